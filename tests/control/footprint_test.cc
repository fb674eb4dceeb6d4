// The base footprints of the obstacle dampers (8): the box's closest point, and the damper row
// checked against finite differences of the true gap along the motion the row describes, at
// yaw 0, pi/2, pi and random ones.
#include "mm/control/footprint.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "common/allocation_counter.h"
#include "common/thrown_message.h"
#include "mm/control/limits.h"
#include "mm/control/planar.h"

namespace mm::control {
namespace {

using ::mm::test::ThrownMessage;
using ::testing::HasSubstr;

constexpr double kPi = M_PI;
const Vector2d kHalf(0.48, 0.3965);  // the Ridgeback chassis (docs/sources.md §2)

// Brute force: the gap from the rectangle's boundary, sampled every 0.1 mm, to the circle.
double SampledBoxGap(const Vector2d& half, const Vector2d& c, double r) {
  double best = std::numeric_limits<double>::infinity();
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double s = -1.0 + 2.0 * i / n;
    for (const Vector2d& p :
         {Vector2d(s * half.x(), half.y()), Vector2d(s * half.x(), -half.y()),
          Vector2d(half.x(), s * half.y()), Vector2d(-half.x(), s * half.y())}) {
      best = std::min(best, (c - p).norm());
    }
  }
  return best - r;
}

TEST(BoxContact, MatchesTheSampledBoundaryOutsideTheBox) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 50; ++k) {
    const Vector2d c(u(rng), u(rng));
    if ((c.cwiseAbs() - kHalf).maxCoeff() <= 0.0) continue;  // inside: below
    const FootprintContact f = BoxContact(kHalf, Vector2d::Zero(), c, 0.1);
    EXPECT_NEAR(f.distance_m, SampledBoxGap(kHalf, c, 0.1), 1e-4) << c.transpose();
    EXPECT_NEAR(f.normal_B.norm(), 1.0, 1e-12);
    // The closest point is on the boundary and the obstacle lies along the normal from it.
    EXPECT_NEAR((f.point_B + (f.distance_m + 0.1) * f.normal_B - c).norm(), 0.0, 1e-12);
  }
}

TEST(BoxContact, FaceCornerInsideAndOffset) {
  // In front of the front face: the nearest point is on it, the normal is +x.
  FootprintContact f = BoxContact(kHalf, Vector2d::Zero(), Vector2d(1.0, 0.2), 0.1);
  EXPECT_NEAR(f.distance_m, 1.0 - 0.48 - 0.1, 1e-15);
  EXPECT_EQ(f.normal_B, Vector2d(1, 0));
  EXPECT_EQ(f.point_B, Vector2d(0.48, 0.2));
  // Off the corner: the corner is the nearest point.
  f = BoxContact(kHalf, Vector2d::Zero(), Vector2d(0.78, 0.7965), 0.0);
  EXPECT_NEAR(f.distance_m, 0.5, 1e-12);
  EXPECT_EQ(f.point_B, Vector2d(0.48, 0.3965));
  // Inside, nearer the left side than the front: out through the left, at minus the depth.
  f = BoxContact(kHalf, Vector2d::Zero(), Vector2d(0.1, 0.3), 0.05);
  EXPECT_NEAR(f.distance_m, -(0.3965 - 0.3) - 0.05, 1e-15);
  EXPECT_EQ(f.normal_B, Vector2d(0, 1));
  EXPECT_EQ(f.point_B, Vector2d(0.1, 0.3965));
  // An offset box is the same box moved.
  const FootprintContact g = BoxContact(kHalf, Vector2d(0.2, -0.1), Vector2d(1.2, 0.1), 0.1);
  EXPECT_NEAR(g.distance_m, 1.0 - 0.48 - 0.1, 1e-15);
  EXPECT_NEAR((g.point_B - Vector2d(0.68, 0.1)).norm(), 0.0, 1e-15);
}

TEST(FootprintReach, HoldsEveryShape) {
  Footprint f;
  EXPECT_EQ(f.Reach(), 0.5);
  f.shape = FootprintShape::kBox;
  f.box_size_m = Vector2d(0.96, 0.793);
  EXPECT_NEAR(f.Reach(), std::hypot(0.48, 0.3965), 1e-15);
  f.box_offset_m = Vector2d(0.03, -0.04);  // the far corner moves out by the offset's length
  EXPECT_NEAR(f.Reach(), 0.05 + std::hypot(0.48, 0.3965), 1e-15);
  const double r = std::hypot(0.16, 0.3965);
  f.shape = FootprintShape::kCircles;
  f.circles = RidgebackCoverCircles();
  EXPECT_NEAR(f.Reach(), 0.32 + r, 1e-15);
  // The cover holds the chassis: every corner of each slice is inside its circle.
  for (const FootprintCircle& c : RidgebackCoverCircles()) {
    EXPECT_LE(std::hypot(0.16, 0.3965), c.radius_m + 1e-15);
  }
}

