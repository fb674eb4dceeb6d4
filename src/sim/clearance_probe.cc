#include "mm/sim/clearance_probe.h"

#include <algorithm>
#include <utility>

#include "mm/control/planar.h"
#include "mm/sim/obstacle_motion.h"

namespace mm::sim {

double PostClearance(const ObstacleConfig& post, double base_radius_m, const Eigen::Vector2d& p_base,
                     double t) {
  return (ObstacleAt(post, t).p_W - p_base).norm() - post.radius_m - base_radius_m;
}

ClearanceProbe::ClearanceProbe(std::vector<ObstacleConfig> posts, double base_radius_m,
                               const Eigen::Vector2d& chassis_half_m)
    : posts_(std::move(posts)), base_radius_(base_radius_m), chassis_half_(chassis_half_m) {
  sample_.per_post_m.assign(posts_.size(), std::numeric_limits<double>::infinity());
}

const ClearanceSample& ClearanceProbe::Measure(const Eigen::Vector3d& q_base, double t) {
  const Eigen::Vector2d p_base = q_base.head<2>();
  const control::PlanarRotation R_BW = control::PlanarRotation(q_base[2]).inverse();
  sample_.nearest_m = sample_.chassis_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < posts_.size(); ++i) {
    // Where the post is at t, once for both footprints.
    const Eigen::Vector2d p_o = ObstacleAt(posts_[i], t).p_W;
    const double d = (p_o - p_base).norm() - posts_[i].radius_m - base_radius_;  // PostClearance
    sample_.per_post_m[i] = d;
    sample_.nearest_m = std::min(sample_.nearest_m, d);
    // The post's centre in the base frame, its distance to the box, minus its radius.
    const Eigen::Vector2d d_B = R_BW * (p_o - p_base);
    const Eigen::Vector2d outside = (d_B.cwiseAbs() - chassis_half_).cwiseMax(0.0);
    sample_.chassis_m = std::min(sample_.chassis_m, outside.norm() - posts_[i].radius_m);
  }
  return sample_;
}

}  // namespace mm::sim
