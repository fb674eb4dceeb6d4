// Metrics of the obstacle experiments (Figs. 8, 9): the ground-truth clearance of the base to
// the posts, and what the lidar gave the controller. Both preallocate; Add() never allocates.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mm/scenario/metrics/metric_accumulator.h"
#include "mm/sim/scene.h"

namespace mm::scenario {

/// d_o = |p_o(t) - p_b| - r_o - r_b (m): the clearance of the base circle (radius r_b about the
/// base position p_b) to one post, where it is at time t (s; sim/obstacle_motion.h).
double PostClearance(const sim::ObstacleConfig& post, double base_radius_m,
                     const Eigen::Vector2d& p_base, double t);

/// The smallest PostClearance over `posts` (+inf for none): TickRecord::clearance_m.
double NearestPostClearance(const std::vector<sim::ObstacleConfig>& posts, double base_radius_m,
                            const Eigen::Vector2d& p_base, double t);

/// The clearance of the sim's posts (not the lidar's circles) over the run.
class ClearanceMetrics : public MetricAccumulator {
 public:
  /// posts: the scene's; base_radius_m, safety_distance_m: r_b and d_s of the obstacle
  /// dampers; chassis_half_m: x-y half extents of the chassis box about the base frame's
  /// origin, which reaches farther than r_b at its corners.
  ClearanceMetrics(std::vector<sim::ObstacleConfig> posts, double base_radius_m,
                   double safety_distance_m, const Eigen::Vector2d& chassis_half_m);

  /// Reads the true base pose, clearance_m, and t (the posts are where they are then).
  void Add(const TickRecord& tick) override;

  /// min_clearance_m, min_clearance_<i>_m per post, clearance_violation_ticks (ticks with the
  /// clearance below d_s), min_chassis_clearance_m (< 0: the box touched a post) and
  /// chassis_violation_ticks (ticks with the box nearer than d_s to a post: what d_s promises
  /// for a box footprint).
  void Write(Metrics* out) const override;

 private:
  std::vector<sim::ObstacleConfig> posts_;
  double base_radius_, safety_distance_;
  Eigen::Vector2d chassis_half_;
  std::vector<double> min_clearance_;  // per post
  double min_chassis_clearance_;
  long violation_ticks_ = 0;
  long chassis_violation_ticks_ = 0;
};

/// What perception delivered: scans taken and obstacles per tick.
class PerceptionMetrics : public MetricAccumulator {
 public:
  void Add(const TickRecord& tick) override;
  /// lidar_scans, mean_obstacles_seen (0 without ticks).
  void Write(Metrics* out) const override;

 private:
  long ticks_ = 0, scans_ = 0;
  double sum_seen_ = 0.0;
};

}  // namespace mm::scenario
