// Scene parts around the robot for the contact experiments (paper Sections IV-D and IV-G): a
// table to press on and wipe (Fig. 6, 7), a free barrel to push (Fig. 11), and a scripted
// force pulse that perturbs the barrel. SceneXml() turns the config into the MJCF that
// WorldConfig::scene_xml inserts; Scene resolves the parts in a loaded World and gives the
// ground truth (barrel pose, contact forces) and applies the perturbation.
//
// Friction: MuJoCo combines two geoms' friction by the element-wise maximum, so the robot's foam
// (default mu = 1) would override any table or barrel value. The table and barrel geoms get
// priority 1: a contact takes the higher-priority geom's friction, so the scenario's number is
// the one that acts. The barrel has one number for the floor and one for the tool.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mm/control/fields.h"
#include "mm/control/se3.h"
#include "mm/sim/config.h"
#include "mm/sim/world.h"

namespace mm::sim {

/// A table: a top slab of thickness_m whose upper surface is at height_m, on four legs.
struct TableConfig {
  bool enabled = false;
  Eigen::Vector2d center_m = Eigen::Vector2d(1.0, 0.0);  ///< world x, y of the top's centre
  Eigen::Vector2d size_m = Eigen::Vector2d(0.8, 1.2);    ///< full extent in x, y (> 0)
  double height_m = 0.6;      ///< top surface above the floor (> thickness_m)
  double thickness_m = 0.04;  ///< top slab (> 0)
  double friction = 0.3;      ///< sliding friction against the foam (>= 0)
};

/// A free upright cylinder (docs/sources.md §0: a plastic drum; no source gives its numbers).
struct BarrelConfig {
  bool enabled = false;
  Eigen::Vector2d position_m = Eigen::Vector2d(2.0, 0.0);  ///< world x, y of the axis
  double radius_m = 0.28;                                  ///< > 0
  double height_m = 0.85;                                  ///< > 0
  double mass_kg = 8.0;                                    ///< > 0, uniform solid cylinder
  double friction = 0.4;  ///< sliding friction against the floor (>= 0)
  /// Sliding friction against the robot's tool (>= 0): the foam on the drum's plastic. No
  /// source gives it; see scenarios/paper/fig11_pushing.yaml for the value used and why.
  double contact_friction = 0.4;
};

/// A constant world-frame force on the barrel's centre of mass during [time_s, time_s +
/// duration_s) (xfrc_applied), like a person shoving it.
struct PerturbationConfig {
  bool enabled = false;
  double time_s = 8.0;                                        ///< >= 0
  double duration_s = 0.5;                                    ///< > 0
  Eigen::Vector3d force_N = Eigen::Vector3d(0.0, 60.0, 0.0);  ///< world frame, finite
};

/// A point of a moving post's path: where its axis is at time t_s.
struct ObstacleWaypoint {
  double t_s = 0.0;                                      ///< s, finite, >= 0
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< world x, y of the axis
};

/// An upright post (the slalom's obstacles, Fig. 8): a cylinder standing on the floor, a plain
/// default-group geom (visible to the lidar, colliding with the robot). Static by default (a
/// geom of the worldbody, as in the paper); with a velocity or a path it moves
/// (obstacle_motion.h) and is a mocap body, placed by Scene::MoveObstacles every tick.
struct ObstacleConfig {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< world x, y of the axis at t = 0
  double radius_m = 0.1;                                 ///< > 0
  double height_m = 1.0;                                 ///< > 0
  /// m/s, world x, y: a constant velocity from position_m; zero: static. Not with a path.
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  /// Piecewise-linear path, strictly increasing t_s, held before the first waypoint and after
  /// the last; empty: none. With a path, position_m must be left out or equal the path's
  /// position at t = 0 (a second, contradicting start is an error, not silently ignored).
  std::vector<ObstacleWaypoint> path;
};

struct SceneConfig {
  TableConfig table;
  /// Posts, geoms "obstacle0", "obstacle1", ... in list order (static ones in the worldbody,
  /// moving ones each in a mocap body "obstacle<i>_body").
  std::vector<ObstacleConfig> obstacles;
  BarrelConfig barrel;
  PerturbationConfig perturbation;  ///< needs the barrel
};

// ---- The declaration (mm/control/fields.h): the scenario's environment keys, in order -------

/// "" when the top surface is above its slab (height_m > thickness_m), else the error.
control::RuleError TableTopAboveSlab(const TableConfig& t);
/// "" unless the perturbation is enabled without a barrel to act on.
control::RuleError PerturbationNeedsBarrel(const SceneConfig& c);
/// "" when the path's times strictly increase, it has no velocity besides, and position_m is
/// left out (zero) or the path's position at t = 0; else the error at the key that breaks it.
control::RuleError PathIsConsistent(const ObstacleConfig& o);

template <class A>
void Fields(A& a, TableConfig& t) {
  using namespace control;
  a.Bool("enabled", &t.enabled, "a table to press on");
  a.template Vector<2>("center_m", &t.center_m, {kAny, "m", "world x, y of the top's centre"});
  a.template Vector<2>("size_m", &t.size_m, {kPositive, "m", "full extent in x, y"});
  a.Number("height_m", &t.height_m, {kPositive, "m", "top surface above the floor"});
  a.Number("thickness_m", &t.thickness_m, {kPositive, "m", "top slab"});
  a.Number("friction", &t.friction, {kNonNegative, "", "sliding friction"});
  a.Rule("height_m > thickness_m", [&] { return TableTopAboveSlab(t); });
}

template <class A>
void Fields(A& a, BarrelConfig& b) {
  using namespace control;
  a.Bool("enabled", &b.enabled, "a free barrel to push");
  a.template Vector<2>("position_m", &b.position_m, {kAny, "m", "world x, y of the axis"});
  a.Number("radius_m", &b.radius_m, {kPositive, "m", "radius"});
  a.Number("height_m", &b.height_m, {kPositive, "m", "height"});
  a.Number("mass_kg", &b.mass_kg, {kPositive, "kg", "mass (uniform solid cylinder)"});
  a.Number("friction", &b.friction, {kNonNegative, "", "sliding friction on the floor"});
  a.Number("contact_friction", &b.contact_friction,
           {kNonNegative, "", "sliding friction against the tool"});
}

template <class A>
void Fields(A& a, ObstacleWaypoint& w) {
  using namespace control;
  a.Number("t_s", &w.t_s, {kNonNegative, "s", "time of the waypoint", kScheduleTime});
  a.template Vector<2>("position_m", &w.position_m, {kAny, "m", "world x, y of the axis then"});
}

template <class A>
void Fields(A& a, ObstacleConfig& o) {
  using namespace control;
  a.template Vector<2>("position_m", &o.position_m,
                       {kAny, "m", "world x, y at t = 0 (with a path: left out or equal)"});
  a.Number("radius_m", &o.radius_m, {kPositive, "m", "radius"});
  a.Number("height_m", &o.height_m, {kPositive, "m", "height"});
  a.template Vector<2>("velocity_mps", &o.velocity_mps,
                       {kAny, "m/s", "constant world x, y velocity; [0, 0]: static"});
  a.List("path", &o.path,
         ListSpec{"waypoints", "a list of {t_s: s, position_m: [x, y]} waypoints",
                  "piecewise-linear path, t_s strictly increasing, held before the "
                  "first and after the last; not with velocity_mps",
                  kMaxListItems, true},
         [](auto& p, ObstacleWaypoint& w) { Fields(p, w); });
  a.Rule("path: t_s increasing, no velocity_mps, position_m left out or its start",
         [&] { return PathIsConsistent(o); });
}

template <class A>
void Fields(A& a, PerturbationConfig& p) {
  using namespace control;
  a.Bool("enabled", &p.enabled, "shove the barrel");
  a.Number("time_s", &p.time_s, {kNonNegative, "s", "start of the pulse"});
  a.Number("duration_s", &p.duration_s, {kPositive, "s", "length of the pulse"});
  a.template Vector<3>("force_N", &p.force_N, {kAny, "N", "world-frame force"});
}

template <class A>
void Fields(A& a, SceneConfig& c) {
  using namespace control;
  a.Section("table", "a table (Fig. 6, 7)", [&](auto& t) { Fields(t, c.table); });
  a.Section("barrel", "a barrel (Fig. 11)", [&](auto& b) { Fields(b, c.barrel); });
  a.List("obstacles", &c.obstacles,
         ListSpec{"posts", "a list of {position_m: [x, y], radius_m: r, height_m: h} posts",
                  "upright posts (Fig. 8), static unless given a velocity or a path",
                  kMaxListItems, false},
         [](auto& p, ObstacleConfig& o) { Fields(p, o); });
  a.Section("perturbation", "a force pulse on the barrel",
            [&](auto& p) { Fields(p, c.perturbation); });
  a.Rule("perturbation.enabled needs barrel.enabled", [&] { return PerturbationNeedsBarrel(c); });
}

/// Throws std::invalid_argument("SceneConfig.<field>: expected ..., found ...") unless the
/// config satisfies its declaration.
void ValidateSceneConfig(const SceneConfig& config);

/// The MJCF of the enabled parts (bodies "table" and "barrel", geoms "table_top", "barrel"
/// (the shell the tool touches) and "barrel_base" (the disc on the floor)), to go before
/// </worldbody>; "" when nothing is enabled. Validates first.
std::string SceneXml(const SceneConfig& config);

/// The scene's parts inside one World. Holds ids only; the World must outlive it. Never
/// allocates after construction.
class Scene {
 public:
  /// Throws std::runtime_error if an enabled part is missing from the world's model (built
  /// without SceneXml(config) in its scene_xml).
  Scene(const SceneConfig& config, const World& world);

