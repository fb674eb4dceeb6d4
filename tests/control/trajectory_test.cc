#include "mm/control/trajectory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/allocation_counter.h"

namespace mm::control {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kPi = 3.14159265358979323846;
constexpr double kT = 30.0;  // the paper's duration (s)

const TrajectoryType kAllTypes[] = {
    TrajectoryType::kLine,   TrajectoryType::kSine,    TrajectoryType::kFigure8,
    TrajectoryType::kSquare, TrajectoryType::kEllipse, TrajectoryType::kSpiral,
    TrajectoryType::kRotate, TrajectoryType::kPoint,
};

// A start pose with no special structure: off the origin, rotated about a skew axis, so that
// a trajectory wrongly built in the EE frame or about the origin shows.
Pose StartPose() {
  Pose pose;
  pose.p = Vector3d(0.83, -0.31, 0.69);
  pose.q = Quaterniond(Eigen::AngleAxisd(2.1, Vector3d(0.3, -0.5, 0.8).normalized()));
  return pose;
}

TrajectoryConfig Config(TrajectoryType type, double duration_s = kT) {
  TrajectoryConfig config;
  config.type = type;
  config.duration_s = duration_s;
  return config;
}

// The rotation vector of q (angle * axis), taken the short way round.
Vector3d Log(Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double n = q.vec().norm();
  if (n < 1e-15) return 2.0 * q.vec();
  return 2.0 * std::atan2(n, q.w()) * q.vec() / n;
}

double AngleBetween(const Quaterniond& a, const Quaterniond& b) {
  return Log(a * b.conjugate()).norm();
}

// Largest |v| over samples 1 ms apart.
double MaxLinearSpeed(const Trajectory& traj) {
  double v_max = 0.0;
  for (double t = 0.0; t <= traj.duration_s(); t += 1e-3) {
    v_max = std::max(v_max, traj.Evaluate(t).twist.head<3>().norm());
  }
  return v_max;
}

class TrajectoryAllTypesTest : public ::testing::TestWithParam<TrajectoryType> {
 protected:
  Trajectory traj_{Config(GetParam()), StartPose()};
};

INSTANTIATE_TEST_SUITE_P(AllTypes, TrajectoryAllTypesTest, ::testing::ValuesIn(kAllTypes),
                         [](const ::testing::TestParamInfo<TrajectoryType>& info) {
                           return std::string(ToString(info.param));
                         });

TEST_P(TrajectoryAllTypesTest, StartsAtTheStartPose) {
  const Pose start = StartPose();
  for (double t : {-1.0, 0.0, std::numeric_limits<double>::quiet_NaN()}) {
    const TrajectorySample x = traj_.Evaluate(t);
    EXPECT_LT((x.pose.p - start.p).norm(), 1e-15) << "t = " << t;
    EXPECT_LT(AngleBetween(x.pose.q, start.q), 1e-12) << "t = " << t;
  }
}

TEST_P(TrajectoryAllTypesTest, ZeroVelocityAndAccelerationAtBothEndsAndHoldsAfterT) {
  for (double t : {0.0, kT, kT + 5.0}) {
    const TrajectorySample x = traj_.Evaluate(t);
    EXPECT_EQ(x.twist.norm(), 0.0) << "t = " << t;
    EXPECT_EQ(x.accel.norm(), 0.0) << "t = " << t;
  }
  const TrajectorySample end = traj_.Evaluate(kT), later = traj_.Evaluate(kT + 5.0);
  EXPECT_EQ(end.pose.p, later.pose.p);
  EXPECT_EQ(end.pose.q.coeffs(), later.pose.q.coeffs());
}

// No jumps anywhere, including where the square and line3 change segment and where the
// figure 8 changes circle: consecutive samples 1 ms apart differ by at most what the peak
// speeds allow (0.44 m/s, 0.2 rad/s, with margin).
TEST_P(TrajectoryAllTypesTest, PoseIsContinuous) {
  constexpr double kDt = 1e-3;
  TrajectorySample prev = traj_.Evaluate(-kDt);
  for (double t = 0.0; t <= kT + 10 * kDt; t += kDt) {
    const TrajectorySample x = traj_.Evaluate(t);
    ASSERT_LE((x.pose.p - prev.pose.p).norm(), 0.5 * kDt) << "t = " << t;
    ASSERT_LE(AngleBetween(x.pose.q, prev.pose.q), 0.25 * kDt) << "t = " << t;
    ASSERT_NEAR(x.pose.q.norm(), 1.0, 1e-12);
    prev = x;
  }
}

// V_d and the acceleration against central differences of the pose and of V_d. With
// h = 1e-4 s the truncation error is h^2/6 |x'''| and the rounding error eps |p| / h ~ 1e-11;
// the worst measured is 1.5e-9 (the square's acceleration: its 3.75 s segments have the
// largest higher derivatives), most are 1e-10 or less. 1e-8 keeps a 6x margin while being
// 1e-7 of the speeds checked, far below any error a wrong derivative (a missed chain-rule
// term, a 2 pi for a 4 pi) would make. The sample times (k + 1/2) T / 600 stay 25 ms clear of the
// segment boundaries (T/8, T/3, T/2, ...), where the acceleration may step: it does on the
// figure 8 at T/2 (see FigureEightAccelerationStepsAtTheCrossing), and the third derivative
// does on the square and line3.
TEST_P(TrajectoryAllTypesTest, TwistAndAccelerationMatchFiniteDifferences) {
  constexpr double kH = 1e-4, kTol = 1e-8;
  constexpr int kN = 600;
  for (int k = 0; k < kN; ++k) {
    const double t = (k + 0.5) * kT / kN;
    const TrajectorySample x = traj_.Evaluate(t);
    const TrajectorySample xp = traj_.Evaluate(t + kH), xm = traj_.Evaluate(t - kH);

    const Vector3d v_fd = (xp.pose.p - xm.pose.p) / (2.0 * kH);
    const Vector3d w_fd = Log(xp.pose.q * xm.pose.q.conjugate()) / (2.0 * kH);
    const Vector6d a_fd = (xp.twist - xm.twist) / (2.0 * kH);
    ASSERT_LT((x.twist.head<3>() - v_fd).norm(), kTol) << "t = " << t;
    ASSERT_LT((x.twist.tail<3>() - w_fd).norm(), kTol) << "t = " << t;
    ASSERT_LT((x.accel - a_fd).norm(), kTol) << "t = " << t;
  }
}

TEST_P(TrajectoryAllTypesTest, EvaluateDoesNotAllocate) {
  const long before = ::mm::test::AllocationCount();
  double sum = 0.0;
  for (double t = -1.0; t <= kT + 1.0; t += 0.008) sum += traj_.Evaluate(t).pose.p.sum();
  EXPECT_EQ(::mm::test::AllocationCount(), before);
  EXPECT_TRUE(std::isfinite(sum));
}

// Rotate turns the EE in place; every other trajectory keeps the start orientation.
TEST_P(TrajectoryAllTypesTest, OnlyRotateTurnsAndRotateStaysInPlace) {
  const bool rotate = GetParam() == TrajectoryType::kRotate;
  for (double t = 0.0; t <= kT; t += 0.1) {
    const TrajectorySample x = traj_.Evaluate(t);
    if (rotate) {
      ASSERT_EQ(x.pose.p, StartPose().p);
      ASSERT_EQ(x.twist.head<3>().norm(), 0.0);
      ASSERT_EQ(x.accel.head<3>().norm(), 0.0);
    } else {
      ASSERT_LT(AngleBetween(x.pose.q, StartPose().q), 1e-12);
      ASSERT_EQ(x.twist.tail<3>().norm(), 0.0);
      ASSERT_EQ(x.accel.tail<3>().norm(), 0.0);
    }
  }
}

// ---- shapes -------------------------------------------------------------------------------

// Offsets from p0 of samples 1 ms apart over [0, T].
std::vector<Vector3d> Offsets(const Trajectory& traj) {
  std::vector<Vector3d> out;
  for (double t = 0.0; t <= traj.duration_s() + 1e-9; t += 1e-3) {
    out.push_back(traj.Evaluate(t).pose.p - traj.start().p);
  }
  return out;
}

struct Extents {
  Vector3d min = Vector3d::Constant(std::numeric_limits<double>::infinity());
  Vector3d max = -Vector3d::Constant(std::numeric_limits<double>::infinity());
};

Extents ExtentsOf(const std::vector<Vector3d>& points) {
  Extents e;
  for (const Vector3d& p : points) {
    e.min = e.min.cwiseMin(p);
    e.max = e.max.cwiseMax(p);
  }
  return e;
}

MATCHER_P2(IsNearVector, expected, tol, "") {
  const double err = (arg - expected).norm();
  *result_listener << "off by " << err;
  return err <= tol;
}

TEST(TrajectoryShapeTest, LineIsThreeMetresAlongXByDefault) {
  const Trajectory traj(Config(TrajectoryType::kLine), StartPose());
  const Vector3d p0 = StartPose().p;
  EXPECT_THAT(traj.Evaluate(kT / 2).pose.p, IsNearVector(p0 + Vector3d(1.5, 0, 0), 1e-12));
  EXPECT_THAT(traj.Evaluate(kT).pose.p, IsNearVector(p0 + Vector3d(3.0, 0, 0), 1e-12));
}

TEST(TrajectoryShapeTest, Line3GoesThereBackAndThereAgainWithinT) {
  TrajectoryConfig config = Config(TrajectoryType::kLine);
  config.line.offset_m = Vector3d(0.0, 0.5, 0.0);
  config.line.segments = 3;
  const Trajectory traj(config, StartPose());
  const Vector3d p0 = StartPose().p, p1 = p0 + config.line.offset_m;
  EXPECT_THAT(traj.Evaluate(kT / 3).pose.p, IsNearVector(p1, 1e-12));
  EXPECT_THAT(traj.Evaluate(2 * kT / 3).pose.p, IsNearVector(p0, 1e-12));
  EXPECT_THAT(traj.Evaluate(kT).pose.p, IsNearVector(p1, 1e-12));
  for (double t : {kT / 3, 2 * kT / 3}) EXPECT_EQ(traj.Evaluate(t).twist.norm(), 0.0);
  // line3.py's geometry peaks at 0.5 m * 1.875 / 10 s = 0.094 m/s: below the paper's range,
  // one reason the default line is the 3 m one (see trajectory.cc).
  EXPECT_NEAR(MaxLinearSpeed(traj), 0.09375, 1e-6);
}

TEST(TrajectoryShapeTest, SlalomLineIsFourMetresInFifteenSeconds) {
  TrajectoryConfig config = Config(TrajectoryType::kLine, 15.0);
  config.line.offset_m = Vector3d(4.0, 0.0, 0.0);
  const Trajectory traj(config, StartPose());
  EXPECT_THAT(traj.Evaluate(15.0).pose.p,
              IsNearVector(StartPose().p + Vector3d(4.0, 0.0, 0.0), 1e-12));
  EXPECT_NEAR(MaxLinearSpeed(traj), 4.0 * 1.875 / 15.0, 1e-6);  // 0.5 m/s at t = 7.5 s
}

TEST(TrajectoryShapeTest, SineIsThreeMetresLongAndOneMetreInAmplitude) {
  const Trajectory traj(Config(TrajectoryType::kSine), StartPose());
  const Extents e = ExtentsOf(Offsets(traj));
  EXPECT_THAT(e.min, IsNearVector(Vector3d(0.0, -1.0, 0.0), 1e-6));
  EXPECT_THAT(e.max, IsNearVector(Vector3d(3.0, 1.0, 0.0), 1e-6));
  EXPECT_THAT(traj.Evaluate(kT).pose.p - StartPose().p, IsNearVector(Vector3d(3, 0, 0), 1e-12));
}

TEST(TrajectoryShapeTest, FigureEightIsOneMetreWideAndHalfAMetreTallInYZ) {
  const Trajectory traj(Config(TrajectoryType::kFigure8), StartPose());
  const Extents e = ExtentsOf(Offsets(traj));
  EXPECT_THAT(e.min, IsNearVector(Vector3d(0.0, -0.5, -0.25), 1e-6));
  EXPECT_THAT(e.max, IsNearVector(Vector3d(0.0, 0.5, 0.25), 1e-6));
  // The crossing is p0, reached at T/2 and T; the -y loop comes first.
  EXPECT_THAT(traj.Evaluate(kT / 2).pose.p, IsNearVector(StartPose().p, 1e-12));
  EXPECT_THAT(traj.Evaluate(kT).pose.p, IsNearVector(StartPose().p, 1e-12));
  for (double t = 0.0; t <= kT; t += 0.01) {
    const double dy = traj.Evaluate(t).pose.p.y() - StartPose().p.y();
    if (t < kT / 2) {
      ASSERT_LE(dy, 1e-12) << "t = " << t;
    } else if (t > kT / 2) {
      ASSERT_GE(dy, -1e-12) << "t = " << t;
    }
  }
}

// Two circles meet at p0 with the same tangent, so the velocity is continuous there but the
// centripetal acceleration reverses: a step of 2 v^2 / r along y, v = 4 pi r 1.875 / T.
TEST(TrajectoryShapeTest, FigureEightAccelerationStepsAtTheCrossing) {
  const Trajectory traj(Config(TrajectoryType::kFigure8), StartPose());
  const TrajectorySample before = traj.Evaluate(kT / 2 - 1e-9),
                         after = traj.Evaluate(kT / 2 + 1e-9);
  EXPECT_LT((before.twist - after.twist).norm(), 1e-9);
  const double v = 4.0 * kPi * 0.25 * 1.875 / kT;
  EXPECT_NEAR(after.accel.y() - before.accel.y(), 2.0 * v * v / 0.25, 1e-6);
}

TEST(TrajectoryShapeTest, SquareVisitsItsCornersAndStopsAtEach) {
  const Trajectory traj(Config(TrajectoryType::kSquare), StartPose());
  const Vector3d p0 = StartPose().p;
  const double times[] = {kT / 8, 3 * kT / 8, 5 * kT / 8, 7 * kT / 8, kT};
  const Vector3d corners[] = {{0, -0.5, 0}, {1, -0.5, 0}, {1, 0.5, 0}, {0, 0.5, 0}, {0, 0, 0}};
  for (int i = 0; i < 5; ++i) {
    const TrajectorySample x = traj.Evaluate(times[i]);
    EXPECT_THAT(x.pose.p, IsNearVector(p0 + corners[i], 1e-12)) << "corner " << i;
    EXPECT_EQ(x.twist.norm(), 0.0) << "corner " << i;
  }
  // Every sample lies on the square's outline.
  for (const Vector3d& d : Offsets(traj)) {
    const bool on_side = std::abs(std::abs(d.y()) - 0.5) < 1e-12 || std::abs(d.x()) < 1e-12 ||
                         std::abs(d.x() - 1.0) < 1e-12;
    ASSERT_TRUE(on_side) << d.transpose();
    ASSERT_EQ(d.z(), 0.0);
  }
}

TEST(TrajectoryShapeTest, EllipseHasItsSemiAxesAndStartsAtTheMinusYExtreme) {
  const Trajectory traj(Config(TrajectoryType::kEllipse), StartPose());
  const std::vector<Vector3d> offsets = Offsets(traj);
  const Extents e = ExtentsOf(offsets);
  EXPECT_THAT(e.min, IsNearVector(Vector3d(-0.2, 0.0, 0.0), 1e-6));
  EXPECT_THAT(e.max, IsNearVector(Vector3d(0.2, 0.8, 0.0), 1e-6));
  for (const Vector3d& d : offsets) {
    ASSERT_NEAR(std::pow(d.x() / 0.2, 2) + std::pow((d.y() - 0.4) / 0.4, 2), 1.0, 1e-12);
  }
  EXPECT_THAT(traj.Evaluate(kT / 2).pose.p - StartPose().p,
              IsNearVector(Vector3d(0, 0.8, 0), 1e-12));
  EXPECT_GT(traj.Evaluate(kT / 4).pose.p.x(), StartPose().p.x());  // counter-clockwise from +z
}

TEST(TrajectoryShapeTest, SpiralEndsThreeMetresAlongXWithinAHalfMetreRadius) {
  const Trajectory traj(Config(TrajectoryType::kSpiral), StartPose());
  EXPECT_THAT(traj.Evaluate(kT).pose.p - StartPose().p, IsNearVector(Vector3d(3, 0, 0), 1e-12));
  // In y-z the EE stays on a circle of radius R = 0.5 s through p0's x-parallel line, centred
  // at (y0 - R, z0), while x = x0 + 3 s.
  for (double t = 0.0; t <= kT; t += 0.01) {
    const double s = QuinticTimeScaling(t, kT).s, R = 0.5 * s;
    const Vector3d d = traj.Evaluate(t).pose.p - StartPose().p;
    ASSERT_NEAR(d.x(), 3.0 * s, 1e-12);
    ASSERT_NEAR(std::hypot(d.y() + R, d.z()), R, 1e-12) << "t = " << t;
  }
  const Extents e = ExtentsOf(Offsets(traj));
  EXPECT_NEAR(e.max.y(), 0.0, 1e-12);
  EXPECT_GT(e.min.y(), -1.0);
  EXPECT_LT(e.max.z(), 0.5);
  EXPECT_LT(-e.min.z(), 0.5);
}

TEST(TrajectoryShapeTest, RotateTurnsAboutWorldZThenWorldMinusX) {
  const Trajectory traj(Config(TrajectoryType::kRotate), StartPose());
  const Pose start = StartPose();
  const Matrix3d R0 = start.q.toRotationMatrix();
  // Written out, not built from AngleAxis: Rz(+90 deg), then Rx(-90 deg) Rz(+90 deg).
  Matrix3d rz, rxrz;
  rz << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  rxrz << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  EXPECT_LT((traj.Evaluate(kT / 2).pose.q.toRotationMatrix() - rz * R0).norm(), 1e-12);
  EXPECT_LT((traj.Evaluate(kT).pose.q.toRotationMatrix() - rxrz * R0).norm(), 1e-12);
  for (double t = 0.0; t <= kT; t += 0.5) {
    ASSERT_EQ(traj.Evaluate(t).pose.p, start.p);
    ASSERT_EQ(traj.Evaluate(t).twist.head<3>().norm(), 0.0);
  }
  // Peak rates 90 deg * 1.875 / 15 s = 0.196 rad/s, about +z, then about -x.
  const double w = 0.5 * kPi * 1.875 / (kT / 2);
  EXPECT_THAT(Vector3d(traj.Evaluate(kT / 4).twist.tail<3>()),
              IsNearVector(Vector3d(0, 0, w), 1e-12));
  EXPECT_THAT(Vector3d(traj.Evaluate(3 * kT / 4).twist.tail<3>()),
              IsNearVector(Vector3d(-w, 0, 0), 1e-12));
  EXPECT_EQ(traj.Evaluate(kT / 2).twist.norm(), 0.0);
}

// Peak linear speeds of the six constant-orientation paths at T = 30 s (measured here and
// equal to the closed forms, ds/dt peaking at 1.875 / T):
//   line     0.1875 m/s  3 m * 1.875 / 30
//   sine     0.4352 m/s  sqrt(3^2 + (2 pi)^2) * 1.875 / 30, at T/2
//   figure8  0.1963 m/s  4 pi 0.25 * 1.875 / 30 (constant path speed in s)
//   square   0.2500 m/s  0.5 m * 1.875 / 3.75 s = 1 m * 1.875 / 7.5 s
//   ellipse  0.1373 m/s  at t = 18.49 s, not at T/2 where the path is slowest in s
//   spiral   0.3256 m/s  at t = 17.47 s
// All lie in the paper's "between 0.13 m/s and 0.44 m/s" (section IV-B): the ellipse is the
// 0.13 (0.137, truncated) and the sine the 0.44.
TEST(TrajectorySpeedTest, PaperPathsPeakWithinTheReportedRange) {
  struct Expected {
    TrajectoryType type;
    double v_max;
  };
  const Expected expected[] = {
      {TrajectoryType::kLine, 0.1875},      {TrajectoryType::kSine, 0.435165},
      {TrajectoryType::kFigure8, 0.196350}, {TrajectoryType::kSquare, 0.25},
      {TrajectoryType::kEllipse, 0.137297}, {TrajectoryType::kSpiral, 0.325596},
  };
  for (const Expected& e : expected) {
    const double v_max = MaxLinearSpeed(Trajectory(Config(e.type), StartPose()));
    EXPECT_NEAR(v_max, e.v_max, 2e-6) << ToString(e.type);
    EXPECT_GE(v_max, 0.13) << ToString(e.type);
    EXPECT_LE(v_max, 0.44) << ToString(e.type);
  }
}

TEST(TimeScalingTest, QuinticValuesAndClamping) {
  const TimeScaling mid = QuinticTimeScaling(15.0, 30.0);
  EXPECT_DOUBLE_EQ(mid.s, 0.5);
  EXPECT_DOUBLE_EQ(mid.ds, 1.875 / 30.0);
  EXPECT_DOUBLE_EQ(mid.dds, 0.0);
  const TimeScaling before = QuinticTimeScaling(-2.0, 30.0), after = QuinticTimeScaling(40.0, 30.0);
  EXPECT_EQ(before.s, 0.0);
  EXPECT_EQ(after.s, 1.0);
  EXPECT_EQ(before.ds, 0.0);
  EXPECT_EQ(after.ds, 0.0);
  EXPECT_EQ(before.dds, 0.0);
  EXPECT_EQ(after.dds, 0.0);
}

// ---- names and errors ----------------------------------------------------------------------

TEST(TrajectoryTypeTest, NamesRoundTrip) {
  for (TrajectoryType type : kAllTypes) EXPECT_EQ(ParseTrajectoryType(ToString(type)), type);
  EXPECT_EQ(ToString(TrajectoryType::kFigure8), "figure8");
}

TEST(TrajectoryTypeTest, UnknownNameListsTheValidOnes) {
  EXPECT_THAT([] { ParseTrajectoryType("circle"); },
              ThrowsMessage<std::invalid_argument>(AllOf(
                  HasSubstr("'circle'"),
                  HasSubstr("[line, sine, figure8, square, ellipse, spiral, rotate, point]"))));
  EXPECT_THROW(ParseTrajectoryType("Line"), std::invalid_argument);  // names are lower-case
}

TEST(TrajectoryConfigTest, BadFieldsAreNamedWithTheirRange) {
  const auto expect_error = [](TrajectoryConfig config, const std::string& field,
                               const std::string& expected) {
    EXPECT_THAT([&] { Trajectory(config, StartPose()); },
                ThrowsMessage<std::invalid_argument>(
                    AllOf(HasSubstr("TrajectoryConfig." + field), HasSubstr(expected))))
        << field;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TrajectoryConfig c = Config(TrajectoryType::kLine);

  c.duration_s = 0.0;
  expect_error(c, "duration_s", "> 0");
  c.duration_s = -1.0;
  expect_error(c, "duration_s", "> 0");
  c.duration_s = std::numeric_limits<double>::infinity();
  expect_error(c, "duration_s", "finite");

  c = Config(TrajectoryType::kLine);
  c.line.segments = 2;
  expect_error(c, "line.segments", "1 or 3");
  c = Config(TrajectoryType::kLine);
  c.line.offset_m.y() = nan;
  expect_error(c, "line.offset_m[1]", "finite");
  c = Config(TrajectoryType::kFigure8);
  c.figure8.radius_m = 0.0;
  expect_error(c, "figure8.radius_m", "> 0");
  c = Config(TrajectoryType::kEllipse);
  c.ellipse.ry_m = -0.4;
  expect_error(c, "ellipse.ry_m", "> 0");
  c = Config(TrajectoryType::kSine);
  c.sine.amplitude_m = nan;
  expect_error(c, "sine.amplitude_m", "finite");
  c = Config(TrajectoryType::kRotate);
  c.rotate.axis2 = Vector3d::Zero();
  expect_error(c, "rotate.axis2", "a non-zero axis");
  c.rotate.axis2 = Vector3d(1e-10, 0, 0);
  expect_error(c, "rotate.axis2", "norm >= 1e-9");
  c = Config(TrajectoryType::kRotate);
  c.rotate.angle1_rad = nan;
  expect_error(c, "rotate.angle1_rad", "finite");
}

TEST(TrajectoryConfigTest, BadStartPoseIsRejected) {
  Pose pose = StartPose();
  pose.q.coeffs() *= 1.01;
  EXPECT_THAT([&] { Trajectory(Config(TrajectoryType::kLine), pose); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unit quaternion")));
  pose = StartPose();
  pose.p.z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { Trajectory(Config(TrajectoryType::kLine), pose); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("finite position")));
}

TEST(TrajectoryConfigTest, RotateAxesAreNormalised) {
  TrajectoryConfig c = Config(TrajectoryType::kRotate);
  c.rotate.axis1 = Vector3d(0, 0, 5);
  c.rotate.axis2 = Vector3d(-0.1, 0, 0);
  const Trajectory scaled(c, StartPose()), unit(Config(TrajectoryType::kRotate), StartPose());
  EXPECT_LT(AngleBetween(scaled.Evaluate(kT).pose.q, unit.Evaluate(kT).pose.q), 1e-12);
}

// ---- Laps ------------------------------------------------------------------------------------

TEST(TrajectoryLaps, EachLapReplaysTheFirstAndTheStartIsHeldAfterTheLast) {
  TrajectoryConfig c;
  c.type = TrajectoryType::kEllipse;
  c.duration_s = 60.0;
  c.laps = 3;
  const Trajectory laps(c, StartPose());
  c.laps = 1;
  const Trajectory one(c, StartPose());
  EXPECT_DOUBLE_EQ(laps.total_duration_s(), 180.0);
  for (double t : {0.0, 7.5, 30.0, 59.9}) {
    for (int k = 0; k < 3; ++k) {
      const TrajectorySample a = laps.Evaluate(t + 60.0 * k), b = one.Evaluate(t);
      EXPECT_TRUE(a.pose.p.isApprox(b.pose.p, 1e-12)) << t << " lap " << k;
      EXPECT_TRUE(a.twist.isApprox(b.twist, 1e-9) || a.twist.norm() < 1e-12) << t;
    }
  }
  EXPECT_TRUE(laps.Evaluate(500.0).pose.p.isApprox(StartPose().p, 1e-12));
  EXPECT_LT(laps.Evaluate(500.0).twist.norm(), 1e-12);
  EXPECT_TRUE(laps.Evaluate(120.0).pose.p.isApprox(StartPose().p, 1e-12));
}

TEST(TrajectoryLaps, OnlyClosedShapesRepeat) {
  TrajectoryConfig c;
  c.laps = 0;
  EXPECT_THROW(ValidateTrajectoryConfig(c), std::invalid_argument);
  c.laps = 2;
  for (TrajectoryType type : {TrajectoryType::kEllipse, TrajectoryType::kFigure8,
                              TrajectoryType::kSquare, TrajectoryType::kPoint}) {
    c.type = type;
    EXPECT_NO_THROW(ValidateTrajectoryConfig(c)) << ToString(type);
  }
  for (TrajectoryType type : {TrajectoryType::kLine, TrajectoryType::kSine, TrajectoryType::kSpiral,
                              TrajectoryType::kRotate}) {
    c.type = type;
    try {
      ValidateTrajectoryConfig(c);
      ADD_FAILURE() << ToString(type);
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("laps"));
    }
  }
}

}  // namespace
}  // namespace mm::control
