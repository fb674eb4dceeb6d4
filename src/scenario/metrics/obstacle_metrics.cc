#include "mm/scenario/metrics/obstacle_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>


namespace mm::scenario {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

ClearanceMetrics::ClearanceMetrics(int num_posts, double safety_distance_m)
    : safety_distance_(safety_distance_m),
      min_clearance_(static_cast<std::size_t>(num_posts), kInf),
      min_chassis_clearance_(kInf) {}

void ClearanceMetrics::Add(const TickRecord& tick) {
  for (std::size_t i = 0; i < min_clearance_.size(); ++i) {
    min_clearance_[i] = std::min(min_clearance_[i], tick.post_clearances_m[i]);
  }
  min_chassis_clearance_ = std::min(min_chassis_clearance_, tick.chassis_clearance_m);
  violation_ticks_ += tick.clearance_m < safety_distance_;
  chassis_violation_ticks_ += tick.chassis_clearance_m < safety_distance_;
}

void ClearanceMetrics::Write(Metrics* out) const {
  double worst = kInf;
  for (double d : min_clearance_) worst = std::min(worst, d);
  out->emplace_back("min_clearance_m", worst);
  for (std::size_t i = 0; i < min_clearance_.size(); ++i) {
    out->emplace_back("min_clearance_" + std::to_string(i) + "_m", min_clearance_[i]);
  }
  out->emplace_back("clearance_violation_ticks", static_cast<double>(violation_ticks_));
  out->emplace_back("min_chassis_clearance_m", min_chassis_clearance_);
  out->emplace_back("chassis_violation_ticks", static_cast<double>(chassis_violation_ticks_));
}

void PerceptionMetrics::Add(const TickRecord& tick) {
  ++ticks_;
  scans_ += tick.new_scan;
  sum_seen_ += tick.obstacles_seen;
}

void PerceptionMetrics::Write(Metrics* out) const {
  out->emplace_back("lidar_scans", static_cast<double>(scans_));
  out->emplace_back("mean_obstacles_seen", ticks_ > 0 ? sum_seen_ / ticks_ : 0.0);
}

}  // namespace mm::scenario
