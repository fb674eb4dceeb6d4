#include "mm/scenario/metrics/metrics.h"

#include <algorithm>
#include <cmath>

namespace mm::scenario {

void TrackingMetrics::Add(const TickRecord& tick) {
  const control::ControllerOutput& out = *tick.output;
  ++ticks_;
  sum_pos_sq_ += tick.pos_err_m * tick.pos_err_m;
  max_pos_ = std::max(max_pos_, tick.pos_err_m);
  sum_ori_sq_ += tick.ori_err_rad * tick.ori_err_rad;
  max_ori_ = std::max(max_ori_, tick.ori_err_rad);
  sum_effort_ += out.u.norm();
  sum_manipulability_ += out.manipulability;
  health_.Add(out);
  const long iterations = out.qp1_iterations + out.qp2_iterations;
  qp_iterations_ += iterations;
  max_qp_iterations_ = std::max(max_qp_iterations_, iterations);
  obstacle_row_ticks_ += out.num_obstacle_rows > 0;
}

void TrackingMetrics::Write(Metrics* out) const {
  const double n = std::max<long>(ticks_, 1);
  out->insert(out->end(), {
                              {"rms_pos_err_mm", 1e3 * std::sqrt(sum_pos_sq_ / n)},
                              {"max_pos_err_mm", 1e3 * max_pos_},
                              {"rms_ori_err_rad", std::sqrt(sum_ori_sq_ / n)},
                              {"max_ori_err_rad", max_ori_},
                              {"mean_effort", sum_effort_ / n},
                              {"mean_manipulability", sum_manipulability_ / n},
                          });
  health_.Write(out);
  out->insert(out->end(), {
                              {"obstacle_row_ticks", static_cast<double>(obstacle_row_ticks_)},
                              {"mean_qp_iterations", qp_iterations_ / n},
                              {"max_qp_iterations", static_cast<double>(max_qp_iterations_)},
                              {"ticks", static_cast<double>(ticks_)},
                          });
}

// A non-finite state stops the run (Experiment checks it after each step); a non-finite
// command is counted here.
void SimHealthMetrics::Add(const TickRecord& tick) {
  non_finite_ticks_ += !tick.output->u.allFinite();
}

void SimHealthMetrics::Write(Metrics* out) const {
  out->emplace_back("non_finite_ticks", static_cast<double>(non_finite_ticks_));
  out->emplace_back("mujoco_warnings", static_cast<double>(warnings_));
}

double RotationAngle(const control::Quaterniond& q_a, const control::Quaterniond& q_b) {
  const control::Quaterniond d = q_a * q_b.conjugate();
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

}  // namespace mm::scenario