// ---- The damper rows against finite differences ---------------------------------------------

// The true gap between each footprint part and the obstacle at base pose q_b (world).
double Gap(const Footprint& c, const Vector3d& q_b, const CircleObstacle& o) {
  const Vector2d c_B = PlanarRotation(q_b.z()).inverse() * (o.p_W - q_b.head<2>());
  switch (c.shape) {
    case FootprintShape::kCircle:
      return c_B.norm() - o.r - c.base_radius_m;
    case FootprintShape::kBox:
      return BoxContact(0.5 * c.box_size_m, c.box_offset_m, c_B, o.r).distance_m;
    case FootprintShape::kCircles: {
      double best = std::numeric_limits<double>::infinity();
      for (const FootprintCircle& f : c.circles) {
        best = std::min(best, (c_B - f.centre_m).norm() - o.r - f.radius_m);
      }
      return best;
    }
  }
  return 0.0;
}

ObstacleDamperConfig Config(FootprintShape shape) {
  ObstacleDamperConfig c;
  c.footprint.shape = shape;
  c.footprint.circles = RidgebackCoverCircles();
  c.footprint.box_offset_m =
      shape == FootprintShape::kBox ? Vector2d(0.05, -0.02) : Vector2d::Zero();
  c.gains.influence_m = 5.0;  // every pose below gets a row
  return c;
}

// q_b + h B(q) u for the base inputs u = (vx, vy, wz) in the base frame, integrated exactly
// enough for a central difference (the midpoint yaw rotates the velocity).
Vector3d Move(const Vector3d& q_b, const Vector3d& u, double h) {
  const Vector2d v_W = PlanarRotation(q_b.z() + 0.5 * h * u.z()) * u.head<2>();
  return Vector3d(q_b.x() + h * v_W.x(), q_b.y() + h * v_W.y(), q_b.z() + h * u.z());
}

// Row k of the one obstacle's rows at q_b; a' u is the approach speed, i.e. -d(gap)/dt. For
// `circles` the row whose gap is smallest is the one that matters for the minimum.
void ExpectRowIsMinusGapRate(FootprintShape shape, const Vector3d& q_b, const CircleObstacle& o,
                             const Vector3d& u) {
  const ObstacleDamperConfig c = Config(shape);
  const ObstacleDamper damper(c);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(8, 9);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(8), lb = Eigen::VectorXd::Zero(9), ub = lb;
  LimitOutput out(lb, ub, A, b);
  LimitContext context;
  context.q.head<3>() = q_b;
  context.obstacles = &o;
  context.num_obstacles = 1;
  const ObstacleRowsInfo info = damper.Apply(context, &out);
  ASSERT_GE(info.num_rows, 1);
  // Rows are sorted nearest first: row 0 belongs to the nearest part.
  const double scale = c.gains.xi / (c.gains.influence_m - c.gains.safety_m);
  EXPECT_NEAR(b[0], scale * (Gap(c.footprint, q_b, o) - c.gains.safety_m), 1e-12);
  const double h = 1e-6;
  const double rate =
      (Gap(c.footprint, Move(q_b, u, h), o) - Gap(c.footprint, Move(q_b, u, -h), o)) / (2 * h);
  EXPECT_NEAR(A.row(0).head<3>().dot(u), -rate, 1e-6)
      << ToString(shape) << " q_b " << q_b.transpose() << " u " << u.transpose();
  EXPECT_EQ(A.row(0).tail<6>(), Eigen::RowVectorXd::Zero(6));  // the arm does not move the base
}

TEST(ObstacleDamperFootprint, RowsAreTheGapRateAtYawZeroHalfPiPiAndRandom) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<double> yaws = {0.0, kPi / 2, kPi, -kPi / 2, 0.7, -2.3};
  for (FootprintShape shape :
       {FootprintShape::kCircle, FootprintShape::kBox, FootprintShape::kCircles}) {
    for (double yaw : yaws) {
      for (int k = 0; k < 20; ++k) {
        const Vector3d q_b(u(rng), u(rng), yaw);
        // An obstacle 0.8 to 2 m away in a random direction: outside every footprint.
        const double angle = kPi * u(rng), dist = 1.4 + 0.6 * u(rng);
        CircleObstacle o;
        o.p_W = q_b.head<2>() + dist * Vector2d(std::cos(angle), std::sin(angle));
        o.r = 0.1;
        ExpectRowIsMinusGapRate(shape, q_b, o, Vector3d(0.5 * u(rng), 0.5 * u(rng), 0.25 * u(rng)));
      }
    }
  }
}

