#include "mm/sim/scene.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mm/sim/obstacle_motion.h"

namespace mm::sim {
namespace {

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

std::string SceneXml(const SceneConfig& c) {
  ValidateSceneConfig(c);
  std::string xml;
  if (c.table.enabled) {
    const TableConfig& t = c.table;
    const double hx = 0.5 * t.size_m.x(), hy = 0.5 * t.size_m.y(), ht = 0.5 * t.thickness_m;
    const double leg_h = 0.5 * (t.height_m - t.thickness_m);
    const double lx = std::max(0.0, hx - 0.05), ly = std::max(0.0, hy - 0.05);
    xml +=
        "<body name=\"table\" pos=\"" + Num(t.center_m.x()) + " " + Num(t.center_m.y()) + " 0\">\n";
    xml += "  <geom name=\"table_top\" type=\"box\" pos=\"0 0 " + Num(t.height_m - ht) +
           "\" size=\"" + Num(hx) + " " + Num(hy) + " " + Num(ht) + "\" friction=\"" +
           Num(t.friction) + " 0.005 0.0001\" priority=\"1\" rgba=\"0.55 0.4 0.25 1\"/>\n";
    int leg = 0;
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        xml += "  <geom name=\"table_leg" + std::to_string(leg++) + "\" type=\"cylinder\" pos=\"" +
               Num(sx * lx) + " " + Num(sy * ly) + " " + Num(leg_h) + "\" size=\"0.025 " +
               Num(leg_h) + "\" rgba=\"0.35 0.25 0.15 1\"/>\n";
      }
    }
    xml += "</body>\n";
  }
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const ObstacleConfig& o = c.obstacles[i];
    const std::string name = "obstacle" + std::to_string(i);
    const std::string size = Num(o.radius_m) + " " + Num(0.5 * o.height_m);
    if (!ObstacleMoves(o)) {  // the paper's static post: the same MJCF as before moving posts
      xml += "<geom name=\"" + name + "\" type=\"cylinder\" pos=\"" + Num(o.position_m.x()) + " " +
             Num(o.position_m.y()) + " " + Num(0.5 * o.height_m) + "\" size=\"" + size +
             "\" rgba=\"0.85 0.45 0.1 1\"" + "/>\n";
      continue;
    }
    // A mocap body: kinematic, placed by the scene each tick, never pushed by the robot (a
    // person or cart that does not yield), and it still collides and blocks the lidar's rays.
    const Eigen::Vector2d p0 = ObstacleAt(o, 0.0).p_W;
    xml += "<body name=\"" + name + "_body\" mocap=\"true\" pos=\"" + Num(p0.x()) + " " +
           Num(p0.y()) + " " + Num(0.5 * o.height_m) + "\">\n";
    xml += "  <geom name=\"" + name + "\" type=\"cylinder\" size=\"" + size +
           "\" rgba=\"0.85 0.2 0.1 1\"/>\n";
    xml += "</body>\n";
  }
  if (c.barrel.enabled) {
    const BarrelConfig& b = c.barrel;
    // Two geoms, so that the floor and the tool each meet the friction of their own pair: the
    // shell (all the mass; a uniform solid cylinder, MuJoCo derives the inertia) touches only
    // the robot (conaffinity 2: the arm and tool have contype 3, the floor contype 1), and a
    // thin massless base disc of the same radius touches the floor (and anything else of the
    // default class). Both have priority 1, so their friction is the contact's.
    const double disc_half = 0.005;
    xml += "<body name=\"barrel\" pos=\"" + Num(b.position_m.x()) + " " + Num(b.position_m.y()) +
           " " + Num(0.5 * b.height_m) + "\">\n";
    xml += "  <freejoint name=\"barrel_joint\"/>\n";
    xml += "  <geom name=\"barrel\" type=\"cylinder\" size=\"" + Num(b.radius_m) + " " +
           Num(0.5 * b.height_m) + "\" mass=\"" + Num(b.mass_kg) + "\" friction=\"" +
           Num(b.contact_friction) +
           " 0.005 0.0001\" priority=\"1\" contype=\"0\" conaffinity=\"2\" "
           "rgba=\"0.15 0.35 0.75 1\"/>\n";
    xml += "  <geom name=\"barrel_base\" type=\"cylinder\" pos=\"0 0 " +
           Num(-0.5 * b.height_m + disc_half) + "\" size=\"" + Num(b.radius_m) + " " +
           Num(disc_half) + "\" mass=\"0\" friction=\"" + Num(b.friction) +
           " 0.005 0.0001\" priority=\"1\" rgba=\"0.1 0.25 0.55 1\"/>\n";
    xml += "</body>\n";
  }
  return xml;
}

