// The arm's capsules, link-point kinematics, the solid distances and the arm collision damper:
// Jacobians and the damper's row against finite differences (base yaw 0, pi/2, pi), closest
// points against dense sampling, no allocation, no NaN rows.
#include "mm/control/arm_collision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/allocation_counter.h"
#include "mm/control/controller.h"
#include "mm/control/kinematics.h"
#include "mm/control/link_kinematics.h"
#include "mm/control/solid_distance.h"

namespace mm::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

const RobotModel& Model() {
  static const RobotModel model =
      RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(), RobotModel::kDefaultEeFrame);
  return model;
}

Vector9d RandomQ(std::mt19937& rng, double yaw) {
  std::uniform_real_distribution<double> u(-kPi, kPi);
  Vector9d q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = u(rng);
  q[0] *= 0.3;
  q[1] *= 0.3;
  q[2] = yaw;
  return q;
}

SolidObstacle Post(double x, double y, double r, double half_height = INFINITY) {
  SolidObstacle o;
  o.shape = SolidObstacle::Shape::kUprightCylinder;
  o.p_W = Vector3d(x, y, std::isinf(half_height) ? 0.0 : half_height);
  o.half = Vector3d(r, 0.0, half_height);
  return o;
}

SolidObstacle Box(const Vector3d& c, const Vector3d& half, double yaw) {
  SolidObstacle o;
  o.p_W = c;
  o.half = half;
  o.yaw = yaw;
  return o;
}

TEST(ArmCapsulesTest, UrdfCylindersAndStatedCapsules) {
  const std::vector<ArmCapsule> caps = ArmCapsules(Model());
  std::vector<std::string> names;
  for (const ArmCapsule& c : caps) names.push_back(c.name);
  for (const char* want :
       {"shoulder_link", "upper_arm_link", "forearm_link", "foam", "wrist_1_link", "wrist_2_link",
        "wrist_3_link", "ft300_link", "tool_rod"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  }
  for (const ArmCapsule& c : caps) {
    if (c.name == "upper_arm_link") {
      // The URDF's cylinder: r 0.06, 0.612 long along the link from the shoulder to the elbow.
      EXPECT_DOUBLE_EQ(c.radius, 0.06);
      EXPECT_NEAR((c.b_J - c.a_J).norm(), 0.612, 1e-12);
      EXPECT_EQ(c.joint, 4);
      EXPECT_FALSE(c.tool);
    }
    if (c.name == "foam") {
      EXPECT_TRUE(c.tool);
      EXPECT_NEAR((c.b_J - c.a_J).norm(), 0.0, 1e-15);
    }
  }
  // The foam's centre is 0.02 m short of the EE (tool_tip), at every q.
  std::mt19937 rng(3);
  for (int k = 0; k < 20; ++k) {
    const Vector9d q = RandomQ(rng, 0.7 * k);
    LinkFrames frames;
    ComputeLinkFrames(Model(), q, &frames);
    KinematicsData kin;
    ComputeKinematics(Model(), q, &kin);
    for (const ArmCapsule& c : caps) {
      if (c.name != "foam") continue;
      EXPECT_NEAR((LinkPoint(frames, c.joint, c.a_J) - kin.X_WE.p).norm(), 0.02, 1e-12);
    }
  }
}

TEST(ArmCapsulesTest, MissingStatedLinkIsNamed) {
  // A model without the tool: the stated capsules' links are missing.
  const RobotModel flange = RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(), "flange");
  EXPECT_NO_THROW(ArmCapsules(flange));  // the links hang off wrist 3 either way
  try {
    (void)flange.link("no_such_link");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'no_such_link'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("forearm_link"), std::string::npos);
  }
}

