// The URDF reader of mjcf_urdf.h: TinyXML elements to UrdfTree, then the tree's shape checks.
#include "mm/sim/mjcf_urdf.h"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace mm::sim {
namespace {

[[noreturn]] void Fail(const std::string& source, int line, const std::string& what) {
  throw UrdfError(source + ":" + std::to_string(line) + ": " + what, line);
}

// Whitespace-separated numbers of attribute `attr` of `e`; `n` of them, or the default when
// the attribute is absent and a default is given.
std::vector<double> Numbers(const TiXmlElement* e, const char* attr, std::size_t n,
                            const std::string& source, const std::vector<double>& fallback) {
  const char* text = e->Attribute(attr);
  if (text == nullptr) {
    if (!fallback.empty()) return fallback;
    Fail(source, e->Row(), "<" + e->ValueStr() + "> has no '" + attr + "' attribute");
  }
  std::vector<double> out;
  const char* p = text;
  while (*p != '\0') {
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) break;
    out.push_back(v);
    p = end;
  }
  while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
  bool finite = true;
  for (double v : out) finite = finite && std::isfinite(v);
  if (*p != '\0' || out.size() != n || !finite) {
    Fail(source, e->Row(),
         "<" + e->ValueStr() + " " + attr + "=\"" + text + "\">: expected " + std::to_string(n) +
             " finite number" + (n > 1 ? "s" : ""));
  }
  return out;
}

double Number(const TiXmlElement* e, const char* attr, const std::string& source, double dflt,
              bool required) {
  if (e->Attribute(attr) == nullptr && !required) return dflt;
  return Numbers(e, attr, 1, source, {})[0];
}

Eigen::Isometry3d Origin(const TiXmlElement* parent, const std::string& source) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const TiXmlElement* o = parent->FirstChildElement("origin");
  if (o == nullptr) return X;
  const std::vector<double> xyz = Numbers(o, "xyz", 3, source, {0.0, 0.0, 0.0});
  const std::vector<double> rpy = Numbers(o, "rpy", 3, source, {0.0, 0.0, 0.0});
  X.linear() = RpyToRotation(Eigen::Vector3d(rpy[0], rpy[1], rpy[2]));
  X.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return X;
}

std::string Name(const TiXmlElement* e, const std::string& source) {
  const char* name = e->Attribute("name");
  if (name == nullptr || *name == '\0') {
    Fail(source, e->Row(), "<" + e->ValueStr() + "> has no name");
  }
  return name;
}

UrdfInertial ReadInertial(const TiXmlElement* link, const std::string& source) {
  UrdfInertial in;
  const TiXmlElement* e = link->FirstChildElement("inertial");
  if (e == nullptr) return in;
  in.present = true;
  in.origin = Origin(e, source);
  const TiXmlElement* m = e->FirstChildElement("mass");
  const TiXmlElement* i = e->FirstChildElement("inertia");
  if (m == nullptr || i == nullptr) Fail(source, e->Row(), "<inertial> needs <mass> and <inertia>");
  in.mass = Number(m, "value", source, 0.0, true);
  const double ixx = Number(i, "ixx", source, 0, true), iyy = Number(i, "iyy", source, 0, true);
  const double izz = Number(i, "izz", source, 0, true), ixy = Number(i, "ixy", source, 0, false);
  const double ixz = Number(i, "ixz", source, 0, false), iyz = Number(i, "iyz", source, 0, false);
  in.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return in;
}

