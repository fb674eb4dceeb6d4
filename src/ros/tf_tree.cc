#include "ros/tf_tree.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <stdexcept>

#include "mm/control/obstacle_extraction.h"
#include "ros/messages.h"
#include "ros/topics.h"

namespace mm::ros {
namespace {

// The URDF link that carries the front lidar (models/ur10_ridgeback.urdf's laser_joint).
constexpr const char* kLaserLink = "laser";
constexpr int kBaseFrames = 2;  // world -> odom, odom -> base_link

control::Transform Compose(const control::Transform& a, const control::Transform& b) {
  return {a.R * b.R, a.R * b.p + a.p};
}

control::Transform Inverse(const control::Transform& a) {
  return {a.R.transpose(), -(a.R.transpose() * a.p)};
}

void SetTransform(const control::Transform& X, geometry_msgs::Transform* tf) {
  tf->translation.x = X.p.x();
  tf->translation.y = X.p.y();
  tf->translation.z = X.p.z();
  const control::Quaterniond q(X.R);
  tf->rotation.x = q.x();
  tf->rotation.y = q.y();
  tf->rotation.z = q.z();
  tf->rotation.w = q.w();
}

// (x, y, yaw) in the plane, z = 0.
void SetPlanar(double x, double y, double yaw, geometry_msgs::Transform* tf) {
  tf->translation.x = x;
  tf->translation.y = y;
  tf->translation.z = 0.0;
  tf->rotation.x = 0.0;
  tf->rotation.y = 0.0;
  tf->rotation.z = std::sin(0.5 * yaw);
  tf->rotation.w = std::cos(0.5 * yaw);
}

geometry_msgs::TransformStamped Named(const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.rotation.w = 1.0;
  return t;
}

int IndexOf(const std::vector<control::LinkFrame>& links, const std::string& name) {
  for (int i = 0; i < static_cast<int>(links.size()); ++i) {
    if (links[i].link == name) return i;
  }
  return -1;
}

}  // namespace

TfTree::TfTree(const control::RobotModel& model, const std::string& urdf_path)
    : model_(model), q_arm_only_(control::VectorNd::Zero(model.n_q())) {
  const control::LinkFrame& base = model.link(kBaseFrame);
  base_joint_ = base.joint;
  base_link_ = IndexOf(model.links(), kBaseFrame);
  msg_.transforms.push_back(Named(kWorldFrame, kOdomFrame));
  msg_.transforms.push_back(Named(kOdomFrame, kBaseFrame));
  control::ComputeLinkFrames(model_, q_arm_only_, &frames_);
  AddLinks(urdf_path);
}

// Every link the base or the arm moves, below its URDF parent: across a fixed joint into the
// static message (its transform now), else into the per-tick one.
void TfTree::AddLinks(const std::string& urdf_path) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path);
  if (!urdf) throw std::runtime_error(urdf_path + ": not a URDF that parses (for /tf)");
  const std::vector<control::LinkFrame>& links = model_.links();
  for (int i = 0; i < static_cast<int>(links.size()); ++i) {
    if (links[i].joint < base_joint_ || i == base_link_) continue;
    const urdf::LinkConstSharedPtr link = urdf->getLink(links[i].link);
    int parent = -1;
    bool fixed = true;
    if (link && link->getParent() && link->parent_joint) {
      parent = IndexOf(links, link->getParent()->name);
      fixed = link->parent_joint->type == urdf::Joint::FIXED;
    }
    if (parent < 0 || links[parent].joint < base_joint_) parent = base_link_;
    geometry_msgs::TransformStamped t = Named(links[parent].link, links[i].link);
    if (fixed) {
      SetTransform(Compose(Inverse(LinkInBase(parent)), LinkInBase(i)), &t.transform);
      static_msg_.transforms.push_back(t);
    } else {
      moving_.push_back({parent, i});
      msg_.transforms.push_back(t);
    }
  }
  // The scan's frame on the URDF's laser link when there is one, else where the controller's
  // obstacle extraction assumes the lidar (obstacle_extraction.h).
  const int laser = IndexOf(links, kLaserLink);
  const bool on_base = laser >= 0 && links[laser].joint == base_joint_;
  geometry_msgs::TransformStamped t = Named(on_base ? kLaserLink : kBaseFrame, kLaserFrame);
  if (!on_base) t.transform.translation.x = control::kFrontLaserX_B;
  static_msg_.transforms.push_back(t);
}

control::Transform TfTree::LinkInBase(int link) const {
  const auto in_world = [this](int i) {
    const control::LinkFrame& l = model_.links()[i];
    return Compose(control::Transform{frames_.R_WJ[l.joint], frames_.p_WJ[l.joint]}, l.X_JL);
  };
  return Compose(Inverse(in_world(base_link_)), in_world(link));
}

void TfTree::Update(const control::VectorNd& q, const control::Vector3d& odom_pose, double stamp) {
  const ::ros::Time time = RosTime(stamp);
  for (geometry_msgs::TransformStamped& t : msg_.transforms) t.header.stamp = time;
  // world -> odom = X_WB * X_OB^-1, in the plane.
  const double yaw_WO = q[2] - odom_pose[2];
  const double c = std::cos(yaw_WO), s = std::sin(yaw_WO);
  SetPlanar(q[0] - (c * odom_pose[0] - s * odom_pose[1]),
            q[1] - (s * odom_pose[0] + c * odom_pose[1]), yaw_WO, &msg_.transforms[0].transform);
  SetPlanar(odom_pose[0], odom_pose[1], odom_pose[2], &msg_.transforms[1].transform);
  // The links in base_link: the chain with the base at the origin.
  const int n_base = model_.n_q_base();
  q_arm_only_.tail(model_.n_q() - n_base) = q.tail(model_.n_q() - n_base);
  control::ComputeLinkFrames(model_, q_arm_only_, &frames_);
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    const control::Transform X_BP = LinkInBase(moving_[k].parent);
    SetTransform(Compose(Inverse(X_BP), LinkInBase(moving_[k].child)),
                 &msg_.transforms[kBaseFrames + k].transform);
  }
}

}  // namespace mm::ros
