// Per-run metrics of the paper's tables: RMS EE position and orientation error (Table I),
// mean control effort ||u|| (Table II), plus the health of the controller (QP failures,
// fallbacks, watchdog stops: controller_health.h) and of the simulation (non-finite commands,
// MuJoCo warnings).
#pragma once

#include "mm/control/controller.h"
#include "mm/scenario/metrics/controller_health.h"
#include "mm/scenario/metrics/metric_accumulator.h"

namespace mm::scenario {

/// Tracking errors, effort, manipulability and the QP's health. No allocation until Write().
class TrackingMetrics : public MetricAccumulator {
 public:
  /// Reads pos_err_m, ori_err_rad (ground truth at the tick's time) and the output.
  void Add(const TickRecord& tick) override;

  /// rms/max_pos_err_mm, rms/max_ori_err_rad, mean_effort, mean_manipulability, the
  /// ControllerHealth columns (qp_failures, fallback_ticks, ...), obstacle_row_ticks,
  /// mean/max_qp_iterations, ticks (zeros without ticks).
  void Write(Metrics* out) const override;

  long ticks() const { return ticks_; }
  const ControllerHealth& health() const { return health_; }
  /// Ticks on which QP1 was solved and gave no usable solution (ControllerHealth).
  long qp_failures() const { return health_.qp_failures(); }

 private:
  long ticks_ = 0;
  double sum_pos_sq_ = 0.0, max_pos_ = 0.0;
  double sum_ori_sq_ = 0.0, max_ori_ = 0.0;
  double sum_effort_ = 0.0;
  double sum_manipulability_ = 0.0;
  ControllerHealth health_;
  long qp_iterations_ = 0;
  long max_qp_iterations_ = 0;
  long obstacle_row_ticks_ = 0;
};

/// Whether the run is a result at all: ticks whose command was not finite, and the warnings
/// MuJoCo counted in this run's mjData (its own, even when a suite runs in parallel).
class SimHealthMetrics : public MetricAccumulator {
 public:
  void Add(const TickRecord& tick) override;
  void End(const EndRecord& end) override { warnings_ = end.mujoco_warnings; }
  /// non_finite_ticks, mujoco_warnings.
  void Write(Metrics* out) const override;

 private:
  long non_finite_ticks_ = 0;
  long warnings_ = 0;
};

/// The rotation angle (rad, in [0, pi]) of q_a * q_b^-1.
double RotationAngle(const control::Quaterniond& q_a, const control::Quaterniond& q_b);

}  // namespace mm::scenario
