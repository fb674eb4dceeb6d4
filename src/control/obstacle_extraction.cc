#include "mm/control/obstacle_extraction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "mm/control/planar.h"

namespace mm::control {
namespace {

// Window membership tolerates this much round-off in angle_min + i * angle_increment, so that
// a beam meant to lie exactly on a window edge (-pi/2 at beam 180) is kept.
constexpr double kAngleTolerance = 1e-9;
// The silhouette model below needs the object to subtend less than a half-plane; an object so
// near that it spans more than 120 deg is fitted as if it spanned 120 deg.
constexpr double kMaxHalfAngle = 1.0471975511965976;  // 60 deg

// Everything Extract needs while walking one scan: the scan, the window, the output.
class Pass {
 public:
  Pass(const ScanView& scan, const Vector2d& reference_S, CircleObstacle* out, int capacity)
      : scan_(scan),
        ref_S_(reference_S),
        R_WS_(scan.sensor_pose_W[2]),
        p_WS_(scan.sensor_pose_W.head<2>()),
        ref_W_(p_WS_ + R_WS_ * ref_S_),
        out_(out),
        capacity_(std::max(capacity, 0)) {}

  double Angle(int i) const { return scan_.angle_min + i * scan_.angle_increment; }
  double Range(int i) const { return scan_.ranges[i]; }
  bool Valid(int i) const {
    const double r = scan_.ranges[i];
    return std::isfinite(r) && r >= scan_.range_min && r <= scan_.range_max;
  }
  Vector2d Point(int i) const {
    const double a = Angle(i), r = scan_.ranges[i];
    return Vector2d(r * std::cos(a), r * std::sin(a));
  }
  double step() const { return std::abs(scan_.angle_increment); }
  const Vector2d& reference_S() const { return ref_S_; }

  // Offers a circle (sensor frame) whose distance from the reference has been checked by the
  // caller. Keeps the nearest `capacity` of all offered: when full, it replaces the farthest
  // stored one if the new one is nearer.
  void Emit(const Vector2d& c_S, double r, double distance_m) {
    ++candidates_;
    CircleObstacle o;
    o.p_W = p_WS_ + R_WS_ * c_S;
    o.r = r;
    if (count_ < capacity_) {
      out_[count_++] = o;
      return;
    }
    ++dropped_;
    int farthest = -1;
    double d_max = distance_m;
    for (int k = 0; k < count_; ++k) {
      const double d = (out_[k].p_W - ref_W_).norm() - out_[k].r;
      if (d > d_max) {
        d_max = d;
        farthest = k;
      }
    }
    if (farthest >= 0) out_[farthest] = o;
  }

  int count() const { return count_; }
  int candidates() const { return candidates_; }
  int dropped() const { return dropped_; }

