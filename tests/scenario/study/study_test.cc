// Study files (mm/scenario/study.h): the draws are a pure function of (file, master seed,
// trial), stay inside their distributions, expand [*] against the drawn scenario, and a bad
// file is reported at its line and key. Also the summary's statistics (study_summary.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "common/files.h"
#include "common/metrics_lookup.h"
#include "common/thrown_message.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/study/study.h"
#include "mm/scenario/study/study_summary.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class StudyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::CleanTempPath("mm_study_", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A study over the Fig. 8 slalom (four posts) with `body` after the scenario line.
  std::string Write(const std::string& body, const std::string& name = "s.yaml") const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << "scenario: " << test::PaperScenario("fig8_slalom.yaml") << "\n" << body;
    return p.string();
  }

  std::string LoadError(const std::string& body) const {
    try {
      LoadStudyFile(Write(body));
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "(no error)";
  }

  static std::string Value(const TrialDraw& d, const std::string& path) {
    for (const auto& [p, v] : d.values) {
      if (p == path) return v;
    }
    return "(not drawn)";
  }

  fs::path dir_;
};

TEST_F(StudyTest, DrawsArePureFunctionsOfTheTrialAndTheMasterSeed) {
  const Study s = LoadStudyFile(Write(
      "trials: 100\nseed: 3\nvary:\n  environment.obstacles[1].radius_m: {uniform: [0.05, 0.15]}\n"));
  const TrialDraw a = DrawTrial(s, 17), b = DrawTrial(s, 17), c = DrawTrial(s, 18);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_NE(a.values, c.values);
  EXPECT_NE(a.seed, c.seed);
  Study other = s;
  other.seed = 4;
  EXPECT_NE(DrawTrial(other, 17).values, a.values);
  // The stream is mt19937_64 seeded by std::seed_seq, both fixed by the C++ standard: these
  // are the numbers on every conforming platform. A change here changes every study's trials.
  EXPECT_EQ(a.seed, 424643894u);
  EXPECT_EQ(Value(a, "environment.obstacles[1].radius_m"), "0.06879113644213719");
}

TEST_F(StudyTest, EveryDistributionStaysInItsRange) {
  const Study s = LoadStudyFile(Write(
      "trials: 400\nvary:\n"
      "  environment.obstacles[0].radius_m: {uniform: [0.05, 0.15]}\n"
      "  sim.latency_ticks: {integer: [1, 3]}\n"
      "  environment.obstacles[1].radius_m: {normal: {mean: 0.1, sd: 0.05, min: 0.08, max: 0.2}}\n"
      "  environment.obstacles[2].radius_m: {choice: [0.07, {uniform: [0.2, 0.3]}]}\n"));
  std::set<std::string> ticks;
  int picked_literal = 0;
  for (int i = 0; i < s.trials; ++i) {
    const TrialDraw d = DrawTrial(s, i);
    const double u = std::stod(Value(d, "environment.obstacles[0].radius_m"));
    EXPECT_GE(u, 0.05);
    EXPECT_LT(u, 0.15);
    ticks.insert(Value(d, "sim.latency_ticks"));
    const double n = std::stod(Value(d, "environment.obstacles[1].radius_m"));
    EXPECT_GE(n, 0.08);
    EXPECT_LE(n, 0.2);
    const double c = std::stod(Value(d, "environment.obstacles[2].radius_m"));
    EXPECT_TRUE(c == 0.07 || (c >= 0.2 && c < 0.3)) << c;
    picked_literal += c == 0.07;
  }
  EXPECT_EQ(ticks, (std::set<std::string>{"1", "2", "3"}));  // both ends are drawn
  EXPECT_GT(picked_literal, 150);                            // about half of 400
  EXPECT_LT(picked_literal, 250);
  // The draws reach the scenario.
  const TrialDraw d = DrawTrial(s, 5);
  const Scenario sc = TrialScenario(s, d);
  EXPECT_EQ(std::to_string(sc.sim.actuation.latency_ticks), Value(d, "sim.latency_ticks"));
  EXPECT_EQ(sc.name, "s_00005");
  EXPECT_EQ(sc.seed, d.seed);
  EXPECT_FALSE(sc.outputs.timeseries);  // a study writes no timeseries unless it asks
}

