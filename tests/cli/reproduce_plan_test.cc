// The reproduce plan (scenarios/paper/reproduce.yaml, src/cli/reproduce_plan.*): what its
// entries make of the scenario files, and its mistakes, each refused with exit 2 and one line
// naming file:line:column and the key before anything runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/mmsim_process.h"

namespace {

namespace fs = std::filesystem;
using ::mm::test::ReadFile;
using ::mm::test::ScenarioFilesUnder;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

using Result = ::mm::test::ProcessResult;

class ReproducePlanTest : public ::mm::test::MmsimProcessTest {
 protected:
  // reproduce over scen/ with `plan` as its reproduce.yaml and one scenario, fig8_a.yaml.
  Result Reproduce(const std::string& plan) {
    Write("scen/fig8_a.yaml", "name: a\nduration_s: 0.1\n");
    Write("scen/reproduce.yaml", plan);
    return Mmsim("reproduce --scenarios scen --out out --no-progress --python /bin/true");
  }
  // A refused plan: exit 2, `message` on one line of stderr, nothing run or written.
  void ExpectRefused(const std::string& plan, const std::string& message) {
    const Result r = Reproduce(plan);
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr("mmsim: error: scen/reproduce.yaml:" + message)) << plan;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << plan;
  }
};

const std::string kFigures = "  - files: \"*\"\n    group: figure\n    seeds: scenario\n";