 private:
  const ScanView& scan_;
  Vector2d ref_S_;
  PlanarRotation R_WS_;
  Vector2d p_WS_, ref_W_;
  CircleObstacle* out_;
  int capacity_;
  int count_ = 0, candidates_ = 0, dropped_ = 0;
};

bool InWindow(double a, double lo, double hi) {
  return a >= lo - kAngleTolerance && a <= hi + kAngleTolerance;
}

// ---- the authors' buckets ---------------------------------------------------------------

void ExtractBuckets(const BucketExtractionConfig& c, Pass& pass, int num_beams,
                    ExtractionInfo& info) {
  // The window is contiguous (angles are monotonic in i).
  int i0 = -1, n = 0;
  for (int i = 0; i < num_beams; ++i) {
    if (!InWindow(pass.Angle(i), c.angle_min_rad, c.angle_max_rad)) continue;
    if (i0 < 0) i0 = i;
    ++n;
    if (pass.Valid(i)) ++info.num_returns;
  }
  if (n == 0) return;
  const double d2_max = c.max_distance_m * c.max_distance_m;
  for (int b = 0; b < c.num_buckets; ++b) {
    const int lo = i0 + static_cast<int>(static_cast<long>(b) * n / c.num_buckets);
    const int hi = i0 + static_cast<int>(static_cast<long>(b + 1) * n / c.num_buckets);
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int i = lo; i < hi; ++i) {
      if (!pass.Valid(i)) continue;
      const double d2 = (pass.Point(i) - pass.reference_S()).squaredNorm();
      if (d2 < best_d2) {  // strict: the first of equals, like numpy's argmin
        best_d2 = d2;
        best = i;
      }
    }
    if (best < 0) continue;
    ++info.num_groups;
    if (best_d2 < d2_max) {
      pass.Emit(pass.Point(best), c.obstacle_radius_m, std::sqrt(best_d2) - c.obstacle_radius_m);
    }
  }
}

// ---- clusters ---------------------------------------------------------------------------

// One circle for a cluster no larger than an object (beams s .. e, all valid).
//
// Silhouette fit. A circle of radius R whose centre is at distance d on bearing phi_c is seen
// over the half-angle alpha = asin(R / d), and the beam at phi_c + delta meets it at range
// d g(delta), g = cos(delta) - sqrt(sin^2(alpha) - sin^2(delta)). The angular extent of the
// cluster does not depend on range noise: alpha = half the span from the first to the last beam
// plus half a beam (each edge beam lies on average half a step inside the true edge), phi_c
// its middle. Given alpha, the model is linear in d: least squares d = sum(r g) / sum(g^2)
// averages the range noise over all the cluster's beams. The circle's front, at d (1 -
// sin(alpha)), is kept where the data put it when R is clamped to [radius_min, size / 2], so a
// clamped circle still touches the measured surface.
void FitObject(const ClusterExtractionConfig& c, Pass& pass, int s, int e, Vector2d& c_S,
               double& radius) {
  const double phi_s = pass.Angle(s), phi_e = pass.Angle(e);
  const double phi_c = 0.5 * (phi_s + phi_e);
  const double alpha = std::min(0.5 * std::abs(phi_e - phi_s) + 0.5 * pass.step(), kMaxHalfAngle);
  const double sin_a = std::sin(alpha), sin2_a = sin_a * sin_a;
  double rg = 0.0, gg = 0.0;
  for (int i = s; i <= e; ++i) {
    const double delta = pass.Angle(i) - phi_c;
    const double sd = std::sin(delta);
    const double g = std::cos(delta) - std::sqrt(std::max(0.0, sin2_a - sd * sd));
    rg += g * pass.Range(i);
    gg += g * g;
  }
  const double d = rg / gg;  // g >= 1 - sin(60 deg) > 0, so gg > 0
  const double front = d * (1.0 - sin_a);
  const double r_max = std::max(c.radius_min_m, 0.5 * c.max_object_size_m);
  radius = std::clamp(d * sin_a, c.radius_min_m, r_max);
  c_S = (front + radius) * Vector2d(std::cos(phi_c), std::sin(phi_c));
}

void EmitIfNear(const ClusterExtractionConfig& c, Pass& pass, const Vector2d& c_S, double r) {
  const double distance_m = (c_S - pass.reference_S()).norm() - r;
  if (distance_m <= c.max_distance_m) pass.Emit(c_S, r, distance_m);
}

// Beams s .. e (valid, neighbours within the gap): one object, or chunks of a wall.
void FitCluster(const ClusterExtractionConfig& c, Pass& pass, int s, int e) {
  const Vector2d p_s = pass.Point(s), p_e = pass.Point(e);
  double extent = 0.0;
  for (int i = s; i <= e; ++i) {
    const Vector2d p = pass.Point(i);
    extent = std::max({extent, (p - p_s).norm(), (p - p_e).norm()});
  }
  if (extent <= c.max_object_size_m) {
    Vector2d c_S;
    double r = 0.0;
    FitObject(c, pass, s, e, c_S, r);
    EmitIfNear(c, pass, c_S, r);
    return;
  }
  // Chunks: each circle is centred between the chunk's end points and encloses all its points.
  int start = s;
  while (start <= e) {
    const Vector2d p0 = pass.Point(start);
    int end = start;
    while (end + 1 <= e && (pass.Point(end + 1) - p0).norm() <= c.chunk_length_m) ++end;
    const Vector2d centre = 0.5 * (p0 + pass.Point(end));
    double r = c.radius_min_m;
    for (int i = start; i <= end; ++i) r = std::max(r, (pass.Point(i) - centre).norm());
    EmitIfNear(c, pass, centre, r);
    start = end + 1;
  }
}

void ExtractClusters(const ClusterExtractionConfig& c, Pass& pass, int num_beams,
                     ExtractionInfo& info) {
  const double gap_slope = pass.step() / std::sin(c.gap_incidence_rad);
  int s = -1;  // first beam of the open cluster, -1: none open
  int prev = -1;
  Vector2d p_prev = Vector2d::Zero();
  double r_prev = 0.0;
  for (int i = 0; i < num_beams; ++i) {
    const bool keep = InWindow(pass.Angle(i), c.angle_min_rad, c.angle_max_rad) && pass.Valid(i);
    if (!keep) {  // a beam without a return passed between objects: it ends the cluster
      if (s >= 0) {
        FitCluster(c, pass, s, prev);
        ++info.num_groups;
        s = -1;
      }
      continue;
    }
    ++info.num_returns;
    const Vector2d p = pass.Point(i);
    const double r = pass.Range(i);
    if (s >= 0 && (p - p_prev).norm() > c.gap_m + std::min(r, r_prev) * gap_slope) {
      FitCluster(c, pass, s, prev);
      ++info.num_groups;
      s = -1;
    }
    if (s < 0) s = i;
    prev = i;
    p_prev = p;
    r_prev = r;
  }
  if (s >= 0) {
    FitCluster(c, pass, s, prev);
    ++info.num_groups;
  }
}

}  // namespace

