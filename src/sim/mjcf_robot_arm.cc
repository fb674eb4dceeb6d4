// The arm part of the generated MJCF (mjcf_robot.h): the URDF subtree below arm.base_link as
// nested bodies, joints, inertials, geoms and sites.
#include <string>
#include <utility>
#include <vector>

#include "mm/sim/mjcf_robot.h"

namespace mm::sim {
namespace detail {

std::string Vec3(const Eigen::Vector3d& v) {
  return control::FormatNumber(v.x()) + " " + control::FormatNumber(v.y()) + " " +
         control::FormatNumber(v.z());
}

std::string PoseAttributes(const Eigen::Isometry3d& X) {
  std::string out;
  if (!X.translation().isZero(0.0)) out += " pos=\"" + Vec3(X.translation()) + "\"";
  if (!X.linear().isIdentity(0.0)) {
    const Eigen::Quaterniond q(X.linear());
    out += " quat=\"" + control::FormatNumber(q.w()) + " " + Vec3(q.vec()) + "\"";
  }
  return out;
}

namespace {

using control::FormatNumber;

std::string Indent(int depth) { return std::string(2 * depth, ' '); }

class ArmWriter {
 public:
  ArmWriter(const RobotSpec& r, const UrdfTree& t) : r_(r), t_(t) {}

  std::string Run() {
    const int base = Find(r_.arm.base_link, "arm.base_link");
    Eigen::Isometry3d X_mount = Eigen::Isometry3d::Identity();
    X_mount.linear() = RpyToRotation(r_.arm.mount_rpy_rad);
    X_mount.translation() = r_.arm.mount_xyz_m;
    if (!r_.tool.foam_link.empty()) ee_in_foam_ = EeBesideFoam();
    Body(base, X_mount, -1, 3, {});
    return out_;
  }

 private:
  using Placed = std::vector<std::pair<int, Eigen::Isometry3d>>;  // (joint, X_B,child frame)

  int Find(const std::string& link, const char* key) const {
    const int l = t_.FindLink(link);
    if (l < 0) {
      throw UrdfError(
          t_.source + ": " + key + " '" + link + "' is not a link; links: " + t_.LinkNames(), 0);
    }
    return l;
  }

  // The EE hangs from the same frame as the foam through fixed joints: its pose in the foam.
  bool EeBesideFoam() {
    const int foam = Find(r_.tool.foam_link, "tool.foam_link");
    const int ee = Find(r_.tool.ee_frame, "tool.ee_frame");
    const int fj = t_.links[foam].parent_joint, ej = t_.links[ee].parent_joint;
    if (fj < 0 || ej < 0 || t_.joints[fj].movable() || t_.joints[ej].movable() ||
        t_.joints[fj].parent != t_.joints[ej].parent) {
      return false;
    }
    X_foam_ee_ = t_.joints[fj].origin.inverse() * t_.joints[ej].origin;
    return true;
  }

  void Inertial(const UrdfLink& l, bool moving, int depth) {
    if (!l.inertial.present) {
      // MuJoCo needs a mass on every moving body: 1 g, as the curated model's base slides.
      if (moving)
        out_ += Indent(depth) +
                "<inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-06 1e-06 1e-06\"/>\n";
      return;
    }
    const Eigen::Matrix3d& I = l.inertial.inertia;
    std::string inertia;
    if (I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0) {
      inertia = " diaginertia=\"" + Vec3(I.diagonal()) + "\"";
    } else {
      inertia = " fullinertia=\"" + Vec3(I.diagonal()) + " " + FormatNumber(I(0, 1)) + " " +
                FormatNumber(I(0, 2)) + " " + FormatNumber(I(1, 2)) + "\"";
    }
    std::string pose = PoseAttributes(l.inertial.origin);
    if (pose.empty()) pose = " pos=\"0 0 0\"";
    out_ += Indent(depth) + "<inertial" + pose + " mass=\"" + FormatNumber(l.inertial.mass) + "\"" +
            inertia + "/>\n";
  }

  void Geoms(const UrdfLink& l, const Eigen::Isometry3d& X_BL, int depth) {
    for (std::size_t i = 0; i < l.collisions.size(); ++i) {
      const UrdfGeometry& g = l.collisions[i];
      std::string shape;
      if (g.kind == UrdfGeometry::kBox) {
        shape = "type=\"box\" size=\"" + Vec3(0.5 * g.box_size) + "\"";
      } else if (g.kind == UrdfGeometry::kCylinder) {
        shape = "type=\"cylinder\" size=\"" + FormatNumber(g.radius) + " " +
                FormatNumber(0.5 * g.length) + "\"";
      } else if (g.kind == UrdfGeometry::kSphere) {
        shape = "type=\"sphere\" size=\"" + FormatNumber(g.radius) + "\"";
      } else {
        continue;  // meshes: the generator writes primitives only (docs/robots.md)
      }
      const std::string name = l.name + (i == 0 ? "" : "_" + std::to_string(i));
      out_ += Indent(depth) + "<geom name=\"" + name + "\" " + shape +
              PoseAttributes(X_BL * g.origin) + " material=\"robot\"/>\n";
    }
  }