TEST_F(ReproducePlanTest, EntriesDecideSeedsGridsFoldersAndVideo) {
  Write("scen/t_a.yaml", "name: t_a\nduration_s: 0.1\n");
  Write("scen/sub/g.yaml", "name: g\nduration_s: 0.1\nseed: 9\n");
  Write("scen/skip.yaml", "name: skip\nduration_s: 0.1\n");
  Write("scen/reproduce.yaml",
        "runs:\n"
        "  - files: t_*\n    group: table\n    seeds: command_line\n    out: s{seed}/x\n"
        "  - files: [nothing*, sub/*]\n    group: figure\n    seeds: scenario\n    out: f\n"
        "    grid: [\"controller.manipulability.weight=0,5\"]\n");
  const Result r = Mmsim(
      "reproduce --scenarios-dir scen --out out --seeds 4,5 --no-progress --python /bin/true");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("scen/skip.yaml: no entry of scen/reproduce.yaml matches it; not "
                               "run"));
  EXPECT_THAT(r.out, AllOf(HasSubstr("4 runs: 4 ok"), HasSubstr("Report: out/report.md")));
  const std::vector<std::string> rows = ::mm::test::SplitLines(ReadFile(dir_ / "out" / "runs.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], "name,group,seed,scenario,run_dir,status,wall_time_s,sim_time_s,video,error");
  // In file order (sub/g.yaml before t_a.yaml), each file's seeds, then its grid points.
  EXPECT_THAT(rows[1], HasSubstr("\"g_weight-0\",figure,9,\"sub/g.yaml\",\"f/g_weight-0\",ok,"));
  EXPECT_THAT(rows[2], HasSubstr("\"g_weight-5\",figure,9,\"sub/g.yaml\",\"f/g_weight-5\",ok,"));
  EXPECT_THAT(rows[3], HasSubstr("\"t_a\",table,4,\"t_a.yaml\",\"s4/x/t_a\",ok,"));
  EXPECT_THAT(rows[4], HasSubstr("\"t_a\",table,5,\"t_a.yaml\",\"s5/x/t_a\",ok,"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "s5" / "x" / "t_a" / "metrics.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "f" / "skip"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "figures"));
}

TEST_F(ReproducePlanTest, UnknownKeysAreRefusedWithTheClosestKey) {
  ExpectRefused("runs:\n  - files: \"*\"\n    group: figure\n    seed: scenario\n    out: f\n",
                "4:5: runs[0].seed: unknown key 'seed' in runs[0]; did you mean 'seeds'? "
                "[valid: files, group, seeds, out, video, grid, fault_free_twin]");
  ExpectRefused("run:\n" + kFigures + "    out: f\n",
                "1:1: run: unknown key 'run' at the top level; did you mean 'runs'? [valid: "
                "runs]");
  ExpectRefused(
      "runs:\n  - files: \"*\"\n    group: figure\n    group: table\n    seeds: scenario\n"
      "    out: f\n",
      "4:5: runs[0].group: given twice (also at line 3)");
}

TEST_F(ReproducePlanTest, BadValuesNameTheChoices) {
  ExpectRefused("runs:\n  - files: \"*\"\n    group: figure\n    seeds: each\n    out: f\n",
                "4:12: runs[0].seeds: expected one of [command_line, scenario], found 'each'");
  ExpectRefused("runs:\n  - files: \"*\"\n    group: figures\n    seeds: scenario\n    out: f\n",
                "3:12: runs[0].group: expected one of [table, figure, faults, robots], found "
                "'figures'");
  ExpectRefused("runs:\n" + kFigures + "    out: f\n    fault_free_twin: yes\n",
                "6:22: runs[0].fault_free_twin: expected one of [true, false], found 'yes'");
  ExpectRefused("runs:\n" + kFigures + "    out: f\n    video: yes\n",
                "6:12: runs[0].video: expected one of [all, first_seed, none], found 'yes'");
  ExpectRefused("runs:\n  - files: []\n    group: figure\n    seeds: scenario\n    out: f\n",
                "2:12: runs[0].files: expected at least one value, found an empty list");
  ExpectRefused("runs:\n" + kFigures + "    out:\n",
                "5:5: runs[0].out: expected a value, found nothing");
  ExpectRefused("runs:\n" + kFigures + "    out: {a: 1}\n",
                "5:10: runs[0].out: expected a value, found a map");
}

TEST_F(ReproducePlanTest, MissingKeysAndEmptyPlans) {
  ExpectRefused("runs:\n  - files: \"*\"\n    group: figure\n    seeds: scenario\n",
                "2:5: runs[0]: missing key 'out' [keys: files, group, seeds, out, video, grid, "
                "fault_free_twin]");
  ExpectRefused("runs: []\n", "1:7: runs: expected a list of entries, found an empty list");
  ExpectRefused("runs:\n  - figures\n",
                "2:5: runs[0]: expected a map of [files, group, seeds, out, video, grid, "
                "fault_free_twin], found "
                "'figures'");
  const Result empty = Reproduce("");
  EXPECT_EQ(empty.code, 2);
  EXPECT_THAT(empty.err, HasSubstr("scen/reproduce.yaml: expected a map of [runs], found nothing"));
}

TEST_F(ReproducePlanTest, OutFoldersAndSeedsMustAgree) {
  ExpectRefused(
      "runs:\n  - files: \"*\"\n    group: table\n    seeds: command_line\n    out: tables\n",
      "5:10: runs[0].out: expected a folder with {seed} in it for seeds: command_line (each "
      "seed's runs go to their own folder), found 'tables'");
  ExpectRefused("runs:\n" + kFigures + "    out: f{seed}\n",
                "5:10: runs[0].out: {seed} needs seeds: command_line, found 'f{seed}'");
  ExpectRefused("runs:\n" + kFigures + "    out: f\n    video: first_seed\n",
                "6:12: runs[0].video: first_seed needs seeds: command_line");
  for (const std::string out : {"../up", "/abs", "a//b", "./a"}) {
    ExpectRefused("runs:\n" + kFigures + "    out: \"" + out + "\"\n",
                  "5:10: runs[0].out: expected a relative folder below OUT (no empty, '.' or "
                  "'..' parts), found '" +
                      out + "'");
  }
}

TEST_F(ReproducePlanTest, GridMistakesNameTheItem) {
  const std::string entry = "runs:\n" + kFigures + "    out: f\n    grid:\n";
  ExpectRefused(entry + "      - seed=1,2\n      - seed\n",
                "8:9: runs[0].grid[1]: seed: expected KEY=v1,v2,...");
  ExpectRefused(entry + "      - seed=1,2,1\n",
                "7:9: runs[0].grid[0]: seed=1,2,1: the value '1' is given twice");
  std::string big = "seed=0", small = "duration_s=1";
  for (int i = 1; i < 101; ++i) big += "," + std::to_string(i);
  for (int i = 2; i <= 100; ++i) small += "," + std::to_string(i);
  ExpectRefused(entry + "      - " + big + "\n      - " + small + "\n",
                "7:7: runs[0].grid: the grid has 101 x 100 = 1.01e+04 points; expected at most "
                "10000 (one run each)");
}

TEST_F(ReproducePlanTest, SyntaxErrorsAndAMissingPlan) {
  const Result syntax = Reproduce("runs: [\n");
  EXPECT_EQ(syntax.code, 2);
  EXPECT_THAT(syntax.err, HasSubstr("mmsim: error: scen/reproduce.yaml:"));
  EXPECT_THAT(syntax.err, HasSubstr(": YAML syntax error: "));
  ExpectRefused("runs:\n" + kFigures + "    out: f\n---\nruns: []\n",
                "7:1: expected one YAML document, found 2 (a '---' line)");
  fs::remove(dir_ / "scen" / "reproduce.yaml");
  const Result missing = Mmsim("reproduce --scenarios scen --out out --no-progress");
  EXPECT_EQ(missing.code, 2);
  EXPECT_THAT(missing.err, HasSubstr("mmsim: error: scen/reproduce.yaml: cannot open the "
                                     "reproduce plan"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(ReproducePlanTest, APlanThatRunsNothingIsRefused) {
  const Result r = Reproduce(
      "runs:\n  - {files: table*, group: table, seeds: command_line, out: "
      "\"s{seed}\"}\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("scen/fig8_a.yaml: no entry of scen/reproduce.yaml matches it"));
  EXPECT_THAT(r.err, HasSubstr("mmsim: error: scen/reproduce.yaml: no scenario file of scen "
                               "matches an entry"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// 100 seeds of a 1001-point grid are 100100 runs, above the bound; refused before any load.
TEST_F(ReproducePlanTest, ThePlansRunsAreBounded) {
  std::string weights = "0";
  for (int i = 1; i <= 1000; ++i) weights += "," + std::to_string(i);
  std::string seeds = "1";
  for (int i = 2; i <= 100; ++i) seeds += "," + std::to_string(i);
  Write("scen/t.yaml", "name: t\nduration_s: 0.1\n");
  Write("scen/reproduce.yaml",
        "runs:\n  - files: \"*\"\n    group: table\n    seeds: command_line\n    out: "
        "\"s{seed}\"\n    grid: [\"controller.manipulability.weight=" +
            weights + "\"]\n");
  const Result r = Mmsim("reproduce --scenarios scen --out out --no-progress --seeds " + seeds);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("mmsim: error: scen/reproduce.yaml with 100 seeds makes 100100 "
                               "runs; expected at most 100000"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// The paper's plan runs every paper scenario, and the fault plan every fault scenario (beside
// its fault-free twin): each file matches an entry, none is left out.
TEST_F(ReproducePlanTest, ThePaperPlanCoversEveryPaperScenario) {
  const Result r = Mmsim(
      "reproduce --out out --seeds 1 --no-progress --python /bin/true --set duration_s=0.008");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("not run")));
  // 19 Table runs, 14 of the Fig. 10 grid, the other 7 figure files once; each fault file
  // twice (as it is and its fault-free twin).
  const int fault_files = static_cast<int>(
      ScenarioFilesUnder(fs::path(MMSIM_SOURCE_DIR) / "scenarios" / "faults").size());
  ASSERT_GE(fault_files, 11);  // one per fault type at least
  // And every file of scenarios/robots/ once (its plan beside the paper's).
  const int robot_files = static_cast<int>(
      ScenarioFilesUnder(fs::path(MMSIM_SOURCE_DIR) / "scenarios" / "robots").size());
  ASSERT_GE(robot_files, 20);  // 5 on each of the 4 robots, and the force steps
  const std::string runs = std::to_string(40 + 2 * fault_files + robot_files);
  EXPECT_THAT(r.out, HasSubstr(runs + " runs: " + runs + " ok"));
  const Result no_faults = Mmsim(
      "reproduce --out out2 --seeds 1 --no-progress --python /bin/true --set duration_s=0.008 "
      "--no-faults");
  ASSERT_EQ(no_faults.code, 0) << no_faults.err;
  const std::string no_fault_runs = std::to_string(40 + robot_files);
  EXPECT_THAT(no_faults.out, HasSubstr(no_fault_runs + " runs: " + no_fault_runs + " ok"));
}

// fault_free_twin: each run again with faults=[], named <name>_fault_free, beside it.
TEST_F(ReproducePlanTest, AFaultFreeTwinRunsBesideEachRun) {
  Write("f/x.yaml",
        "name: x\nduration_s: 0.2\nfaults: [{type: command_drop, t_s: 0, duration_s: 0.1}]\n");
  Write("f/reproduce.yaml",
        "runs:\n  - {files: \"*\", group: faults, seeds: scenario, out: ff, fault_free_twin: "
        "true}\n");
  Write("scen/fig8_a.yaml", "name: a\nduration_s: 0.1\n");
  Write("scen/reproduce.yaml", "runs:\n" + kFigures + "    out: f\n");
  const Result ok =
      Mmsim("reproduce --scenarios scen --faults f --out out --no-progress --python /bin/true");
  ASSERT_EQ(ok.code, 0) << ok.err;
  const std::vector<std::string> rows = ::mm::test::SplitLines(ReadFile(dir_ / "out" / "runs.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_THAT(rows[2], AllOf(HasSubstr("\"x\",faults,"), HasSubstr(",\"x.yaml\",\"ff/x\",ok,")));
  EXPECT_THAT(rows[3], AllOf(HasSubstr("\"x_fault_free\",faults,"),
                             HasSubstr(",\"x.yaml\",\"ff/x_fault_free\",ok,")));
  EXPECT_THAT(ReadFile(dir_ / "out/ff/x_fault_free/scenario.yaml"), Not(HasSubstr("command_drop")));
  EXPECT_THAT(ReadFile(dir_ / "out/ff/x/scenario.yaml"), HasSubstr("command_drop"));
  const Result both = Mmsim("reproduce --scenarios scen --faults f --no-faults --out o2");
  EXPECT_EQ(both.code, 2);
}

TEST_F(ReproducePlanTest, SuiteLeavesThePlanOut) {
  Write("suite/a.yaml", "name: a\nduration_s: 0.1\n");
  Write("suite/reproduce.yaml", "runs:\n" + kFigures + "    out: f\n");
  const Result r = Mmsim("suite suite --out out --no-progress");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("1 scenarios: 1 ok, 0 failed, 0 bad files"));
}

}  // namespace
