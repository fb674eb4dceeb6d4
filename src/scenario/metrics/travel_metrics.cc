#include "mm/scenario/metrics/travel_metrics.h"

namespace mm::scenario {

TravelMetrics::TravelMetrics(const Eigen::Vector2d& base_start_xy)
    : start_(base_start_xy), previous_(base_start_xy) {}

void TravelMetrics::Add(const TickRecord& tick) {
  const Eigen::Vector2d p_base = tick.q.head<2>();
  distance_ += (p_base - previous_).norm();
  previous_ = p_base;
}

void TravelMetrics::End(const EndRecord& end) {
  final_pos_err_ = 1e3 * (end.ee_desired.p - end.ee.p).norm();
  final_ee_x_ = end.ee.p.x();
  final_dx_ = end.q.x() - start_.x();
}

void TravelMetrics::Write(Metrics* out) const {
  out->emplace_back("final_pos_err_mm", final_pos_err_);
  out->emplace_back("final_ee_x_m", final_ee_x_);
  out->emplace_back("base_distance_m", distance_);
  out->emplace_back("base_dx_m", final_dx_);
}

void HumanForceMetrics::Add(const TickRecord& tick) {
  ++ticks_;
  sum_ += tick.f_human_N.norm();
}

void HumanForceMetrics::Write(Metrics* out) const {
  out->emplace_back("mean_human_force_N", ticks_ > 0 ? sum_ / ticks_ : 0.0);
}

}  // namespace mm::scenario
