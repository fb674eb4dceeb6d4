// Where a post of the scene is at time t: the one definition used by the scene (to place its
// mocap body), the ground-truth clearance metrics and the tests, so that the robot is judged
// against the post where the physics had it.
#pragma once

#include <Eigen/Core>

#include "mm/sim/scene.h"

namespace mm::sim {

struct ObstacleState {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< m, world x, y of the axis
  Eigen::Vector2d v_W = Eigen::Vector2d::Zero();  ///< m/s
};

/// Whether the post moves (a path, or a non-zero velocity): only those are mocap bodies.
bool ObstacleMoves(const ObstacleConfig& post);

/// The post's axis and velocity at time t (s): position_m + t velocity_mps, or the path
/// interpolated linearly (held, with zero velocity, before its first and after its last
/// waypoint; at a waypoint the velocity is that of the segment that starts there). Allocates
/// nothing.
ObstacleState ObstacleAt(const ObstacleConfig& post, double t);

}  // namespace mm::sim
