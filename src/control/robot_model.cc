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

// One joint of the chain as the model is built from it: a URDF joint, or one of the planar
// base's joints that the model adds at the root when the URDF has none.
struct ChainJoint {
  std::string name;
  Transform origin;  // in the parent link's frame (the URDF's <origin>)
  Vector3d axis = Vector3d::UnitZ();
  bool fixed = false;
  JointInfo info;
};

// Each link whose nearest movable ancestor joint is on the chain, with its pose in that joint's
// moving frame, and the link's collision cylinders and spheres. The moving frame of a joint is
// its child link's frame times the pre-rotation AxisToZ (see FromDescription), so a child-link
// pose X becomes AxisToZ' X. Links fixed to the URDF's root belong to `root_joint` (the added
// base yaw) when there is one, else to the world (not listed).
void AttachLinks(const urdf::ModelInterface& urdf, const std::vector<ChainJoint>& movable,
                 int root_joint, std::vector<LinkFrame>* links,
                 std::vector<LinkCollision>* collisions) {
  for (const auto& [name, link] : urdf.links_) {
    Transform X;  // the link in the current ancestor's frame
    urdf::LinkConstSharedPtr l = link;
    while (l->parent_joint && l->parent_joint->type == urdf::Joint::FIXED) {
      X = Compose(ToTransform(l->parent_joint->parent_to_joint_origin_transform), X);
      l = urdf.getLink(l->parent_joint->parent_link_name);
      if (!l) break;
    }
    if (!l) continue;
    int joint = -1;
    if (!l->parent_joint) {
      joint = root_joint;  // fixed to the root
    } else {
      for (int i = 0; i < static_cast<int>(movable.size()); ++i) {
        if (movable[i].name == l->parent_joint->name) joint = i;
      }
    }
    if (joint < 0) continue;  // fixed to the world, or a branch off the chain
    X = Compose(Transform{AxisToZ(movable[joint].axis).transpose(), Vector3d::Zero()}, X);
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

// The joints from the root to `ee_frame`, in world-to-EE order (fixed ones included), and
// how many of them lie above `base_link` (-1 when base_link is empty).
std::vector<ChainJoint> ChainTo(const urdf::ModelInterface& urdf, const std::string& ee_frame,
                                const std::string& base_link, const std::string& where,
                                int* split) {
  const urdf::LinkConstSharedPtr ee_link = urdf.getLink(ee_frame);
  if (!ee_link) {
    throw std::runtime_error(where + ": frame '" + ee_frame +
                             "' not in model; available: " + ListFrames(urdf));
  }
  // Walk from the EE up to the root, then reverse.
  std::vector<ChainJoint> chain;
  std::vector<std::string> chain_links = {ee_frame};
  *split = base_link.empty() ? -1 : (base_link == ee_frame ? 0 : -2);
  for (urdf::LinkConstSharedPtr link = ee_link; link->parent_joint;
       link = urdf.getLink(link->parent_joint->parent_link_name)) {
    const urdf::Joint& j = *link->parent_joint;
    if (j.type != urdf::Joint::FIXED && j.type != urdf::Joint::PRISMATIC && !IsRevolute(j)) {
      throw std::runtime_error(where + ": joint '" + j.name + "' on the chain to '" + ee_frame +
                               "' is neither fixed, prismatic, revolute nor continuous");
    }
    chain.push_back({j.name, ToTransform(j.parent_to_joint_origin_transform),
                     Vector3d(j.axis.x, j.axis.y, j.axis.z), j.type == urdf::Joint::FIXED,
                     JointInfoOf(j)});
    chain_links.push_back(j.parent_link_name);
    if (j.parent_link_name == base_link) *split = static_cast<int>(chain.size());
  }
  std::reverse(chain.begin(), chain.end());
  if (*split == -2) {
    std::reverse(chain_links.begin(), chain_links.end());
    std::string on = "[";
    for (size_t i = 0; i < chain_links.size(); ++i) on += (i ? ", " : "") + chain_links[i];
    throw std::runtime_error(where + ": base link '" + base_link + "' is not on the chain to '" +
                             ee_frame + "'; the chain's links: " + on + "]");
  }
  if (*split >= 0) *split = static_cast<int>(chain.size()) - *split;  // joints above it
  return chain;
}

int CountMovable(const std::vector<ChainJoint>& chain, int from, int to) {
  int n = 0;
  for (int i = from; i < to; ++i) n += chain[i].fixed ? 0 : 1;
  return n;
}

std::string DescribeMovable(const std::vector<ChainJoint>& chain, int from) {
  std::string out = "[";
  bool first = true;
  for (int i = from; i < static_cast<int>(chain.size()); ++i) {
    if (chain[i].fixed) continue;
    out += (first ? "" : ", ") + chain[i].name;
    first = false;
  }
  return out + "]";
}

// The planar base's joints x, y (prismatic) and yaw (revolute), added at the URDF's root.
std::vector<ChainJoint> PlanarBaseJoints() {
  const double inf = std::numeric_limits<double>::infinity();
  auto joint = [&](const char* name, const Vector3d& axis, JointType type) {
    ChainJoint j;
    j.name = name;
    j.axis = axis;
    j.info.name = name;
    j.info.type = type;
    j.info.lower = -inf;
    j.info.upper = inf;
    return j;
  };
  return {joint("base_x", Vector3d::UnitX(), JointType::kPrismatic),
          joint("base_y", Vector3d::UnitY(), JointType::kPrismatic),
          joint("base_yaw", Vector3d::UnitZ(), JointType::kRevolute)};
}

std::string BaseName(BaseType b) {
  return b == BaseType::kOmni ? "omnidirectional" : b == BaseType::kDiffDrive ? "differential-drive" : "fixed";
}

// The chain with the base's joints first: those of the URDF (checked: the planar base's
// prismatic x, y and revolute yaw, or none for a fixed base) or added ones. `added` tells
// which. Checks the arm's size against the manipulability's 6 and the capacity.
std::vector<ChainJoint> ArrangeChain(std::vector<ChainJoint> chain, int split,
                                     const RobotDescription& d, const std::string& where,
                                     bool* added) {
  const int n_base = BaseCoordinates(d.base);
  const int total = CountMovable(chain, 0, static_cast<int>(chain.size()));
  const int above = split < 0 ? std::min(n_base, total) : CountMovable(chain, 0, split);
  const std::string base = "the " + BaseName(d.base) + " base";
  *added = false;
  if (split >= 0 && above != 0 && above != n_base) {
    throw std::runtime_error(where + ": " + base + " expects " +
                             (n_base == 0 ? std::string("no movable joint")
                                          : "0 or 3 movable joints (prismatic x, prismatic y, "
                                            "revolute yaw)") +
                             " from the root to base link '" + d.base_link + "'; found " +
                             std::to_string(above) + ": " + DescribeMovable(chain, 0));
  }
  if (split >= 0 && above == 0 && n_base > 0) {
    const std::vector<ChainJoint> planar = PlanarBaseJoints();
    chain.insert(chain.begin(), planar.begin(), planar.end());
    *added = true;
  }
  const int n_arm = total - (*added ? 0 : n_base);
  const int max_arm = kMaxDofs - n_base;
  if (n_arm < 6 || n_arm > max_arm) {
    throw std::runtime_error(
        where + ": expected 6 to " + std::to_string(max_arm) + " movable arm joints to '" +
        d.ee_frame + "' on " + base + " (the manipulability (9) needs 6; the capacity is " +
        std::to_string(kMaxDofs) + " coordinates); found " + std::to_string(n_arm) +
        " (movable joints: " + std::to_string(total + (*added ? n_base : 0)) + "): " +
        DescribeMovable(chain, 0));
  }
  return chain;
}

// The base joints must move along / about the world axes so that B(q) of (1) applies.
void CheckBaseJoint(int index, const Vector3d& world_axis, const ChainJoint& j,
                    const std::string& where) {
  const bool want_prismatic = index < 2;
  const std::string expected =
      "expected the planar base's joints first: prismatic x, prismatic y, revolute yaw";
  if ((j.info.type == JointType::kPrismatic) != want_prismatic) {
    throw std::runtime_error(where + ": " + expected + "; joint " + std::to_string(index) +
                             " '" + j.name + "' has the wrong type");
  }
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

std::string ReadText(const RobotDescription& d) {
  if (!d.urdf_text.empty()) return d.urdf_text;
  std::ifstream in(d.urdf_path);
  if (!in) throw std::runtime_error("robot model '" + d.urdf_path + "': cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string RobotModel::DefaultUrdfPath() { return DataDir() + "/models/ur10_ridgeback.urdf"; }

RobotDescription DefaultRobotDescription() {
  RobotDescription d;
  d.base = BaseType::kOmni;
  d.urdf_path = RobotModel::DefaultUrdfPath();
  d.ee_frame = RobotModel::kDefaultEeFrame;
  d.base_link = "base_link";
  return d;
}

RobotModel RobotModel::FromUrdfFile(const std::string& path, const std::string& ee_frame) {
  RobotDescription d;
  d.urdf_path = path;
  d.ee_frame = ee_frame;
  return FromDescription(d);
}

RobotModel RobotModel::FromUrdfString(const std::string& urdf_xml, const std::string& ee_frame,
                                      const std::string& source_name) {
  RobotDescription d;
  d.urdf_text = urdf_xml;
  d.urdf_path = source_name;
  d.ee_frame = ee_frame;
  return FromDescription(d);
}

RobotModel RobotModel::FromDescription(const RobotDescription& d) {
  const std::string source = d.urdf_path.empty() ? "<urdf string>" : d.urdf_path;
  const std::string text = ReadText(d);
  const std::string where = "robot model '" + source + "'";
  const urdf::ModelInterfaceSharedPtr urdf = ParseUrdf(text, where);
  int split = -1;
  std::vector<ChainJoint> urdf_chain = ChainTo(*urdf, d.ee_frame, d.base_link, where, &split);
  bool added = false;
  const std::vector<ChainJoint> chain =
      ArrangeChain(std::move(urdf_chain), split, d, where, &added);

  RobotModel model;
  model.base_type_ = d.base;
  model.source_ = source;
  model.ee_frame_ = d.ee_frame;
  const int n_base = BaseCoordinates(d.base);

  // Accumulate fixed transforms between movable joints; pre-rotate each joint frame so its
  // axis is z. R_prev_axis undoes the previous joint's pre-rotation.
  Transform pending;                 // from the previous joint's (pre-rotated) moving frame
  Transform world_rotation_at_zero;  // orientation of each base joint frame at q = 0
  std::vector<ChainJoint> movable;
  for (const ChainJoint& j : chain) {
    pending = Compose(pending, j.origin);
    if (j.fixed) continue;
    if (!(j.axis.norm() > 1e-9)) {
      throw std::runtime_error(where + ": joint '" + j.name + "' has a zero axis");
    }
    const Matrix3d R_axis = AxisToZ(j.axis);
    pending.R = pending.R * R_axis;
    model.parent_to_joint_.push_back(pending);
    world_rotation_at_zero = Compose(world_rotation_at_zero, pending);
    const int index = static_cast<int>(movable.size());
    if (index < n_base) CheckBaseJoint(index, world_rotation_at_zero.R.col(2), j, where);
    model.joints_.push_back(j.info);
    movable.push_back(j);
    pending = Transform{R_axis.transpose(), Vector3d::Zero()};
  }
  model.joint_to_ee_ = pending;
  AttachLinks(*urdf, movable, added ? n_base - 1 : -1, &model.links_, &model.collisions_);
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

VectorNd RobotModel::lower_limits() const {
  VectorNd v(n_q());
  for (int i = 0; i < n_q(); ++i) v[i] = joints_[i].lower;
  return v;
}

VectorNd RobotModel::upper_limits() const {
  VectorNd v(n_q());
  for (int i = 0; i < n_q(); ++i) v[i] = joints_[i].upper;
  return v;
}

}  // namespace mm::control