// The point Jacobian of a point on each arm link against central differences of its position.
TEST(LinkKinematicsTest, PointJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  const Vector3d p_J(0.05, -0.1, 0.2);
  for (double yaw : {0.0, kPi / 2, kPi}) {
    for (int k = 0; k < 10; ++k) {
      const Vector9d q = RandomQ(rng, yaw);
      LinkFrames frames;
      ComputeLinkFrames(Model(), q, &frames);
      for (int j = 0; j < kNumJoints; ++j) {
        const Vector3d p = LinkPoint(frames, j, p_J);
        const Matrix3Nd J = PointJacobian(Model(), frames, j, p);
        for (int i = 0; i < kNumJoints; ++i) {
          const double h = 1e-6;
          Vector9d qp = q, qm = q;
          qp[i] += h;
          qm[i] -= h;
          LinkFrames fp, fm;
          ComputeLinkFrames(Model(), qp, &fp);
          ComputeLinkFrames(Model(), qm, &fm);
          const Vector3d fd = (LinkPoint(fp, j, p_J) - LinkPoint(fm, j, p_J)) / (2 * h);
          EXPECT_LT((J.col(i) - fd).norm(), 1e-8) << "yaw " << yaw << " joint " << j << " q" << i;
        }
      }
      // The last frame is the EE's joint frame: J_p at the EE equals the EE Jacobian's top.
      KinematicsData kin;
      ComputeKinematics(Model(), q, &kin);
      EXPECT_LT((PointJacobian(Model(), frames, 8, kin.X_WE.p) - kin.J_WE.topRows<3>()).norm(),
                1e-12);
      const Matrix3Nd JB =
          PointInputJacobian(Model(), PointJacobian(Model(), frames, 8, kin.X_WE.p), yaw);
      EXPECT_LT((JB - (kin.J_WE * InputMap(Model(), yaw)).topRows<3>()).norm(), 1e-12);
    }
  }
}

// Signed distance by brute force: the nearest of many sampled points of the segment.
double SampledMin(const Vector3d& a, const Vector3d& b, const SolidObstacle& o) {
  double best = INFINITY;
  Vector3d n;
  for (int i = 0; i <= 20000; ++i) {
    best = std::min(best, SignedDistance(o, a + (i / 20000.0) * (b - a), &n));
  }
  return best;
}

