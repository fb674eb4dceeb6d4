#include "mm/control/robot_model.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "mm/control/data_dir.h"

namespace mm::control {
namespace {

// urdfdom reports parse errors through console_bridge; collect them so the exception can say
// what was wrong instead of leaving it on stderr.
class CollectingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages_ += (messages_.empty() ? "" : "; ") + text;
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

class ScopedOutputHandler {
 public:
  explicit ScopedOutputHandler(console_bridge::OutputHandler* handler) {
    console_bridge::useOutputHandler(handler);
  }
  ~ScopedOutputHandler() { console_bridge::restorePreviousOutputHandler(); }
  ScopedOutputHandler(const ScopedOutputHandler&) = delete;
  ScopedOutputHandler& operator=(const ScopedOutputHandler&) = delete;
};

Transform ToTransform(const urdf::Pose& pose) {
  Transform t;
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  t.R = Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.p = Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

Transform Compose(const Transform& a, const Transform& b) {
  return Transform{a.R * b.R, a.R * b.p + a.p};
}

// A rotation whose z column is `axis`, so that joint motion about `axis` becomes motion about
// the local z of the pre-rotated frame.
Matrix3d AxisToZ(const Vector3d& axis) {
  return Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
}

std::string ListFrames(const urdf::ModelInterface& model) {
  std::vector<std::string> names;
  for (const auto& [name, link] : model.links_) names.push_back(name);
  std::sort(names.begin(), names.end());
  std::string out = "[";
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out + "]";
}

std::string DescribeChain(const std::vector<urdf::JointConstSharedPtr>& movable) {
  std::string out = "[";
  for (size_t i = 0; i < movable.size(); ++i) out += (i ? ", " : "") + movable[i]->name;
  return out + "]";
}

// The 1-based line and the byte offset of the first byte of `text` that does not start a
// complete UTF-8 sequence (or is a NUL), or line 0. TinyXML 2.6 (under urdfdom too) trusts a
// lead byte's length: a truncated sequence at the end of the text makes it read past the
// terminating NUL (found by tests/fuzz/urdf_loader_fuzz). XML is UTF-8 text, so such input
// is rejected before any parser sees it.
std::pair<int, size_t> FirstBadUtf8(const std::string& text) {
  int line = 1;
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = -1;  // continuation bytes; -1: a NUL or not a lead byte
    if (c != 0 && c < 0x80) {
      extra = 0;
    } else if (c >= 0xC2 && c <= 0xDF) {
      extra = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      extra = 2;
    } else if (c >= 0xF0 && c <= 0xF4) {
      extra = 3;
    }
    if (extra < 0 || i + extra >= text.size()) return {line, i};
    for (int k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return {line, i};
    }
    if (c == '\n') ++line;
    i += 1 + extra;
  }
  return {0, 0};
}

// urdfdom 3.0 (Debian 12) accepts joints that close a loop (a link that is its own
// ancestor): its links then own each other through shared_ptr and are never freed, even when
// it goes on to reject the model, and the walk to the root below would never end. So loops
// are rejected before urdfdom builds its tree, on the TinyXML document its API is built on;
// any other fault is left to urdfdom's messages.
void RejectJointLoops(const std::string& urdf_xml, const std::string& where) {
  TiXmlDocument doc;
  doc.Parse(urdf_xml.c_str());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (doc.Error() || robot == nullptr) return;
  struct Edge {
    std::string child, joint;
  };
  std::map<std::string, std::vector<Edge>> children;  // parent link -> its joints
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* parent_link = parent != nullptr ? parent->Attribute("link") : nullptr;
    const char* child_link = child != nullptr ? child->Attribute("link") : nullptr;
    const char* name = j->Attribute("name");
    if (parent_link == nullptr || child_link == nullptr) continue;
    children[parent_link].push_back({child_link, name != nullptr ? name : ""});
  }
  // Depth-first from every link, without recursion (a fuzzed chain can be long): meeting a
  // link that is on the current path closes a loop.
  enum Mark { kUnseen, kOnPath, kDone };
  std::map<std::string, Mark> mark;
  for (const auto& [start, unused] : children) {
    if (mark[start] != kUnseen) continue;
    mark[start] = kOnPath;
    std::vector<std::pair<std::string, size_t>> path = {{start, 0}};
    while (!path.empty()) {
      const std::string link = path.back().first;
      const auto it = children.find(link);
      if (it == children.end() || path.back().second == it->second.size()) {
        mark[link] = kDone;
        path.pop_back();
        continue;
      }
      const Edge& edge = it->second[path.back().second++];
      Mark& m = mark[edge.child];
      if (m == kOnPath) {
        throw std::runtime_error(where + ": joint '" + edge.joint + "' closes a loop: link '" +
                                 edge.child + "' would be its own ancestor");
      }
      if (m == kUnseen) {
        m = kOnPath;
        path.push_back({edge.child, 0});
      }
    }
  }
}

bool IsRevolute(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS;
}

// Each link whose nearest movable ancestor joint is on the chain, with its pose in that joint's
// moving frame, and the link's collision cylinders and spheres. The moving frame of a joint is
// its child link's frame times the pre-rotation AxisToZ (see FromUrdfString), so a child-link
// pose X becomes AxisToZ' X.
void AttachLinks(const urdf::ModelInterface& urdf,
                 const std::vector<urdf::JointConstSharedPtr>& movable,
                 std::vector<LinkFrame>* links, std::vector<LinkCollision>* collisions) {
  for (const auto& [name, link] : urdf.links_) {
    Transform X;  // the link in the current ancestor's frame
    urdf::LinkConstSharedPtr l = link;
    while (l->parent_joint && l->parent_joint->type == urdf::Joint::FIXED) {
      X = Compose(ToTransform(l->parent_joint->parent_to_joint_origin_transform), X);
      l = urdf.getLink(l->parent_joint->parent_link_name);
      if (!l) break;
    }
    if (!l || !l->parent_joint) continue;  // fixed to the world
    int joint = -1;
    for (int i = 0; i < static_cast<int>(movable.size()); ++i) {
      if (movable[i]->name == l->parent_joint->name) joint = i;
    }
    if (joint < 0) continue;  // a branch off the chain
    const urdf::Vector3& a = movable[joint]->axis;
    X = Compose(Transform{AxisToZ(Vector3d(a.x, a.y, a.z)).transpose(), Vector3d::Zero()}, X);
    links->push_back({name, joint, X});
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      LinkCollision out{name, joint, Compose(X, ToTransform(c->origin))};
      if (c->geometry->type == urdf::Geometry::CYLINDER) {
        const auto& cyl = static_cast<const urdf::Cylinder&>(*c->geometry);
        out.radius = cyl.radius;
        out.length = cyl.length;
      } else if (c->geometry->type == urdf::Geometry::SPHERE) {
        out.sphere = true;
        out.radius = static_cast<const urdf::Sphere&>(*c->geometry).radius;
      } else {
        continue;
      }
      collisions->push_back(out);
    }
  }
}

