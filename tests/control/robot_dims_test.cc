// The controller's sizes come from the robot: a 7-joint arm on an omni base, a 6-joint arm on a
// differential-drive base, a fixed base and a prismatic torso (tests/common/test_robots.h),
// beside the default UR10. Kinematics, the input map, the manipulability gradient and the
// footprint rows against finite differences; the controller's tick for each.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/allocation_counter.h"
#include "common/test_robots.h"
#include "mm/control/controller.h"
#include "mm/control/kinematics.h"
#include "mm/control/limits.h"
#include "mm/control/manipulability.h"
#include "mm/control/planar.h"
#include "mm/control/robot_model.h"

namespace mm::control {
namespace {

using ::testing::HasSubstr;

// q within the joint limits (a 0.1 margin; +-pi for unlimited joints), base anywhere in a 4 m
// square with any yaw.
VectorNd RandomQ(const RobotModel& model, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  VectorNd q(model.n_q());
  for (int i = 0; i < model.n_q(); ++i) {
    const JointInfo& j = model.joints()[i];
    double lo = std::isfinite(j.lower) ? j.lower + 0.1 : -M_PI;
    double hi = std::isfinite(j.upper) ? j.upper - 0.1 : M_PI;
    if (i < model.n_q_base() && i < 2) lo = -2.0, hi = 2.0;
    if (hi < lo) lo = hi = 0.5 * (j.lower + j.upper);
    q[i] = lo + (hi - lo) * unit(rng);
  }
  return q;
}

// The EE pose's velocity [v; omega] along dq, by central differences.
Vector6d PoseRate(const RobotModel& model, const VectorNd& q, const VectorNd& dq) {
  const double h = 1e-6;
  KinematicsData plus, minus;
  ComputeKinematics(model, q + h * dq, &plus);
  ComputeKinematics(model, q - h * dq, &minus);
  Vector6d V;
  V.head<3>() = (plus.X_WE.p - minus.X_WE.p) / (2 * h);
  const Eigen::AngleAxisd w(plus.X_WE.q.toRotationMatrix() *
                            minus.X_WE.q.toRotationMatrix().transpose());
  V.tail<3>() = w.angle() * w.axis() / (2 * h);
  return V;
}

class EachRobot : public ::testing::TestWithParam<test::TestRobot> {
 protected:
  RobotModel Model() const { return RobotModel::FromDescription(GetParam().description); }
};

TEST_P(EachRobot, SizesComeFromTheBaseAndTheChain) {
  const RobotModel model = Model();
  const std::string name = GetParam().name;
  const int n_arm = name.rfind("ur10", 0) == 0 ? 6 : name.find("torso") != std::string::npos ? 8 : 7;
  EXPECT_EQ(model.n_arm(), n_arm);
  const BaseType base = GetParam().description.base;
  EXPECT_EQ(model.n_q(), BaseCoordinates(base) + n_arm);
  EXPECT_EQ(model.n_u(), BaseInputs(base) + n_arm);
  EXPECT_EQ(model.dims().n_u(), model.n_u());
  EXPECT_EQ(model.lower_limits().size(), model.n_q());
}

TEST_P(EachRobot, JacobianMatchesFiniteDifferences) {
  const RobotModel model = Model();
  std::mt19937_64 rng(7);
  KinematicsData data;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorNd q = RandomQ(model, rng);
    ComputeKinematics(model, q, &data);
    ASSERT_EQ(data.J_WE.cols(), model.n_q());
    for (int i = 0; i < model.n_q(); ++i) {
      const Vector6d fd = PoseRate(model, q, VectorNd::Unit(model.n_q(), i));
      EXPECT_LT((data.J_WE.col(i) - fd).norm(), 1e-7) << "joint " << i << " trial " << trial;
    }
  }
}

TEST_P(EachRobot, InputJacobianMatchesMotionThroughB) {
  const RobotModel model = Model();
  std::mt19937_64 rng(11);
  KinematicsData data;
  for (int trial = 0; trial < 10; ++trial) {
    const VectorNd q = RandomQ(model, rng);
    ComputeKinematics(model, q, &data);
    const double yaw = model.n_q_base() > 0 ? q[2] : 0.0;
    const Matrix6Nd JB = InputJacobian(model, data.J_WE, yaw);
    const MatrixNNd B = InputMap(model, yaw);
    ASSERT_EQ(JB.cols(), model.n_u());
    ASSERT_EQ(B.rows(), model.n_q());
    EXPECT_LT((JB - data.J_WE * B).norm(), 1e-12);
    for (int k = 0; k < model.n_u(); ++k) {
      const VectorNd u = VectorNd::Unit(model.n_u(), k);
      const VectorNd qdot = ApplyInputMap(model.base_type(), PlanarRotation(yaw), u);
      EXPECT_LT((qdot - B * u).norm(), 1e-15);
      EXPECT_LT((JB.col(k) - PoseRate(model, q, qdot)).norm(), 1e-7) << "input " << k;
    }
    const VectorNd g = VectorNd::LinSpaced(model.n_q(), -1.0, 2.0);
    EXPECT_LT((ApplyInputMapTranspose(model.base_type(), PlanarRotation(yaw), g) -
               B.transpose() * g).norm(),
              1e-15);
  }
}

TEST_P(EachRobot, ManipulabilityGradientMatchesFiniteDifferences) {
  const RobotModel model = Model();
  std::mt19937_64 rng(13);
  KinematicsData data, plus, minus;
  std::array<Matrix6Nd, kMaxDofs> dJ, dJa;
  const double h = 1e-6;
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorNd q = RandomQ(model, rng);
    ComputeKinematics(model, q, &data);
    ComputeJacobianDerivatives(model, data, &dJ);
    ComputeArmJacobianDerivatives(model, data, &dJa);
    VectorNd grad, arm_grad;
    const double m = ManipulabilityGradient(data.J_WE, model.n_arm(), dJ, &grad);
    const double m_arm = ArmManipulabilityGradient(data.J_WE, model.n_arm(), dJa, &arm_grad);
    EXPECT_NEAR(m, ManipulabilityIndex(data.J_WE, model.n_arm()), 1e-12 * (1.0 + m));
    EXPECT_EQ(m, m_arm);
    if (m < 1e-3) continue;  // near a singularity the differences are poor
    ++checked;
    ASSERT_EQ(grad.size(), model.n_q());
    for (int i = 0; i < model.n_q(); ++i) {
      const VectorNd e = VectorNd::Unit(model.n_q(), i);
      ComputeKinematics(model, q + h * e, &plus);
      ComputeKinematics(model, q - h * e, &minus);
      const double fd = (ManipulabilityIndex(plus.J_WE, model.n_arm()) -
                         ManipulabilityIndex(minus.J_WE, model.n_arm())) /
                        (2 * h);
      EXPECT_NEAR(grad[i], fd, 1e-7 * (1.0 + std::abs(fd))) << "joint " << i;
      EXPECT_NEAR(arm_grad[i], fd, 1e-7 * (1.0 + std::abs(fd))) << "joint " << i;
    }
  }
  EXPECT_GT(checked, 5);
}

