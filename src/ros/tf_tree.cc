#include "ros/tf_tree.h"

#include <cmath>

#include "mm/control/obstacle_extraction.h"
#include "ros/messages.h"
#include "ros/topics.h"

namespace mm::ros {
namespace {

// The URDF link that carries the front lidar (models/ur10_ridgeback.urdf's laser_joint).
constexpr const char* kLaserLink = "laser";
constexpr int kFixedFrames = 3;  // world -> odom, odom -> base_link, base_link -> front_laser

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

}  // namespace

TfTree::TfTree(const control::RobotModel& model)
    : model_(model), q_arm_only_(control::VectorNd::Zero(model.n_q())) {
  const control::LinkFrame& base = model.link(kBaseFrame);
  base_joint_ = base.joint;
  X_JB_ = base.X_JL;
  msg_.transforms.push_back(Named(kWorldFrame, kOdomFrame));
  msg_.transforms.push_back(Named(kOdomFrame, kBaseFrame));
  msg_.transforms.push_back(Named(kBaseFrame, kLaserFrame));
  const std::vector<control::LinkFrame>& links = model.links();
  for (int i = 0; i < static_cast<int>(links.size()); ++i) {
    if (links[i].joint < base_joint_ || links[i].link == kBaseFrame) continue;
    links_.push_back(i);
    msg_.transforms.push_back(Named(kBaseFrame, links[i].link));
  }
  // The scan's frame sits on the URDF's laser link when there is one, else where the
  // controller's obstacle extraction assumes the lidar (obstacle_extraction.h).
  X_BL_laser_.p = control::Vector3d(control::kFrontLaserX_B, 0.0, 0.0);
  control::ComputeLinkFrames(model_, q_arm_only_, &frames_);
  for (const control::LinkFrame& l : links) {
    if (l.link != kLaserLink || l.joint != base_joint_) continue;
    X_BL_laser_ = Compose(Inverse(X_JB_), l.X_JL);
  }
  SetTransform(X_BL_laser_, &msg_.transforms[2].transform);
}

void TfTree::Update(const control::VectorNd& q, const control::Vector3d& odom_pose,
                    double stamp) {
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
  const auto joint_frame = [this](int j) {
    return control::Transform{frames_.R_WJ[j], frames_.p_WJ[j]};
  };
  const control::Transform X_BW = Inverse(Compose(joint_frame(base_joint_), X_JB_));
  const std::vector<control::LinkFrame>& links = model_.links();
  for (std::size_t k = 0; k < links_.size(); ++k) {
    const control::LinkFrame& l = links[links_[k]];
    SetTransform(Compose(X_BW, Compose(joint_frame(l.joint), l.X_JL)),
                 &msg_.transforms[kFixedFrames + k].transform);
  }
}

}  // namespace mm::ros
