#include "mm/control/limits.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/allocation_counter.h"
#include "common/thrown_message.h"

namespace mm::control {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = M_PI;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using ::mm::test::ThrownMessage;

// World-frame base velocity (x, y) that input u produces: [I2 0] B(q) u.
Vector2d BaseVelocityWorld(double theta, const Vector9d& u) {
  return Eigen::Rotation2Dd(theta) * Vector2d(u[0], u[1]);
}

// The context of a tick at configuration q with these obstacles.
LimitContext At(const Vector9d& q, const std::vector<CircleObstacle>& obstacles = {}) {
  LimitContext context;
  context.q = q;
  context.obstacles = obstacles.data();
  context.num_obstacles = static_cast<int>(obstacles.size());
  return context;
}
Vector9d BaseAt(const Vector3d& q_b) {
  Vector9d q = Vector9d::Zero();
  q.head<3>() = q_b;
  return q;
}

// The obstacle rows alone, into A / b from row 0 (the box is not looked at).
ObstacleRowsInfo Rows(const ObstacleDamper& damper, const Vector3d& q_b,
                      const std::vector<CircleObstacle>& obstacles, Eigen::Ref<Eigen::MatrixXd> A,
                      Eigen::Ref<Eigen::VectorXd> b) {
  Eigen::VectorXd lb = Eigen::VectorXd::Zero(9), ub = Eigen::VectorXd::Zero(9);
  LimitOutput output(lb, ub, A, b);
  const ObstacleRowsInfo info = damper.Apply(At(BaseAt(q_b), obstacles), &output);
  EXPECT_EQ(output.num_rows, info.num_rows);
  EXPECT_EQ(lb, Eigen::VectorXd::Zero(9));  // rows only: the box is not the damper's
  EXPECT_EQ(ub, Eigen::VectorXd::Zero(9));
  return info;
}

// The joint dampers applied to the box [lb, ub] (in/out) at configuration q.
JointDamperInfo Tighten(const JointLimitDamper& damper, const Vector9d& q, Eigen::VectorXd& lb,
                        Eigen::VectorXd& ub) {
  LimitOutput output(lb, ub);
  const JointDamperInfo info = damper.Apply(At(q), &output);
  EXPECT_EQ(output.num_rows, 0);  // bounds only: no rows
  return info;
}

// ---- Velocity bounds -------------------------------------------------------------------

TEST(VelocityBoundsTest, DefaultsAreThePapers) {
  const VelocityBounds b;
  Vector9d u_max;
  u_max << 0.5, 0.5, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25;
  EXPECT_EQ(b.u_max, u_max);
  EXPECT_EQ(b.u_min, -u_max);
  const VelocityLimit limit;
  Eigen::VectorXd lb(9), ub(9);
  LimitOutput output(lb, ub);
  output.Clear();
  limit.Apply(LimitContext(), &output);
  EXPECT_EQ(lb, -u_max);
  EXPECT_EQ(ub, u_max);
  EXPECT_EQ(VelocityLimit::name(), "velocity");
}

TEST(VelocityBoundsTest, ValidationNamesTheField) {
  VelocityBounds b;
  b.u_min[4] = 0.3;
  EXPECT_THAT(ThrownMessage([&] { Validate(b); }),
              HasSubstr("VelocityBounds.u_min[4] (shoulder_lift): expected u_min[4] <= u_max[4] = "
                        "0.25, found 0.3"));
  b = {};
  b.u_max[2] = kNaN;
  EXPECT_THAT(ThrownMessage([&] { VelocityLimit l(b); }),
              HasSubstr("VelocityBounds.u_max[2] (base wz): expected a finite number (m/s, rad/s), "
                        "found .nan"));
  b = {};
  b.u_min[0] = -kInf;
  EXPECT_THAT(ThrownMessage([&] { Validate(b); }), HasSubstr("u_min[0] (base vx)"));
  b = {};
  b.u_min[8] = 0.1;
  b.u_max[8] = 0.2;  // min <= max but 0 not admissible
  EXPECT_THAT(ThrownMessage([&] { Validate(b); }),
              HasSubstr("u_min[8] (wrist_3): expected <= 0 (u = 0, the safe stop "
                        "command, must be admissible), found 0.1"));
  b = {};
  b.u_min[5] = b.u_max[5] = 0.0;  // a locked joint is fine
  EXPECT_NO_THROW(Validate(b));
}

// ---- Obstacle dampers ------------------------------------------------------------------

class ObstacleDamperTest : public ::testing::Test {
 protected:
  ObstacleDamper damper_;
  Eigen::MatrixXd A_ = Eigen::MatrixXd::Constant(8, 9, 7.0);  // 7: "not written"
  Eigen::VectorXd b_ = Eigen::VectorXd::Constant(8, 7.0);
};

TEST_F(ObstacleDamperTest, SingleObstacleGivesTheExactRow) {
  // Base at the origin, yaw 0; obstacle centre 1.2 m ahead, r_o 0.1:
  // d_o = 1.2 - 0.1 - 0.5 = 0.6; b = 1 * (0.6 - 0.1) / (1 - 0.1) = 5/9; n_o = +x.
  const std::vector<CircleObstacle> obs = {{Vector2d(1.2, 0.0), 0.1}};
  const ObstacleRowsInfo info = Rows(damper_, Vector3d::Zero(), obs, A_, b_);
  ASSERT_EQ(info.num_rows, 1);
  EXPECT_EQ(info.num_in_influence, 1);
  EXPECT_NEAR(info.min_distance_m, 0.6, 1e-15);
  Eigen::RowVectorXd a = Eigen::RowVectorXd::Zero(9);
  a[0] = 1.0;
  EXPECT_EQ(Eigen::RowVectorXd(A_.row(0)), a);  // exact: n_o = (1.2, 0) / 1.2
  EXPECT_NEAR(b_[0], 5.0 / 9.0, 1e-15);
  EXPECT_EQ(A_.row(1), Eigen::RowVectorXd::Constant(9, 7.0));  // untouched
  EXPECT_EQ(b_[1], 7.0);
}

TEST_F(ObstacleDamperTest, RotatedBaseRowActsOnWorldVelocity) {
  // Base at (1, 1) facing world +y (theta = 90 deg); obstacle centre 1.2 m to its world +y,
  // which is straight ahead in the base frame: the row must limit base-frame vx.
  const Vector3d q_b(1.0, 1.0, kPi / 2);
  const std::vector<CircleObstacle> obs = {{Vector2d(1.0, 2.2), 0.1}};
  ASSERT_EQ(Rows(damper_, q_b, obs, A_, b_).num_rows, 1);
  EXPECT_NEAR(A_(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(A_(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(b_[0], 5.0 / 9.0, 1e-15);
  // Base-frame vy = +1 moves the base to world -x: no approach.
  Vector9d u = Vector9d::Zero();
  u[1] = 1.0;
  EXPECT_TRUE(BaseVelocityWorld(q_b.z(), u).isApprox(Vector2d(-1.0, 0.0)));
  EXPECT_NEAR(A_.row(0) * u, 0.0, 1e-15);

  // General case: a' u equals n_o' (world velocity) for random u at an odd yaw.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Vector3d q_b2(0.3, -0.2, 0.7);
  const Vector2d p_o(1.0, 0.4);
  const std::vector<CircleObstacle> obs2 = {{p_o, 0.05}};
  ASSERT_EQ(Rows(damper_, q_b2, obs2, A_, b_).num_rows, 1);
  const Vector2d n = (p_o - q_b2.head<2>()).normalized();
  for (int trial = 0; trial < 20; ++trial) {
    Vector9d ur;
    for (int i = 0; i < 9; ++i) ur[i] = U(rng);
    EXPECT_NEAR(A_.row(0) * ur, n.dot(BaseVelocityWorld(q_b2.z(), ur)), 1e-14);
  }
  EXPECT_EQ(A_.row(0).tail<7>(), Eigen::RowVectorXd::Zero(7));  // no wz, no arm
}

TEST_F(ObstacleDamperTest, ObstacleBeyondInfluenceGivesNoRow) {
  // d_o = 2 - 0.1 - 0.5 = 1.4 > 1; and exactly d_o = d_i (strict <) also gives none.
  const std::vector<CircleObstacle> obs = {{Vector2d(2.0, 0.0), 0.1}, {Vector2d(0.0, -1.5), 0.0}};
  const ObstacleRowsInfo info = Rows(damper_, Vector3d::Zero(), obs, A_, b_);
  EXPECT_EQ(info.num_rows, 0);
  EXPECT_EQ(info.num_in_influence, 0);
  EXPECT_EQ(b_[0], 7.0);
}

TEST_F(ObstacleDamperTest, AtSafetyDistanceTheBoundIsZeroAndBelowItNegative) {
  // d_o = 0.7 - 0.1 - 0.5 = 0.1 = d_s.
  std::vector<CircleObstacle> obs = {{Vector2d(0.0, 0.7), 0.1}};
  ASSERT_EQ(Rows(damper_, Vector3d::Zero(), obs, A_, b_).num_rows, 1);
  EXPECT_NEAR(b_[0], 0.0, 1e-15);
  EXPECT_NEAR(A_(0, 1), 1.0, 1e-15);
  obs[0].p_W.y() = 0.6;  // d_o = 0: must back away at xi / 9 m/s
  ASSERT_EQ(Rows(damper_, Vector3d::Zero(), obs, A_, b_).num_rows, 1);
  EXPECT_NEAR(b_[0], -1.0 / 9.0, 1e-15);
}

TEST_F(ObstacleDamperTest, BaseRadiusIsPartOfTheDistance) {
  // Centre 0.9 m away, r_o = 0.1: gap d_o = 0.9 - 0.1 - 0.5 = 0.3, b = 0.2 / 0.9.
  const std::vector<CircleObstacle> obs = {{Vector2d(0.9, 0.0), 0.1}};
  ASSERT_EQ(Rows(damper_, Vector3d::Zero(), obs, A_, b_).num_rows, 1);
  EXPECT_NEAR(b_[0], 0.2 / 0.9, 1e-15);
  // The paper's printed formula (no r_b) would allow 0.7 / 0.9 m/s toward it.
  ObstacleDamperConfig c;
  c.footprint.base_radius_m = 0.0;
  ASSERT_EQ(Rows(ObstacleDamper(c), Vector3d::Zero(), obs, A_, b_).num_rows, 1);
  EXPECT_NEAR(b_[0], 0.7 / 0.9, 1e-15);
}

TEST_F(ObstacleDamperTest, KeepsTheNearestWhenCapacityRunsOutSortedNearestFirst) {
  // Five obstacles in influence at d_o = 0.5, 0.2, 0.8, 0.3, 0.6 (r_o = 0), capacity 3.
  const double d[] = {0.5, 0.2, 0.8, 0.3, 0.6};
  std::vector<CircleObstacle> obs;
  for (int i = 0; i < 5; ++i) {
    obs.push_back({(0.5 + d[i]) * Vector2d(std::cos(i), std::sin(i)), 0.0});
  }
  obs.push_back({Vector2d(5.0, 5.0), 0.1});  // out of influence
  auto A3 = A_.topRows(3);
  auto b3 = b_.head(3);
  const ObstacleRowsInfo info = Rows(damper_, Vector3d::Zero(), obs, A3, b3);
  EXPECT_EQ(info.num_rows, 3);
  EXPECT_EQ(info.num_in_influence, 5);
  EXPECT_NEAR(info.min_distance_m, 0.2, 1e-15);
  const int expected_obstacle[] = {1, 3, 0};  // d = 0.2, 0.3, 0.5
  for (int k = 0; k < 3; ++k) {
    const int o = expected_obstacle[k];
    EXPECT_NEAR(b_[k], (d[o] - 0.1) / 0.9, 1e-14) << k;
    EXPECT_NEAR(A_(k, 0), std::cos(o), 1e-14) << k;
    EXPECT_NEAR(A_(k, 1), std::sin(o), 1e-14) << k;
  }
  EXPECT_EQ(b_[3], 7.0);
}

TEST_F(ObstacleDamperTest, WritesIntoABlockOfQpStorageWithoutAllocating) {
  Eigen::MatrixXd A_in = Eigen::MatrixXd::Constant(20, 9, 7.0);
  Eigen::VectorXd b_in = Eigen::VectorXd::Constant(20, 7.0);
  std::vector<CircleObstacle> obs;
  for (int i = 0; i < 10; ++i) obs.push_back({Vector2d(0.6 + 0.05 * i, 0.1 * i), 0.05});
  Eigen::VectorXd lb(9), ub(9);
  const VelocityLimit velocity;
  const JointLimitDamper joints;
  Vector9d q = Vector9d::Zero();
  q[3] = 0.75 * kPi - 0.1;  // a joint damper active too
  {                         // the counter works
    const long start = ::mm::test::AllocationCount();
    std::vector<int> v(3);
    ASSERT_GT(::mm::test::AllocationCount(), start);
  }
  q[2] = 0.3;
  const long before = ::mm::test::AllocationCount();
  LimitContext context;
  context.q = q;
  context.obstacles = obs.data();
  context.num_obstacles = 10;
  LimitOutput output(lb, ub, A_in.middleRows(4, 6), b_in.segment(4, 6));
  output.Clear();
  velocity.Apply(context, &output);
  joints.Apply(context, &output);
  const ObstacleRowsInfo info = damper_.Apply(context, &output);
  const double m = MinOverBox(A_in.row(4), lb, ub);
  RelaxRowsToBox(lb, ub, A_in.middleRows(4, 6), b_in.segment(4, 6), info.num_rows);
  RelaxRowsToStop(b_in.segment(4, 6), info.num_rows);
  EXPECT_EQ(::mm::test::AllocationCount(), before);
  EXPECT_TRUE(std::isfinite(m));
  EXPECT_EQ(info.num_rows, 6);
  EXPECT_EQ(output.num_rows, 6);
  EXPECT_EQ(A_in.topRows(4), Eigen::MatrixXd::Constant(4, 9, 7.0));
  EXPECT_EQ(A_in.bottomRows(10), Eigen::MatrixXd::Constant(10, 9, 7.0));
  for (int k = 4; k < 9; ++k) EXPECT_LE(b_in[k], b_in[k + 1]);
  EXPECT_LT(ub[3], 0.25);
}

TEST_F(ObstacleDamperTest, InvalidObstaclesAreSkippedAndCounted) {
  const std::vector<CircleObstacle> obs = {{Vector2d(kNaN, 0.0), 0.1},
                                           {Vector2d(0.0, 0.0), 0.1},  // on the base centre
                                           {Vector2d(1.0, 0.0), -0.1},
                                           {Vector2d(1.0, 0.0), 0.1}};
  const ObstacleRowsInfo info = Rows(damper_, Vector3d::Zero(), obs, A_, b_);
  EXPECT_EQ(info.num_invalid, 3);
  EXPECT_EQ(info.num_rows, 1);
  EXPECT_TRUE(b_.head(1).allFinite());
  EXPECT_EQ(Rows(damper_, Vector3d(kNaN, 0, 0), obs, A_, b_).num_rows, 0);
}

TEST(ObstacleDamperConfigTest, DefaultsAndValidation) {
  const ObstacleDamperConfig c;
  EXPECT_EQ(c.gains.influence_m, 1.0);
  EXPECT_EQ(c.gains.safety_m, 0.1);
  EXPECT_EQ(c.gains.xi, 1.0);
  EXPECT_EQ(c.footprint.base_radius_m, 0.5);
  ObstacleDamperConfig bad;
  bad.gains.influence_m = 0.05;
  EXPECT_THAT(ThrownMessage([&] { ObstacleDamper d(bad); }),
              HasSubstr("ObstacleDamperConfig.safety_m: expected safety_m < influence_m = 0.05, "
                        "found 0.1"));
  bad = {};
  bad.gains.safety_m = 0.0;
  EXPECT_THAT(
      ThrownMessage([&] { ObstacleDamper d(bad); }),
      HasSubstr("ObstacleDamperConfig.safety_m: expected a finite number > 0 (m), found 0"));
  bad = {};
  bad.gains.xi = -1.0;
  EXPECT_THAT(ThrownMessage([&] { ObstacleDamper d(bad); }),
              HasSubstr("ObstacleDamperConfig.xi_mps: expected a finite number > 0 (m/s), found -1"));
  bad = {};
  bad.gains.xi = kNaN;
  EXPECT_THAT(ThrownMessage([&] { ObstacleDamper d(bad); }),
              HasSubstr("ObstacleDamperConfig.xi_mps: expected a finite number > 0 (m/s), found .nan"));
}

// ---- Joint position dampers ------------------------------------------------------------

Vector9d ArmAt(const Vector6d& q_a) {
  Vector9d q = Vector9d::Zero();
  q.tail<6>() = q_a;
  return q;
}

Vector6d Home() {  // docs/sources.md §0 `standard`, well inside all limits
  Vector6d q;
  q << 0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  return q;
}

TEST(JointLimitDamperTest, DefaultsAndFarFromLimitsNothingChanges) {
  const JointLimitDamperConfig c;
  EXPECT_NEAR(c.q_min[0], -0.75 * kPi, 1e-15);
  EXPECT_NEAR(c.q_max[1], -0.25 * kPi, 1e-15);
  EXPECT_NEAR(c.q_min[2], -kPi, 1e-15);
  EXPECT_NEAR(c.q_max[5], 2 * kPi, 1e-15);
  const JointLimitDamper damper;
  const VelocityBounds vb;
  Eigen::VectorXd lb = vb.u_min, ub = vb.u_max;
  const JointDamperInfo info = Tighten(damper, ArmAt(Home()), lb, ub);
  EXPECT_EQ(info.lower_active | info.upper_active | info.clamped, 0u);
  EXPECT_EQ(lb, Eigen::VectorXd(vb.u_min));
  EXPECT_EQ(ub, Eigen::VectorXd(vb.u_max));
}

TEST(JointLimitDamperTest, HandComputedBounds) {
  const JointLimitDamper damper;  // i = 0.3, s = 0.05, xi = 0.25: bound = (gap - 0.05)
  const VelocityBounds vb;
  Vector6d q_a = Home();
  q_a[0] = 0.75 * kPi - 0.2;   // pan 0.2 from q_max: ub = 0.15
  q_a[1] = -1.25 * kPi + 0.1;  // lift 0.1 from q_min: lb = -0.05
  q_a[2] = kPi - 0.05;         // elbow exactly at the safety margin: ub = 0
  q_a[3] = -2 * kPi + 0.02;    // wrist_1 inside the margin: lb = +0.03 (move out)
  q_a[4] = 2 * kPi + 0.5;      // wrist_2 past the limit: ub = -0.55 < u_min: clamped, lb = ub
  Eigen::VectorXd lb = vb.u_min, ub = vb.u_max;
  const JointDamperInfo info = Tighten(damper, ArmAt(q_a), lb, ub);
  EXPECT_NEAR(ub[3], 0.15, 1e-12);
  EXPECT_EQ(lb[3], -0.25);
  EXPECT_NEAR(lb[4], -0.05, 1e-12);
  EXPECT_EQ(ub[4], 0.25);
  EXPECT_NEAR(ub[5], 0.0, 1e-12);
  EXPECT_NEAR(lb[6], 0.03, 1e-12);
  EXPECT_EQ(lb[7], -0.25);
  EXPECT_EQ(ub[7], -0.25);
  EXPECT_EQ(lb[8], -0.25);  // wrist_3 untouched
  EXPECT_EQ(ub[8], 0.25);
  EXPECT_EQ(lb.head<3>(), Eigen::VectorXd(vb.u_min.head<3>()));  // base untouched
  EXPECT_EQ(info.upper_active, 0b010101u);
  EXPECT_EQ(info.lower_active, 0b001010u);
  EXPECT_EQ(info.clamped, 0b010000u);
}

TEST(JointLimitDamperTest, LowerNeverExceedsUpperAnywhere) {
  const JointLimitDamper damper;
  const VelocityBounds vb;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-8.0, 8.0);
  for (int trial = 0; trial < 20000; ++trial) {
    Vector6d q_a;
    for (int j = 0; j < 6; ++j) q_a[j] = U(rng);
    if (trial % 100 == 0) q_a[trial % 6] = kNaN;
    Eigen::VectorXd lb = vb.u_min, ub = vb.u_max;
    Tighten(damper, ArmAt(q_a), lb, ub);
    for (int i = 0; i < 9; ++i) {
      ASSERT_LE(lb[i], ub[i]) << "joint " << i << " q = " << q_a.transpose();
      ASSERT_GE(lb[i], vb.u_min[i]);
      ASSERT_LE(ub[i], vb.u_max[i]);
    }
  }
}

// The invariance claim: under q += dt u, with u the most adverse admissible input every tick,
// a joint that starts outside the safety margin never enters it; one that starts inside it
// (or past the limit) moves out monotonically and never gets worse.
TEST(JointLimitDamperTest, AdverseInputsNeverLeaveTheLimitsAt125Hz) {
  const JointLimitDamper damper;
  const JointLimitDamperConfig& c = damper.config();
  const VelocityBounds vb;
  const double dt = 0.008;
  std::mt19937 rng(3);
  std::bernoulli_distribution coin(0.5);
  for (int j = 0; j < 6; ++j) {
    const double lo = c.q_min[j], hi = c.q_max[j];
    for (double start : {lo + c.safety, lo + 0.051, lo + 0.2, lo + 0.31, 0.5 * (lo + hi), hi - 0.2,
                         hi - c.safety}) {
      for (int policy = 0; policy < 3; ++policy) {  // always down, always up, random
        Vector6d q_a = Home();
        q_a[j] = start;
        for (int tick = 0; tick < 125 * 60; ++tick) {
          Eigen::VectorXd lb = vb.u_min, ub = vb.u_max;
          Tighten(damper, ArmAt(q_a), lb, ub);
          const bool down = policy == 0 || (policy == 2 && coin(rng));
          q_a[j] += dt * (down ? lb[3 + j] : ub[3 + j]);
          ASSERT_GE(q_a[j], lo + c.safety - 1e-12) << "joint " << j << " tick " << tick;
          ASSERT_LE(q_a[j], hi - c.safety + 1e-12) << "joint " << j << " tick " << tick;
        }
      }
    }
    // Starting inside the margin or past the limit: the gap to the limit never shrinks.
    for (double start : {lo + 0.01, lo - 0.3, hi - 0.01, hi + 0.3}) {
      Vector6d q_a = Home();
      q_a[j] = start;
      const bool near_lower = start < 0.5 * (lo + hi);
      double prev = start;
      for (int tick = 0; tick < 125 * 10; ++tick) {
        Eigen::VectorXd lb = vb.u_min, ub = vb.u_max;
        Tighten(damper, ArmAt(q_a), lb, ub);
        q_a[j] += dt * (near_lower ? lb[3 + j] : ub[3 + j]);  // adverse: toward the limit
        if (near_lower) {
          ASSERT_GE(q_a[j], prev - 1e-15);
        } else {
          ASSERT_LE(q_a[j], prev + 1e-15);
        }
        prev = q_a[j];
      }
      // ... and after 10 s it is back outside the margin (to within the exponential tail).
      if (near_lower) {
        EXPECT_GT(q_a[j], lo + c.safety - 1e-3) << j << " " << start;
      } else {
        EXPECT_LT(q_a[j], hi - c.safety + 1e-3) << j << " " << start;
      }
    }
  }
}

TEST(JointLimitDamperTest, ValidationNamesTheField) {
  JointLimitDamperConfig c;
  c.influence = 0.04;
  EXPECT_THAT(ThrownMessage([&] { JointLimitDamper d(c); }),
              HasSubstr("JointLimitDamperConfig.safety_rad: expected safety_rad < influence_rad = "
                        "0.04, found 0.05"));
  c = {};
  c.q_max[2] = c.q_min[2] + 0.05;
  EXPECT_THAT(
      ThrownMessage([&] { JointLimitDamper d(c); }),
      HasSubstr("JointLimitDamperConfig.q_max_rad[2]: expected q_max_rad[2] > q_min_rad[2] + 2 "
                "safety_rad = -3.041592653589793, found -3.0915926535897933"));
  c = {};
  c.q_min[1] = kInf;
  EXPECT_THAT(
      ThrownMessage([&] { JointLimitDamper d(c); }),
      HasSubstr("JointLimitDamperConfig.q_min_rad[1] (shoulder_lift): expected a finite number "
                "(rad), found .inf"));
  c = {};
  c.xi = 0.0;
  EXPECT_THAT(
      ThrownMessage([&] { JointLimitDamper d(c); }),
      HasSubstr("JointLimitDamperConfig.xi_radps: expected a finite number > 0 (rad/s), found 0"));
}

// ---- The one limit interface -----------------------------------------------------------

static_assert(IsLimit<VelocityLimit>::value && IsLimit<ObstacleDamper>::value &&
              IsLimit<JointLimitDamper>::value);
static_assert(!IsLimit<ObstacleDamperConfig>::value && !IsLimit<int>::value);

TEST(LimitInterfaceTest, ClearOpensTheBoxAndLimitsOnlyNarrowIt) {
  Eigen::VectorXd lb = Eigen::VectorXd::Zero(9), ub = Eigen::VectorXd::Zero(9);
  LimitOutput output(lb, ub);
  EXPECT_EQ(output.capacity(), 0);
  output.num_rows = 3;
  output.Clear();
  EXPECT_EQ(output.num_rows, 0);
  EXPECT_EQ(lb, Eigen::VectorXd::Constant(9, -kInf));
  EXPECT_EQ(ub, Eigen::VectorXd::Constant(9, kInf));
  // A box already tighter than the velocity bounds stays as it is; a looser one is cut.
  lb[0] = -0.1;
  ub[4] = 0.05;
  const VelocityLimit velocity;
  velocity.Apply(LimitContext(), &output);
  EXPECT_EQ(lb[0], -0.1);
  EXPECT_EQ(ub[4], 0.05);
  EXPECT_EQ(lb[1], -0.5);
  EXPECT_EQ(ub[0], 0.5);
  EXPECT_EQ(ub[8], 0.25);
  EXPECT_EQ(output.num_rows, 0);
}

TEST_F(ObstacleDamperTest, RowsAppendAfterThoseAlreadyWritten) {
  // Another limit has written rows 0 and 1; the damper's rows go to 2 .. 4, nearest first.
  const std::vector<CircleObstacle> obs = {
      {Vector2d(1.0, 0.0), 0.0}, {Vector2d(0.0, 0.8), 0.0}, {Vector2d(-0.9, 0.0), 0.0}};
  Eigen::VectorXd lb = Eigen::VectorXd::Zero(9), ub = Eigen::VectorXd::Zero(9);
  LimitOutput output(lb, ub, A_, b_);
  output.num_rows = 2;
  const ObstacleRowsInfo info = damper_.Apply(At(Vector9d::Zero(), obs), &output);
  EXPECT_EQ(info.num_rows, 3);
  EXPECT_EQ(output.num_rows, 5);
  EXPECT_EQ(A_.topRows(2), Eigen::MatrixXd::Constant(2, 9, 7.0));  // earlier rows kept
  EXPECT_EQ(b_.head(2), Eigen::VectorXd::Constant(2, 7.0));
  EXPECT_NEAR(b_[2], (0.3 - 0.1) / 0.9, 1e-15);  // d_o = 0.8 - 0.5
  EXPECT_NEAR(A_(2, 1), 1.0, 1e-15);
  EXPECT_NEAR(b_[3], (0.4 - 0.1) / 0.9, 1e-15);
  EXPECT_NEAR(A_(3, 0), -1.0, 1e-15);
  EXPECT_NEAR(b_[4], (0.5 - 0.1) / 0.9, 1e-15);
  EXPECT_EQ(b_[5], 7.0);

  // With the storage full the damper writes nothing but still counts what it saw.
  output.num_rows = 8;
  const ObstacleRowsInfo full = damper_.Apply(At(Vector9d::Zero(), obs), &output);
  EXPECT_EQ(full.num_rows, 0);
  EXPECT_EQ(full.num_in_influence, 3);
  EXPECT_EQ(output.num_rows, 8);
}

TEST_F(ObstacleDamperTest, NoObstacleArrayGivesNoRows) {
  Eigen::VectorXd lb = Eigen::VectorXd::Zero(9), ub = Eigen::VectorXd::Zero(9);
  LimitOutput output(lb, ub, A_, b_);
  LimitContext context;
  context.num_obstacles = 5;  // but no array: nothing to read
  const ObstacleRowsInfo info = damper_.Apply(context, &output);
  EXPECT_EQ(info.num_rows, 0);
  EXPECT_EQ(info.num_invalid, 0);
  EXPECT_EQ(output.num_rows, 0);
  EXPECT_EQ(b_[0], 7.0);
}

// ---- Relaxation --------------------------------------------------------------------------

bool Feasible1D(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int rows,
                const Eigen::VectorXd& u) {
  for (int k = 0; k < rows; ++k) {
    if (A.row(k).dot(u) > b[k]) return false;
  }
  return true;
}

TEST(RelaxTest, MinOverBox) {
  Eigen::RowVectorXd a(3);
  a << 2.0, -1.0, 0.0;
  Eigen::VectorXd lb(3), ub(3);
  lb << -1.0, -2.0, -kInf;
  ub << 3.0, 4.0, kInf;
  EXPECT_EQ(MinOverBox(a, lb, ub), 2.0 * -1.0 + -1.0 * 4.0);  // the unbounded a_i = 0 is skipped
}

TEST(RelaxTest, MakesAnInfeasibleRowFeasibleAndLeavesFeasibleOnesAlone) {
  // Noisy obstacle 0.05 m inside the base circle with xi = 10: b = 10 (-0.05 - 0.1) / 0.9
  // = -1.67 m/s, but vx >= -0.5: infeasible. A second, farther obstacle is fine.
  ObstacleDamperConfig c;
  c.gains.xi = 10.0;
  const ObstacleDamper damper(c);
  const std::vector<CircleObstacle> obs = {{Vector2d(0.5, 0.0), 0.05}, {Vector2d(0.0, -1.2), 0.1}};
  Eigen::MatrixXd A(4, 9);
  Eigen::VectorXd b(4);
  const int rows = Rows(damper, Vector3d::Zero(), obs, A, b).num_rows;
  ASSERT_EQ(rows, 2);
  const VelocityBounds vb;
  const Eigen::VectorXd lb = vb.u_min, ub = vb.u_max;
  ASSERT_LT(b[0], MinOverBox(A.row(0), lb, ub));
  const double b1 = b[1];

  EXPECT_EQ(RelaxRowsToBox(lb, ub, A, b, rows), 1);
  EXPECT_NEAR(b[0], -0.5, 1e-8);
  EXPECT_GE(b[0], -0.5);
  EXPECT_EQ(b[1], b1);  // bitwise unchanged
  // The vertex u = (-0.5, 0, ...) (back away at full speed) satisfies both rows.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(9);
  u[0] = -0.5;
  EXPECT_TRUE(Feasible1D(A, b, rows, u));

  // Already feasible: nothing changes.
  const Eigen::VectorXd before = b;
  EXPECT_EQ(RelaxRowsToBox(lb, ub, A, b, rows), 0);
  EXPECT_EQ(b, before);
  EXPECT_EQ(RelaxRowsToStop(b.head(0), 0), 0);
}

TEST(RelaxTest, OppositeObstaclesNeedTheStopFallback) {
  // Obstacles on both sides, each at d_o = -0.05: each row alone is satisfiable, together
  // (vx <= -0.167 and -vx <= -0.167) they are not. RelaxRowsToBox cannot help; RelaxRowsToStop
  // makes u_b = 0 feasible.
  const ObstacleDamper damper;
  const std::vector<CircleObstacle> obs = {{Vector2d(0.5, 0.0), 0.05}, {Vector2d(-0.5, 0.0), 0.05}};
  Eigen::MatrixXd A(4, 9);
  Eigen::VectorXd b(4);
  const int rows = Rows(damper, Vector3d::Zero(), obs, A, b).num_rows;
  ASSERT_EQ(rows, 2);
  const VelocityBounds vb;
  const Eigen::VectorXd lb = vb.u_min, ub = vb.u_max;
  EXPECT_EQ(RelaxRowsToBox(lb, ub, A, b, rows), 0);
  EXPECT_LT(b[0] + b[1], 0.0);  // sum of rows: 0 <= b0 + b1 < 0, still infeasible
  EXPECT_EQ(RelaxRowsToStop(b, rows), 2);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(9);
  u.tail(6).setConstant(0.2);  // any arm input
  EXPECT_TRUE(Feasible1D(A, b, rows, u));
}

}  // namespace
}  // namespace mm::control
