// The testbed's MJCF generated from a robot file and its URDF, so that adding a robot needs no
// hand-written model: the planar base joints (x, y slides and a yaw hinge, in separate bodies
// as in the curated UR10 model, for a moving base), the chassis and riser, the cameras and the
// lidar site; below the arm's mount, the URDF's links with their inertias, joint limits and
// collision primitives; the FT sensor, the foam slide and the EE site; one motor per joint (the
// velocity servo of World drives them, its limits in <custom> mm_velocity_limit).
//
// How the URDF maps to MJCF (MuJoCo 2.2.2 would fuse fixed links away and drop their names,
// FACTS W3.5, so the generator writes the MJCF itself):
//   - a link behind a movable joint, or with an <inertial>, is a body (a massless moving link
//     gets 1 g, as MuJoCo needs a mass on every moving body);
//   - a link fixed to its parent without an inertial is a site (its collisions go to the body);
//   - the FT sensor's body carries the links mounted beside it on the same frame, so that the
//     sensor reads the whole tool (weight included), as on the real wrist;
//   - the foam link gets a slide along its z (the foam's stiffness and damping), and the EE
//     site rides on it when it is mounted beside it.
#pragma once

#include <string>

#include "mm/sim/mjcf_robot_spec.h"
#include "mm/sim/mjcf_urdf.h"

namespace mm::sim {

/// The MJCF text of `robot` with the arm of `urdf`. Throws UrdfError when a frame the robot
/// file names is not in the URDF or not below arm.base_link.
std::string RobotMjcf(const RobotSpec& robot, const UrdfTree& urdf);

/// The arm's movable joints, from arm.base_link to tool.ee_frame, root side first.
std::vector<int> ArmJoints(const RobotSpec& robot, const UrdfTree& urdf);

namespace detail {
/// The MJCF bodies of the URDF subtree at arm.base_link (internal to the generator).
std::string ArmBodiesXml(const RobotSpec& robot, const UrdfTree& urdf);
/// "x y z" and "w x y z" of a transform, shortest round-trip numbers.
std::string Vec3(const Eigen::Vector3d& v);
std::string PoseAttributes(const Eigen::Isometry3d& X);
}  // namespace detail

}  // namespace mm::sim