TEST_F(StudyTest, WildcardsExpandOverTheListAsDrawnSoFar) {
  const Study base = LoadStudyFile(
      Write("vary:\n  environment.obstacles[*].radius_m: {uniform: [0.05, 0.15]}\n"));
  EXPECT_EQ(DrawTrial(base, 0).values.size(), 4u);  // the file's four posts
  // A choice of lists first: [*] then covers the list the trial drew (2 or 3 posts).
  const Study s = LoadStudyFile(Write(
      "trials: 50\nvary:\n"
      "  environment.obstacles:\n"
      "    choice:\n"
      "      - [{position_m: [1, 1]}, {position_m: [2, -1]}]\n"
      "      - [{position_m: [1, 1]}, {position_m: [2, -1]}, {position_m: [3, 1]}]\n"
      "  environment.obstacles[*].radius_m: {uniform: [0.05, 0.15]}\n"));
  std::set<std::size_t> sizes;
  for (int i = 0; i < s.trials; ++i) {
    const TrialDraw d = DrawTrial(s, i);
    const Scenario sc = TrialScenario(s, d);
    sizes.insert(sc.environment.obstacles.size());
    ASSERT_EQ(d.values.size(), 1 + sc.environment.obstacles.size());
    for (std::size_t k = 0; k < sc.environment.obstacles.size(); ++k) {
      EXPECT_EQ(std::to_string(sc.environment.obstacles[k].radius_m).substr(0, 6),
                std::to_string(std::stod(d.values[1 + k].second)).substr(0, 6));
    }
  }
  EXPECT_EQ(sizes, (std::set<std::size_t>{2, 3}));
}

TEST_F(StudyTest, BadFilesNameTheLineAndTheKey) {
  EXPECT_THAT(LoadError("trails: 3\n"),
              HasSubstr("s.yaml:2:1: trails: unknown key 'trails' at the top level; did you "
                        "mean 'trials'?"));
  EXPECT_THAT(LoadError("trials: 0\n"), HasSubstr("s.yaml:2:9: trials: expected an integer in [1,"));
  EXPECT_THAT(LoadError("vary:\n  environment.obstacles[0].radius_m: {uniform: [0.2, 0.1]}\n"),
              HasSubstr("s.yaml:3:48: vary.environment.obstacles[0].radius_m: expected uniform: "
                        "[lo, hi], two finite numbers with lo <= hi"));
  EXPECT_THAT(LoadError("vary:\n  environment.obstaclez[0].radius_m: {uniform: [0.1, 0.2]}\n"),
              HasSubstr("s.yaml:3:3: vary.environment.obstaclez[0].radius_m: in trial 0"));
  EXPECT_THAT(LoadError("vary:\n  duration_s[*]: {uniform: [1, 2]}\n"),
              HasSubstr("[*] needs a list at 'duration_s'"));
  EXPECT_THAT(LoadError("vary:\n  name: x\n"), HasSubstr("vary.name: the study sets this key"));
  EXPECT_THAT(LoadError("pass:\n  ok: rms_pos_err_mm <> 3\n"),
              HasSubstr("s.yaml:3:7: pass.ok: expected 'metric OP number'"));
  EXPECT_THAT(LoadError("set: [duration_s=-1]\n"), HasSubstr("s.yaml:2:7: set[0]: --set duration_s=-1"));
  EXPECT_THAT(LoadError("vary:\n  sim.latency_ticks: {normal: {mean: 1, sd: 0}}\n"),
              HasSubstr("expected sd > 0"));
}

