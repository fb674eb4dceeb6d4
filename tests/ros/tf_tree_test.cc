// /tf and /tf_static against MuJoCo's forward kinematics of the simulated robot: the EE, the
// FT sensor and the lidar where the sim has them, world -> base_link the base pose whatever the
// odometry says, the URDF's tree with only the moving joints per tick, and no allocation per
// tick.
#include "ros/tf_tree.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "common/allocation_counter.h"
#include "mm/scenario/experiment/experiment.h"
#include "ros/topics.h"

namespace mm::ros {
namespace {

struct Edge {
  std::string parent;
  control::Transform X;  // child in parent
};

control::Transform FromMsg(const geometry_msgs::Transform& tf) {
  control::Transform X;
  X.p << tf.translation.x, tf.translation.y, tf.translation.z;
  X.R = control::Quaterniond(tf.rotation.w, tf.rotation.x, tf.rotation.y, tf.rotation.z)
            .toRotationMatrix();
  return X;
}

// Every frame's pose in `world`, composed up the tree of /tf and /tf_static as a tf listener
// would.
std::map<std::string, control::Transform> InWorld(const TfTree& tree) {
  std::map<std::string, Edge> edges;
  for (const TfMessage* msg : {&tree.message(), &tree.static_message()}) {
    for (const geometry_msgs::TransformStamped& t : msg->transforms) {
      EXPECT_EQ(edges.count(t.child_frame_id), 0u) << t.child_frame_id << " has two parents";
      edges[t.child_frame_id] = {t.header.frame_id, FromMsg(t.transform)};
    }
  }
  std::map<std::string, control::Transform> world;
  for (const auto& [child, edge] : edges) {
    control::Transform X = edge.X;
    std::string parent = edge.parent;
    for (int depth = 0; parent != kWorldFrame; ++depth) {
      if (depth > 100 || !edges.count(parent)) {
        ADD_FAILURE() << child << " does not reach " << kWorldFrame << " (stuck at " << parent
                      << ")";
        break;
      }
      const Edge& up = edges.at(parent);
      X = {up.X.R * X.R, up.X.R * X.p + up.X.p};
      parent = up.parent;
    }
    world[child] = X;
  }
  return world;
}

void ExpectSamePose(const control::Transform& X, const control::Pose& pose, double tol,
                    const std::string& what) {
  EXPECT_LT((X.p - pose.p).norm(), tol)
      << what << ": " << X.p.transpose() << " against " << pose.p.transpose();
  EXPECT_LT((X.R - pose.q.toRotationMatrix()).norm(), 1e-9) << what;
}

void ExpectMatchesSim(const scenario::Experiment& e, const TfTree& tree) {
  const auto world = InWorld(tree);
  const control::Vector9d q = e.world().TrueQ();
  // The foam's slide moves the MuJoCo tool tip along the tool axis; the URDF's is rigid.
  ExpectSamePose(world.at("tool_tip"), e.world().TrueEePose(),
                 std::abs(e.world().foam_deflection()) + 1e-9, "tool_tip");
  ExpectSamePose(world.at("ft_sensor"), e.world().TrueFtPose(), 1e-9, "ft_sensor");
  const control::Transform& B = world.at(kBaseFrame);
  EXPECT_NEAR(B.p.x(), q[0], 1e-12);
  EXPECT_NEAR(B.p.y(), q[1], 1e-12);
  EXPECT_NEAR(std::atan2(B.R(1, 0), B.R(0, 0)), q[2], 1e-12);
  // The scan's frame at the sim's laser site (its height is the URDF link's).
  const Eigen::Vector3d laser = e.world().LidarSitePosition();
  EXPECT_LT((world.at(kLaserFrame).p.head<2>() - laser.head<2>()).norm(), 1e-9)
      << world.at(kLaserFrame).p.transpose() << " against " << laser.transpose();
  EXPECT_LT((world.at(kLaserFrame).p - world.at("laser").p).norm(), 1e-12);
}

TEST(TfTree, MatchesTheSimsForwardKinematics) {
  scenario::Scenario s = scenario::LoadScenarioFile(std::string(MMSIM_SOURCE_DIR) +
                                                    "/scenarios/paper/fig8_slalom.yaml");
  s.duration_s = 1.0;
  scenario::Experiment e(s, "");
  const control::RobotModel model = control::RobotModel::FromUrdfFile(
      control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame);
  TfTree tree(model, model.source());
  // The odometry drifts from the motion capture: world -> odom absorbs it.
  const control::Vector3d odom(0.3, -0.2, 0.4);
  tree.Update(e.world().TrueQ(), odom, 0.0);
  ExpectMatchesSim(e, tree);
  while (!e.done()) e.Tick();  // the base and the arm have moved
  const long before = test::AllocationCount();
  tree.Update(e.world().TrueQ(), odom, 1.0);
  EXPECT_EQ(test::AllocationCount() - before, 0) << "TfTree::Update allocated";
  ExpectMatchesSim(e, tree);
  const auto world = InWorld(tree);
  for (const char* link : {"shoulder_link", "wrist_3_link", "ur10_base_link", "tool0"}) {
    EXPECT_EQ(world.count(link), 1u) << link;
  }
  // Per tick: the base's two frames and one per arm joint, each below its URDF parent.
  std::map<std::string, std::string> moving;
  for (const auto& t : tree.message().transforms) moving[t.child_frame_id] = t.header.frame_id;
  EXPECT_EQ(moving.size(), 8u);
  EXPECT_EQ(moving["shoulder_link"], "ur10_base_link");
  EXPECT_EQ(moving["wrist_3_link"], "wrist_2_link");
  std::map<std::string, std::string> fixed;
  for (const auto& t : tree.static_message().transforms)
    fixed[t.child_frame_id] = t.header.frame_id;
  EXPECT_EQ(fixed["tool_tip"], "tool0");
  EXPECT_EQ(fixed["ft_sensor"], "tool0");
  EXPECT_EQ(fixed["ur10_base_link"], kBaseFrame);
  EXPECT_EQ(fixed[kLaserFrame], "laser");
  for (const geometry_msgs::TransformStamped& t : tree.message().transforms) {
    EXPECT_EQ(t.header.stamp, ::ros::Time(1.0)) << t.child_frame_id;
  }
}

}  // namespace
}  // namespace mm::ros
