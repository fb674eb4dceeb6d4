// Arm and tool collision avoidance: the links as capsules, and the velocity damper (8) of the
// base written for a point on a link, with the link-point Jacobian (link_kinematics.h).
//
// For each capsule (segment [a, b] of radius r on joint j's frame) and each obstacle, with the
// segment's point p nearest the obstacle (solid_distance.h), the distance d = f(p) - r (f the
// obstacle's signed distance) and n its unit gradient, the row is
//
//   -n' J_p(q) B(q) u <= xi (d - d_s) / (d_i - d_s) - n' v_o,
//
// i.e. the capsule approaches the obstacle no faster than the damper allows: d' = n'(J_p B u -
// v_o) >= -xi (d - d_s) / (d_i - d_s). (By the envelope theorem d' is n' times the velocity of
// the nearest point held fixed on the link, so the row is exact to first order.)
//
// Obstacles: the lidar's circles (LimitContext::obstacles), taken as infinitely tall posts: a
// 2D scan says nothing of a post's height, and a post the lidar sees at 0.26 m may rise past
// the arm, so its whole height is the only safe guess (the arm may not reach over a post it
// sees); and the known solids (LimitContext::solids: the table, the barrel), of which the tool
// may touch a task's contact target (SolidObstacle::tool_target).
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "mm/control/damper_gains.h"
#include "mm/control/limit.h"
#include "mm/control/robot_model.h"

namespace mm::control {

/// A link's capsule: the segment [a_J, b_J] in joint `joint`'s moving frame, radius r.
struct ArmCapsule {
  std::string name;  ///< the link's name
  int joint = 0;     ///< 3..8: the arm joint that moves it
  Vector3d a_J = Vector3d::Zero(), b_J = Vector3d::Zero();
  double radius = 0.0;  ///< m
  bool tool = false;    ///< part of the tool, which may touch a contact target
};

/// The arm's capsules: the URDF's collision cylinders (segment = the cylinder's axis, same
/// radius, so the capsule holds the cylinder) and spheres of the links the arm joints move,
/// then the stated capsules of the links the URDF gives no collision shape (the wrists, the
/// FT 300 body, the tool rod: the URDF's visual cylinders, which are the MJCF's geoms; see
/// arm_collision.cc for their sources). Throws std::invalid_argument when a stated link is not
/// in the model.
std::vector<ArmCapsule> ArmCapsules(const RobotModel& model);

/// Defaults: no paper value (the paper has no arm avoidance); off, so the paper's results stay.
/// - influence 0.3 m and safety 0.05 m: a link passing 0.3 m from an obstacle is left alone;
///   d_s is half the base's 0.1 m, since a link must pass nearer to things than the base (the
///   tool works next to the table it presses on).
/// - xi 0.5 m/s: about the fastest a forearm point moves (base 0.5 m/s + arm 0.25 rad/s x 1 m);
///   dt xi / (d_i - d_s) = 0.016 <= 1, so (as for the joint dampers) a capsule starting outside
///   d_s never crosses it in the kinematic model.
struct ArmCollisionConfig {
  bool enabled = false;
  DamperGains gains = {0.3, 0.05, 0.5};  ///< d_i, d_s (0 <= d_s < d_i), xi, for every pair
  bool tool = true;                      ///< the tool's capsules (rod, foam) avoid obstacles too
  bool posts = true;  ///< the lidar's circles (tall posts) are obstacles for the arm
  /// Capsules (link names) that avoid obstacles; empty: all of ArmCapsules(). Checked against
  /// the model by ArmCollisionDamper, so not in the declaration.
  std::vector<std::string> links;
};

/// The declaration (fields.h) of the ranged fields; the scenario's
/// controller.arm_avoidance section adds its own keys around them.
template <class A>
void Fields(A& a, ArmCollisionConfig& c) {
  a.Bool("enabled", &c.enabled, "arm and tool capsule dampers on (off: the paper's controller)");
  Fields(a, c.gains);
  a.Bool("tool", &c.tool, "the tool's rod and foam avoid obstacles too");
  a.Bool("posts", &c.posts, "the lidar's circles, as infinitely tall posts");
}

/// What ArmCollisionDamper::Apply produced this tick.
struct ArmRowsInfo {
  int num_rows = 0;          ///< rows written (tightest bound first)
  int num_in_influence = 0;  ///< capsule-obstacle pairs with d < d_i
  int num_invalid = 0;       ///< obstacles skipped: NaN/Inf or negative sizes; or a NaN q
  double min_distance_m = std::numeric_limits<double>::infinity();  ///< nearest d, m
};

class ArmCollisionDamper {
 public:
  /// Validates the config (std::invalid_argument naming the field) and, when enabled, resolves
  /// the capsules in `model` (kept by copy).
  ArmCollisionDamper(const RobotModel& model, const ArmCollisionConfig& config = {});
  static constexpr std::string_view name() { return "arm_collision_damper"; }
  const ArmCollisionConfig& config() const { return config_; }
  const std::vector<ArmCapsule>& capsules() const { return capsules_; }

  /// Appends up to output->capacity() - output->num_rows rows at q = context.q, keeping the
  /// tightest bounds when more pairs are in influence than fit. Nothing when disabled. No
  /// allocation; never a NaN row.
  ArmRowsInfo Apply(const LimitContext& context, LimitOutput* output) const;

 private:
  RobotModel model_;
  ArmCollisionConfig config_;
  std::vector<ArmCapsule> capsules_;  // the active ones
};

static_assert(IsLimit<ArmCollisionDamper>::value);

}  // namespace mm::control