// The URDF text parsed, after the checks urdfdom does not make (UTF-8, joint loops); its
// parse errors, which urdfdom logs, in the exception.
urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& urdf_xml, const std::string& where) {
  if (const auto [line, offset] = FirstBadUtf8(urdf_xml); line > 0) {
    throw std::runtime_error(where + ":" + std::to_string(line) +
                             ": not a valid URDF: not UTF-8 text (byte " +
                             std::to_string(offset) + ")");
  }
  RejectJointLoops(urdf_xml, where);
  CollectingOutputHandler collector;
  urdf::ModelInterfaceSharedPtr urdf;
  {
    ScopedOutputHandler scoped(&collector);
    urdf = urdf::parseURDF(urdf_xml);
  }
  if (!urdf) {
    throw std::runtime_error(where + ": not a valid URDF" +
                             (collector.messages().empty() ? "" : ": " + collector.messages()));
  }
  return urdf;
}

// The joints from the root to `ee_frame`, in world-to-EE order (fixed ones included).
std::vector<urdf::JointConstSharedPtr> ChainTo(const urdf::ModelInterface& urdf,
                                               const std::string& ee_frame,
                                               const std::string& where) {
  const urdf::LinkConstSharedPtr ee_link = urdf.getLink(ee_frame);
  if (!ee_link) {
    throw std::runtime_error(where + ": frame '" + ee_frame +
                             "' not in model; available: " + ListFrames(urdf));
  }
  // Walk from the EE up to the root, then reverse.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr link = ee_link; link->parent_joint;
       link = urdf.getLink(link->parent_joint->parent_link_name)) {
    chain.push_back(link->parent_joint);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

std::string ExpectedChain(const std::string& ee_frame) {
  return "expected 9 movable joints from the root to '" + ee_frame +
         "': prismatic x, prismatic y, revolute yaw (the planar base), then 6 revolute arm "
         "joints";
}

// The chain's movable joints: the planar base's two prismatic and one revolute joint, then
// the arm's six revolute ones.
std::vector<urdf::JointConstSharedPtr> MovableJoints(
    const std::vector<urdf::JointConstSharedPtr>& chain, const std::string& ee_frame,
    const std::string& where) {
  std::vector<urdf::JointConstSharedPtr> movable;
  for (const auto& j : chain) {
    if (j->type == urdf::Joint::FIXED) continue;
    if (j->type != urdf::Joint::PRISMATIC && !IsRevolute(*j)) {
      throw std::runtime_error(where + ": joint '" + j->name + "' on the chain to '" + ee_frame +
                               "' is neither fixed, prismatic, revolute nor continuous");
    }
    movable.push_back(j);
  }
  const std::string expected = ExpectedChain(ee_frame);
  if (movable.size() != kNumJoints) {
    throw std::runtime_error(where + ": " + expected + "; found " + std::to_string(movable.size()) +
                             ": " + DescribeChain(movable));
  }
  for (int i = 0; i < kNumJoints; ++i) {
    const bool want_prismatic = i < 2;
    if ((movable[i]->type == urdf::Joint::PRISMATIC) != want_prismatic) {
      throw std::runtime_error(where + ": " + expected + "; joint " + std::to_string(i) + " '" +
                               movable[i]->name + "' has the wrong type in " +
                               DescribeChain(movable));
    }
  }
  return movable;
}

// The base joints must move along / about the world axes so that B(q) of (1) applies.
void CheckBaseAxis(int index, const Vector3d& world_axis, const urdf::Joint& j,
                   const std::string& expected, const std::string& where) {
  const Vector3d want = index == 0   ? Vector3d::UnitX()
                        : index == 1 ? Vector3d::UnitY()
                                     : Vector3d::UnitZ();
  if ((world_axis - want).norm() > 1e-9) {
    throw std::runtime_error(where + ": " + expected + "; base joint '" + j.name +
                             "' does not move along the world " +
                             (index == 0   ? "x"
                              : index == 1 ? "y"
                                           : "z") +
                             " axis");
  }
}

// The name, type and limits of a movable joint (a continuous joint has no position limits).
JointInfo JointInfoOf(const urdf::Joint& j) {
  JointInfo info;
  info.name = j.name;
  info.type = j.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
  const double inf = std::numeric_limits<double>::infinity();
  info.lower = -inf;
  info.upper = inf;
  if (j.limits) {
    info.velocity = j.limits->velocity;
    info.effort = j.limits->effort;
    if (j.type != urdf::Joint::CONTINUOUS) {
      info.lower = j.limits->lower;
      info.upper = j.limits->upper;
    }
  }
  return info;
}

}  // namespace

