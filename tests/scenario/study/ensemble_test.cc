// The ensemble facility: perturbed starts, member order, determinism across thread counts,
// errors before any run, and the statistics the figure tests assert.
#include "mm/scenario/study/ensemble.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/metrics_lookup.h"

namespace mm::scenario {
namespace {

using ::mm::test::PaperScenario;
using ::testing::HasSubstr;

TEST(PerturbStart, MemberZeroIsTheFilesStart) {
  RobotStart start;
  const RobotStart before = start;
  PerturbStart(7, 0, 1e-9, 1e-9, &start);
  EXPECT_EQ(start.base, before.base);
  EXPECT_EQ(start.arm, before.arm);
}

TEST(PerturbStart, OtherMembersMoveEveryCoordinateWithinTheBound) {
  RobotStart start;
  const RobotStart before = start;
  PerturbStart(7, 1, 1e-9, 2e-9, &start);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NE(start.base[i], before.base[i]) << i;
    EXPECT_LE(std::abs(start.base[i] - before.base[i]), 1e-9) << i;
  }
  EXPECT_NE(start.base[2], before.base[2]);
  EXPECT_LE(std::abs(start.base[2] - before.base[2]), 2e-9);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NE(start.arm[i], before.arm[i]) << i;
    EXPECT_LE(std::abs(start.arm[i] - before.arm[i]), 2e-9) << i;
  }
}

TEST(PerturbStart, IsAFunctionOfSeedAndIndexOnly) {
  RobotStart a, b, c, d;
  PerturbStart(3, 2, 1e-9, 1e-9, &a);
  PerturbStart(3, 2, 1e-9, 1e-9, &b);
  PerturbStart(4, 2, 1e-9, 1e-9, &c);
  PerturbStart(3, 1, 1e-9, 1e-9, &d);
  EXPECT_EQ(a.arm, b.arm);
  EXPECT_NE(a.arm, c.arm);
  EXPECT_NE(a.arm, d.arm);
}

const std::string kShortRun = "duration_s=0.4";

TEST(RunEnsemble, RunsEveryMemberInVariantSeedStartOrder) {
  EnsembleSpec spec;
  spec.seeds = {5, 6};
  spec.starts = 2;
  spec.variants = {{"controller.Kp=1"}, {"controller.Kp=2"}};
  const std::vector<EnsembleRun> runs =
      RunEnsemble(PaperScenario("table1/line_pose.yaml"), {kShortRun}, spec);
  ASSERT_EQ(runs.size(), 8u);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].variant, static_cast<int>(i / 4)) << i;
    EXPECT_EQ(runs[i].seed, i % 4 < 2 ? 5u : 6u) << i;
    EXPECT_EQ(runs[i].perturbation, static_cast<int>(i % 2)) << i;
    EXPECT_TRUE(MetricOf(runs[i], "rms_pos_err_mm").has_value());
  }
  EXPECT_THAT(runs[5].label, HasSubstr("controller.Kp=2"));
  EXPECT_THAT(runs[5].label, HasSubstr("seed=5 p=1"));
  // Different seeds (sensor noise) and gains give different runs.
  EXPECT_NE(runs[0].metrics, runs[2].metrics);
  EXPECT_NE(runs[0].metrics, runs[4].metrics);
}

TEST(RunEnsemble, GivesTheSameRunsOnOneThreadAndOnTwo) {
  EnsembleSpec spec;
  spec.seeds = {1, 2};
  spec.starts = 2;
  spec.threads = 1;
  const auto one = RunEnsemble(PaperScenario("table1/line_pose.yaml"), {kShortRun}, spec);
  spec.threads = 2;
  const auto two = RunEnsemble(PaperScenario("table1/line_pose.yaml"), {kShortRun}, spec);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i].metrics, two[i].metrics) << i;
}

TEST(RunEnsemble, ABadVariantIsAScenarioErrorBeforeAnyRun) {
  EnsembleSpec spec;
  spec.variants = {{"controller.Kp=1"}, {"controller.Kpp=2"}};
  try {
    RunEnsemble(PaperScenario("table1/line_pose.yaml"), {kShortRun}, spec);
    ADD_FAILURE() << "no ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Kpp"));
  }
}

EnsembleRun WithX(double value) {
  EnsembleRun r;
  r.metrics = {{"x", value}};
  return r;
}

TEST(SpreadOf, CountsFiniteValuesAndSkipsTheRest) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<EnsembleRun> runs = {WithX(3), WithX(1), WithX(nan), WithX(2), WithX(10)};
  runs.push_back(EnsembleRun{});  // no metric at all
  const Spread s = SpreadOf(runs, "x");
  EXPECT_EQ(s.n, 4);
  EXPECT_EQ(s.missing, 2);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 10.0);
  EXPECT_EQ(s.median, 2.5);
  EXPECT_EQ(s.mean, 4.0);
  EXPECT_THAT(FormatSpread("x", s), HasSubstr("median 2.5"));
  EXPECT_THAT(FormatSpread("x", s), HasSubstr("2 without a value"));
  EXPECT_EQ(SpreadOf({}, "x").n, 0);
}

TEST(FractionOf, IsTheShareOfRunsThatHoldThePredicate) {
  const std::vector<EnsembleRun> runs = {WithX(1), WithX(2), WithX(3), WithX(4)};
  EXPECT_EQ(FractionOf(runs, [](const EnsembleRun& r) { return *MetricOf(r, "x") > 2.5; }), 0.5);
  EXPECT_EQ(FractionOf({}, [](const EnsembleRun&) { return true; }), 0.0);
}

}  // namespace
}  // namespace mm::scenario
