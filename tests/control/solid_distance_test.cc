// The segment's minimum distance to a finite upright cylinder (ClosestOnSegment's case
// analysis) against brute force: a dense sampling of the segment, refined by a golden-section
// search in the bracket of the best sample (f is convex along the segment), over random
// cylinders and segments of every kind: crossing the caps, inside, beside, over the rim,
// vertical (parallel to the axis), horizontal, in a cap's plane, through the axis, and points.
#include "mm/control/solid_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace mm::control {
namespace {

SolidObstacle Cylinder(const Vector3d& p, double radius, double half_height) {
  SolidObstacle o;
  o.shape = SolidObstacle::Shape::kUprightCylinder;
  o.p_W = p;
  o.half = Vector3d(radius, 0.0, half_height);
  return o;
}

double At(const SolidObstacle& o, const Vector3d& a, const Vector3d& b, double s) {
  Vector3d n;
  return SignedDistance(o, a + s * (b - a), &n);
}

// The brute-force minimum: 1000 samples, then the bracket around the best one (which holds
// the minimum, f being convex) to 1e-14.
double BruteForceMinimum(const SolidObstacle& o, const Vector3d& a, const Vector3d& b) {
  constexpr int kSamples = 1000;
  int best = 0;
  double f_best = At(o, a, b, 0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const double f = At(o, a, b, static_cast<double>(i) / kSamples);
    if (f < f_best) {
      best = i;
      f_best = f;
    }
  }
  const double lo = std::max(0, best - 1) / static_cast<double>(kSamples);
  const double hi = std::min(kSamples, best + 1) / static_cast<double>(kSamples);
  const double s = GoldenMinimum([&](double x) { return At(o, a, b, x); }, lo, hi, 1e-14);
  return std::min(f_best, At(o, a, b, s));
}

void ExpectExact(const SolidObstacle& o, const Vector3d& a, const Vector3d& b, const char* kind) {
  const SegmentClosest c = ClosestOnSegment(a, b, o);
  const double brute = BruteForceMinimum(o, a, b);
  EXPECT_LE(c.distance, brute + 1e-12) << kind << " a " << a.transpose() << " b " << b.transpose();
  EXPECT_NEAR(c.distance, brute, 1e-9) << kind << " a " << a.transpose() << " b " << b.transpose();
  EXPECT_GE(c.s, 0.0);
  EXPECT_LE(c.s, 1.0);
  EXPECT_LT((c.p_W - (a + c.s * (b - a))).norm(), 1e-15);
  Vector3d n;
  EXPECT_EQ(SignedDistance(o, c.p_W, &n), c.distance);
  EXPECT_NEAR(c.n_W.norm(), 1.0, 1e-12);
}

TEST(ClosestOnSegmentFiniteCylinder, MatchesBruteForceOnRandomSegments) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.02, 0.6);
  for (int k = 0; k < 3000; ++k) {
    const SolidObstacle o = Cylinder(Vector3d(u(rng), u(rng), u(rng)), pos(rng), pos(rng));
    const double R = o.half.x(), H = o.half.z();
    // Endpoints in a box 1.5 times the cylinder's, so that many cross it or lie inside.
    auto point = [&] {
      return Vector3d(o.p_W.x() + 1.5 * R * u(rng), o.p_W.y() + 1.5 * R * u(rng),
                      o.p_W.z() + 1.5 * H * u(rng));
    };
    Vector3d a = point();
    Vector3d b = point();
    const char* kind = "random";
    switch (k % 8) {
      case 1:
        b.head<2>() = a.head<2>();
        kind = "vertical";
        break;
      case 2:
        b.z() = a.z();
        kind = "horizontal";
        break;
      case 3:
        b = a;
        kind = "point";
        break;
      case 4:
        a.z() = b.z() = o.p_W.z() + (u(rng) < 0 ? -H : H);
        kind = "in a cap's plane";
        break;
      case 5: {  // through the axis (in xy)
        const Vector3d d = a - o.p_W;
        b.head<2>() = o.p_W.head<2>() - 0.7 * d.head<2>();
        kind = "through the axis";
        break;
      }
      case 6: {  // well above a cap and beyond the radius: the rim piece's minimum
        a.z() = o.p_W.z() + H * (1.2 + u(rng) * 0.1);
        b.z() = o.p_W.z() + H * (1.0 + 0.5 * std::abs(u(rng)));
        kind = "over the rim";
        break;
      }
      case 7: {  // long segments from afar
        a = o.p_W + 4.0 * Vector3d(u(rng), u(rng), u(rng));
        b = o.p_W + 4.0 * Vector3d(u(rng), u(rng), u(rng));
        kind = "long";
        break;
      }
      default:
        break;
    }
    ExpectExact(o, a, b, kind);
  }
}

TEST(ClosestOnSegmentFiniteCylinder, KnownDistances) {
  const SolidObstacle o = Cylinder(Vector3d(0, 0, 0.5), 0.2, 0.5);  // from z = 0 to z = 1
  // Level, 0.5 m above the top and past its rim: the radial closest approach, 1.4 / sqrt(5)
  // from the axis, is nearest the rim.
  const SegmentClosest rim = ClosestOnSegment(Vector3d(0.2, -1, 1.5), Vector3d(1.2, 1, 1.5), o);
  EXPECT_NEAR(rim.distance, std::hypot(1.4 / std::sqrt(5.0) - 0.2, 0.5), 1e-15);
  // Tilted past the rim (0.2, 0, 1): a rim piece's interior minimum.
  ExpectExact(o, Vector3d(0.5, -1, 1.0), Vector3d(0.3, 1, 1.6), "tilted past the rim");
  // Beside the post, parallel to its side: every point is 0.3 away; the first is returned.
  const SegmentClosest side = ClosestOnSegment(Vector3d(0.5, 0, 0.2), Vector3d(0.5, 0, 0.8), o);
  EXPECT_DOUBLE_EQ(side.distance, 0.3);
  EXPECT_EQ(side.s, 0.0);
  // Through the middle: the deepest point is on the axis, half-way up, at minus the radius.
  const SegmentClosest through = ClosestOnSegment(Vector3d(-1, 0, 0.5), Vector3d(1, 0, 0.5), o);
  EXPECT_NEAR(through.distance, -0.2, 1e-15);
  EXPECT_NEAR(through.s, 0.5, 1e-15);
  // Down the axis, from above: the deepest points tie at -0.2 along z in [0.2, 0.8].
  const SegmentClosest axis = ClosestOnSegment(Vector3d(0, 0, 2), Vector3d(0, 0, -1), o);
  EXPECT_NEAR(axis.distance, -0.2, 1e-15);
  // A point above the top.
  EXPECT_NEAR(ClosestOnSegment(Vector3d(0.1, 0, 1.3), Vector3d(0.1, 0, 1.3), o).distance, 0.3,
              1e-15);
}

}  // namespace
}  // namespace mm::control
