#include "mm/scenario/metrics/push_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mm::scenario {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kOffLineM = 0.01;  // "pushed off y = 0" once |y| exceeds this
// A loss of contact counts as caused by the perturbation if it starts within this time of the
// perturbation's start; a later one (e.g. the EE stopping at the goal) is not a "slip".
constexpr double kLossWindowS = 3.0;
}  // namespace

PushMetrics::PushMetrics(const Eigen::Vector2d& goal_xy, double f_threshold_N,
                         double perturbation_s)
    : goal_(goal_xy), f_threshold_(f_threshold_N), perturbation_s_(perturbation_s) {}

void PushMetrics::Add(const TickRecord& tick) {
  const double t = tick.t;
  const Eigen::Vector2d barrel_xy = tick.barrel.p.head<2>(), ee_xy = tick.ee.p.head<2>();
  const Eigen::Vector2d f_xy = tick.w_measured.head<2>();
  if (ticks_ == 0) {
    barrel_start_ = barrel_xy;
    const Eigen::Vector2d d = goal_ - ee_xy;
    if (d.norm() > 0.0) line_dir_ = d.normalized();
    min_dist_ = (barrel_xy - goal_).norm();
  }
  ++ticks_;
  min_dist_ = std::min(min_dist_, (barrel_xy - goal_).norm());
  if (arrival_s_ < 0.0 && (goal_ - ee_xy).dot(line_dir_) <= 0.0) {
    arrival_s_ = t;
    arrival_dist_ = (barrel_xy - goal_).norm();
  }
  barrel_ = barrel_xy;
  ee_ = ee_xy;
  const bool contact = f_xy.norm() >= f_threshold_;
  contact_ticks_ += contact;
  if (perturbation_s_ < 0.0 || t < perturbation_s_ - 1e-9) return;

  // Lateral excursion relative to the target line y = goal_y, signed by its first side.
  const double y = barrel_xy.y() - goal_.y();
  if (offset_sign_ == 0.0 && std::abs(y) > kOffLineM) offset_sign_ = y > 0 ? 1.0 : -1.0;
  if (offset_sign_ != 0.0) {
    max_offset_ = std::max(max_offset_, offset_sign_ * y);
    if (offset_sign_ * y <= 0.0) recrossed_ = true;
  }
  if (lost_t_ < 0.0) {
    if (!contact && t < perturbation_s_ + kLossWindowS) lost_t_ = t;
  } else if (regained_t_ < 0.0 && contact) {
    regained_t_ = t;
  }
}

void PushMetrics::Write(Metrics* out) const {
  const bool perturbed = perturbation_s_ >= 0.0;
  double lost = kNaN, regained = kNaN;
  if (perturbed) {
    if (lost_t_ < 0.0) {
      lost = regained = 0.0;
    } else {
      lost = lost_t_ - perturbation_s_;
      regained = regained_t_ >= 0.0 ? regained_t_ - perturbation_s_ : kNaN;
    }
  }
  out->insert(
      out->end(),
      {
          {"arrival_s", arrival_s_ >= 0.0 ? arrival_s_ : kNaN},
          {"barrel_goal_dist_at_arrival_m", arrival_s_ >= 0.0 ? arrival_dist_ : kNaN},
          {"barrel_min_goal_dist_m", min_dist_},
          {"barrel_final_x_m", barrel_.x()},
          {"barrel_final_y_m", barrel_.y()},
          {"barrel_goal_dist_m", (barrel_ - goal_).norm()},
          {"ee_goal_dist_m", (ee_ - goal_).norm()},
          {"barrel_travel_m", (barrel_ - barrel_start_).norm()},
          {"contact_fraction", ticks_ > 0 ? static_cast<double>(contact_ticks_) / ticks_ : kNaN},
          {"max_lateral_after_perturbation_m", perturbed ? max_offset_ : kNaN},
          {"contact_lost_after_s", lost},
          {"regain_contact_s", regained},
          {"recrossed_y0", recrossed_ ? 1.0 : 0.0},
      });
}

}  // namespace mm::scenario