// An ensemble study: the trials are every (variant, seed, start); member k > 0 of a seed is the
// file's start moved exactly as PerturbStart moves it (the overrides round-trip every bit).
TEST_F(StudyTest, AnEnsembleStudysTrialsAreItsMembers) {
  const Study s = LoadStudyFile(Write(
      "ensemble:\n  seeds: [4, 9]\n  starts: 2\n  perturbation_m: 1e-6\n"
      "  variants: [[duration_s=2], [duration_s=3]]\n"));
  ASSERT_TRUE(s.ensemble.has_value());
  EXPECT_EQ(s.trials, 8);
  const Scenario file = LoadScenarioFile(test::PaperScenario("fig8_slalom.yaml"));
  for (int i = 0; i < s.trials; ++i) {
    const TrialDraw d = DrawTrial(s, i);
    EXPECT_EQ(d.member.variant, i / 4);
    EXPECT_EQ(d.member.seed, (i / 2) % 2 ? 9u : 4u);
    EXPECT_EQ(d.member.start, i % 2);
    EXPECT_EQ(d.seed, d.member.seed);
    const Scenario t = TrialScenario(s, d);
    EXPECT_EQ(t.seed, d.member.seed);
    EXPECT_EQ(t.duration_s, i < 4 ? 2.0 : 3.0);
    RobotStart expected = file.robot;
    PerturbStart(d.member.seed, d.member.start, 1e-6, 1e-9, &expected);
    EXPECT_EQ(t.robot.base, expected.base) << i;
    EXPECT_EQ(t.robot.arm, expected.arm) << i;
    if (d.member.start == 0) {
      EXPECT_EQ(t.robot.base, file.robot.base);
    } else {
      EXPECT_NE(t.robot.base, file.robot.base);
      EXPECT_LE((t.robot.base - file.robot.base).head<2>().cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST_F(StudyTest, AnEnsembleStudysBadKeysAreNamed) {
  EXPECT_THAT(LoadError("ensemble: {seeds: [1], starts: 2}\ntrials: 3\n"),
              HasSubstr("trials: an ensemble has variants x seeds x starts = 2 trials, found 3"));
  EXPECT_THAT(LoadError("ensemble: {seedz: [1]}\n"),
              HasSubstr("ensemble.seedz: unknown key 'seedz'"));
  EXPECT_THAT(LoadError("ensemble: {seeds: []}\n"),
              HasSubstr("ensemble.seeds: expected a non-empty list of seeds"));
  EXPECT_THAT(LoadError("ensemble: {variants: [[duration_s=-1]]}\n"), HasSubstr("duration_s"));
}

TEST_F(StudyTest, PredicatesFailForAMissingOrNanMetric) {
  StudyPredicate p;
  std::string error;
  ASSERT_TRUE(ParseStudyPredicate("clear", "min_clearance_m >= 0.1", &p, &error)) << error;
  EXPECT_TRUE(p.Holds({{"min_clearance_m", 0.1}}));
  EXPECT_FALSE(p.Holds({{"min_clearance_m", 0.0999}}));
  EXPECT_FALSE(p.Holds({{"min_clearance_m", NAN}}));
  EXPECT_FALSE(p.Holds({{"other", 1.0}}));
  EXPECT_FALSE(ParseStudyPredicate("x", "a >= inf", &p, &error));
  EXPECT_FALSE(ParseStudyPredicate("x", "a >= 1 extra", &p, &error));
}

TEST(StudySummary, WilsonIntervalsMatchTheirClosedForm) {
  // Reference values from the formula, computed by hand (p = 0.5, n = 10: 0.2366, 0.7634).
  const RateInterval half = Wilson95(5, 10);
  EXPECT_NEAR(half.lo, 0.236593, 1e-6);
  EXPECT_NEAR(half.hi, 0.763407, 1e-6);
  const RateInterval none = Wilson95(0, 10);  // not empty at 0 successes
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.277533, 1e-6);
  const RateInterval all = Wilson95(1000, 1000);
  EXPECT_NEAR(all.lo, 0.996173, 1e-6);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_EQ(Wilson95(0, 0).hi, 1.0);
}

TEST(StudySummary, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(Quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile(v, 1.0), 4.0);
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
}

// Every study that comes with mmsim loads, and its first trials' scenarios too.
TEST(StudyFiles, EveryShippedStudyLoads) {
  const auto files = test::StudyFilesUnder(test::SourceDir() + "/scenarios");
  EXPECT_EQ(files.size(), 4u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const Study s = LoadStudyFile(f.string());
    // A randomized study draws hundreds of trials; an ensemble is every member, each start of
    // each seed of each variant.
    if (s.ensemble) {
      EXPECT_EQ(s.trials, s.ensemble->size());
      EXPECT_GE(s.ensemble->starts, 2);
      EXPECT_GE(s.ensemble->seeds.size(), 3u);
    } else {
      EXPECT_GE(s.trials, 200);
    }
    EXPECT_FALSE(s.predicates.empty());
    for (int i = 0; i < 5; ++i) EXPECT_NO_THROW(TrialScenario(s, DrawTrial(s, i)));
  }
}

// The same trial twice in one process: the second World is built from the cached compiled
// model (model_cache.h), and the run is the same to the last bit.
TEST_F(StudyTest, ATrialRunsTheSameFromTheCachedModel) {
  const Study s = LoadStudyFile(Write(
      "set: [duration_s=2, lidar.noise=true]\nvary:\n  environment.obstacles[*].radius_m: "
      "{uniform: [0.05, 0.15]}\n"));
  const Scenario sc = TrialScenario(s, DrawTrial(s, 2));
  const RunSummary first = RunScenario(sc, {});
  const RunSummary second = RunScenario(sc, {});
  EXPECT_EQ(first.metrics, second.metrics);
}

}  // namespace
}  // namespace mm::scenario
