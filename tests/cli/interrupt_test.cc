// SIGTERM and SIGINT sent to a real mmsim process while it runs: the run stops at the end of a
// tick, exits 130 / 143 with one line saying where it stopped, leaves no temporary file, and
// leaves an earlier complete run of the same name as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/mmsim_process.h"
#include "mm/scenario/scenario.h"

namespace {

namespace fs = std::filesystem;
using ::mm::test::ReadFile;
using ::mm::test::WaitFor;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::StartsWith;

using InterruptTest = ::mm::test::MmsimProcessTest;

// Generous: the machine may be busy with other builds and tests.
constexpr double kStartTimeoutS = 180.0;
constexpr double kExitTimeoutS = 60.0;
// Long runs report an output estimate far above the test machine's disk; the tests kill them
// after a few seconds, so the free space is declared (output_space.h).
const std::string kPlentyOfSpace = "MMSIM_TEST_FREE_BYTES=1e15";

// Every path under `root` whose name holds ".tmp" (temporary files and hidden run folders).
std::vector<std::string> Temporaries(const fs::path& root) {
  std::vector<std::string> found;
  if (!fs::exists(root)) return found;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().filename().string().find(".tmp") != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

// Whether the run named `name` is in its loop: its hidden folder holds the timeseries under
// way (created just before the first tick, after the handlers are installed).
bool RunIsUnderWay(const fs::path& out, const std::string& name) {
  std::error_code ec;
  for (fs::directory_iterator it(out, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename().string().rfind("." + name + ".tmp-", 0) == 0 &&
        fs::exists(it->path() / "timeseries.csv.tmp")) {
      return true;
    }
  }
  return false;
}

// Waits until the run `name` under `out` is in its loop, then sends `sig` to the child.
::testing::AssertionResult SignalWhenUnderWay(::mm::test::ChildProcess& child, const fs::path& out,
                                              const std::string& name, int sig) {
  if (!WaitFor([&] { return RunIsUnderWay(out, name) || child.Exited(); }, kStartTimeoutS)) {
    return ::testing::AssertionFailure() << "the run never started: " << child.Err();
  }
  if (child.Exited()) return ::testing::AssertionFailure() << "exited early: " << child.Err();
  if (!child.Signal(sig)) return ::testing::AssertionFailure() << "kill failed";
  return ::testing::AssertionSuccess();
}

TEST_F(InterruptTest, SigtermStopsTheRunAndKeepsTheEarlierOne) {
  Write("long.yaml", "name: long_run\nduration_s: 0.2\n");
  // An earlier complete run of the same name.
  const ::mm::test::ProcessResult first = Mmsim("run long.yaml --out out --no-progress");
  ASSERT_EQ(first.code, 0) << first.err;
  const fs::path run = dir_ / "out" / "long_run";
  const std::string yaml_before = ReadFile(run / "scenario.yaml");
  const std::string metrics_before = ReadFile(run / "metrics.csv");
  const std::string timeseries_before = ReadFile(run / "timeseries.csv");
  ASSERT_FALSE(metrics_before.empty());

  auto child =
      Start({"run", "long.yaml", "--out", "out", "--no-progress", "--set", "duration_s=50000"},
            {kPlentyOfSpace});
  ASSERT_TRUE(child->started());
  ASSERT_TRUE(SignalWhenUnderWay(*child, dir_ / "out", "long_run", SIGTERM));
  const auto signalled = std::chrono::steady_clock::now();
  ASSERT_TRUE(child->Wait(kExitTimeoutS)) << "no exit " << kExitTimeoutS << " s after SIGTERM";
  const double exit_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  RecordProperty("signal_to_exit_ms", static_cast<int>(1000 * exit_s));
  EXPECT_LT(exit_s, 10.0);

  EXPECT_EQ(child->code(), 143) << child->Err();
  // Two lines: the >1 GB estimate at the start, then where the run stopped.
  const std::vector<std::string> lines = ::mm::test::SplitLines(child->Err());
  ASSERT_EQ(lines.size(), 2u) << child->Err();
  EXPECT_THAT(lines[0], HasSubstr("mmsim: long_run: the outputs will take up to "));
  EXPECT_THAT(lines[0], HasSubstr(" GB in 'out'"));
  EXPECT_THAT(lines[1], MatchesRegex("mmsim: interrupted by SIGTERM at t = [0-9]+\\.[0-9]{3} s of "
                                     "50000 s in long_run; nothing written to out/long_run \\(it "
                                     "still holds the earlier run\\)"));
  EXPECT_THAT(Temporaries(dir_ / "out"), ::testing::IsEmpty());
  // The earlier run is whole and of one run: the same bytes, its scenario the 0.2 s one.
  EXPECT_EQ(ReadFile(run / "scenario.yaml"), yaml_before);
  EXPECT_EQ(ReadFile(run / "metrics.csv"), metrics_before);
  EXPECT_EQ(ReadFile(run / "timeseries.csv"), timeseries_before);
  EXPECT_EQ(mm::scenario::LoadScenarioFile((run / "scenario.yaml").string()).duration_s, 0.2);
  // Nothing else next to it (no hidden folder of the stopped run).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "out"), fs::directory_iterator()), 1);
}

TEST_F(InterruptTest, SigintExits130AndLeavesNothing) {
  Write("long.yaml", "name: long_run\nduration_s: 10000\n");
  auto child = Start({"run", "long.yaml", "--out", "out", "--no-progress"}, {kPlentyOfSpace});
  ASSERT_TRUE(SignalWhenUnderWay(*child, dir_ / "out", "long_run", SIGINT));
  ASSERT_TRUE(child->Wait(kExitTimeoutS));
  EXPECT_EQ(child->code(), 130) << child->Err();
  // One line on stderr (the estimate is below 1 GB, so there is no notice).
  EXPECT_THAT(child->Err(), MatchesRegex("mmsim: interrupted by SIGINT at t = [0-9]+\\.[0-9]{3} s "
                                         "of 10000 s in long_run; nothing written to "
                                         "out/long_run\n"));
  EXPECT_THAT(child->Out(), ::testing::IsEmpty());
  EXPECT_TRUE(fs::is_empty(dir_ / "out"));
}

// A suite of three on one worker: a finishes, b is stopped, c never starts.
TEST_F(InterruptTest, SuiteKeepsTheFinishedRunsAndStartsNoMore) {
  Write("suite/a.yaml", "name: a\nduration_s: 0.1\n");
  Write("suite/b.yaml", "name: b\nduration_s: 50000\n");
  Write("suite/c.yaml", "name: c\nduration_s: 0.1\n");
  auto child =
      Start({"suite", "suite", "--out", "out", "--jobs", "1", "--no-progress"}, {kPlentyOfSpace});
  ASSERT_TRUE(SignalWhenUnderWay(*child, dir_ / "out", "b", SIGTERM));
  ASSERT_TRUE(fs::exists(dir_ / "out" / "a" / "metrics.csv"));  // a ran before b started
  ASSERT_TRUE(child->Wait(kExitTimeoutS));
  EXPECT_EQ(child->code(), 143) << child->Err();
  EXPECT_THAT(child->Out(),
              HasSubstr("3 scenarios: 1 ok, 0 failed, 0 bad files; interrupted by SIGTERM: 1 "
                        "stopped, 1 not started;"));
  EXPECT_THAT(child->Err(), MatchesRegex("(.*\n)?mmsim: interrupted by SIGTERM: 1 run finished, 1 "
                                         "stopped \\(b at t = [0-9.]+ s of 50000 s\\), 1 not "
                                         "started; nothing written for those\n"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "a" / "scenario.yaml"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "a" / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "b"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "c"));
  EXPECT_THAT(Temporaries(dir_ / "out"), ::testing::IsEmpty());
  // The summary covers the finished run only.
  const std::string csv = ReadFile(dir_ / "out" / "suite_summary.csv");
  const std::vector<std::string> rows = ::mm::test::SplitLines(csv);
  ASSERT_EQ(rows.size(), 2u) << csv;
  EXPECT_THAT(rows[1], StartsWith("\"a\","));
  EXPECT_THAT(rows[1], HasSubstr(",ok,"));
}

// The same for a sweep, by SIGINT: the point that finished stays, sweep.csv lists it alone.
TEST_F(InterruptTest, SweepStopsAtTheSignal) {
  Write("base.yaml", "name: grid\nduration_s: 0.1\n");
  auto child = Start({"sweep", "base.yaml", "--param", "duration_s=0.1,50000,0.2", "--out", "out",
                      "--jobs", "1", "--no-progress"},
                     {kPlentyOfSpace});
  const fs::path root = dir_ / "out" / "grid";
  ASSERT_TRUE(SignalWhenUnderWay(*child, root, "grid_duration_s-50000", SIGINT));
  ASSERT_TRUE(child->Wait(kExitTimeoutS));
  EXPECT_EQ(child->code(), 130) << child->Err();
  EXPECT_THAT(child->Out(), HasSubstr("interrupted by SIGINT: 1 stopped, 1 not started"));
  EXPECT_TRUE(fs::exists(root / "grid_duration_s-0.1" / "metrics.csv"));
  EXPECT_FALSE(fs::exists(root / "grid_duration_s-50000"));
  EXPECT_FALSE(fs::exists(root / "grid_duration_s-0.2"));
  EXPECT_THAT(Temporaries(dir_ / "out"), ::testing::IsEmpty());
  const std::vector<std::string> rows = ::mm::test::SplitLines(ReadFile(root / "sweep.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_THAT(rows[1], StartsWith("\"0.1\",\"grid_duration_s-0.1\",ok,"));
}

// reproduce: the finished figure run stays and runs.csv lists it alone; no report is made.
TEST_F(InterruptTest, ReproduceKeepsTheFinishedRunsAndMakesNoReport) {
  Write("scenarios/fig8_a.yaml", "name: a\nduration_s: 0.1\n");
  Write("scenarios/fig9_b.yaml", "name: b\nduration_s: 50000\n");
  fs::copy(source_ / "scenarios/paper/reproduce.yaml", dir_ / "scenarios" / "reproduce.yaml");
  auto child = Start(
      {"reproduce", "--scenarios", "scenarios", "--out", "out", "--jobs", "1", "--no-progress"},
      {kPlentyOfSpace});
  const fs::path figures = dir_ / "out" / "figures";
  ASSERT_TRUE(SignalWhenUnderWay(*child, figures, "b", SIGTERM));
  ASSERT_TRUE(child->Wait(kExitTimeoutS));
  EXPECT_EQ(child->code(), 143) << child->Err();
  EXPECT_THAT(child->Out(), HasSubstr("2 runs: 1 ok, 0 failed, 0 bad files; interrupted by "
                                      "SIGTERM: 1 stopped, 0 not started;"));
  EXPECT_THAT(child->Out(), HasSubstr("report.md not updated (interrupted)"));
  EXPECT_THAT(child->Err(), HasSubstr("mmsim: interrupted by SIGTERM: 1 run finished, 1 stopped "
                                      "(figures/b at t = "));
  EXPECT_TRUE(fs::exists(figures / "a" / "metrics.csv"));
  EXPECT_FALSE(fs::exists(figures / "b"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "report.md"));
  EXPECT_THAT(Temporaries(dir_ / "out"), ::testing::IsEmpty());
  const std::vector<std::string> rows = ::mm::test::SplitLines(ReadFile(dir_ / "out" / "runs.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_THAT(rows[1], StartsWith("\"a\",figure,"));
  EXPECT_THAT(rows[1], HasSubstr(",ok,"));
}

}  // namespace
