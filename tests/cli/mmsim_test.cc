// Runs the built mmsim binary ($MMSIM_BINARY_DIR/mmsim) and checks exit codes and messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/files.h"
#include "common/mmsim_process.h"
#include "mm/scenario/scenario.h"

namespace {

namespace fs = std::filesystem;
using ::mm::test::ReadFile;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

using Result = ::mm::test::ProcessResult;
using MmsimTest = ::mm::test::MmsimProcessTest;

TEST_F(MmsimTest, TopLevelHelp) {
  const Result r = Mmsim("--help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, AllOf(HasSubstr("run"), HasSubstr("suite"), HasSubstr("--version"),
                           HasSubstr("Exit codes")));
}

TEST_F(MmsimTest, RunHelp) {
  const Result r = Mmsim("run --help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, AllOf(HasSubstr("FILE"), HasSubstr("--out"), HasSubstr("--set"),
                           HasSubstr("key.path=value"), HasSubstr("--no-progress")));
}

TEST_F(MmsimTest, SuiteHelp) {
  const Result r = Mmsim("suite --help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, AllOf(HasSubstr("DIR"), HasSubstr("--out"), HasSubstr("--jobs"),
                           HasSubstr("--set"), HasSubstr("--recursive")));
}

TEST_F(MmsimTest, Version) {
  const Result r = Mmsim("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("mmsim "));
}

TEST_F(MmsimTest, BadCommandLineExits2) {
  EXPECT_EQ(Mmsim("").code, 2);
  EXPECT_EQ(Mmsim("run").code, 2);  // FILE missing
  EXPECT_EQ(Mmsim("frobnicate").code, 2);
  EXPECT_EQ(Mmsim("run x.yaml --bogus").code, 2);
  EXPECT_EQ(Mmsim("suite . --jobs 0").code, 2);
}

TEST_F(MmsimTest, BadScenarioFileExits2WithTheMessageAlone) {
  Write("bad.yaml", "name: bad\ncontroller:\n  Qx: [1, 1, 1, 1, 1, 1]\n");
  const Result r = Mmsim("run bad.yaml --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:3:3: controller.Qx: unknown key 'Qx' in controller; did "
                               "you mean 'Q'? [valid: Q, R,"));
  // One line, nothing else (no stack, no "terminate called").
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));  // nothing is written for a bad file
}

TEST_F(MmsimTest, OtherScenarioMistakesExit2) {
  Write("range.yaml", "duration_s: -1\n");
  Result r = Mmsim("run range.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("range.yaml:1:13: duration_s: expected a finite number > 0, found -1"));
  Write("syntax.yaml", "controller: {Q: [1, 2\n");
  r = Mmsim("run syntax.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("syntax.yaml:"));
  EXPECT_THAT(r.err, HasSubstr("YAML syntax error"));
  r = Mmsim("run missing.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing.yaml: cannot open scenario file"));
}

TEST_F(MmsimTest, UnknownSetKeyExits2) {
  Write("ok.yaml", "name: ok\nduration_s: 0.1\n");
  const Result r = Mmsim("run ok.yaml --set controller.Qx=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--set controller.Qx=1: unknown key 'Qx' in controller; did you "
                               "mean 'Q'?"));
}

TEST_F(MmsimTest, BadSetSyntaxExits2) {
  Write("ok.yaml", "name: ok\nduration_s: 0.1\n");
  const Result r = Mmsim("run ok.yaml --set duration_s");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--set duration_s: expected key.path=value, found no '='"));
}

TEST_F(MmsimTest, SuiteWithOnlyBadFilesExits2) {
  Write("suite/a.yaml", "name: a\nduraton_s: 1\n");
  const Result r = Mmsim("suite suite --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("a.yaml:2:1: duraton_s: unknown key 'duraton_s' at the top level; "
                               "did you mean 'duration_s'?"));
  EXPECT_THAT(r.out, HasSubstr("bad file"));
}

TEST_F(MmsimTest, SuiteWithoutScenariosExits2) {
  fs::create_directories(dir_ / "empty");
  Result r = Mmsim("suite empty");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("empty: no *.yaml scenario files"));
  r = Mmsim("suite no_such_dir");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("no_such_dir: expected a folder of *.yaml scenario files"));
}

// End to end through the lead's runner and the MuJoCo world: a 0.1 s scenario.
TEST_F(MmsimTest, RunWritesTheOutputFolder) {
  Write("short.yaml", "name: short_run\nduration_s: 0.1\ntask: {trajectory: {type: figure8}}\n");
  const Result r = Mmsim("run short.yaml --out results --set seed=5 --no-progress");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path run_dir = dir_ / "results" / "short_run";
  EXPECT_TRUE(fs::exists(run_dir / "scenario.yaml"));
  EXPECT_TRUE(fs::exists(run_dir / "metrics.csv"));
  EXPECT_THAT(r.out, AllOf(HasSubstr("short_run"), HasSubstr("metric"),
                           HasSubstr("Outputs: results/short_run/")));
  // No temporary files left behind.
  for (const auto& e : fs::directory_iterator(run_dir)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  }
  // The effective scenario reproduces the run: it holds the override.
  const mm::scenario::Scenario s =
      mm::scenario::LoadScenarioFile((run_dir / "scenario.yaml").string());
  EXPECT_EQ(s.name, "short_run");
  EXPECT_EQ(s.seed, 5u);
  EXPECT_EQ(s.duration_s, 0.1);
  EXPECT_EQ(s.task.trajectory.type, mm::control::TrajectoryType::kFigure8);
}

