#include "mm/scenario/metrics/obstacle_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "mm/control/planar.h"
#include "mm/sim/obstacle_motion.h"

namespace mm::scenario {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double PostClearance(const sim::ObstacleConfig& post, double base_radius_m,
                     const Eigen::Vector2d& p_base, double t) {
  return (sim::ObstacleAt(post, t).p_W - p_base).norm() - post.radius_m - base_radius_m;
}

double NearestPostClearance(const std::vector<sim::ObstacleConfig>& posts, double base_radius_m,
                            const Eigen::Vector2d& p_base, double t) {
  double clearance = kInf;
  for (const sim::ObstacleConfig& post : posts) {
    clearance = std::min(clearance, PostClearance(post, base_radius_m, p_base, t));
  }
  return clearance;
}

ClearanceMetrics::ClearanceMetrics(std::vector<sim::ObstacleConfig> posts, double base_radius_m,
                                   double safety_distance_m, const Eigen::Vector2d& chassis_half_m)
    : posts_(std::move(posts)),
      base_radius_(base_radius_m),
      safety_distance_(safety_distance_m),
      chassis_half_(chassis_half_m),
      min_clearance_(posts_.size(), kInf),
      min_chassis_clearance_(kInf) {}

void ClearanceMetrics::Add(const TickRecord& tick) {
  const Eigen::Vector2d p_base = tick.q.head<2>();
  const control::PlanarRotation R_BW = control::PlanarRotation(tick.q[2]).inverse();
  double chassis_clearance = kInf;
  for (std::size_t i = 0; i < posts_.size(); ++i) {
    min_clearance_[i] =
        std::min(min_clearance_[i], PostClearance(posts_[i], base_radius_, p_base, tick.t));
    // The post's centre (where it is at the tick's time) in the base frame, its distance to the
    // box, minus its radius.
    const Eigen::Vector2d d_B = R_BW * (sim::ObstacleAt(posts_[i], tick.t).p_W - p_base);
    const Eigen::Vector2d outside = (d_B.cwiseAbs() - chassis_half_).cwiseMax(0.0);
    chassis_clearance = std::min(chassis_clearance, outside.norm() - posts_[i].radius_m);
  }
  min_chassis_clearance_ = std::min(min_chassis_clearance_, chassis_clearance);
  violation_ticks_ += tick.clearance_m < safety_distance_;
  chassis_violation_ticks_ += chassis_clearance < safety_distance_;
}

void ClearanceMetrics::Write(Metrics* out) const {
  double worst = kInf;
  for (double d : min_clearance_) worst = std::min(worst, d);
  out->emplace_back("min_clearance_m", worst);
  for (std::size_t i = 0; i < posts_.size(); ++i) {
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
