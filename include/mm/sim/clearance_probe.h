// The ground-truth clearance of the base to the posts, where they are at time t
// (obstacle_motion.h): of the base circle (the obstacle dampers' r_b about the base origin) and
// of the chassis box, which reaches farther at its corners. The scenario layer's metrics only
// accumulate what this reports.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "mm/sim/scene.h"

namespace mm::sim {

/// d_o = |p_o(t) - p_b| - r_o - r_b (m): the clearance of the base circle (radius r_b about the
/// base position p_b) to one post at time t (s).
double PostClearance(const ObstacleConfig& post, double base_radius_m, const Eigen::Vector2d& p_base,
                     double t);

/// What ClearanceProbe found at one tick (m; +inf without posts).
struct ClearanceSample {
  double nearest_m = std::numeric_limits<double>::infinity();  ///< base circle, nearest post
  double chassis_m = std::numeric_limits<double>::infinity();  ///< chassis box, nearest post
  std::vector<double> per_post_m;                              ///< base circle, per post
};

class ClearanceProbe {
 public:
  /// chassis_half_m: the x-y half extents of the chassis box about the base frame's origin.
  ClearanceProbe(std::vector<ObstacleConfig> posts, double base_radius_m,
                 const Eigen::Vector2d& chassis_half_m);
  /// q_base: x (m), y (m), yaw (rad) in the world. Never allocates; the sample is valid until
  /// the next call.
  const ClearanceSample& Measure(const Eigen::Vector3d& q_base, double t);
  int num_posts() const { return static_cast<int>(posts_.size()); }

 private:
  std::vector<ObstacleConfig> posts_;
  double base_radius_;
  Eigen::Vector2d chassis_half_;
  ClearanceSample sample_;
};

}  // namespace mm::sim