UrdfGeometry ReadGeometry(const TiXmlElement* c, const std::string& source) {
  UrdfGeometry g;
  g.origin = Origin(c, source);
  const TiXmlElement* geo = c->FirstChildElement("geometry");
  const TiXmlElement* s = geo != nullptr ? geo->FirstChildElement() : nullptr;
  if (s == nullptr) Fail(source, c->Row(), "<collision> has no <geometry>");
  if (s->ValueStr() == "box") {
    const std::vector<double> v = Numbers(s, "size", 3, source, {});
    g.box_size = Eigen::Vector3d(v[0], v[1], v[2]);
  } else if (s->ValueStr() == "cylinder") {
    g.kind = UrdfGeometry::kCylinder;
    g.radius = Number(s, "radius", source, 0, true);
    g.length = Number(s, "length", source, 0, true);
  } else if (s->ValueStr() == "sphere") {
    g.kind = UrdfGeometry::kSphere;
    g.radius = Number(s, "radius", source, 0, true);
  } else {
    g.kind = UrdfGeometry::kMesh;
  }
  return g;
}

UrdfLink ReadLink(const TiXmlElement* e, const std::string& source) {
  UrdfLink l;
  l.name = Name(e, source);
  l.line = e->Row();
  l.inertial = ReadInertial(e, source);
  for (const TiXmlElement* c = e->FirstChildElement("collision"); c != nullptr;
       c = c->NextSiblingElement("collision")) {
    l.collisions.push_back(ReadGeometry(c, source));
  }
  return l;
}

UrdfJoint::Type JointType(const std::string& t) {
  if (t == "fixed") return UrdfJoint::kFixed;
  if (t == "revolute") return UrdfJoint::kRevolute;
  if (t == "continuous") return UrdfJoint::kContinuous;
  if (t == "prismatic") return UrdfJoint::kPrismatic;
  return UrdfJoint::kOther;
}

std::string LinkOf(const TiXmlElement* j, const char* tag, const std::string& source) {
  const TiXmlElement* e = j->FirstChildElement(tag);
  const char* link = e != nullptr ? e->Attribute("link") : nullptr;
  if (link == nullptr) {
    Fail(source, j->Row(), "joint '" + Name(j, source) + "' has no <" + tag + " link=...>");
  }
  return link;
}

void ReadLimit(const TiXmlElement* e, const std::string& source, UrdfJoint* j) {
  const TiXmlElement* l = e->FirstChildElement("limit");
  const bool bounded = j->type == UrdfJoint::kRevolute || j->type == UrdfJoint::kPrismatic;
  if (l == nullptr) {
    if (bounded) {
      Fail(source, j->line,
           "joint '" + j->name + "' (" + j->type_name +
               ") has no <limit lower upper velocity effort>");
    }
    return;
  }
  j->has_limit = true;
  j->lower = Number(l, "lower", source, 0.0, bounded);
  j->upper = Number(l, "upper", source, 0.0, bounded);
  j->velocity = Number(l, "velocity", source, 0.0, true);
  j->effort = Number(l, "effort", source, 0.0, false);
  if (bounded && !(j->lower < j->upper)) {
    Fail(source, l->Row(),
         "joint '" + j->name + "': expected lower < upper, found lower " + l->Attribute("lower") +
             ", upper " + l->Attribute("upper"));
  }
  if (!(j->velocity > 0.0)) {
    Fail(source, l->Row(), "joint '" + j->name + "': expected a velocity limit > 0");
  }
}

UrdfJoint ReadJoint(const TiXmlElement* e, const std::string& source) {
  UrdfJoint j;
  j.name = Name(e, source);
  j.line = e->Row();
  const char* type = e->Attribute("type");
  j.type_name = type != nullptr ? type : "";
  j.type = JointType(j.type_name);
  if (j.type == UrdfJoint::kOther) {
    Fail(source, j.line,
         "joint '" + j.name + "': type '" + j.type_name +
             "' is not one of fixed, revolute, continuous, prismatic");
  }
  j.parent = LinkOf(e, "parent", source);
  j.child = LinkOf(e, "child", source);
  j.origin = Origin(e, source);
  if (const TiXmlElement* a = e->FirstChildElement("axis")) {
    const std::vector<double> v = Numbers(a, "xyz", 3, source, {1.0, 0.0, 0.0});
    const Eigen::Vector3d axis(v[0], v[1], v[2]);
    if (!(axis.norm() > 0.0)) Fail(source, a->Row(), "joint '" + j.name + "': zero axis");
    j.axis = axis.normalized();
  }
  ReadLimit(e, source, &j);
  return j;
}