Scene::Scene(const SceneConfig& config, const World& world) : config_(config) {
  ValidateSceneConfig(config_);
  const mjModel* m = world.model();
  auto need = [&](int type, const char* name) {
    const int id = mj_name2id(m, type, name);
    if (id < 0) {
      throw std::runtime_error(std::string("Scene: the world's model has no '") + name +
                               "'; build WorldConfig::scene_xml with SceneXml(config)");
    }
    return id;
  };
  if (config_.table.enabled) table_geom_ = need(mjOBJ_GEOM, "table_top");
  if (config_.barrel.enabled) {
    barrel_body_ = need(mjOBJ_BODY, "barrel");
    barrel_geom_ = need(mjOBJ_GEOM, "barrel");
  }
  robot_root_ = m->body_rootid[need(mjOBJ_BODY, "base_link")];
  for (std::size_t i = 0; i < config_.obstacles.size(); ++i) {
    if (!ObstacleMoves(config_.obstacles[i])) continue;
    const std::string body = "obstacle" + std::to_string(i) + "_body";
    moving_.push_back(Moving{static_cast<int>(i), m->body_mocapid[need(mjOBJ_BODY, body.c_str())]});
  }
}

void Scene::MoveObstacles(double t, World* world) const {
  for (const Moving& mv : moving_) {
    const Eigen::Vector2d p = ObstacleAt(config_.obstacles[mv.post], t).p_W;
    world->SetMocapXY(mv.mocap, p.x(), p.y());
  }
}

bool Scene::PerturbationActive(double t) const {
  const PerturbationConfig& p = config_.perturbation;
  // Half a control tick of slack: tick times are multiples of 8 ms up to rounding.
  constexpr double kEps = 1e-9;
  return p.enabled && barrel_body_ >= 0 && t >= p.time_s - kEps &&
         t < p.time_s + p.duration_s - kEps;
}

void Scene::ApplyDisturbances(double t, World* world) const {
  if (barrel_body_ < 0) return;
  const Eigen::Vector3d force =
      PerturbationActive(t) ? config_.perturbation.force_N : Eigen::Vector3d::Zero();
  world->SetAppliedWrench(barrel_body_, force, Eigen::Vector3d::Zero());
}

control::Pose Scene::BarrelPose(const World& world) const {
  control::Pose X;
  if (barrel_body_ < 0) return X;
  const mjData* d = world.data();
  X.p = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * barrel_body_);
  const double* q = d->xquat + 4 * barrel_body_;
  X.q = control::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  return X;
}

double Scene::BarrelYaw(const World& world) const {
  const Eigen::Matrix3d R = BarrelPose(world).q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

double Scene::ContactForceWith(const World& world, int geom) const {
  if (geom < 0) return 0.0;
  const mjModel* m = world.model();
  const mjData* d = world.data();
  double total = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int other = c.geom1 == geom ? c.geom2 : (c.geom2 == geom ? c.geom1 : -1);
    if (other < 0 || m->body_rootid[m->geom_bodyid[other]] != robot_root_) continue;
    mjtNum wrench[6];
    mj_contactForce(m, d, i, wrench);
    total += wrench[0];  // contact frame: normal first
  }
  return total;
}

double Scene::TableContactForce(const World& world) const {
  return ContactForceWith(world, table_geom_);
}

double Scene::BarrelContactForce(const World& world) const {
  return ContactForceWith(world, barrel_geom_);
}

}  // namespace mm::sim