// Pure yaw about the base centre moves a box corner but not a centred circle: only the box
// row has a yaw coefficient.
TEST(ObstacleDamperFootprint, OnlyTheBoxCouplesTheYaw) {
  CircleObstacle o;
  o.p_W = Vector2d(0.48 + 0.3, 0.3965 + 0.1);  // off the front-left corner at yaw 0
  o.r = 0.05;
  for (FootprintShape shape : {FootprintShape::kCircle, FootprintShape::kBox}) {
    const ObstacleDamper damper(Config(shape));
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 9);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(4), lb = Eigen::VectorXd::Zero(9), ub = lb;
    LimitOutput out(lb, ub, A, b);
    LimitContext context;
    context.obstacles = &o;
    context.num_obstacles = 1;
    ASSERT_EQ(damper.Apply(context, &out).num_rows, 1);
    if (shape == FootprintShape::kCircle) {
      EXPECT_EQ(A(0, 2), 0.0);
    } else {
      // Turning left (wz > 0) swings the front-left corner back and out, away from a post
      // ahead of it: a negative approach rate, so the QP may turn to make room.
      EXPECT_LT(A(0, 2), -0.05);
    }
  }
}

// A moving obstacle: the bound grows by n' v_o, so a post receding at the base's speed allows
// that speed on top, and one approaching takes it off (below zero: the base must back away).
TEST(ObstacleDamperFootprint, BoundsTheSpeedRelativeToTheObstacle) {
  for (FootprintShape shape :
       {FootprintShape::kCircle, FootprintShape::kBox, FootprintShape::kCircles}) {
    const ObstacleDamper damper(Config(shape));
    auto bound = [&](const Vector2d& v) {
      CircleObstacle o;
      o.p_W = Vector2d(1.5, 0.0);
      o.r = 0.1;
      o.v_W = v;
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(8, 9);
      Eigen::VectorXd b = Eigen::VectorXd::Zero(8), lb = Eigen::VectorXd::Zero(9), ub = lb;
      LimitOutput out(lb, ub, A, b);
      LimitContext context;
      context.q[2] = 0.3;
      context.obstacles = &o;
      context.num_obstacles = 1;
      damper.Apply(context, &out);
      return b[0];
    };
    EXPECT_GT(bound(Vector2d(0.2, 0.0)), bound(Vector2d::Zero()) + 0.15) << ToString(shape);
    EXPECT_LT(bound(Vector2d(-5.0, 0.0)), 0.0) << ToString(shape);
  }
}

TEST(ObstacleDamperFootprint, CirclesGiveOneRowPerCircleAndNoAllocation) {
  const ObstacleDamper damper(Config(FootprintShape::kCircles));
  std::vector<CircleObstacle> obstacles(4);
  for (int i = 0; i < 4; ++i) obstacles[i].p_W = Vector2d(1.5 * std::cos(i), 1.5 * std::sin(i));
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(16, 9);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(16), lb = Eigen::VectorXd::Zero(9), ub = lb;
  LimitOutput out(lb, ub, A, b);
  LimitContext context;
  context.obstacles = obstacles.data();
  context.num_obstacles = 4;
  const long before = ::mm::test::AllocationCount();
  const ObstacleRowsInfo info = damper.Apply(context, &out);
  EXPECT_EQ(::mm::test::AllocationCount(), before);
  EXPECT_EQ(info.num_in_influence, 12);
  EXPECT_EQ(info.num_rows, 12);
  for (int k = 1; k < 12; ++k) EXPECT_LE(b[k - 1], b[k]);  // nearest first
}

TEST(ObstacleDamperFootprint, ValidatesTheShapes) {
  ObstacleDamperConfig c;
  c.footprint.box_size_m = Vector2d(0.96, 0.0);
  EXPECT_THAT(
      ThrownMessage([&] { ObstacleDamper d(c); }),
      HasSubstr("ObstacleDamperConfig.box_size_m[1]: expected a finite number > 0 (m), found 0"));
  c = {};
  c.footprint.shape = FootprintShape::kCircles;
  EXPECT_THAT(ThrownMessage([&] { ObstacleDamper d(c); }),
              HasSubstr("ObstacleDamperConfig.circles: expected at least one circle for footprint: "
                        "circles, found none"));
  c.footprint.circles = {{Vector2d::Zero(), -0.1}};
  EXPECT_THAT(ThrownMessage([&] { ObstacleDamper d(c); }),
              HasSubstr("ObstacleDamperConfig.circles[0].radius_m: expected a finite number > 0 "
                        "(m), found -0.1"));
  c.footprint.circles.assign(kMaxFootprintCircles + 1, FootprintCircle{});
  EXPECT_THAT(ThrownMessage([&] { ObstacleDamper d(c); }),
              HasSubstr("ObstacleDamperConfig.circles: expected at most 8 circles, found 9"));
  EXPECT_EQ(ToString(FootprintShape::kBox), "box");
}

}  // namespace
}  // namespace mm::control
