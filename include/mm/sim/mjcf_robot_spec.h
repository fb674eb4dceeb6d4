// A robot file (models/robots/<name>/robot.yaml) as typed values, and the one declaration of
// its keys. The same Fields() drives the scenario layer's strict reader (mm/scenario/robot/
// robot_file.h), `mmsim robot check` and the key table of docs/robots.md, in the style of the
// control configs (mm/control/fields.h); the MJCF generator (mjcf_robot.h) reads the values.
//
// The archive vocabulary is mm/control/fields.h's plus two calls of its own:
//   a.Numbers(key, std::vector<double>*, VectorSpec)   a list whose length depends on the robot
//   a.String(key, std::string*, doc) / a.Path(key, std::string*, doc)
// Every robot-specific number lives in a robot file, with its source in docs/sources.md.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "mm/control/fields.h"

namespace mm::sim {

/// How the base moves: omnidirectional (x, y, yaw; inputs vx, vy, wz in the base frame),
/// differential drive (x, y, yaw; inputs v, wz: it cannot move sideways) or fixed (none).
enum class BaseType { kOmni, kDiffDrive, kFixed };
inline constexpr int kNumBaseTypes = 3;

inline std::string_view ToString(BaseType t) {
  switch (t) {
    case BaseType::kOmni:
      return "omni";
    case BaseType::kDiffDrive:
      return "diff_drive";
    case BaseType::kFixed:
      return "fixed";
  }
  return "?";
}
/// n_q of the base: the planar pose (x, y, yaw) for a moving base, none for a fixed one.
inline int BaseCoordinates(BaseType t) { return t == BaseType::kFixed ? 0 : 3; }
/// n_u of the base: vx, vy, wz (omni); v, wz (diff drive); none (fixed).
inline int BaseInputs(BaseType t) {
  return t == BaseType::kOmni ? 3 : t == BaseType::kDiffDrive ? 2 : 0;
}

struct RobotBaseSpec {
  BaseType type = BaseType::kOmni;
  /// The footprint polygon in the base frame (m), counter-clockwise or clockwise.
  std::vector<Eigen::Vector2d> footprint;
  Eigen::Vector3d size_m = Eigen::Vector3d(0.96, 0.793, 0.288);  ///< chassis box L, W, H
  double clearance_m = 0.018;                                    ///< chassis bottom above the floor
  double mass_kg = 135.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();                   ///< base frame
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d(8.0, 11.3, 17.4);  ///< about the CoM, diagonal
  double riser_radius_m = 0.0;             ///< a column from the deck to the arm mount; 0: none
  std::vector<double> velocity_limit;      ///< per base input: m/s, rad/s (hardware)
  std::vector<double> acceleration_limit;  ///< per base input: m/s^2, rad/s^2 (the actuation lag)
  double track_m = 0.0;          ///< diff drive: the wheel track for v, wz -> wheel speeds
  double effort_limit = 1000.0;  ///< N, N m: the servo's force on each base joint
};

struct RobotArmSpec {
  std::string urdf;       ///< resolved against the robot file's folder
  std::string base_link;  ///< the URDF link the arm starts at (mounted on the base)
  Eigen::Vector3d mount_xyz_m = Eigen::Vector3d::Zero();  ///< base_link in the base frame
  Eigen::Vector3d mount_rpy_rad = Eigen::Vector3d::Zero();
  std::vector<double> acceleration_limit;  ///< rad/s^2 (m/s^2), one for all or one per joint
};

struct RobotToolSpec {
  std::string ee_frame = "tool_tip";  ///< the controlled point (a URDF link)
  std::string foam_link;              ///< the compliant tip's URDF link; "": a rigid tool
  double foam_stiffness_N_m = 3000.0;
  double foam_damping_N_s_m = 5.0;
  double foam_armature_kg = 0.03;
  Eigen::Vector2d foam_range_m = Eigen::Vector2d(-0.03, 0.01);
};

struct RobotFtSpec {
  std::string frame;  ///< the measurement frame (a URDF link); "": no FT sensor
  std::string body;   ///< the sensor's body (a URDF link with mass); it carries the tool
};

struct RobotLidarSpec {
  std::string frame;                                ///< "": no lidar
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();  ///< in the base frame
  double yaw_rad = 0.0;
  double fov_deg = 270.0;
  Eigen::Vector2d range_m = Eigen::Vector2d(0.06, 10.0);
};

/// A named arm configuration (rad, or m for a prismatic joint), one value per arm joint.
struct ArmHome {
  std::string name;
  std::vector<double> q;
};

struct RobotSpec {
  std::string name;
  std::string doc;
  std::string curated_mjcf;  ///< a hand-written MJCF used instead of the generated one; ""
  RobotBaseSpec base;
  RobotArmSpec arm;
  RobotToolSpec tool;
  RobotFtSpec ft_sensor;
  RobotLidarSpec lidar;
  std::vector<ArmHome> homes;
  std::string source;  ///< the robot file's path (for messages)
};

namespace detail {
// Whether point p is inside (or on) polygon `poly` (even-odd rule).
inline bool PolygonContains(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    const Eigen::Vector2d ab = b - a;
    const Eigen::Vector2d ap = p - a;
    const double cross = ab.x() * ap.y() - ab.y() * ap.x();
    const bool on_edge =
        std::abs(cross) <= 1e-12 * (1.0 + ab.squaredNorm()) && ap.dot(p - b) <= 1e-12;
    if (on_edge) return true;
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}
std::string FootprintRule(const RobotBaseSpec& b);
std::string BaseLimitRule(const std::vector<double>& v, BaseType t);
}  // namespace detail

template <class A>
void Fields(A& a, RobotBaseSpec& b) {
  using control::kNonNegative;
  using control::kPositive;
  a.Enum("type", &b.type, "a base type", control::EnumChoices<BaseType, kNumBaseTypes>(),
         "omni: x, y, yaw with inputs vx, vy, wz (base frame); diff_drive: x, y, yaw with "
         "inputs v, wz (no sideways motion); fixed: no base joints");
  a.template VectorList<2>("footprint", &b.footprint,
                           {"vertices", "a list of at least 3 points [x, y]",
                            "the base's outline in the base frame, for the obstacle dampers; it "
                            "must enclose the chassis box",
                            64},
                           {control::kAny, "m", "a vertex [x, y]"});
  a.template Vector<3>("size_m", &b.size_m,
                       {control::kPositive, "m", "the chassis box: length, width, height"});
  a.Number("clearance_m", &b.clearance_m,
           {kNonNegative, "m", "the chassis box's bottom above the floor"});
  a.Number("mass_kg", &b.mass_kg, {kPositive, "kg", "the base's mass"});
  a.template Vector<3>("com_m", &b.com_m,
                       {control::kAny, "m", "the base's centre of mass in the base frame"});
  a.template Vector<3>("inertia_kg_m2", &b.inertia_kg_m2,
                       {kPositive, "kg m^2", "the base's principal inertia about its CoM"});
  a.Number("riser_radius_m", &b.riser_radius_m,
           {kNonNegative, "m", "a column from the deck up to the arm mount; 0: none"});
  a.Numbers("velocity_limit", &b.velocity_limit,
            {kPositive, "m/s, rad/s",
             "the hardware limit of each base input (omni: vx, vy, "
             "wz; diff_drive: v, wz; fixed: [])"});
  a.Numbers("acceleration_limit", &b.acceleration_limit,
            {kPositive, "m/s^2, rad/s^2",
             "the simulated actuation's acceleration limit of each base input"});
  a.Number("track_m", &b.track_m,
           {kNonNegative, "m", "diff_drive: the effective wheel track (v, wz to wheel speeds)"});
  a.Number("effort_limit", &b.effort_limit,
           {kPositive, "N, N m", "the simulated servo's force (torque) on each base joint"});
  a.Rule("footprint", [&b] {
    const std::string m = detail::FootprintRule(b);
    return control::RuleError{m.empty() ? "" : "footprint", m};
  });
  a.Rule("velocity_limit", [&b] {
    const std::string m = detail::BaseLimitRule(b.velocity_limit, b.type);
    return control::RuleError{m.empty() ? "" : "velocity_limit", m};
  });
  a.Rule("acceleration_limit", [&b] {
    const std::string m = detail::BaseLimitRule(b.acceleration_limit, b.type);
    return control::RuleError{m.empty() ? "" : "acceleration_limit", m};
  });
}

template <class A>
void Fields(A& a, RobotArmSpec& arm) {
  a.Path("urdf", &arm.urdf,
         "the URDF holding the arm (and the tool), relative to the robot file's folder");
  a.String("base_link", &arm.base_link, "the URDF link the arm starts at, mounted on the base");
  a.template Vector<3>("mount_xyz_m", &arm.mount_xyz_m,
                       {control::kAny, "m", "base_link's position in the base frame"});
  a.template Vector<3>("mount_rpy_rad", &arm.mount_rpy_rad,
                       {control::kAny, "rad", "base_link's roll, pitch, yaw in the base frame"});
  a.Numbers("acceleration_limit", &arm.acceleration_limit,
            {control::kPositive, "rad/s^2",
             "the simulated actuation's acceleration limit: one for all joints or one each"});
}

template <class A>
void Fields(A& a, RobotToolSpec& t) {
  using control::kNonNegative;
  using control::kPositive;
  a.String("ee_frame", &t.ee_frame, "the controlled point: a URDF link below the arm");
  a.String("foam_link", &t.foam_link,
           "the compliant tip's URDF link (a slide along its z in the MJCF); \"\": rigid");
  a.Number("foam_stiffness_N_m", &t.foam_stiffness_N_m, {kPositive, "N/m", "the foam's stiffness"});
  a.Number("foam_damping_N_s_m", &t.foam_damping_N_s_m,
           {kNonNegative, "N s/m", "the foam's damping"});
  a.Number("foam_armature_kg", &t.foam_armature_kg,
           {kNonNegative, "kg", "added axial mass that keeps the foam's spring resolved"});
  a.template Vector<2>("foam_range_m", &t.foam_range_m,
                       {control::kAny, "m", "the foam slide's travel [compressed, extended]"});
  a.Rule("foam_range_m", [&t] {
    const bool ok = t.foam_range_m[0] < 0.0 && t.foam_range_m[1] >= 0.0;
    return control::RuleError{ok ? "" : "foam_range_m",
                              "expected [lo < 0, hi >= 0], found [" +
                                  control::FormatNumber(t.foam_range_m[0]) + ", " +
                                  control::FormatNumber(t.foam_range_m[1]) + "]"};
  });
}

template <class A>
void Fields(A& a, RobotFtSpec& f) {
  a.String("frame", &f.frame, "the FT sensor's measurement frame (a URDF link); \"\": none");
  a.String("body", &f.body,
           "the sensor's URDF link (with mass); the links mounted beside it on the same "
           "frame ride on it, so the sensor reads the whole tool");
}

template <class A>
void Fields(A& a, RobotLidarSpec& l) {
  a.String("frame", &l.frame, "the lidar's site name in the MJCF; \"\": no lidar");
  a.template Vector<3>("xyz_m", &l.xyz_m,
                       {control::kAny, "m", "the scan centre in the base frame"});
  a.Number("yaw_rad", &l.yaw_rad, {control::kAny, "rad", "the scan's heading in the base frame"});
  a.Number("fov_deg", &l.fov_deg,
           {control::Range{0.0, 360.0, true, false}, "deg", "field of view"});
  a.template Vector<2>("range_m", &l.range_m, {control::kPositive, "m", "[min, max] range"});
}

template <class A>
void Fields(A& a, ArmHome& h) {
  a.String("name", &h.name, "the configuration's name (scenarios select it by name)");
  a.Numbers("q", &h.q, {control::kAny, "rad", "one value per arm joint, in chain order"});
}

template <class A>
void Fields(A& a, RobotSpec& r) {
  a.String("name", &r.name, "the robot's name: its folder's name under models/robots/");
  a.String("doc", &r.doc, "one line on what the robot is");
  a.Path("curated_mjcf", &r.curated_mjcf,
         "a hand-written MJCF the testbed loads instead of the generated one; \"\": generate");
  a.Section("base", "The mobile base.", [&r](auto& s) { Fields(s, r.base); });
  a.Section("arm", "The arm: its URDF and where it is mounted.",
            [&r](auto& s) { Fields(s, r.arm); });
  a.Section("tool", "The end effector.", [&r](auto& s) { Fields(s, r.tool); });
  a.Section("ft_sensor", "The wrist force/torque sensor.",
            [&r](auto& s) { Fields(s, r.ft_sensor); });
  a.Section("lidar", "The planar laser scanner on the base.",
            [&r](auto& s) { Fields(s, r.lidar); });
  a.List("homes", &r.homes,
         {"homes", "a list of {name: ..., q: [...]}", "named arm configurations", 64, true},
         [](auto& s, ArmHome& h) { Fields(s, h); });
}

}  // namespace mm::sim