std::string RobotModel::DefaultUrdfPath() { return DataDir() + "/models/ur10_ridgeback.urdf"; }

RobotModel RobotModel::FromUrdfFile(const std::string& path, const std::string& ee_frame) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("robot model '" + path + "': cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return FromUrdfString(text.str(), ee_frame, path);
}

RobotModel RobotModel::FromUrdfString(const std::string& urdf_xml, const std::string& ee_frame,
                                      const std::string& source_name) {
  const std::string where = "robot model '" + source_name + "'";
  const urdf::ModelInterfaceSharedPtr urdf = ParseUrdf(urdf_xml, where);
  const std::vector<urdf::JointConstSharedPtr> chain = ChainTo(*urdf, ee_frame, where);
  const std::vector<urdf::JointConstSharedPtr> movable = MovableJoints(chain, ee_frame, where);

  RobotModel model;
  model.source_ = source_name;
  model.ee_frame_ = ee_frame;

  // Accumulate fixed transforms between movable joints; pre-rotate each joint frame so its
  // axis is z. R_prev_axis undoes the previous joint's pre-rotation.
  Transform pending;                 // from the previous joint's (pre-rotated) moving frame
  Transform world_rotation_at_zero;  // orientation of each base joint frame at q = 0
  int index = 0;
  for (const auto& j : chain) {
    pending = Compose(pending, ToTransform(j->parent_to_joint_origin_transform));
    if (j->type == urdf::Joint::FIXED) continue;
    const Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 1e-9)) {
      throw std::runtime_error(where + ": joint '" + j->name + "' has a zero axis");
    }
    const Matrix3d R_axis = AxisToZ(axis);
    pending.R = pending.R * R_axis;
    model.parent_to_joint_[index] = pending;
    world_rotation_at_zero = Compose(world_rotation_at_zero, pending);
    if (index < kNumBaseJoints) {
      CheckBaseAxis(index, world_rotation_at_zero.R.col(2), *j, ExpectedChain(ee_frame), where);
    }
    model.joints_[index] = JointInfoOf(*j);
    pending = Transform{R_axis.transpose(), Vector3d::Zero()};
    ++index;
  }
  model.joint_to_ee_ = pending;
  AttachLinks(*urdf, movable, &model.links_, &model.collisions_);
  return model;
}

const LinkFrame& RobotModel::link(const std::string& name) const {
  for (const LinkFrame& l : links_) {
    if (l.link == name) return l;
  }
  std::string valid = "[";
  for (size_t i = 0; i < links_.size(); ++i) valid += (i ? ", " : "") + links_[i].link;
  throw std::invalid_argument("robot model '" + source_ + "': link '" + name +
                              "' is not moved by the chain; available: " + valid + "]");
}

Vector9d RobotModel::lower_limits() const {
  Vector9d v;
  for (int i = 0; i < kNumJoints; ++i) v[i] = joints_[i].lower;
  return v;
}

Vector9d RobotModel::upper_limits() const {
  Vector9d v;
  for (int i = 0; i < kNumJoints; ++i) v[i] = joints_[i].upper;
  return v;
}

}  // namespace mm::control
