// FaultMetrics on a hand-made record stream.
#include "mm/scenario/metrics/fault_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace mm::scenario {
namespace {

constexpr double kDt = 0.008;

FaultSpec Fault(double t_s, double duration_s) {
  return MakeFault(MocapDropoutParams{}, t_s, duration_s);
}

std::map<std::string, double> AsMap(const Metrics& m) {
  std::map<std::string, double> out;
  for (const auto& [name, value] : m) out[name] = value;
  return out;
}

// 10 s of ticks: the robot moves at 0.1 m/s in x until it stops at 3.2 s; the watchdog flags
// an input fault from 2.4 s to 5.6 s; faults at [2, 3) and [4, 5): t0 = 2, t1 = 5.
struct Stream {
  std::vector<control::ControllerOutput> outputs;
  std::vector<TickRecord> ticks;
  Stream() {
    const int n = 1250;
    outputs.resize(n);
    ticks.resize(n);
    double x = 0.0;
    for (int k = 0; k < n; ++k) {
      const double t = k * kDt;
      control::ControllerOutput& o = outputs[k];
      o.u.setZero();
      if (t < 3.2) o.u[0] = 0.5;  // half of its bound (Bounds below)
      if (t >= 2.4 - 1e-9 && t < 5.6 - 1e-9) o.input_faults = control::kBaseStale;
      TickRecord& r = ticks[k];
      r.t = t;
      r.q.setZero();
      r.q[0] = x;
      if (t < 3.2 - 1e-9) x += 0.1 * kDt;
      r.output = &o;
      r.pos_err_m = t >= 7.0 - 1e-9 ? 0.002 : 0.05;
      // A 50 N impact before the faults (not theirs) and 30 N during them.
      r.f_table_N = k == 4 ? 50.0 : (k == 560 ? 30.0 : 1.0);
    }
  }
};

control::VelocityBounds Bounds() {
  control::VelocityBounds b;
  b.u_max.setConstant(1.0);
  b.u_min.setConstant(-2.0);
  return b;
}

TEST(FaultMetrics, TimesForcesCommandsAndTracking) {
  Stream s;
  FaultMetrics m({Fault(2.0, 1.0), Fault(4.0, 1.0)}, Bounds());
  EXPECT_DOUBLE_EQ(m.t0(), 2.0);
  EXPECT_DOUBLE_EQ(m.t1(), 5.0);
  for (const TickRecord& r : s.ticks) m.Add(r);
  const std::map<std::string, double> v = AsMap(m.Finish());
  EXPECT_NEAR(v.at("fault_detect_s"), 0.4, 1e-9);
  // The first tick whose step from the previous one is at rest: the one after x stops.
  EXPECT_NEAR(v.at("fault_safe_s"), 1.2 + kDt, 1e-9);
  EXPECT_NEAR(v.at("fault_resume_s"), 0.6, 1e-9);
  EXPECT_EQ(v.at("fault_max_force_N"), 30.0) << "from t0 to t1 + recovery_s only";
  EXPECT_DOUBLE_EQ(v.at("fault_max_command_ratio"), 0.5);
  EXPECT_EQ(v.at("fault_nan_ticks"), 0.0);
  EXPECT_NEAR(v.at("post_fault_pos_rms_mm"), 2.0, 1e-9);
}

TEST(FaultMetrics, ColumnOrder) {
  FaultMetrics m({Fault(1.0, 1.0)}, Bounds());
  std::vector<std::string> names;
  for (const auto& [name, value] : m.Finish()) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"fault_detect_s", "fault_safe_s", "fault_resume_s",
                                             "fault_max_force_N", "fault_max_command_ratio",
                                             "fault_nan_ticks", "post_fault_pos_rms_mm"}));
}

TEST(FaultMetrics, NeverDetectedNeverAtRestNoTicksAfter) {
  FaultMetrics m({Fault(1.0, 100.0)}, Bounds());
  control::ControllerOutput o;
  o.u.setConstant(-1.0);  // half of |u_min|
  TickRecord r;
  r.output = &o;
  for (int k = 0; k < 500; ++k) {
    r.t = k * kDt;
    r.q.setConstant(0.01 * k);  // always moving
    m.Add(r);
  }
  const std::map<std::string, double> v = AsMap(m.Finish());
  EXPECT_TRUE(std::isnan(v.at("fault_detect_s")));
  EXPECT_TRUE(std::isnan(v.at("fault_safe_s")));
  EXPECT_TRUE(std::isnan(v.at("fault_resume_s")));
  EXPECT_TRUE(std::isnan(v.at("post_fault_pos_rms_mm")));
  EXPECT_DOUBLE_EQ(v.at("fault_max_command_ratio"), 0.5);
}

TEST(FaultMetrics, SafeStopFallbackCountsAsDetectedAndNanCommandsAreCounted) {
  FaultMetrics m({Fault(0.0, 0.04)}, Bounds());
  std::vector<control::ControllerOutput> o(10);
  TickRecord r;
  for (int k = 0; k < 10; ++k) {
    o[k].u.setZero();
    if (k == 2) o[k].fallback = control::Fallback::kSafeStop;
    if (k == 5) o[k].fallback = control::Fallback::kBackAway;
    if (k == 7) o[k].u[4] = std::numeric_limits<double>::quiet_NaN();
    r.t = k * kDt;
    r.output = &o[k];
    m.Add(r);
  }
  const std::map<std::string, double> v = AsMap(m.Finish());
  EXPECT_NEAR(v.at("fault_detect_s"), 2 * kDt, 1e-12);
  // t1 = 0.04 (tick 5), still backing away: tick 6 resumes.
  EXPECT_NEAR(v.at("fault_resume_s"), kDt, 1e-12);
  EXPECT_EQ(v.at("fault_nan_ticks"), 1.0);
  EXPECT_EQ(v.at("fault_max_command_ratio"), 0.0);
}

TEST(FaultMetrics, RefusesNoFaults) {
  EXPECT_THROW(FaultMetrics({}, Bounds()), std::invalid_argument);
}

}  // namespace
}  // namespace mm::scenario
