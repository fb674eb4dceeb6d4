// mmsim study run / merge / replay on the built binary: shards merge to the single process's
// table byte for byte, --resume reruns exactly the torn and missing trials, a replayed trial
// gives the trial's metrics, and failures are reported, never dropped.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/files.h"
#include "common/mmsim_process.h"

namespace {

namespace fs = std::filesystem;
using ::mm::test::ReadFile;
using ::testing::HasSubstr;

class StudyCli : public ::mm::test::MmsimProcessTest {
 protected:
  // tests/slurm/study_40.yaml (3 s slalom trials), its first `trials`.
  std::string Study() const { return "'" + (source_ / "tests/slurm/study_40.yaml").string() + "'"; }
  fs::path Folder(const std::string& out) const { return dir_ / out / "slurm_40"; }
};

TEST_F(StudyCli, ShardsMergeToTheSingleProcessTableByteForByte) {
  const auto whole = Mmsim("study run " + Study() + " --trials 7 --out whole --jobs 2 --no-progress");
  ASSERT_EQ(whole.code, 0) << whole.err;
  EXPECT_THAT(whole.out, HasSubstr("Study slurm_40: 7 trials, 7 ok"));
  for (int k = 0; k < 3; ++k) {
    const auto shard = Mmsim("study run " + Study() + " --trials 7 --out shards --shard " +
                             std::to_string(k) + "/3 --jobs 1 --no-progress");
    ASSERT_EQ(shard.code, 0) << shard.err;
    EXPECT_FALSE(fs::exists(Folder("shards") / "trials.csv"));  // a shard writes no table
  }
  const auto merged = Mmsim("study merge shards");
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(ReadFile(Folder("shards") / "trials.csv"), ReadFile(Folder("whole") / "trials.csv"));
  EXPECT_EQ(ReadFile(Folder("shards") / "summary.csv"), ReadFile(Folder("whole") / "summary.csv"));
  EXPECT_EQ(mm::test::SplitLines(ReadFile(Folder("whole") / "trials.csv")).size(), 8u);
  // Every trial's manifest names the build, MuJoCo, the scenario's hash, seed, host and time.
  const std::string manifest = ReadFile(Folder("whole") / "trials/slurm_40_00003/manifest.json");
  for (const char* key : {"\"mmsim_version\"", "\"git_commit\"", "\"mujoco_version\": \"2.2.2\"",
                          "\"scenario_hash\"", "\"seed\"", "\"host\"", "\"wall_time_s\"",
                          "\"status\": \"ok\""}) {
    EXPECT_THAT(manifest, HasSubstr(key));
  }
  // Shards in separate folders merge too.
  ASSERT_EQ(Mmsim("study run " + Study() + " --trials 7 --out a --shard 0/2 --no-progress").code, 0);
  ASSERT_EQ(Mmsim("study run " + Study() + " --trials 7 --out b --shard 1/2 --no-progress").code, 0);
  ASSERT_EQ(Mmsim("study merge a b --out ab").code, 0);
  EXPECT_EQ(ReadFile(Folder("ab") / "trials.csv"), ReadFile(Folder("whole") / "trials.csv"));
}

TEST_F(StudyCli, MissingAndTornTrialsAreReportedAndResumeRerunsExactlyThem) {
  ASSERT_EQ(Mmsim("study run " + Study() + " --trials 5 --out r --no-progress").code, 0);
  const std::string before = ReadFile(Folder("r") / "trials.csv");
  fs::remove_all(Folder("r") / "trials/slurm_40_00001");                    // an unfinished shard
  std::ofstream(Folder("r") / "trials/slurm_40_00003/metrics.csv", std::ios::app) << "x";  // torn
  const auto merged = Mmsim("study merge r");
  EXPECT_EQ(merged.code, 1);
  EXPECT_THAT(merged.err, HasSubstr("trial 1 missing"));
  EXPECT_THAT(merged.err, HasSubstr("trial 3 torn"));
  EXPECT_THAT(ReadFile(Folder("r") / "trials.csv"), HasSubstr("\n1,,,missing,"));
  const auto resumed = Mmsim("study run " + Study() + " --trials 5 --out r --resume --no-progress");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("3 already done (--resume)"));
  EXPECT_THAT(resumed.out, HasSubstr("2 ok, 0 failed, 0 bad, 3 resumed"));
  EXPECT_EQ(ReadFile(Folder("r") / "trials.csv"), before);
}

TEST_F(StudyCli, AReplayedTrialGivesTheTrialsMetrics) {
  ASSERT_EQ(Mmsim("study run " + Study() + " --trials 3 --out s --no-progress").code, 0);
  const auto replay = Mmsim("study replay " + Study() + " --trial 2 --out replay");
  ASSERT_EQ(replay.code, 0) << replay.err;
  const auto run = Mmsim("run replay/slurm_40_00002.yaml --out rerun --no-progress");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(ReadFile(dir_ / "rerun/slurm_40_00002/metrics.csv"),
            ReadFile(Folder("s") / "trials/slurm_40_00002/metrics.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "rerun/slurm_40_00002/timeseries.csv"));  // the replay records it
}

TEST_F(StudyCli, BadInputExitsTwoWithFileLineAndKey) {
  const std::string bad = Write("bad.yaml", "scenario: nowhere.yaml\ntrials: many\n");
  const auto r = Mmsim("study run " + bad);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:2:9: trials: expected an integer"));
  EXPECT_EQ(Mmsim("study run " + Study() + " --shard 3/3").code, 2);
  EXPECT_EQ(Mmsim("study run " + Study() + " --shard x").code, 2);
  EXPECT_EQ(Mmsim("study merge nothing_here").code, 2);
  EXPECT_EQ(Mmsim("study replay " + Study() + " --trial 40").code, 2);
  // Two different studies never share a folder.
  ASSERT_EQ(Mmsim("study run " + Study() + " --trials 2 --out o --no-progress").code, 0);
  const auto other = Mmsim("study run " + Study() + " --trials 3 --out o --no-progress");
  EXPECT_EQ(other.code, 2);
  EXPECT_THAT(other.err, HasSubstr("holds the trials of another study"));
}

}  // namespace