  const SceneConfig& config() const { return config_; }
  bool has_table() const { return table_geom_ >= 0; }
  bool has_barrel() const { return barrel_body_ >= 0; }

  /// Writes this tick's perturbation into xfrc_applied (the force during the pulse, zero
  /// otherwise). Call every control tick before World::Step(); t is the tick's time (s).
  void ApplyDisturbances(double t, World* world) const;
  /// Places the moving posts (mocap bodies) where obstacle_motion.h puts them at time t (s).
  /// Call before World::Step() with the time the step ends at: the step's final kinematics
  /// then put the geoms there, so the lidar at that tick sees each post where it is.
  void MoveObstacles(double t, World* world) const;
  bool has_moving_obstacles() const { return !moving_.empty(); }
  /// Whether the pulse acts at time t.
  bool PerturbationActive(double t) const;

  /// Barrel pose (world frame); identity at the origin without a barrel.
  control::Pose BarrelPose(const World& world) const;
  /// Barrel yaw about world z (rad), from its pose.
  double BarrelYaw(const World& world) const;
  /// Sum of the normal forces (N, >= 0) of the contacts between the table and the robot: the
  /// true pressing force, without sensor noise or bias.
  double TableContactForce(const World& world) const;
  /// Same between the barrel and the robot.
  double BarrelContactForce(const World& world) const;

 private:
  double ContactForceWith(const World& world, int geom) const;

  SceneConfig config_;
  int table_geom_ = -1;
  int barrel_body_ = -1;
  int barrel_geom_ = -1;
  int robot_root_ = -1;  // base_link: robot geoms are in its subtree
  struct Moving {
    int post = -1;   // index in config_.obstacles
    int mocap = -1;  // index in mjData::mocap_pos
  };
  std::vector<Moving> moving_;
};

}  // namespace mm::sim
