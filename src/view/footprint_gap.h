// Where the base's footprint is nearest an obstacle circle, in the world frame, as the
// obstacle dampers measure it (control/limits.cc): the viewer's damper lines, footprint rings
// and the clearance in the panel.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mm/control/limits.h"

namespace mm::view {

struct FootprintGap {
  double gap_m = 0.0;  ///< footprint to obstacle edge; < 0 when they overlap
  Eigen::Vector2d on_footprint = Eigen::Vector2d::Zero();  ///< world, m
  Eigen::Vector2d on_obstacle = Eigen::Vector2d::Zero();   ///< world, m
};

/// base: (x, y, yaw) in the world (m, m, rad); obstacle: (x, y, r) (m). For a `circles`
/// footprint, the nearest of its circles.
FootprintGap NearestGap(const control::Footprint& footprint, const Eigen::Vector3d& base,
                        const Eigen::Vector3d& obstacle);

/// The outline of the footprint grown by `offset_m` (0: the footprint itself), as closed
/// polylines in the world at height z: one for a circle or a box, one per circle of `circles`.
std::vector<std::vector<Eigen::Vector3d>> FootprintOutlines(const control::Footprint& footprint,
                                                            const Eigen::Vector3d& base,
                                                            double offset_m, double z);

}  // namespace mm::view