// For every footprint, row k of the obstacle damper is the rate at which input k closes the
// gap: a_k = -d(d_o)/dt along qdot = B(q) e_k. So a diff-drive base's rows are written
// through its B(q): they never hold a sideways velocity it cannot have.
TEST_P(EachRobot, ObstacleRowsAreTheGapRateThroughB) {
  const RobotModel model = Model();
  // A fixed base cannot move away from a post: its damper writes no rows at all.
  const bool fixed = model.base_type() == BaseType::kFixed;
  int checked = 0;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> pos(-1.5, 1.5);
  for (FootprintShape shape : {FootprintShape::kCircle, FootprintShape::kBox}) {
    ObstacleDamperConfig config;
    config.footprint.shape = shape;
    config.gains = {3.0, 0.1, 1.0};
    const ObstacleDamper damper(config, model.base_type());
    for (int trial = 0; trial < 20; ++trial) {
      LimitContext context;
      context.q = RandomQ(model, rng);
      const CircleObstacle obstacle{Vector2d(pos(rng), pos(rng)) + context.q.head<2>(), 0.1};
      context.obstacles = &obstacle;
      context.num_obstacles = 1;
      const int n_u = model.n_u();
      Eigen::VectorXd lb = Eigen::VectorXd::Constant(n_u, -1.0), ub = -lb, b(4);
      Eigen::MatrixXd A(4, n_u);
      LimitOutput out(lb, ub, A, b);
      const ObstacleRowsInfo info = damper.Apply(context, &out);
      if (fixed) {
        EXPECT_EQ(info.num_rows, 0);
        EXPECT_EQ(out.num_rows, 0);
        continue;
      }
      if (info.num_rows != 1) continue;
      ++checked;
      // The gap, by the damper's own bound: b = scale (d_o - d_s) for a static obstacle.
      auto gap = [&](const VectorNd& q) {
        LimitContext c = context;
        c.q = q;
        Eigen::VectorXd lb2 = lb, ub2 = ub, b2(4);
        Eigen::MatrixXd A2(4, n_u);
        LimitOutput o(lb2, ub2, A2, b2);
        damper.Apply(c, &o);
        return b2[0];
      };
      const double h = 1e-6;
      const PlanarRotation R(context.q[2]);
      for (int k = 0; k < n_u; ++k) {
        const VectorNd qdot =
            ApplyInputMap(model.base_type(), R, VectorNd::Unit(n_u, k));
        const double rate = (gap(context.q + h * qdot) - gap(context.q - h * qdot)) / (2 * h);
        EXPECT_NEAR(A(0, k), -rate * (3.0 - 0.1) / 1.0, 1e-6) << "input " << k;
      }
    }
  }
  if (!fixed) EXPECT_GT(checked, 5);  // both footprints, 20 draws each: most are in range
}