// Parents, children and the one root; a link that is its own ancestor is a loop.
void Connect(UrdfTree* t) {
  std::map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(t->links.size()); ++i) {
    if (!index.emplace(t->links[i].name, i).second) {
      Fail(t->source, t->links[i].line, "link '" + t->links[i].name + "' is defined twice");
    }
  }
  for (int k = 0; k < static_cast<int>(t->joints.size()); ++k) {
    const UrdfJoint& j = t->joints[k];
    for (const std::string* l : {&j.parent, &j.child}) {
      if (index.count(*l) == 0) {
        Fail(t->source, j.line,
             "joint '" + j.name + "' names link '" + *l +
                 "', which is not defined; links: " + t->LinkNames());
      }
    }
    UrdfLink& child = t->links[index[j.child]];
    if (child.parent_joint >= 0) {
      Fail(t->source, j.line,
           "link '" + j.child + "' has two parent joints: '" + t->joints[child.parent_joint].name +
               "' and '" + j.name + "'");
    }
    child.parent_joint = k;
    t->links[index[j.parent]].child_joints.push_back(k);
  }
  for (int i = 0; i < static_cast<int>(t->links.size()); ++i) {
    // Walk up at most links.size() steps: more means a loop.
    int l = i;
    for (std::size_t steps = 0; t->links[l].parent_joint >= 0; ++steps) {
      const UrdfJoint& j = t->joints[t->links[l].parent_joint];
      if (steps > t->links.size()) {
        Fail(t->source, j.line,
             "joint '" + j.name + "' closes a loop: link '" + j.child + "' is its own ancestor");
      }
      l = index[j.parent];
    }
    if (t->root >= 0 && t->root != l) {
      Fail(t->source, t->links[l].line,
           "two root links: '" + t->links[t->root].name + "' and '" + t->links[l].name + "'");
    }
    t->root = l;
  }
}

}  // namespace

Eigen::Matrix3d RpyToRotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

int UrdfTree::FindLink(const std::string& link) const {
  for (int i = 0; i < static_cast<int>(links.size()); ++i) {
    if (links[i].name == link) return i;
  }
  return -1;
}

std::vector<int> UrdfTree::Path(const std::string& from, const std::string& to) const {
  std::vector<int> up;
  int l = FindLink(to);
  if (l < 0) throw UrdfError(source + ": no link '" + to + "'; links: " + LinkNames(), 0);
  while (links[l].name != from) {
    if (links[l].parent_joint < 0) {
      throw UrdfError(source + ": link '" + to + "' is not below link '" + from + "'", 0);
    }
    up.push_back(links[l].parent_joint);
    l = FindLink(joints[links[l].parent_joint].parent);
  }
  return std::vector<int>(up.rbegin(), up.rend());
}

std::string UrdfTree::LinkNames() const {
  std::string out;
  for (const UrdfLink& l : links) out += (out.empty() ? "" : ", ") + l.name;
  return out;
}

UrdfTree ParseUrdf(const std::string& text, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) Fail(source, doc.ErrorRow(), std::string("not valid XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) throw UrdfError(source + ": no <robot> element", 0);
  UrdfTree t;
  t.source = source;
  const char* name = robot->Attribute("name");
  t.name = name != nullptr ? name : "";
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e != nullptr;
       e = e->NextSiblingElement("link")) {
    t.links.push_back(ReadLink(e, source));
  }
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e != nullptr;
       e = e->NextSiblingElement("joint")) {
    t.joints.push_back(ReadJoint(e, source));
  }
  if (t.links.empty()) throw UrdfError(source + ": the <robot> has no <link>", robot->Row());
  Connect(&t);
  return t;
}

UrdfTree ReadUrdfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UrdfError(path + ": cannot open the URDF file", 0);
  std::stringstream text;
  text << in.rdbuf();
  return ParseUrdf(text.str(), path);
}

}  // namespace mm::sim
