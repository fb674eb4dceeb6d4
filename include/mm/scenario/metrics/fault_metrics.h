// How a run gets through its injected faults: from the first fault's start t0 to
// the last fault's end t1, how soon the controller noticed, how soon the TRUE robot was at
// rest, how soon it resumed, and what it did meanwhile (force, command, tracking after).
#pragma once

#include <vector>

#include "mm/control/limits.h"
#include "mm/scenario/experiment/faults.h"
#include "mm/scenario/metrics/metric_accumulator.h"

namespace mm::scenario {

class FaultMetrics : public MetricAccumulator {
 public:
  /// `faults` not empty (throws std::invalid_argument otherwise); `bounds`: the controller's
  /// velocity bounds, against which the command ratio is taken.
  FaultMetrics(const std::vector<FaultSpec>& faults, const control::VelocityBounds& bounds);

  void Add(const TickRecord& tick) override;

  /// fault_detect_s (first tick at or after t0 with an input fault or a safe_stop / back_away
  /// fallback, minus t0), fault_safe_s (first tick after t0 at which every true joint speed,
  /// from successive true q, is below 1e-3 m/s or rad/s, minus t0), fault_resume_s (first tick
  /// at or after t1 with neither, minus t1): NaN when it never happened. fault_max_force_N
  /// (true table or barrel contact force, from t0 to the end of the recovery windows),
  /// fault_max_command_ratio (max over
  /// ticks and joints of |u_i| / its bound), fault_nan_ticks (ticks with a non-finite u),
  /// post_fault_pos_rms_mm (true EE position error from the latest fault end + its recovery_s
  /// to the end; NaN if no tick).
  void Write(Metrics* out) const override;

  double t0() const { return t0_; }
  double t1() const { return t1_; }

 private:
  double t0_ = 0.0, t1_ = 0.0;
  double t_settled_ = 0.0;                 // max over faults of end + recovery_s
  control::VectorNd bound_hi_, bound_lo_;  // n_u: |u_max|, |u_min|
  double detect_s_, safe_s_, resume_s_;    // NaN until found
  double max_force_N_ = 0.0, max_ratio_ = 0.0;
  long nan_ticks_ = 0;
  double sum_sq_mm_ = 0.0;
  long n_post_ = 0;
  bool has_previous_ = false;
  double t_previous_ = 0.0;
  control::VectorNd q_previous_ = control::VectorNd::Zero(control::kNumJoints);  // n_q
};

}  // namespace mm::scenario
