#include "mm/scenario/metrics/controller_health.h"

#include <gtest/gtest.h>

#include <string>

#include "common/metrics_lookup.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using control::ControllerOutput;
using control::Fallback;
using control::QpStatus;
using ::mm::test::Get;
using ::mm::test::PaperScenario;

ControllerOutput Tick(Fallback fallback, bool solved, QpStatus status) {
  ControllerOutput out;
  out.fallback = fallback;
  out.qp1_solved = solved;
  out.qp1_status = status;
  return out;
}

TEST(ControllerHealth, CountsEachKindApart) {
  ControllerHealth health;
  health.Add(Tick(Fallback::kNone, true, QpStatus::kOptimal));
  health.Add(Tick(Fallback::kZeroCommand, true, QpStatus::kIterationLimit));  // the solver's
  health.Add(Tick(Fallback::kZeroCommand, false, QpStatus::kBadInput));       // q not finite
  for (int k = 0; k < 3; ++k) health.Add(Tick(Fallback::kSafeStop, false, QpStatus::kBadInput));
  health.Add(Tick(Fallback::kBackAway, true, QpStatus::kOptimal));
  health.Add(Tick(Fallback::kRelaxedObstacleRows, true, QpStatus::kOptimal));
  health.Add(Tick(Fallback::kStopTowardObstacles, true, QpStatus::kOptimal));
  health.Add(Tick(Fallback::kStopTowardObstacles, true, QpStatus::kOptimal));

  Metrics m;
  health.Write(&m);
  ASSERT_EQ(m.size(), 7u);
  EXPECT_EQ(m[0].first, "qp_failures");  // where metrics.csv has always had it
  EXPECT_EQ(m[1].first, "fallback_ticks");
  EXPECT_EQ(Get(m, "qp_failures"), 1.0);
  EXPECT_EQ(Get(m, "fallback_ticks"), 9.0);
  EXPECT_EQ(Get(m, "relaxed_obstacle_rows_ticks"), 1.0);
  EXPECT_EQ(Get(m, "stop_toward_obstacles_ticks"), 2.0);
  EXPECT_EQ(Get(m, "watchdog_stop_ticks"), 3.0);
  EXPECT_EQ(Get(m, "back_away_ticks"), 1.0);
  EXPECT_EQ(Get(m, "non_finite_q_ticks"), 1.0);
  EXPECT_EQ(health.qp_failures(), 1);
  EXPECT_EQ(health.watchdog_stops(), 3);
  EXPECT_EQ(health.Count(Fallback::kZeroCommand), 2);
  EXPECT_EQ(health.Count(static_cast<Fallback>(99)), 0);  // out of the table: no crash
}

TEST(ControllerHealth, StatusNamesTheWorstThatHappened) {
  ControllerHealth health;
  EXPECT_EQ(health.Status(), "ok");
  health.Add(Tick(Fallback::kNone, true, QpStatus::kOptimal));
  EXPECT_EQ(health.Status(), "ok");
  health.Add(Tick(Fallback::kRelaxedObstacleRows, true, QpStatus::kOptimal));
  EXPECT_EQ(health.Status(), "obstacle_fallback");
  health.Add(Tick(Fallback::kBackAway, true, QpStatus::kOptimal));
  EXPECT_EQ(health.Status(), "back_away");
  health.Add(Tick(Fallback::kSafeStop, false, QpStatus::kBadInput));
  EXPECT_EQ(health.Status(), "watchdog_stop");
  health.Add(Tick(Fallback::kZeroCommand, false, QpStatus::kBadInput));
  EXPECT_EQ(health.Status(), "non_finite_q");
  health.Add(Tick(Fallback::kZeroCommand, true, QpStatus::kInfeasible));
  EXPECT_EQ(health.Status(), "qp_failures");
}

// Counts, from the controller's own outputs, the ticks whose QP1 ran and did not end optimal.
class SolverFailures : public RunObserver {
 public:
  void OnTick(const TickView& view) override {
    failed += view.output->qp1_solved && view.output->qp1_status != QpStatus::kOptimal;
  }
  long failed = 0;
};

// A 3 s mocap dropout during Fig. 6's force regulation: the watchdog brakes the robot from the
// moment the base pose is older than its max age (0.05 s) until it is fresh again. Those are
// safe stops by design, not solver failures.
TEST(ControllerHealthRun, AMocapDropoutIsWatchdogStopsNotQpFailures) {
  const Scenario s =
      LoadScenarioFile(PaperScenario("fig6_force_regulation.yaml"),
                       {"duration_s=16", "faults=[{type: mocap_dropout, t_s: 12, duration_s: 3}]"});
  SolverFailures solver;
  RunOptions options;
  options.observer = &solver;
  const RunSummary r = RunScenario(s, options);
  const double expected_stops = (3.0 - s.controller.watchdog.max_age_base_s) / 0.008;
  EXPECT_NEAR(Get(r.metrics, "watchdog_stop_ticks"), expected_stops, 1.0);
  EXPECT_EQ(Get(r.metrics, "qp_failures"), 0.0);
  EXPECT_EQ(solver.failed, 0);
  EXPECT_EQ(Get(r.metrics, "fallback_ticks"), Get(r.metrics, "watchdog_stop_ticks"));
  EXPECT_EQ(r.qp_failures, 0);
  EXPECT_EQ(r.watchdog_stops, static_cast<long>(Get(r.metrics, "watchdog_stop_ticks")));
  EXPECT_EQ(r.status, "watchdog_stop");
}

// A real solver failure: one active-set change per solve, no warm start, on the slalom whose
// obstacle rows need more. Every failed solve is counted, and nothing else is.
TEST(ControllerHealthRun, ASolverThatFailsIsStillCounted) {
  const Scenario s = LoadScenarioFile(
      PaperScenario("fig8_slalom.yaml"),
      {"duration_s=6", "controller.qp.max_iterations=1", "controller.qp.warm_start=false"});
  SolverFailures solver;
  RunOptions options;
  options.observer = &solver;
  const RunSummary r = RunScenario(s, options);
  EXPECT_GT(solver.failed, 10);
  EXPECT_EQ(Get(r.metrics, "qp_failures"), static_cast<double>(solver.failed));
  EXPECT_EQ(r.qp_failures, solver.failed);
  EXPECT_EQ(Get(r.metrics, "watchdog_stop_ticks"), 0.0);
  EXPECT_EQ(r.status, "qp_failures");
}

TEST(ControllerHealthRun, AHealthyRunIsOk) {
  const Scenario s = LoadScenarioFile(PaperScenario("table1/figure8_pose.yaml"), {"duration_s=2"});
  const RunSummary r = RunScenario(s, {});
  EXPECT_EQ(r.status, "ok");
  EXPECT_EQ(Get(r.metrics, "fallback_ticks"), 0.0);
}

}  // namespace
}  // namespace mm::scenario
