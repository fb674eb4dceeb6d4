// The checks of a robot file against its URDF (robot_file.h): each fault at the robot file's key.
#include "scenario/robot/robot_checks.h"

#include <cmath>
#include <string>
#include <vector>

#include "mm/control/dims.h"
#include "mm/sim/mjcf_robot.h"

namespace mm::scenario::detail {
namespace {

using sim::UrdfError;
using sim::UrdfJoint;
using sim::UrdfTree;

void CheckLink(const RobotReader& r, const UrdfTree& t, const std::string& key,
               const std::string& link, const std::string& below) {
  if (t.FindLink(link) < 0) {
    r.FailAt(key, "'" + link + "' is not a link of " + t.source + "; links: " + t.LinkNames());
  }
  try {
    t.Path(below, link);
  } catch (const UrdfError&) {
    r.FailAt(key, "link '" + link + "' is not below link '" + below + "' in " + t.source);
  }
}

std::string Names(const UrdfTree& t, const std::vector<int>& joints) {
  std::string out;
  for (int k : joints) out += (out.empty() ? "" : ", ") + t.joints[k].name;
  return out;
}

// The URDF's pose of `link` in its `base_link` through fixed joints; false when it has none.
bool MountInUrdf(const UrdfTree& t, const std::string& link, Eigen::Isometry3d* X) {
  if (t.FindLink("base_link") < 0) return false;
  std::vector<int> path;
  try {
    path = t.Path("base_link", link);
  } catch (const UrdfError&) {
    return false;
  }
  *X = Eigen::Isometry3d::Identity();
  for (int k : path) {
    if (t.joints[k].movable()) return false;
    *X = *X * t.joints[k].origin;
  }
  return true;
}

void CheckMount(const RobotReader& r, const sim::RobotSpec& s, const UrdfTree& t) {
  Eigen::Isometry3d X;
  if (!MountInUrdf(t, s.arm.base_link, &X)) return;
  const Eigen::Matrix3d R = sim::RpyToRotation(s.arm.mount_rpy_rad);
  if ((X.translation() - s.arm.mount_xyz_m).norm() > 1e-9) {
    r.FailAt("arm.mount_xyz_m", "expected the URDF's pose of '" + s.arm.base_link +
                                    "' in base_link, [" + sim::detail::Vec3(X.translation()) +
                                    "] (" + t.source + ")");
  }
  if ((X.linear() - R).norm() > 1e-9) {
    r.FailAt("arm.mount_rpy_rad", "does not match the URDF's orientation of '" + s.arm.base_link +
                                      "' in base_link (" + t.source + ")");
  }
}

void CheckLimits(const RobotReader& r, const UrdfTree& t, const std::vector<int>& arm) {
  for (int k : arm) {
    const UrdfJoint& j = t.joints[k];
    if (!j.has_limit) {
      r.FailAt("arm.urdf", t.source + ":" + std::to_string(j.line) + ": joint '" + j.name +
                               "' has no <limit velocity=...>: the velocity servo needs one");
    }
  }
}

void CheckHomes(const RobotReader& r, const sim::RobotSpec& s, const UrdfTree& t,
                const std::vector<int>& arm) {
  for (std::size_t i = 0; i < s.homes.size(); ++i) {
    const std::string key = "homes[" + std::to_string(i) + "].q";
    const std::vector<double>& q = s.homes[i].q;
    if (q.size() != arm.size()) {
      r.FailAt(key, "expected " + std::to_string(arm.size()) + " values (one per arm joint: " +
                        Names(t, arm) + "), found " + std::to_string(q.size()));
    }
    for (std::size_t j = 0; j < q.size(); ++j) {
      const UrdfJoint& joint = t.joints[arm[j]];
      if (joint.type == UrdfJoint::kContinuous) continue;
      if (q[j] < joint.lower || q[j] > joint.upper) {
        r.FailAt(key + "[" + std::to_string(j) + "]",
                 "expected a value in [" + control::FormatNumber(joint.lower) + ", " +
                     control::FormatNumber(joint.upper) + "] (joint '" + joint.name + "'), found " +
                     control::FormatNumber(q[j]));
      }
    }
  }
}

}  // namespace

std::vector<int> CheckAgainstUrdf(const RobotReader& r, const sim::RobotSpec& s,
                                  const UrdfTree& t) {
  if (t.FindLink(s.arm.base_link) < 0) {
    r.FailAt("arm.base_link", "'" + s.arm.base_link + "' is not a link of " + t.source +
                                  "; links: " + t.LinkNames());
  }
  CheckLink(r, t, "tool.ee_frame", s.tool.ee_frame, s.arm.base_link);
  if (!s.tool.foam_link.empty())
    CheckLink(r, t, "tool.foam_link", s.tool.foam_link, s.arm.base_link);
  if (!s.ft_sensor.frame.empty()) {
    CheckLink(r, t, "ft_sensor.frame", s.ft_sensor.frame, s.arm.base_link);
    CheckLink(r, t, "ft_sensor.body", s.ft_sensor.body, s.arm.base_link);
    if (!t.links[t.FindLink(s.ft_sensor.body)].inertial.present) {
      r.FailAt("ft_sensor.body", "link '" + s.ft_sensor.body +
                                     "' has no <inertial>: the "
                                     "sensor's body needs a mass");
    }
  }
  const std::vector<int> arm = sim::ArmJoints(s, t);
  constexpr std::size_t kMinArmJoints = 6;  // a 6-D pose task needs at least 6
  if (arm.size() < kMinArmJoints) {
    r.FailAt("arm.urdf", "the chain from '" + s.arm.base_link + "' to '" + s.tool.ee_frame +
                             "' in " + t.source + " has " + std::to_string(arm.size()) +
                             " movable joints [" + Names(t, arm) +
                             "]; expected at least 6 "
                             "(the controller tracks a 6-D pose)");
  }
  // The controller's fixed capacity (mm/control/dims.h): the base's coordinates and the arm's.
  const std::size_t max_arm = control::kMaxDofs - sim::BaseCoordinates(s.base.type);
  if (arm.size() > max_arm) {
    r.FailAt("arm.urdf", "the chain from '" + s.arm.base_link + "' to '" + s.tool.ee_frame +
                             "' in " + t.source + " has " + std::to_string(arm.size()) +
                             " movable joints; expected at most " + std::to_string(max_arm) +
                             " for base type '" + std::string(sim::ToString(s.base.type)) + "'" +
                             " (the controller's capacity is " +
                             std::to_string(control::kMaxDofs) + " coordinates)");
  }
  CheckLimits(r, t, arm);
  const std::size_t na = s.arm.acceleration_limit.size();
  if (na != 1 && na != arm.size()) {
    r.FailAt("arm.acceleration_limit", "expected 1 value (for all) or " +
                                           std::to_string(arm.size()) + " (one per joint), found " +
                                           std::to_string(na));
  }
  CheckHomes(r, s, t, arm);
  CheckMount(r, s, t);
  return arm;
}

}  // namespace mm::scenario::detail
