// Per-run metrics of the paper's tables: RMS EE position and orientation error (Table I),
// mean control effort ||u|| (Table II), plus the controller's health (QP failures, fallbacks).
#pragma once

#include "mm/control/controller.h"
#include "mm/scenario/runner.h"

namespace mm::scenario {

/// Accumulates one value per tick; no allocation until Finish().
class TrackingMetrics {
 public:
  /// pos_err_m: |p_d - p_ee|; ori_err_rad: rotation angle between desired and actual EE
  /// orientation (ground truth, both at the tick's time).
  void Add(double pos_err_m, double ori_err_rad, const control::ControllerOutput& out);

  /// Named values in the order of metrics.csv's columns.
  Metrics Finish() const;

  long ticks() const { return ticks_; }
  long qp_failures() const { return qp_failures_; }

 private:
  long ticks_ = 0;
  double sum_pos_sq_ = 0.0, max_pos_ = 0.0;
  double sum_ori_sq_ = 0.0, max_ori_ = 0.0;
  double sum_effort_ = 0.0;
  double sum_manipulability_ = 0.0;
  long qp_failures_ = 0;
  long fallbacks_ = 0;
  long qp_iterations_ = 0;
  long max_qp_iterations_ = 0;
  long obstacle_row_ticks_ = 0;
};

/// The rotation angle (rad, in [0, pi]) of q_a * q_b^-1.
double RotationAngle(const control::Quaterniond& q_a, const control::Quaterniond& q_b);

}  // namespace mm::scenario
