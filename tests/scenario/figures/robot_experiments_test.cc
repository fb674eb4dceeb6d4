// Table I on every shipped robot (scenarios/robots/<robot>/): the position RMS of each robot
// within 2x of the UR10's on the same trajectory, as a mean over 3 noise seeds x 2 starts (the
// file's, and one moved by 1e-9 m / 1e-9 rad: another machine's rounding), or the measured
// reason where it is not; and a differential-drive base that tracks with its arm what it
// cannot drive, and never slides sideways.
//
// The line and the position-only figure 8 run kShortS of their 30 s (both robots cut alike:
// the same trajectory), to keep the test's time in the CI's budget; the full-pose figure 8 runs
// whole, as its error grows after 10 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/metrics_lookup.h"
#include "mm/scenario/experiment/experiment.h"
#include "mm/scenario/study/ensemble.h"

namespace mm::scenario {
namespace {

constexpr double kShortS = 10.0;

std::string RobotScenario(const std::string& robot, const std::string& name) {
  return test::SourceDir() + "/scenarios/robots/" + robot + "/" + name + ".yaml";
}

std::vector<EnsembleRun> SixRuns(const std::string& file,
                                 std::vector<std::string> overrides = {}) {
  EnsembleSpec spec;
  spec.seeds = {1, 2, 3};
  spec.starts = 2;
  spec.threads = 2;
  return RunEnsemble(file, overrides, spec);
}

constexpr const char* kOtherRobots[] = {"ur5e_ridgeback", "panda_ridgeback", "ur5e_husky"};

// The mean of rms_pos_err_mm over the six runs, printed.
double MeanRms(const std::string& robot, const std::string& trajectory,
               const std::vector<std::string>& overrides) {
  const std::vector<EnsembleRun> runs = SixRuns(RobotScenario(robot, trajectory), overrides);
  const Spread s = SpreadOf(runs, "rms_pos_err_mm");
  std::printf("%s %s: %s\n", trajectory.c_str(), robot.c_str(),
              FormatSpread("rms_pos_err_mm", s).c_str());
  EXPECT_EQ(s.n, 6) << robot << " " << trajectory;
  EXPECT_EQ(SpreadOf(runs, "qp_failures").max, 0.0) << robot << " " << trajectory;
  return s.mean;
}

class RobotTable1 : public ::testing::TestWithParam<std::string> {};

// One trajectory on every robot against the UR10 (its file in scenarios/robots/ur10_ridgeback,
// the paper's with robot.model named). Measured means (mm, 10 s, ur10 / ur5e / panda / husky):
// line_position 0.75 / 0.78 / 0.81 / 0.79; figure8_position 0.48 / 0.53 / 0.54 / 0.64;
// line_pose 0.75 / 0.78 / 0.82 / 0.78.
TEST_P(RobotTable1, PositionRmsWithinTwiceTheUr10s) {
  const std::string trajectory = GetParam();
  const std::vector<std::string> cut = {"duration_s=" + std::to_string(kShortS)};
  const double ur10 = MeanRms("ur10_ridgeback", trajectory, cut);
  for (const char* robot : kOtherRobots) {
    EXPECT_LE(MeanRms(robot, trajectory, cut), 2.0 * ur10) << robot;
  }
}

INSTANTIATE_TEST_SUITE_P(Trajectories, RobotTable1,
                         ::testing::Values("line_position", "figure8_position", "line_pose"));

// The full-pose figure 8 is not within 2x on the smaller arms, and the reason is measured: its
// vertical and tilting motion is the arm's alone (the base moves in the plane), a shorter arm
// needs faster joints for it, and the paper's 0.25 rad/s arm bound caps them. Over the 30 s
// (ur10 / ur5e / panda / husky) the RMS is 2.25 / 10.6 / 7.8 / 12.8 mm; the UR5e's shoulder lift
// and wrist 1 sit at the bound in 18 % of the ticks (the UR10's never reach it: 0.234 rad/s at
// most). With the bound at 0.5 rad/s nothing saturates and the RMS falls to 2.25 / 4.4 / 4.9 /
// 5.2 mm, within 2.5x; the rest is the diff-drive base's sideways part (the husky) and the
// shorter reach's larger joint motion for the same tool rotation.
TEST(RobotTable1Figure8Pose, LimitedByTheArmsVelocityBound) {
  const std::vector<std::string> relaxed = {"controller.bounds.arm_radps=0.5"};
  const double ur10 = MeanRms("ur10_ridgeback", "figure8_pose", {});
  for (const char* robot : kOtherRobots) {
    const double paper = MeanRms(robot, "figure8_pose", {});
    const double unbound = MeanRms(robot, "figure8_pose", relaxed);
    EXPECT_GT(paper, 2.0 * ur10) << robot << ": the bound no longer limits it; tighten the claim";
    EXPECT_GT(paper, 1.5 * unbound) << robot;
    EXPECT_LE(unbound, 2.5 * ur10) << robot;
  }
}

// The base's velocity along its own y axis (m/s).
double Sideways(const control::VectorNd& q, const control::VectorNd& qdot) {
  return -std::sin(q[2]) * qdot[0] + std::cos(q[2]) * qdot[1];
}

// The figure 8 asks the EE to move sideways as much as forwards; the differential-drive base
// cannot, so its arm takes that part while the base turns. In the whole closed-loop run the
// base's sideways velocity stays at rounding level (measured: 2.7e-18 m/s at most, without the
// wheels' constraint in World 1.3e-5 m/s), while the base drives (0.057 m/s at most).
TEST(RobotDiffDrive, TracksWithTheArmAndNeverSlidesSideways) {
  Experiment experiment(LoadScenarioFile(RobotScenario("ur5e_husky", "figure8_position"),
                                         {"duration_s=" + std::to_string(kShortS)}),
                        "");
  double sideways = 0.0, forward = 0.0;
  while (!experiment.done()) {
    experiment.Tick();
    const control::VectorNd q = experiment.world().TrueQ();
    const control::VectorNd qdot = experiment.world().TrueQdot();
    sideways = std::max(sideways, std::abs(Sideways(q, qdot)));
    forward = std::max(forward, std::hypot(qdot[0], qdot[1]));
  }
  const RunSummary summary = experiment.Finish();
  std::printf("diff drive figure 8: worst sideways %.3g m/s, fastest %.3g m/s\n", sideways,
              forward);
  EXPECT_LT(sideways, 1e-14);
  EXPECT_GT(forward, 0.05);
  EXPECT_EQ(summary.qp_failures, 0);
}

}  // namespace
}  // namespace mm::scenario