TEST(SolidDistanceTest, PointDistances) {
  Vector3d n;
  const SolidObstacle post = Post(1.0, 0.0, 0.1);
  EXPECT_NEAR(SignedDistance(post, Vector3d(1.5, 0.0, 7.0), &n), 0.4, 1e-15);
  EXPECT_LT((n - Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_NEAR(SignedDistance(post, Vector3d(1.05, 0.0, -3.0), &n), -0.05, 1e-15);  // inside
  const SolidObstacle barrel = Post(0.0, 0.0, 0.3, 0.4);  // 0.8 m tall, on the floor
  EXPECT_NEAR(SignedDistance(barrel, Vector3d(0.6, 0.0, 1.2), &n), 0.5, 1e-15);  // 0.3, 0.4 off
  EXPECT_LT((n - Vector3d(0.6, 0.0, 0.8)).norm(), 1e-15);
  EXPECT_NEAR(SignedDistance(barrel, Vector3d(0.1, 0.0, 1.0), &n), 0.2, 1e-15);  // above the top
  const SolidObstacle box = Box(Vector3d(0, 0, 0.3), Vector3d(0.4, 0.6, 0.3), kPi / 2);
  EXPECT_NEAR(SignedDistance(box, Vector3d(0.0, 0.5, 0.3), &n), 0.1, 1e-12);  // turned: x <-> y
  EXPECT_LT((n - Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_NEAR(SignedDistance(box, Vector3d(0.0, 0.0, 0.5), &n), -0.1, 1e-12);  // inside, top
  EXPECT_LT((n - Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(SolidDistanceTest, SegmentClosestPointsMatchSampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const SolidObstacle shapes[] = {Post(0.1, -0.2, 0.1), Post(0.0, 0.0, 0.3, 0.4),
                                  Box(Vector3d(0.2, 0.1, 0.3), Vector3d(0.4, 0.6, 0.3), 0.4)};
  for (const SolidObstacle& o : shapes) {
    for (int k = 0; k < 200; ++k) {
      const Vector3d a(2 * u(rng), 2 * u(rng), 0.7 + u(rng));
      const Vector3d b = a + 0.6 * Vector3d(u(rng), u(rng), u(rng));
      const SegmentClosest c = ClosestOnSegment(a, b, o);
      const double sampled = SampledMin(a, b, o);
      EXPECT_LE(c.distance, sampled + 1e-12);  // never worse than any sample
      EXPECT_NEAR(c.distance, sampled, 1e-4);
      Vector3d n;
      EXPECT_NEAR(SignedDistance(o, c.p_W, &n), c.distance, 1e-15);
      EXPECT_NEAR(c.n_W.norm(), 1.0, 1e-12);
    }
  }
  // Segment parallel to a post, along its side: the distance is exact.
  EXPECT_NEAR(
      ClosestOnSegment(Vector3d(0.5, -0.2, 0.1), Vector3d(0.5, -0.2, 2.0), Post(0.1, -0.2, 0.1))
          .distance,
      0.3, 1e-12);
  // Segment crossing over a box's top edge at 0.1 m.
  EXPECT_NEAR(ClosestOnSegment(Vector3d(-1, 0.0, 0.7), Vector3d(1, 0.0, 0.7),
                               Box(Vector3d(0, 0, 0.3), Vector3d(0.4, 0.6, 0.3), 0.0))
                  .distance,
              0.1, 1e-9);
}

ArmCollisionConfig OnConfig() {
  ArmCollisionConfig c;
  c.enabled = true;
  c.gains.influence_m = 5.0;  // every pair gets a row
  c.gains.safety_m = 0.05;
  return c;
}

// The nearest-pair distance of one capsule to one obstacle at q.
double CapsuleDistance(const ArmCapsule& cap, const Vector9d& q, const SolidObstacle& o) {
  LinkFrames f;
  ComputeLinkFrames(Model(), q, &f);
  return ClosestOnSegment(LinkPoint(f, cap.joint, cap.a_J), LinkPoint(f, cap.joint, cap.b_J), o)
             .distance -
         cap.radius;
}

// d(d)/dt = n' J_p B u = -row' u, against central differences of d along qdot = B(q) u.
TEST(ArmCollisionDamperTest, RowIsTheDistanceRate) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(-1.0, 1.0);
  const SolidObstacle obstacles[] = {
      Post(1.2, 0.4, 0.15, 0.8), Box(Vector3d(-0.9, -0.8, 0.35), Vector3d(0.3, 0.4, 0.35), 0.3)};
  const std::vector<ArmCapsule> all = ArmCapsules(Model());
  int checked = 0;
  for (double yaw : {0.0, kPi / 2, kPi}) {
    for (int k = 0; k < 10; ++k) {
      const Vector9d q = RandomQ(rng, yaw);
      for (const SolidObstacle& o : obstacles) {
        for (const ArmCapsule& cap : all) {
          ArmCollisionConfig config = OnConfig();
          config.links = {cap.name};
          const ArmCollisionDamper damper(Model(), config);
          LimitContext context;
          context.q = q;
          context.solids = &o;
          context.num_solids = 1;
          Eigen::VectorXd lb(9), ub(9), b(4);
          Eigen::MatrixXd A(4, 9);
          LimitOutput out(lb, ub, A, b);
          out.Clear();
          const ArmRowsInfo info = damper.Apply(context, &out);
          ASSERT_EQ(info.num_rows, 1);
          const double d0 = CapsuleDistance(cap, q, o);
          if (d0 < 0.02) continue;  // touching: the nearest point is not unique
          EXPECT_NEAR(info.min_distance_m, d0, 1e-12);
          EXPECT_NEAR(b[0], 0.5 / (5.0 - 0.05) * (d0 - 0.05), 1e-12);
          Vector9d uu;
          for (int i = 0; i < 9; ++i) uu[i] = u01(rng);
          const Vector9d qdot = InputMap(Model(), yaw) * uu;
          const double h = 1e-6;
          const double fd =
              (CapsuleDistance(cap, q + h * qdot, o) - CapsuleDistance(cap, q - h * qdot, o)) /
              (2 * h);
          EXPECT_NEAR(-A.row(0).dot(uu), fd, 1e-5) << cap.name << " yaw " << yaw;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 400);
}

TEST(ArmCollisionDamperTest, LidarCirclesAreTallPostsAndMovingOnesShiftTheBound) {
  ArmCollisionConfig config = OnConfig();
  config.links = {"forearm_link"};
  const ArmCollisionDamper damper(Model(), config);
  CircleObstacle circle;
  circle.p_W = Vector2d(1.0, 0.5);
  circle.r = 0.1;
  LimitContext context;
  context.q.tail<6>() << 0, -kPi / 2, kPi / 2, 0, 0, 0;
  context.obstacles = &circle;
  context.num_obstacles = 1;
  Eigen::VectorXd lb(9), ub(9), b(2);
  Eigen::MatrixXd A(2, 9);
  LimitOutput out(lb, ub, A, b);
  out.Clear();
  const ArmRowsInfo still = damper.Apply(context, &out);
  ASSERT_EQ(still.num_rows, 1);
  const double d = CapsuleDistance(damper.capsules()[0], context.q,
                                   Post(1.0, 0.5, 0.1));  // the same, as a solid
  EXPECT_NEAR(still.min_distance_m, d, 1e-12);
  const double b_still = b[0];
  const Eigen::RowVectorXd a_still = A.row(0);
  // Moving toward the arm at 0.1 m/s along -n: the bound drops by 0.1 |n_xy|... n is horizontal.
  out.Clear();
  LinkFrames f;
  ComputeLinkFrames(Model(), context.q, &f);
  const ArmCapsule& cap = damper.capsules()[0];
  const SegmentClosest c = ClosestOnSegment(LinkPoint(f, cap.joint, cap.a_J),
                                            LinkPoint(f, cap.joint, cap.b_J), Post(1.0, 0.5, 0.1));
  EXPECT_NEAR(c.n_W.z(), 0.0, 1e-15);
  circle.v_W = 0.1 * c.n_W.head<2>();  // toward the arm
  damper.Apply(context, &out);
  EXPECT_NEAR(b[0], b_still - 0.1, 1e-12);
  EXPECT_EQ(A.row(0), a_still);
}

TEST(ArmCollisionDamperTest, ToolMayTouchItsTarget) {
  ArmCollisionConfig config = OnConfig();
  const ArmCollisionDamper damper(Model(), config);
  SolidObstacle table = Box(Vector3d(1.0, 0.0, 0.3), Vector3d(0.4, 0.6, 0.3), 0.0);
  LimitContext context;
  context.q.tail<6>() << 0, -kPi / 2, kPi / 2, 0, 0, 0;
  context.solids = &table;
  context.num_solids = 1;
  Eigen::VectorXd lb(9), ub(9), b(64);
  Eigen::MatrixXd A(64, 9);
  LimitOutput out(lb, ub, A, b);
  out.Clear();
  const int all = damper.Apply(context, &out).num_rows;
  table.tool_target = true;
  out.Clear();
  const int arm_only = damper.Apply(context, &out).num_rows;
  EXPECT_EQ(all, static_cast<int>(damper.capsules().size()));
  EXPECT_EQ(arm_only, all - 2);  // the rod and the foam
}

TEST(ArmCollisionDamperTest, DisabledOrFarWritesNothing) {
  ArmCollisionConfig config;
  const ArmCollisionDamper off(Model(), config);
  EXPECT_TRUE(off.capsules().empty());
  config.enabled = true;
  const ArmCollisionDamper on(Model(), config);  // influence 0.3 m
  const SolidObstacle far = Post(30.0, 0.0, 0.1);
  LimitContext context;
  context.solids = &far;
  context.num_solids = 1;
  Eigen::VectorXd lb(9), ub(9), b(8);
  Eigen::MatrixXd A(8, 9);
  LimitOutput out(lb, ub, A, b);
  out.Clear();
  EXPECT_EQ(off.Apply(context, &out).num_rows, 0);
  EXPECT_EQ(on.Apply(context, &out).num_rows, 0);
  EXPECT_EQ(out.num_rows, 0);
}

TEST(ArmCollisionDamperTest, NanInputGivesNoRows) {
  const ArmCollisionDamper damper(Model(), OnConfig());
  SolidObstacle solids[2] = {Post(1.0, 0.0, 0.1, 0.5), Post(1.0, 0.0, 0.1, 0.5)};
  solids[0].p_W.x() = NAN;
  solids[1].half.x() = -0.1;
  CircleObstacle circles[2];
  circles[0].p_W = Vector2d(NAN, 0.0);
  circles[1].r = INFINITY;
  LimitContext context;
  context.solids = solids;
  context.num_solids = 2;
  context.obstacles = circles;
  context.num_obstacles = 2;
  Eigen::VectorXd lb(9), ub(9), b(8);
  Eigen::MatrixXd A(8, 9);
  LimitOutput out(lb, ub, A, b);
  out.Clear();
  ArmRowsInfo info = damper.Apply(context, &out);
  EXPECT_EQ(info.num_rows, 0);
  EXPECT_EQ(info.num_invalid, 4);
  context.q[4] = NAN;
  solids[0].p_W.x() = 1.0;
  info = damper.Apply(context, &out);
  EXPECT_EQ(info.num_rows, 0);
  EXPECT_EQ(out.num_rows, 0);
}

TEST(ArmCollisionDamperTest, ApplyDoesNotAllocateAndKeepsTheTightest) {
  const ArmCollisionDamper damper(Model(), OnConfig());
  std::vector<CircleObstacle> circles(8);
  for (int i = 0; i < 8; ++i) {
    circles[i].p_W = Vector2d(0.5 + 0.2 * i, -0.4 + 0.1 * i);
    circles[i].r = 0.1;
  }
  const SolidObstacle table = Box(Vector3d(1.0, 0.0, 0.3), Vector3d(0.4, 0.6, 0.3), 0.2);
  LimitContext context;
  context.q.tail<6>() << 0.3, -kPi / 2, kPi / 2, 0, 0.2, 0;
  context.obstacles = circles.data();
  context.num_obstacles = 8;
  context.solids = &table;
  context.num_solids = 1;
  Eigen::VectorXd lb(9), ub(9), b(12);
  Eigen::MatrixXd A(12, 9);
  LimitOutput out(lb, ub, A, b);
  out.Clear();
  const long before = ::mm::test::AllocationCount();
  const ArmRowsInfo info = damper.Apply(context, &out);
  EXPECT_EQ(::mm::test::AllocationCount(), before);
  EXPECT_EQ(info.num_rows, 12);
  EXPECT_GT(info.num_in_influence, 12);
  for (int k = 0; k + 1 < 12; ++k) EXPECT_LE(b[k], b[k + 1]);
  EXPECT_TRUE(A.allFinite() && b.allFinite());
}

TEST(ArmCollisionDamperTest, BadConfigNamesTheField) {
  ArmCollisionConfig c;
  c.gains.safety_m = 0.5;
  EXPECT_THROW(
      {
        try {
          ArmCollisionDamper d(Model(), c);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("ArmCollisionConfig.safety_m: expected safety_m < "
                                               "influence_m = 0.3, found 0.5"),
                    std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  c = ArmCollisionConfig{};
  c.enabled = true;
  c.links = {"elbow"};
  try {
    ArmCollisionDamper d(Model(), c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'elbow'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("forearm_link"), std::string::npos);
  }
}

// In the controller: the arm's rows are reserved beside the base's, the command satisfies them,
// and a tick allocates nothing.
TEST(ArmCollisionInController, RowsAreReservedAndTheCommandKeepsThem) {
  ControllerConfig config;
  config.arm_avoidance.enabled = true;
  WholeBodyController controller(Model(), config);
  CircleObstacle post;  // 0.1 m beside the forearm, which points toward +x
  post.p_W = Vector2d(0.9, 0.25);
  post.r = 0.1;
  ControllerInput in;
  in.q.tail<6>() << 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;  // the standard home
  KinematicsData kin;
  ComputeKinematics(Model(), in.q, &kin);
  in.desired = kin.X_WE;
  in.desired.p.y() += 0.3;  // pull the EE (and the arm) toward the post
  in.obstacles = &post;
  in.num_obstacles = 1;
  controller.Update(in);  // warm up
  const long before = ::mm::test::AllocationCount();
  const ControllerOutput& out = controller.Update(in);
  EXPECT_EQ(::mm::test::AllocationCount(), before);
  EXPECT_EQ(out.qp1_status, QpStatus::kOptimal);
  EXPECT_GT(out.num_arm_rows, 0);
  EXPECT_GT(out.num_obstacle_rows, 0);
  EXPECT_LT(out.min_arm_distance_m, 0.3);
  ASSERT_TRUE(out.u.allFinite());
  // The same rows, rebuilt: the command satisfies every one.
  const ArmCollisionDamper damper(Model(), config.arm_avoidance);
  LimitContext context;
  context.q = in.q;
  context.obstacles = &post;
  context.num_obstacles = 1;
  Eigen::VectorXd lb(9), ub(9), b(32);
  Eigen::MatrixXd A(32, 9);
  LimitOutput rows(lb, ub, A, b);
  rows.Clear();
  const int n = damper.Apply(context, &rows).num_rows;
  ASSERT_EQ(n, out.num_arm_rows);
  bool binding = false;
  for (int k = 0; k < n; ++k) {
    EXPECT_LE(A.row(k).dot(out.u), b[k] + 1e-7) << k;
    binding |= A.row(k).dot(out.u) > b[k] - 1e-6;
  }
  EXPECT_TRUE(binding);  // the pull toward the post is what the rows stop
  // Off (the default): no arm rows, and the paper's QP size.
  WholeBodyController paper(Model(), ControllerConfig{});
  EXPECT_EQ(paper.Update(in).num_arm_rows, 0);
}

}  // namespace
}  // namespace mm::control