TEST_F(MmsimTest, SweepRunsTheGridAndWritesOneTable) {
  Write("base.yaml", "name: grid\nduration_s: 0.1\ntask: {trajectory: {type: figure8}}\n");
  const Result r = Mmsim(
      "sweep base.yaml --param controller.manipulability.mode=objective,constraint "
      "--param controller.manipulability.weight=0,5,50 --param 'controller.Q=[1,1,1,0,0,0],1' "
      "--out results --jobs 2 --set seed=3 --no-progress");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path root = dir_ / "results" / "grid";
  const std::string csv = ReadFile(root / "sweep.csv");
  // A header and 2 x 3 x 2 rows, the first parameter varying slowest.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13) << csv;
  EXPECT_THAT(csv, AllOf(HasSubstr("\"controller.manipulability.mode\",\"controller.manipulability"
                                   ".weight\",\"controller.Q\",name,status,wall_time_s,"
                                   "rms_pos_err_mm"),
                         HasSubstr("\n\"objective\",\"0\",\"[1,1,1,0,0,0]\",\"grid_mode-objective_"
                                   "weight-0_Q-_1_1_1_0_0_0_\",ok,"),
                         HasSubstr("\n\"constraint\",\"50\",\"1\",\"grid_mode-constraint_"
                                   "weight-50_Q-1\",ok,")));
  EXPECT_THAT(r.out, AllOf(HasSubstr("12 grid points: 12 ok"), HasSubstr("mean_manipulability"),
                           HasSubstr("Sweep table: results/grid/sweep.csv")));
  // Each point is a run folder whose effective scenario holds its values and the --set.
  const mm::scenario::Scenario s = mm::scenario::LoadScenarioFile(
      (root / "grid_mode-constraint_weight-5_Q-_1_1_1_0_0_0_" / "scenario.yaml").string());
  EXPECT_EQ(s.controller.manipulability, mm::control::ManipulabilityMode::kConstraint);
  EXPECT_EQ(s.controller.manipulability_weight, 5.0);
  EXPECT_EQ(s.controller.Q_diag[3], 0.0);
  EXPECT_EQ(s.seed, 3u);
  for (const auto& e : fs::directory_iterator(root)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  }
}

TEST_F(MmsimTest, SweepMistakesExit2) {
  Write("base.yaml", "duration_s: 0.1\n");
  EXPECT_EQ(Mmsim("sweep base.yaml --out results").code, 2);  // no --param
  const Result no_eq = Mmsim("sweep base.yaml --param seed --out results");
  EXPECT_EQ(no_eq.code, 2);
  EXPECT_THAT(no_eq.err, HasSubstr("--param seed: expected KEY=v1,v2,..."));
  const Result bad_key = Mmsim("sweep base.yaml --param controller.Qx=1,2 --out results");
  EXPECT_EQ(bad_key.code, 2);
  EXPECT_THAT(bad_key.err, HasSubstr("controller.Qx"));
  const Result twice = Mmsim("sweep base.yaml --param seed=1,2,1 --out results");
  EXPECT_EQ(twice.code, 2);
  EXPECT_THAT(twice.err, HasSubstr("--param seed=1,2,1: the value '1' is given twice"));
  EXPECT_FALSE(fs::exists(dir_ / "results" / "base" / "sweep.csv"));
}

TEST_F(MmsimTest, SuiteReportsAnUnreadableEntryAndRunsTheRest) {
  Write("suite/a.yaml", "name: a\nduration_s: 0.1\n");
  fs::create_symlink("loop2.yaml", dir_ / "suite" / "loop1.yaml");
  fs::create_symlink("loop1.yaml", dir_ / "suite" / "loop2.yaml");
  const Result r = Mmsim("suite suite --out out --no-progress");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("loop1.yaml: cannot open scenario file"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "a" / "metrics.csv"));
}

TEST_F(MmsimTest, SuiteRunsEveryScenarioAndReportsFailures) {
  Write("suite/a.yaml", "name: a\nduration_s: 0.1\n");
  Write("suite/b.yaml", "name: b\nduration_s: 0.1\n");
  Write("suite/c.yaml", "name: c\nfoo: 1\n");  // bad: the others still run
  const Result r = Mmsim("suite suite --out out --jobs 2 --no-progress");
  EXPECT_EQ(r.code, 2) << r.err;  // no run failed, one file was bad
  EXPECT_TRUE(fs::exists(dir_ / "out" / "a" / "metrics.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "b" / "metrics.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "c"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "suite_summary.csv"));
  EXPECT_THAT(r.out, AllOf(HasSubstr("3 scenarios: 2 ok, 0 failed, 1 bad files")));
  EXPECT_THAT(r.err, HasSubstr("c.yaml:2:1: foo: unknown key 'foo'"));
  EXPECT_THAT(r.err, Not(HasSubstr("FAILED")));
}

}  // namespace
