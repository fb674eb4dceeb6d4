#include "mm/control/obstacle_extraction.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "common/allocation_counter.h"

namespace mm::control {
namespace {

using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = M_PI / 180.0;

// ---- synthetic scans: exact ray casting against circles and segments, in the world -------

struct Circle {
  Vector2d c_W;
  double r;
};
struct Segment {
  Vector2d a_W, b_W;
};

// A UST-10LX-like scan (1081 beams over 270 deg unless told otherwise) from a sensor at
// pose_W, filled analytically. Noise: Gaussian on every return, seeded.
struct SyntheticScan {
  std::vector<double> ranges;
  ScanView view;

  SyntheticScan(const Vector3d& pose_W, const std::vector<Circle>& circles,
                const std::vector<Segment>& segments = {}, double noise_std = 0.0,
                std::uint64_t seed = 1, int num_beams = 1081, double angle_min = -135.0 * kDeg,
                double increment = 0.25 * kDeg) {
    ranges.assign(num_beams, kInf);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    const Vector2d o = pose_W.head<2>();
    for (int i = 0; i < num_beams; ++i) {
      const double a = pose_W[2] + angle_min + i * increment;
      const Vector2d u(std::cos(a), std::sin(a));
      double best = kInf;
      for (const Circle& c : circles) {  // |o + t u - c|^2 = r^2, nearest t > 0
        const Vector2d w = o - c.c_W;
        const double b = w.dot(u), disc = b * b - (w.squaredNorm() - c.r * c.r);
        if (disc < 0.0) continue;
        const double t = -b - std::sqrt(disc);
        if (t > 0.0) best = std::min(best, t);
      }
      for (const Segment& s : segments) {  // o + t u = a + v (b - a), 0 <= v <= 1
        const Vector2d e = s.b_W - s.a_W, w = s.a_W - o;
        const double den = u.x() * e.y() - u.y() * e.x();
        if (std::abs(den) < 1e-12) continue;
        const double t = (w.x() * e.y() - w.y() * e.x()) / den;
        const double v = (w.x() * u.y() - w.y() * u.x()) / den;
        if (t > 0.0 && v >= 0.0 && v <= 1.0) best = std::min(best, t);
      }
      if (std::isfinite(best) && best <= 10.0) ranges[i] = best + noise_std * normal(rng);
    }
    view.ranges = ranges.data();
    view.num_beams = num_beams;
    view.angle_min = angle_min;
    view.angle_increment = increment;
    view.range_min = 0.06;
    view.range_max = 10.0;
    view.sensor_pose_W = pose_W;
  }
};

ObstacleExtractionConfig Buckets() {
  ObstacleExtractionConfig c;
  c.method = ExtractionMethod::kBuckets;
  return c;
}

std::vector<CircleObstacle> ExtractAll(const ObstacleExtractor& x, const ScanView& scan,
                                       ExtractionInfo* info = nullptr, int capacity = 64) {
  std::vector<CircleObstacle> out(capacity);
  out.resize(x.Extract(scan, out.data(), capacity, info));
  return out;
}

// ---- empty, invalid, range --------------------------------------------------------------

TEST(ObstacleExtraction, EmptyScanGivesNothing) {
  SyntheticScan scan(Vector3d(1.0, 2.0, 0.3), {});
  for (const auto& config : {ObstacleExtractionConfig(), Buckets()}) {
    ExtractionInfo info;
    EXPECT_TRUE(ExtractAll(ObstacleExtractor(config), scan.view, &info).empty());
    EXPECT_TRUE(info.scan_ok);
    EXPECT_EQ(info.num_returns, 0);
  }
}

TEST(ObstacleExtraction, BadScanGivesNothingAndSaysSo) {
  ObstacleExtractor x;
  ScanView v;  // no ranges
  ExtractionInfo info;
  CircleObstacle out[4];
  EXPECT_EQ(x.Extract(v, out, 4, &info), 0);
  EXPECT_FALSE(info.scan_ok);
  SyntheticScan scan(Vector3d::Zero(), {{Vector2d(1.5, 0.0), 0.1}});
  scan.view.angle_increment = 0.0;
  EXPECT_EQ(x.Extract(scan.view, out, 4, &info), 0);
  EXPECT_FALSE(info.scan_ok);
  scan.view.angle_increment = 0.25 * kDeg;
  EXPECT_EQ(x.Extract(scan.view, nullptr, 4, &info), 0);  // no storage: nothing written
  EXPECT_TRUE(info.scan_ok);
  EXPECT_EQ(info.num_candidates, 1);
  EXPECT_EQ(info.num_dropped, 1);
}

TEST(ObstacleExtraction, ReturnsOutsideTheRangeLimitsAreIgnored) {
  // A cylinder 1.5 m ahead, but every range is marked beyond range_max (or below range_min).
  SyntheticScan scan(Vector3d::Zero(), {{Vector2d(1.5, 0.0), 0.1}});
  for (double scale : {0.0, 1.0}) {
    for (const auto& config : {ObstacleExtractionConfig(), Buckets()}) {
      SyntheticScan s = scan;
      s.view.ranges = s.ranges.data();
      for (double& r : s.ranges) {
        if (std::isfinite(r)) r = scale > 0 ? 10.5 : 0.03;  // beyond 10 m / nearer than 0.06
      }
      ExtractionInfo info;
      EXPECT_TRUE(ExtractAll(ObstacleExtractor(config), s.view, &info).empty());
      EXPECT_EQ(info.num_returns, 0);
    }
  }
  // NaN and -inf are no returns too.
  SyntheticScan s = scan;
  s.view.ranges = s.ranges.data();
  int k = 0;
  for (double& r : s.ranges) {
    if (std::isfinite(r)) r = (k++ % 2) ? std::nan("") : -kInf;
  }
  EXPECT_TRUE(ExtractAll(ObstacleExtractor(), s.view).empty());
}

TEST(ObstacleExtraction, ObstaclesBeyondMaxDistanceFromTheBaseAreIgnored) {
  // Distances count from the base centre, 0.3932 m behind the laser. A cylinder of radius 0.1
  // whose near surface is 1.95 m from the base centre is kept, one at 2.05 m is not.
  for (const double surface : {1.95, 2.05}) {
    const double x_S = surface - kFrontLaserX_B + 0.1;  // centre, sensor frame
    SyntheticScan scan(Vector3d::Zero(), {{Vector2d(x_S, 0.0), 0.1}});
    const auto clusters = ExtractAll(ObstacleExtractor(), scan.view);
    EXPECT_EQ(clusters.size(), surface < 2.0 ? 1u : 0u) << surface;
    // The buckets test the return point: at 1.95 m it is kept, at 2.05 m not.
    const auto buckets = ExtractAll(ObstacleExtractor(Buckets()), scan.view);
    EXPECT_EQ(buckets.empty(), surface > 2.0) << surface;
  }
}

// ---- one cylinder -----------------------------------------------------------------------

// Tolerances for a noise-free scan. The fit's only error is the beam quantisation: each edge
// beam lies up to one step (0.25 deg) inside the true silhouette edge, so the half-angle alpha
// is known to +-half a step, i.e. R = d sin(alpha) to +-d * 0.00218 = 4.4 mm at d = 2 m, and
// the centre distance (fitted with that alpha) to about the same. 6 mm covers it.
constexpr double kExactTol = 0.006;

TEST(ObstacleExtraction, OneCylinderIsOneObstacleAtItsCentreAndRadius) {
  ObstacleExtractionConfig config;
  config.clusters.max_distance_m = 5.0;  // so that 2 m ahead of the laser is in
  ObstacleExtractor x(config);
  double worst_c = 0.0, worst_r = 0.0;
  for (double range : {0.6, 1.0, 1.5, 2.0}) {
    for (double bearing_deg : {-120.0, -60.0, -7.0, 0.0, 13.0, 45.0, 89.0, 120.0}) {
      const double b = bearing_deg * kDeg;
      const Vector2d c(range * std::cos(b), range * std::sin(b));
      SyntheticScan scan(Vector3d::Zero(), {{c, 0.1}});
      const auto obs = ExtractAll(x, scan.view);
      ASSERT_EQ(obs.size(), 1u) << range << " m at " << bearing_deg << " deg";
      worst_c = std::max(worst_c, (obs[0].p_W - c).norm());
      worst_r = std::max(worst_r, std::abs(obs[0].r - 0.1));
    }
  }
  EXPECT_LT(worst_c, kExactTol);
  EXPECT_LT(worst_r, kExactTol);
  std::printf("noise-free cylinder r 0.1 m, 0.6-2 m: worst centre error %.2f mm, radius %.2f mm\n",
              1e3 * worst_c, 1e3 * worst_r);
}

TEST(ObstacleExtraction, LargerCylindersAndTheBarrelAreFittedToo) {
  ObstacleExtractor x;
  for (double r : {0.05, 0.2, 0.28}) {
    const Vector2d c(1.4, -0.3);
    SyntheticScan scan(Vector3d::Zero(), {{c, r}});
    const auto obs = ExtractAll(x, scan.view);
    ASSERT_EQ(obs.size(), 1u) << r;
    EXPECT_LT((obs[0].p_W - c).norm(), kExactTol) << r;
    EXPECT_NEAR(obs[0].r, r, kExactTol) << r;
  }
}

TEST(ObstacleExtraction, NoisyCylinderStaysOneObstacleNearItsCentre) {
  // The UST-10LX's sigma 0.03 m. The radius comes from the angular width (noise-free); the
  // distance from ~30 ranges, so its noise is about 0.03 / sqrt(30) = 5.5 mm (and sin(alpha) =
  // 0.066 passes 7 % of that to the radius). Over 300 seeded scans: always one obstacle, mean
  // centre error within 1 cm (the quantisation bias plus 0.3 mm of averaged noise), RMS within
  // 1.5 cm, mean radius within 5 mm.
  ObstacleExtractor x;
  const Vector2d c(1.5, 0.2);
  double sum_c = 0.0, sum_c2 = 0.0, sum_r = 0.0;
  const int n = 300;
  for (int k = 0; k < n; ++k) {
    SyntheticScan scan(Vector3d::Zero(), {{c, 0.1}}, {}, 0.03, 1000 + k);
    const auto obs = ExtractAll(x, scan.view);
    ASSERT_EQ(obs.size(), 1u) << "seed " << 1000 + k;
    const double e = (obs[0].p_W - c).norm();
    sum_c += e;
    sum_c2 += e * e;
    sum_r += obs[0].r;
  }
  const double mean_c = sum_c / n, rms_c = std::sqrt(sum_c2 / n), mean_r = sum_r / n;
  EXPECT_LT(mean_c, 0.01);
  EXPECT_LT(rms_c, 0.015);
  EXPECT_NEAR(mean_r, 0.1, 0.005);
  std::printf(
      "noisy cylinder (sigma 0.03 m) at 1.51 m: centre error mean %.1f mm, RMS %.1f mm; "
      "mean radius %.4f m\n",
      1e3 * mean_c, 1e3 * rms_c, mean_r);
}

TEST(ObstacleExtraction, AuthorsBucketsPutASmallCircleOnTheSurface) {
  // What the default improves on: the buckets' obstacle is the nearest return, ON the surface
  // (0.1 m from the true centre), with radius 0.05; a cylinder across a bucket boundary even
  // gives two (beam 540, straight ahead, is the first beam of bucket 5 of 10).
  const Vector2d c(1.5, 0.0);
  SyntheticScan scan(Vector3d::Zero(), {{c, 0.1}});
  const auto obs = ExtractAll(ObstacleExtractor(Buckets()), scan.view);
  ASSERT_EQ(obs.size(), 2u);
  for (const auto& o : obs) {
    EXPECT_NEAR((o.p_W - c).norm(), 0.1, 1e-9);
    EXPECT_EQ(o.r, 0.05);
  }
}

// ---- two close obstacles ----------------------------------------------------------------

TEST(ObstacleExtraction, TwoCylindersAFootApartAreTwoObstacles) {
  // 0.3 m apart centre to centre (0.1 m of free space between them) at 1.5 m, side by side,
  // then staggered in depth; noise-free and noisy.
  ObstacleExtractor x;
  const std::vector<std::pair<Vector2d, Vector2d>> layouts = {
      {Vector2d(1.5, -0.15), Vector2d(1.5, 0.15)},
      // Staggered, 0.3 m apart: the far one just clear of the near one's shadow (three beams,
      // 0.25 to 0.75 deg, pass between them).
      {Vector2d(1.4, -0.1), Vector2d(1.6, 0.124)},
  };
  for (const auto& [a, b] : layouts) {
    for (double noise : {0.0, 0.03}) {
      for (int seed = 1; seed <= (noise > 0 ? 50 : 1); ++seed) {
        SyntheticScan scan(Vector3d::Zero(), {{a, 0.1}, {b, 0.1}}, {}, noise, seed);
        const auto obs = ExtractAll(x, scan.view);
        ASSERT_EQ(obs.size(), 2u) << a.transpose() << " / " << b.transpose() << " noise " << noise
                                  << " seed " << seed;
        // In beam order (counter-clockwise): a (right) first. Tolerances: the noise-free one
        // of OneCylinder..., and 4 cm with noise (several sigma of the fitted distance).
        const double tol = noise > 0 ? 0.04 : kExactTol;
        EXPECT_LT((obs[0].p_W - a).norm(), tol);
        EXPECT_LT((obs[1].p_W - b).norm(), tol);
      }
    }
  }
}

// ---- walls ------------------------------------------------------------------------------

TEST(ObstacleExtraction, WallIsCoveredBySeveralCircles) {
  // A 3 m wall 1 m ahead, across the view. Every return lies inside some circle, every circle
  // is centred within its radius of the wall (it touches the wall) and none bulges more than
  // chunk_length / 2 + a few mm in front of it.
  const ObstacleExtractor x;
  const Segment wall{Vector2d(1.0, -1.5), Vector2d(1.0, 1.5)};
  SyntheticScan scan(Vector3d::Zero(), {}, {wall});
  const auto obs = ExtractAll(x, scan.view);
  // Returns within 2 m of the base centre: y in +-sqrt(2^2 - 1.3932^2) = +-1.43 m.
  EXPECT_GE(obs.size(), 12u);
  EXPECT_LE(obs.size(), 20u);
  const double half_chunk = 0.5 * x.config().clusters.chunk_length_m;
  for (const auto& o : obs) {
    EXPECT_LE(std::abs(o.p_W.x() - 1.0), o.r + 1e-9);
    EXPECT_LE(1.0 - (o.p_W.x() - o.r), half_chunk + 0.005);  // bulge in front of the wall
  }
  int covered = 0, counted = 0;
  for (int i = 0; i < scan.view.num_beams; ++i) {
    if (!std::isfinite(scan.ranges[i])) continue;
    const double a = scan.view.angle_min + i * scan.view.angle_increment;
    const Vector2d p = scan.ranges[i] * Vector2d(std::cos(a), std::sin(a));
    if ((p - Vector2d(-kFrontLaserX_B, 0.0)).norm() > 1.9) continue;  // well inside the gate
    ++counted;
    for (const auto& o : obs) {
      if ((p - o.p_W).norm() <= o.r + 1e-9) {
        ++covered;
        break;
      }
    }
  }
  EXPECT_GT(counted, 300);
  EXPECT_EQ(covered, counted);
}

// ---- the authors' buckets, by hand ------------------------------------------------------

// 25 beams from -135 deg in steps of 11.25 deg: beam 4 is at -90 deg, beam 20 at +90 deg, so
// the window holds beams 4 .. 20 (n = 17). With 4 buckets: floor(b 17 / 4) = 0, 4, 8, 12, 17,
// so buckets 4-7, 8-11, 12-15, 16-20.
struct HandScan {
  std::vector<double> ranges = std::vector<double>(25, kInf);
  ScanView view;
  HandScan(const Vector3d& pose_W) {
    view.ranges = ranges.data();
    view.num_beams = 25;
    view.angle_min = -135.0 * kDeg;
    view.angle_increment = 11.25 * kDeg;
    view.range_min = 0.06;
    view.range_max = 10.0;
    view.sensor_pose_W = pose_W;
  }
  double angle(int i) const { return view.angle_min + i * view.angle_increment; }
  // The world point of beam i's return.
  Vector2d PointW(int i) const {
    const double a = view.sensor_pose_W[2] + angle(i);
    return view.sensor_pose_W.head<2>() + ranges[i] * Vector2d(std::cos(a), std::sin(a));
  }
};

TEST(BucketExtraction, ReproducesTheDefinitionByHand) {
  ObstacleExtractionConfig config = Buckets();
  config.buckets.num_buckets = 4;
  config.reference_S.setZero();  // distances are the ranges: easy to check by hand
  HandScan s(Vector3d(0.5, -2.0, 2.0));
  s.ranges[3] = 0.5;   // outside the window (-101.25 deg): ignored
  s.ranges[21] = 0.3;  // outside the window (+101.25 deg): ignored
  s.ranges[5] = 1.0;   // bucket 0: 1.0 and 0.9 -> beam 6
  s.ranges[6] = 0.9;
  // bucket 1: no returns -> nothing
  s.ranges[12] = 2.5;  // bucket 2: nearest is 2.0, not strictly below max_distance -> nothing
  s.ranges[14] = 2.0;
  s.ranges[16] = 1.2;  // bucket 3: 1.2 twice -> the first (beam 16); 0.01 < range_min ignored
  s.ranges[18] = 0.01;
  s.ranges[19] = std::nan("");
  s.ranges[20] = 1.2;
  ExtractionInfo info;
  const auto obs = ExtractAll(ObstacleExtractor(config), s.view, &info);
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_LT((obs[0].p_W - s.PointW(6)).norm(), 1e-12);
  EXPECT_LT((obs[1].p_W - s.PointW(16)).norm(), 1e-12);
  EXPECT_EQ(obs[0].r, 0.05);
  EXPECT_EQ(obs[1].r, 0.05);
  EXPECT_EQ(info.num_returns, 6);  // beams 5, 6, 12, 14, 16, 20 (3 and 21 are outside)
  EXPECT_EQ(info.num_groups, 3);   // buckets 0, 2, 3 had a valid return
}

TEST(BucketExtraction, NearestMeansNearestToTheBaseCentre) {
  // Default reference: the base centre, 0.3932 m behind the laser. In bucket 16-20, beam 16
  // (+45 deg) at 0.9 m is nearer the LASER than beam 20 (+90 deg) at 1.0 m, but beam 20 is
  // nearer the BASE: |(0.636, 0.636) + (0.3932, 0)| = 1.21 m against |(0, 1) + (0.3932, 0)| =
  // 1.075 m. The authors' code measures from the base, so beam 20 wins.
  ObstacleExtractionConfig config = Buckets();
  config.buckets.num_buckets = 4;
  HandScan s(Vector3d(-1.0, 3.0, -0.4));
  s.ranges[16] = 0.9;
  s.ranges[20] = 1.0;
  const auto obs = ExtractAll(ObstacleExtractor(config), s.view);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_LT((obs[0].p_W - s.PointW(20)).norm(), 1e-12);
}

TEST(BucketExtraction, DefaultWindowIsTheFront721BeamsInTenBuckets) {
  // A ring 1 m around the laser: every beam returns. The buckets see 721 (beams 180 .. 900),
  // one obstacle per bucket, each within the 2 m gate.
  SyntheticScan scan(Vector3d::Zero(), {});
  for (double& r : scan.ranges) r = 1.0;
  ExtractionInfo info;
  const auto obs = ExtractAll(ObstacleExtractor(Buckets()), scan.view, &info);
  EXPECT_EQ(info.num_returns, 721);
  EXPECT_EQ(obs.size(), 10u);
  // The clusters use the whole scan.
  ExtractAll(ObstacleExtractor(), scan.view, &info);
  EXPECT_EQ(info.num_returns, 1081);
}

// ---- frames -----------------------------------------------------------------------------

TEST(ObstacleExtraction, WorldFrameWithAYawedTranslatedSensor) {
  // The same cylinder seen from sensors anywhere, at any yaw: the obstacle is at its world
  // centre for both methods (the buckets' on its surface).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-5.0, 5.0), yaw(-M_PI, M_PI), bearing(-2.0, 2.0);
  for (int k = 0; k < 50; ++k) {
    const Vector3d pose(pos(rng), pos(rng), yaw(rng));
    const double b = pose[2] + bearing(rng);
    const Vector2d c = pose.head<2>() + 1.2 * Vector2d(std::cos(b), std::sin(b));
    SyntheticScan scan(pose, {{c, 0.1}});
    const auto obs = ExtractAll(ObstacleExtractor(), scan.view);
    ASSERT_EQ(obs.size(), 1u);
    EXPECT_LT((obs[0].p_W - c).norm(), kExactTol);
    for (const auto& o : ExtractAll(ObstacleExtractor(Buckets()), scan.view)) {
      EXPECT_NEAR((o.p_W - c).norm(), 0.1, 1e-9);
    }
  }
}

TEST(ObstacleExtraction, SensorPoseFromTheBasePose) {
  const Vector3d q_b(1.0, -2.0, M_PI / 2);
  const Vector3d p = SensorPoseFromBase(q_b);
  EXPECT_NEAR(p[0], 1.0, 1e-12);
  EXPECT_NEAR(p[1], -2.0 + kFrontLaserX_B, 1e-12);
  EXPECT_NEAR(p[2], M_PI / 2, 1e-12);
  const Vector3d p2 = SensorPoseFromBase(Vector3d(0, 0, 0.3), Vector2d(1.0, 1.0), 0.1);
  EXPECT_NEAR(p2[0], std::cos(0.3) - std::sin(0.3), 1e-12);
  EXPECT_NEAR(p2[1], std::sin(0.3) + std::cos(0.3), 1e-12);
  EXPECT_NEAR(p2[2], 0.4, 1e-12);
}

// ---- capacity, allocation, errors -------------------------------------------------------

TEST(ObstacleExtraction, WhenOutOfRoomTheNearestAreKept) {
  // Five posts at 0.8 .. 1.6 m from the base: with room for two, the two nearest.
  std::vector<Circle> posts;
  for (int k = 0; k < 5; ++k) {
    const double b = (-60.0 + 30.0 * k) * kDeg, d = 1.6 - 0.2 * ((k + 2) % 5);
    posts.push_back({Vector2d(-kFrontLaserX_B, 0.0) + d * Vector2d(std::cos(b), std::sin(b)), 0.1});
  }
  SyntheticScan scan(Vector3d::Zero(), posts);
  ExtractionInfo info;
  const auto obs = ExtractAll(ObstacleExtractor(), scan.view, &info, 2);
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_EQ(info.num_candidates, 5);
  EXPECT_EQ(info.num_dropped, 3);
  std::vector<double> d;
  for (const auto& o : obs) d.push_back((o.p_W - Vector2d(-kFrontLaserX_B, 0.0)).norm());
  std::sort(d.begin(), d.end());
  EXPECT_NEAR(d[0], 0.8, 0.01);
  EXPECT_NEAR(d[1], 1.0, 0.01);
}

TEST(ObstacleExtraction, ExtractDoesNotAllocate) {
  SyntheticScan scan(Vector3d(0.3, 0.1, 0.2),
                     {{Vector2d(1.5, 0.2), 0.1}, {Vector2d(1.0, -1.0), 0.2}},
                     {{Vector2d(2.0, -3.0), Vector2d(2.0, 3.0)}}, 0.03);
  const ObstacleExtractor clusters, buckets(Buckets());
  CircleObstacle out[32];
  ExtractionInfo info;
  const long before = mm::test::AllocationCount();
  const int n1 = clusters.Extract(scan.view, out, 32, &info);
  const int n2 = buckets.Extract(scan.view, out, 32, &info);
  EXPECT_EQ(mm::test::AllocationCount() - before, 0);
  EXPECT_GT(n1, 2);
  EXPECT_GT(n2, 2);
}

TEST(ObstacleExtractionConfig, BadFieldsAreNamed) {
  auto message = [](auto edit) {
    ObstacleExtractionConfig c;
    edit(c);
    try {
      ObstacleExtractor x(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message([](auto& c) { c.clusters.gap_m = -1.0; }),
              HasSubstr("ObstacleExtractionConfig.clusters.gap_m: expected a finite number > 0 (m), "
                        "found -1"));
  EXPECT_THAT(message([](auto& c) { c.buckets.num_buckets = 0; }),
              HasSubstr("buckets.num_buckets: expected an integer in [1, 1081], found 0"));
  EXPECT_THAT(message([](auto& c) {
                c.clusters.angle_min_rad = 1.0;
                c.clusters.angle_max_rad = 0.0;
              }),
              HasSubstr("clusters.angle_min_rad: expected angle_min_rad < angle_max_rad = 0, found 1"));
  EXPECT_THAT(message([](auto& c) { c.clusters.gap_incidence_rad = 2.0; }),
              HasSubstr("clusters.gap_incidence_rad: expected a finite number in (0, 1.57"));
  EXPECT_THAT(message([](auto& c) { c.buckets.max_distance_m = 0.0; }),
              HasSubstr("buckets.max_distance_m: expected a finite number > 0 (m), found 0"));
  EXPECT_EQ(message([](auto&) {}), "no error");
}

}  // namespace
}  // namespace mm::control
