#include "mm/control/controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "common/allocation_counter.h"
#include "common/default_robot.h"
#include "common/random_config.h"
#include "mm/control/manipulability.h"

namespace mm::control {
namespace {

using ::testing::HasSubstr;

const RobotModel& Model() { return ::mm::test::DefaultRobot(); }

Vector9d StandardHome() {
  Vector9d q;
  q << -2.0, 0.0, 0.0, 0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  return q;
}

Pose EePose(const Vector9d& q) {
  KinematicsData data;
  ComputeKinematics(Model(), q, &data);
  return data.X_WE;
}

Matrix6Nd InputJacobianAt(const Vector9d& q) {
  KinematicsData data;
  ComputeKinematics(Model(), q, &data);
  return InputJacobian(Model(), data.J_WE, q[2]);
}

bool WithinBounds(const VectorNd& u, const VelocityBounds& b) {
  return (u.array() >= b.u_min.array()).all() && (u.array() <= b.u_max.array()).all();
}

TEST(Controller, UnconstrainedSolutionIsTheClosedForm) {
  ControllerConfig config;
  config.limit_joints = false;
  WholeBodyController controller(Model(), config);
  ControllerInput in;
  in.q = StandardHome();
  in.desired = EePose(in.q);
  in.desired.p += Vector3d(0.01, -0.005, 0.002);  // small: no bound is reached
  const ControllerOutput& out = controller.Update(in);
  ASSERT_EQ(out.qp1_status, QpStatus::kOptimal);
  EXPECT_EQ(out.num_active, 0);

  // (4) with Q = 100 I, R = I and V_ref = Kp dP: u = (A'QA + R)^-1 A'Q V_ref.
  const Matrix69d A = InputJacobianAt(in.q);
  Vector6d V_ref = Vector6d::Zero();
  V_ref.head<3>() = Vector3d(0.01, -0.005, 0.002);
  EXPECT_LT((out.V_ref - V_ref).norm(), 1e-12);
  const Matrix9d H = 100.0 * A.transpose() * A + Matrix9d::Identity();
  const Vector9d expected = H.ldlt().solve(100.0 * A.transpose() * V_ref);
  EXPECT_LT((out.u - expected).norm(), 1e-12);
  EXPECT_TRUE(out.qp2_solved == false);
}

TEST(Controller, CommandStaysWithinBoundsForLargeErrors) {
  WholeBodyController controller(Model(), {});
  ControllerInput in;
  in.q = StandardHome();
  in.desired = EePose(in.q);
  in.desired.p += Vector3d(3.0, -2.0, 0.5);
  const ControllerOutput& out = controller.Update(in);
  ASSERT_EQ(out.qp1_status, QpStatus::kOptimal);
  EXPECT_TRUE(WithinBounds(out.u, controller.config().bounds));
  EXPECT_GT(out.num_active, 0);
  EXPECT_NEAR(out.u.head<2>().cwiseAbs().maxCoeff(), 0.5, 1e-12);  // base at its limit
}

TEST(Controller, TracksAGoalInClosedLoop) {
  // Kinematic model of the paper: q_{t+1} = q_t + dt B(q_t) u_t.
  WholeBodyController controller(Model(), {});
  ControllerInput in;
  in.q = StandardHome();
  in.desired = EePose(in.q);
  in.desired.p += Vector3d(0.2, 0.1, -0.1);
  in.desired.q = Quaterniond(Eigen::AngleAxisd(0.2, Vector3d::UnitZ())) * in.desired.q;
  for (int k = 0; k < 1250; ++k) {  // 10 s
    const ControllerOutput& out = controller.Update(in);
    ASSERT_EQ(out.qp1_status, QpStatus::kOptimal);
    in.q += 0.008 * InputMap(Model(), in.q[2]) * out.u;
  }
  const Vector6d e = PoseError(in.desired, EePose(in.q));
  // Position errors decay as exp(-Kp t): 0.245 m * e^-10 = 1.1e-5 m.
  EXPECT_LT(e.head<3>().norm(), 1e-4);
  // The orientation error of (5) is sin(angle / 2), so Kp dP turns at half the angle's rate:
  // the angle decays as exp(-Kp t / 2), sin(0.1) e^-5 = 6.7e-4 after 10 s. The paper's law,
  // kept as printed; the test pins the rate so a change to it is noticed.
  EXPECT_NEAR(e.tail<3>().norm(), std::sin(0.1) * std::exp(-5.0), 0.1 * 6.7e-4);
}

class ManipulabilityForms : public ::testing::Test {
 protected:
  // A configuration away from home with a sizeable gradient, a moving reference.
  void SetUp() override {
    in_.q = StandardHome();
    in_.q.tail<6>() += (Vector6d() << 0.3, 0.2, -0.4, 0.1, 0.2, -0.3).finished();
    in_.desired = EePose(in_.q);
    in_.desired.p += Vector3d(0.02, 0.01, -0.01);
    in_.V_d << 0.05, 0.1, 0.0, 0.0, 0.0, 0.05;
  }
  ControllerOutput Run(ManipulabilityMode mode, double w) {
    ControllerConfig config;
    config.manipulability = mode;
    config.manipulability_weight = w;
    WholeBodyController controller(Model(), config);
    return controller.Update(in_);
  }
  double GradientTerm(const Vector9d& u) {
    KinematicsData data;
    ComputeKinematics(Model(), in_.q, &data);
    std::array<Matrix6Nd, kMaxDofs> dJ;
    ComputeJacobianDerivatives(Model(), data, &dJ);
    VectorNd grad;
    ManipulabilityGradient(data.J_WE, 6, dJ, &grad);
    return grad.dot(InputMap(Model(), in_.q[2]) * u);  // dm/dt = grad' B u, from (10)
  }
  ControllerInput in_;
};

TEST_F(ManipulabilityForms, ConstraintKeepsTheTaskTwistAndRaisesManipulability) {
  const ControllerOutput off = Run(ManipulabilityMode::kOff, 0.0);
  const ControllerOutput con = Run(ManipulabilityMode::kConstraint, 10.0);
  ASSERT_TRUE(con.qp2_solved);
  ASSERT_EQ(con.qp2_status, QpStatus::kOptimal);
  const Matrix69d A = InputJacobianAt(in_.q);
  EXPECT_LT((A * con.u - A * off.u).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(GradientTerm(con.u), GradientTerm(off.u) + 1e-6);
  EXPECT_GT((con.u - off.u).norm(), 1e-6);  // the null space did move
}

TEST_F(ManipulabilityForms, ConstraintWithZeroWeightChangesNothing) {
  const ControllerOutput off = Run(ManipulabilityMode::kOff, 0.0);
  const ControllerOutput con = Run(ManipulabilityMode::kConstraint, 0.0);
  EXPECT_LT((con.u - off.u).norm(), 1e-12);
}

TEST_F(ManipulabilityForms, ObjectiveTradesTheTaskTwistForManipulability) {
  const ControllerOutput off = Run(ManipulabilityMode::kOff, 0.0);
  const ControllerOutput obj = Run(ManipulabilityMode::kObjective, 10.0);
  EXPECT_FALSE(obj.qp2_solved);
  const Matrix69d A = InputJacobianAt(in_.q);
  EXPECT_GT((A * obj.u - A * off.u).norm(), 1e-6);
  EXPECT_GT(GradientTerm(obj.u), GradientTerm(off.u));
}

TEST(Controller, ObstacleRowHoldsTheBaseBack) {
  ControllerConfig config;
  WholeBodyController controller(Model(), config);
  ControllerInput in;
  in.q = StandardHome();  // base at (-2, 0)
  in.desired = EePose(in.q);
  in.desired.p += Vector3d(2.0, 0.0, 0.0);                  // pull everything toward +x
  const CircleObstacle obstacle{Vector2d(-1.2, 0.0), 0.1};  // d_o = 0.8 - 0.1 - 0.5 = 0.2 m
  in.obstacles = &obstacle;
  in.num_obstacles = 1;
  const ControllerOutput& out = controller.Update(in);
  ASSERT_EQ(out.qp1_status, QpStatus::kOptimal);
  EXPECT_EQ(out.num_obstacle_rows, 1);
  // (8): n' p_b_dot <= xi (d_o - d_s) / (d_i - d_s) = (0.2 - 0.1) / 0.9.
  EXPECT_LE(out.u[0], 0.1 / 0.9 + 1e-9);
  EXPECT_NEAR(out.u[0], 0.1 / 0.9, 1e-9);  // the row binds: the task wants more
}

TEST(Controller, ObstacleInsideSafetyDistanceFallsBackWithinBounds) {
  WholeBodyController controller(Model(), {});
  ControllerInput in;
  in.q = StandardHome();
  in.desired = EePose(in.q);
  // Two obstacles touching the base on opposite sides: d_o < d_s for both, so the rows ask
  // the base to back away from each faster than the other allows.
  const CircleObstacle obstacles[] = {{Vector2d(-2.0 + 0.55, 0.0), 0.0},
                                      {Vector2d(-2.0 - 0.55, 0.0), 0.0}};
  in.obstacles = obstacles;
  in.num_obstacles = 2;
  const ControllerOutput& out = controller.Update(in);
  EXPECT_NE(out.fallback, Fallback::kNone);
  EXPECT_EQ(out.qp1_status, QpStatus::kOptimal);
  EXPECT_TRUE(out.u.allFinite());
  EXPECT_TRUE(WithinBounds(out.u, controller.config().bounds));
  EXPECT_NEAR(out.u[0], 0.0, 1e-9);  // may approach neither obstacle
}

TEST(Controller, NonFiniteMeasurementGivesTheZeroCommand) {
  WholeBodyController controller(Model(), {});
  ControllerInput in;
  in.q = StandardHome();
  in.q[4] = std::numeric_limits<double>::quiet_NaN();
  const ControllerOutput& out = controller.Update(in);
  EXPECT_EQ(out.fallback, Fallback::kZeroCommand);
  EXPECT_TRUE(out.u.isZero());
}

TEST(Controller, NonFiniteReferenceNeverReachesTheCommand) {
  WholeBodyController controller(Model(), {});
  ControllerInput in;
  in.q = StandardHome();
  in.desired = EePose(in.q);
  in.V_d[0] = std::numeric_limits<double>::infinity();
  const ControllerOutput& out = controller.Update(in);
  EXPECT_TRUE(out.u.allFinite());
  EXPECT_TRUE(WithinBounds(out.u, controller.config().bounds));
}

TEST(Controller, RandomInputsNeverGiveNaNOrOutOfBounds) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ControllerConfig config;
  config.manipulability = ManipulabilityMode::kConstraint;
  config.manipulability_weight = 25.0;
  WholeBodyController controller(Model(), config);
  CircleObstacle obstacles[8];
  for (int k = 0; k < 2000; ++k) {
    ControllerInput in;
    in.q = testing::RandomConfiguration(rng);
    in.desired = EePose(in.q);
    in.desired.p += 0.5 * Vector3d(unit(rng), unit(rng), unit(rng));
    for (auto& o : obstacles) o = {in.q.head<2>() + 1.5 * Vector2d(unit(rng), unit(rng)), 0.1};
    in.obstacles = obstacles;
    in.num_obstacles = 8;
    const ControllerOutput& out = controller.Update(in);
    ASSERT_TRUE(out.u.allFinite()) << k;
    ASSERT_TRUE(WithinBounds(out.u, config.bounds)) << k;
  }
}

TEST(Controller, PushModeHeadsForTheGoalWithoutContact) {
  ControllerConfig config;
  config.task = TaskMode::kPush;
  config.push.goal_xy_m = Vector2d(3.0, 0.0);
  WholeBodyController controller(Model(), config);
  ControllerInput in;
  in.q = StandardHome();
  in.desired = EePose(in.q);
  const ControllerOutput& out = controller.Update(in);
  // No force: n_f starts toward the goal, the EE is asked to move at v_push toward it (15).
  const Vector2d n_p = (Vector2d(3.0, 0.0) - in.desired.p.head<2>()).normalized();
  EXPECT_LT((out.V_ref.head<2>() - 0.2 * n_p).norm(), 1e-12);
  const Vector6d V = InputJacobianAt(in.q) * out.u;
  EXPECT_GT(V.head<2>().dot(n_p), 0.15);
}

TEST(Controller, UpdateDoesNotAllocate) {
  ControllerConfig config;
  config.manipulability = ManipulabilityMode::kConstraint;
  config.manipulability_weight = 10.0;
  WholeBodyController controller(Model(), config);
  ControllerInput in;
  in.q = StandardHome();
  in.desired = EePose(in.q);
  in.desired.p += Vector3d(1.0, 0.5, 0.0);
  const CircleObstacle obstacles[] = {{Vector2d(-1.2, 0.3), 0.1}, {Vector2d(-2.0, 0.9), 0.1}};
  in.obstacles = obstacles;
  in.num_obstacles = 2;
  controller.Update(in);  // first call may touch lazily initialised state
  const long before = ::mm::test::AllocationCount();
  for (int k = 0; k < 100; ++k) {
    const ControllerOutput& out = controller.Update(in);
    in.q += 0.008 * InputMap(Model(), in.q[2]) * out.u;
  }
  EXPECT_EQ(::mm::test::AllocationCount() - before, 0);
}

TEST(Controller, ConfigErrorsNameTheField) {
  ControllerConfig config;
  config.R_diag[4] = 0.0;
  try {
    WholeBodyController controller(Model(), config);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("R_diag[4]"));
  }
  config = {};
  config.dt = -1.0;
  EXPECT_THROW(WholeBodyController(Model(), config), std::invalid_argument);
  EXPECT_THAT([] { ParseManipulabilityMode("hierarchical"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("constraint")));
  EXPECT_EQ(ParseTaskMode("admittance"), TaskMode::kAdmittance);
}

}  // namespace
}  // namespace mm::control