Vector3d SensorPoseFromBase(const Vector3d& q_b, const Vector2d& p_BS, double yaw_BS) {
  const Vector2d p_WS = TransformPoint(q_b, p_BS);
  return Vector3d(p_WS.x(), p_WS.y(), q_b[2] + yaw_BS);
}

const std::vector<std::pair<std::string, ExtractionMethod>>& ExtractionChoices() {
  static const std::vector<std::pair<std::string, ExtractionMethod>> choices = {
      {"buckets", ExtractionMethod::kBuckets}, {"clusters", ExtractionMethod::kClusters}};
  return choices;
}

ObstacleExtractor::ObstacleExtractor(const ObstacleExtractionConfig& config) : config_(config) {
  Validate(config_);
}

int ObstacleExtractor::Extract(const ScanView& scan, CircleObstacle* out, int capacity,
                               ExtractionInfo* info) const {
  ExtractionInfo local;
  ExtractionInfo& i = info != nullptr ? *info : local;
  i = ExtractionInfo();
  i.scan_ok = scan.ranges != nullptr && scan.num_beams > 0 && std::isfinite(scan.angle_min) &&
              std::isfinite(scan.angle_increment) && scan.angle_increment != 0.0 &&
              scan.sensor_pose_W.allFinite();
  if (!i.scan_ok) return 0;
  Pass pass(scan, config_.reference_S, out, out != nullptr ? capacity : 0);
  if (config_.method == ExtractionMethod::kBuckets) {
    ExtractBuckets(config_.buckets, pass, scan.num_beams, i);
  } else {
    ExtractClusters(config_.clusters, pass, scan.num_beams, i);
  }
  i.num_candidates = pass.candidates();
  i.num_dropped = pass.dropped();
  return pass.count();
}

}  // namespace mm::control
