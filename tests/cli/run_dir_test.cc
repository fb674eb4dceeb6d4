// The run folder is built beside its place and renamed into it: a finished run replaces an
// earlier one whole, a failed run leaves its scenario.yaml and error.txt and nothing of the
// earlier run, and hidden folders of killed processes are cleaned up.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/mmsim_process.h"
#include "mm/scenario/scenario.h"

namespace {

namespace fs = std::filesystem;
using ::mm::test::ReadFile;
using ::testing::HasSubstr;
using ::testing::UnorderedElementsAre;

using RunDirTest = ::mm::test::MmsimProcessTest;

std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

TEST_F(RunDirTest, ARunReplacesTheEarlierRunWhole) {
  Write("s.yaml", "name: s\nduration_s: 0.1\n");
  ASSERT_EQ(Mmsim("run s.yaml --out out --no-progress --set seed=1").code, 0);
  // A file the earlier run's folder held that the new run does not write.
  std::ofstream(dir_ / "out" / "s" / "notes.txt") << "from the first run\n";
  const auto r =
      Mmsim("run s.yaml --out out --no-progress --set seed=2 --set outputs.metrics=false");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Outputs: out/s/"));
  EXPECT_THAT(Names(dir_ / "out" / "s"),
              UnorderedElementsAre("scenario.yaml", "timeseries.csv", "timing.csv"));
  EXPECT_EQ(mm::scenario::LoadScenarioFile((dir_ / "out" / "s" / "scenario.yaml").string()).seed,
            2u);
  EXPECT_THAT(Names(dir_ / "out"), UnorderedElementsAre("s"));
}

TEST_F(RunDirTest, AFailedRunLeavesItsScenarioAndTheError) {
  Write("s.yaml", "name: s\nduration_s: 0.5\n");
  ASSERT_EQ(Mmsim("run s.yaml --out out --no-progress --set seed=1").code, 0);
  // An ffmpeg that exits at once (on PATH before any real one): the video, and so the run,
  // fails in its first ticks. Needs a build with OSMesa, as every --video test.
  Write("fakebin/ffmpeg", "#!/bin/sh\nexit 3\n");
  ASSERT_EQ(::chmod((dir_ / "fakebin" / "ffmpeg").c_str(), 0755), 0);
  const auto r =
      Mmsim("run s.yaml --out out --no-progress --set seed=7 --video v.mp4 --size 320x240",
            "PATH='" + (dir_ / "fakebin").string() + ":'\"$PATH\"");
  ASSERT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("ffmpeg"));
  const fs::path run = dir_ / "out" / "s";
  EXPECT_THAT(Names(run), UnorderedElementsAre("scenario.yaml", "error.txt"));
  EXPECT_EQ(mm::scenario::LoadScenarioFile((run / "scenario.yaml").string()).seed, 7u);
  const std::string error = ReadFile(run / "error.txt");
  EXPECT_THAT(error, HasSubstr("This run failed"));
  EXPECT_THAT(error, HasSubstr("ffmpeg"));
  EXPECT_THAT(error, HasSubstr("Repeat it with: mmsim run out/s/scenario.yaml"));
  EXPECT_THAT(Names(dir_ / "out"), UnorderedElementsAre("s"));
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

TEST_F(RunDirTest, HiddenFoldersOfDeadProcessesAreRemoved) {
  // The pid of a process that has exited: a folder it left is stale.
  auto gone = std::make_unique<::mm::test::ChildProcess>(
      std::vector<std::string>{"/bin/true"}, dir_, std::vector<std::string>{},
      dir_ / "true_out.txt", dir_ / "true_err.txt");
  ASSERT_TRUE(gone->Wait(60));
  const std::string dead = std::to_string(gone->pid());
  fs::create_directories(dir_ / "out" / (".s.tmp-" + dead + "-0"));
  fs::create_directories(dir_ / "out" / (".s.old-" + dead + "-3"));
  // A live process's (this test's) and another name's are kept.
  const std::string live = ".s.tmp-" + std::to_string(::getpid()) + "-0";
  fs::create_directories(dir_ / "out" / live);
  fs::create_directories(dir_ / "out" / (".other.tmp-" + dead + "-0"));
  Write("s.yaml", "name: s\nduration_s: 0.1\n");
  ASSERT_EQ(Mmsim("run s.yaml --out out --no-progress").code, 0);
  EXPECT_THAT(Names(dir_ / "out"), UnorderedElementsAre("s", live, ".other.tmp-" + dead + "-0"));
}

// --video into the run's own folder: the video moves into place with the run (and is not
// removed with the earlier run's folder it would otherwise have been written into).
TEST_F(RunDirTest, AVideoInsideTheRunFolderMovesWithIt) {
  ASSERT_TRUE(Have("ffmpeg")) << "ffmpeg not installed; run tools/setup.sh";
  Write("s.yaml", "name: s\nduration_s: 0.5\n");
  for (int i = 0; i < 2; ++i) {  // the second time over an earlier run
    const auto r = Mmsim(
        "run s.yaml --out out --no-progress --video out/s/video.mp4 --size "
        "160x120 --fps 10 --camera fixed");
    ASSERT_EQ(r.code, 0) << r.err << "\nOUT:" << r.out;
    EXPECT_THAT(r.out, HasSubstr("Video: out/s/video.mp4 (5 frames"));
    EXPECT_THAT(Names(dir_ / "out" / "s"),
                UnorderedElementsAre("scenario.yaml", "timeseries.csv", "timing.csv", "metrics.csv",
                                     "video.mp4"));
    EXPECT_GT(fs::file_size(dir_ / "out" / "s" / "video.mp4"), 0u);
  }
}

}  // namespace