  void Site(const std::string& name, const Eigen::Isometry3d& X, int depth) {
    out_ += Indent(depth) + "<site name=\"" + name + "\"" + PoseAttributes(X) +
            " size=\"0.005\" rgba=\"0 0 0 0\"/>\n";
  }

  void Joint(const UrdfJoint& j, int depth) {
    const bool hinge = j.type != UrdfJoint::kPrismatic;
    std::string range;
    if (j.type != UrdfJoint::kContinuous) {
      range = " range=\"" + FormatNumber(j.lower) + " " + FormatNumber(j.upper) + "\"";
    }
    out_ += Indent(depth) + "<joint name=\"" + j.name + "\" type=\"" + (hinge ? "hinge" : "slide") +
            "\" axis=\"" + Vec3(j.axis) + "\"" + range + "/>\n";
  }

  void FoamJoint(const UrdfLink& l, int depth) {
    const RobotToolSpec& t = r_.tool;
    const std::string name = l.parent_joint >= 0 ? t_.joints[l.parent_joint].name : l.name;
    out_ += Indent(depth) + "<joint name=\"" + name +
            "\" type=\"slide\" axis=\"0 0 1\" stiffness=\"" + FormatNumber(t.foam_stiffness_N_m) +
            "\" damping=\"" + FormatNumber(t.foam_damping_N_s_m) + "\" armature=\"" +
            FormatNumber(t.foam_armature_kg) + "\" range=\"" + FormatNumber(t.foam_range_m[0]) +
            " " + FormatNumber(t.foam_range_m[1]) + "\"/>\n";
  }

  // Link `l` as a body at X_PL in its parent body; `joint` is its movable parent joint or -1;
  // `beside` are links to carry (the FT body's neighbours), at their pose in this body.
  void Body(int l, const Eigen::Isometry3d& X_PL, int joint, int depth, const Placed& beside) {
    const UrdfLink& link = t_.links[l];
    const bool foam = link.name == r_.tool.foam_link;
    out_ += Indent(depth) + "<body name=\"" + link.name + "\"" + PoseAttributes(X_PL) + ">\n";
    if (joint >= 0) Joint(t_.joints[joint], depth + 1);
    if (foam) FoamJoint(link, depth + 1);
    Inertial(link, joint >= 0 || foam, depth + 1);
    Geoms(link, Eigen::Isometry3d::Identity(), depth + 1);
    if (foam && ee_in_foam_) Site(r_.tool.ee_frame, X_foam_ee_, depth + 1);
    Children(l, Eigen::Isometry3d::Identity(), depth + 1);
    for (const auto& [k, X] : beside) Child(k, X, depth + 1);
    out_ += Indent(depth) + "</body>\n";
  }

  void Children(int l, const Eigen::Isometry3d& X_BL, int depth) {
    const std::vector<int>& kids = t_.links[l].child_joints;
    int ft = -1;
    for (int k : kids) {
      if (!r_.ft_sensor.body.empty() && t_.joints[k].child == r_.ft_sensor.body) ft = k;
    }
    if (ft < 0) {
      for (int k : kids) Child(k, X_BL * t_.joints[k].origin, depth);
      return;
    }
    const Eigen::Isometry3d X_LF = t_.joints[ft].origin;
    Placed beside;
    for (int k : kids) {
      if (k != ft) beside.emplace_back(k, X_LF.inverse() * t_.joints[k].origin);
    }
    Body(FindChild(ft), X_BL * X_LF, t_.joints[ft].movable() ? ft : -1, depth, beside);
  }

  int FindChild(int joint) const { return t_.FindLink(t_.joints[joint].child); }

  // The link behind joint k, at X_BC in the current body.
  void Child(int k, const Eigen::Isometry3d& X_BC, int depth) {
    const UrdfJoint& j = t_.joints[k];
    const int c = FindChild(k);
    const UrdfLink& link = t_.links[c];
    if (ee_in_foam_ && link.name == r_.tool.ee_frame) return;  // a site on the foam
    if (j.movable()) return Body(c, X_BC, k, depth, {});
    if (link.inertial.present || link.name == r_.tool.foam_link)
      return Body(c, X_BC, -1, depth, {});
    Site(link.name, X_BC, depth);
    Geoms(link, X_BC, depth);
    Children(c, X_BC, depth);
  }

  const RobotSpec& r_;
  const UrdfTree& t_;
  std::string out_;
  bool ee_in_foam_ = false;
  Eigen::Isometry3d X_foam_ee_ = Eigen::Isometry3d::Identity();
};

}  // namespace

std::string ArmBodiesXml(const RobotSpec& robot, const UrdfTree& urdf) {
  return ArmWriter(robot, urdf).Run();
}

}  // namespace detail
}  // namespace mm::sim