TEST_P(EachRobot, ControllerTicksWithoutAllocatingWithinBounds) {
  const RobotModel model = Model();
  for (ManipulabilityMode mode : {ManipulabilityMode::kOff, ManipulabilityMode::kObjective,
                                  ManipulabilityMode::kConstraint}) {
    ControllerConfig config = ControllerConfigFor(model);
    config.manipulability = mode;
    config.manipulability_weight = 10.0;
    config.arm_avoidance.enabled = true;
    config.arm_avoidance.links.clear();
    WholeBodyController controller(model, config);
    std::mt19937_64 rng(19);
    ControllerInput in;
    in.q = RandomQ(model, rng);
    in.q.head(model.n_q_base()).setZero();
    KinematicsData data;
    ComputeKinematics(model, in.q, &data);
    in.desired = data.X_WE;
    // Sideways too: a diff drive must turn. A fixed base's arm gets a goal within its reach.
    const Vector3d offset = model.base_type() == BaseType::kFixed ? Vector3d(0.15, 0.1, 0.05)
                                                                   : Vector3d(0.6, 0.4, 0.1);
    in.desired.p += offset;
    const CircleObstacle obstacles[] = {{Vector2d(-1.2, 0.3), 0.1}, {Vector2d(1.0, -0.9), 0.1}};
    in.obstacles = obstacles;
    in.num_obstacles = 2;
    controller.Update(in);
    const long before = ::mm::test::AllocationCount();
    double max_sideways = 0.0;
    for (int k = 0; k < 200; ++k) {
      in.t = 0.008 * (k + 1);
      in.stamp = {in.t, in.t, in.t, in.t};
      const ControllerOutput& out = controller.Update(in);
      ASSERT_EQ(out.u.size(), model.n_u());
      ASSERT_TRUE(out.u.allFinite()) << k;
      ASSERT_TRUE((out.u.array() >= config.bounds.u_min.array()).all() &&
                  (out.u.array() <= config.bounds.u_max.array()).all())
          << k;
      const double yaw = model.n_q_base() > 0 ? in.q[2] : 0.0;
      const VectorNd qdot = ApplyInputMap(model.base_type(), PlanarRotation(yaw), out.u);
      if (model.base_type() == BaseType::kDiffDrive) {
        // The base's velocity in its own frame has no sideways part.
        const Vector2d v_B = PlanarRotation(yaw).inverse() * Vector2d(qdot.head<2>());
        max_sideways = std::max(max_sideways, std::abs(v_B.y()));
      }
      in.q += 0.008 * qdot;
    }
    EXPECT_EQ(::mm::test::AllocationCount() - before, 0);
    EXPECT_LT(max_sideways, 1e-15);
    KinematicsData end;
    ComputeKinematics(model, in.q, &end);
    EXPECT_LT((end.X_WE.p - in.desired.p).norm(), 0.5 * offset.norm())
        << "the EE did not approach its goal";
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, EachRobot, ::testing::ValuesIn(test::TestRobots()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RobotDims, ConfigOfAnotherSizeIsRejectedNamingTheField) {
  const RobotModel panda =
      RobotModel::FromDescription(test::PandaDescription(BaseType::kOmni, false));
  try {
    WholeBodyController controller(panda, ControllerConfig{});
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("ControllerConfig.R_diag: expected 10 entries"));
  }
}

TEST(RobotDims, InputOfAnotherSizeGetsTheZeroCommand) {
  const RobotModel panda =
      RobotModel::FromDescription(test::PandaDescription(BaseType::kOmni, false));
  WholeBodyController controller(panda, ControllerConfigFor(panda));
  ControllerInput in;  // the default robot's 9 entries
  const ControllerOutput& out = controller.Update(in);
  EXPECT_EQ(out.qp1_status, QpStatus::kBadInput);
  EXPECT_EQ(out.u, VectorNd::Zero(10));
}

TEST(RobotDims, ChainsThatDoNotFitTheBaseAreRejected) {
  RobotDescription d = DefaultRobotDescription();
  d.base = BaseType::kFixed;  // the URDF's planar joints above base_link
  EXPECT_THAT([&] { RobotModel::FromDescription(d); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("the fixed base expects no movable joint from the root to base link "
                            "'base_link'; found 3")));
  d = DefaultRobotDescription();
  d.base_link = "no_such_link";
  EXPECT_THAT([&] { RobotModel::FromDescription(d); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("base link 'no_such_link' is not on the chain to 'tool_tip'")));
  d = DefaultRobotDescription();
  d.ee_frame = "upper_arm_link";  // 2 arm joints
  EXPECT_THAT([&] { RobotModel::FromDescription(d); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("expected 6 to 9 movable arm joints to 'upper_arm_link' on the "
                            "omnidirectional base")));
}

}  // namespace
}  // namespace mm::control
