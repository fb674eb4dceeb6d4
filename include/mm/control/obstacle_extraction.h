// From a planar laser scan to the circular obstacles of the velocity dampers (8) (Section
// III-C). No MuJoCo here: the scan comes as a plain view, from the simulator (mm/sim/lidar.h,
// ToScanView) or from a real sensor_msgs/LaserScan.
//
// Two methods:
// - kBuckets, the authors' (mm_diff_ik mm_lidar/extract.py + publish_obstacles.py, docs/sources.md
// §3):
//   the front 180 deg split into 10 buckets of consecutive beams; the return of each bucket
//   nearest the base centre, if nearer than 2.0 m, becomes an obstacle of radius 0.05 m at the
//   return point. A cylinder gives a 0.05 m circle ON its surface (the controller sees it
//   about its true radius farther away than it is), and one that straddles a bucket boundary
//   gives two.
// - kClusters (default): consecutive returns are grouped into clusters where neighbouring
//   points are closer than an adaptive gap; a cluster no larger than an object becomes ONE
//   circle fitted to its silhouette (its angular width gives the radius, its ranges the
//   distance), so a cylinder is seen near its true centre and radius; a larger cluster (a wall)
//   is cut into short chunks, each covered by a circle enclosing its points.
//
// Extract() never allocates and never throws; construction validates and throws
// std::invalid_argument naming the field.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mm/control/limits.h"
#include "mm/control/se3.h"

namespace mm::control {

/// The front laser's position in the base frame: 0.3932 m ahead of the chassis centre, on the
/// centre line, no yaw (docs/sources.md §2, the Ridgeback's hokuyo_ust-10lx_mount). Its height does
/// not matter here. (A constexpr scalar, not a global Eigen vector: no static-initialisation
/// order.)
inline constexpr double kFrontLaserX_B = 0.3932;  ///< m

/// A planar scan in the layout of sensor_msgs/LaserScan, not owned.
struct ScanView {
  const double* ranges = nullptr;  ///< m, num_beams values; a non-finite value is no return
  int num_beams = 0;
  /// rad: beam i points at angle_min + i * angle_increment in the sensor frame (x ahead, z up)
  double angle_min = 0.0;
  double angle_increment = 0.0;  ///< rad, != 0
  double range_min = 0.0;        ///< m: returns outside [range_min, range_max] are ignored
  double range_max = std::numeric_limits<double>::infinity();
  Vector3d sensor_pose_W = Vector3d::Zero();  ///< (x, y, yaw) of the sensor in the world
};

/// (x, y, yaw) in the world of a sensor at p_BS with yaw yaw_BS in the base frame, for a base
/// at q_b = (x_b, y_b, theta_b) (m, m, rad, world). As the authors' publish_obstacles.py does,
/// from the measured base pose.
Vector3d SensorPoseFromBase(const Vector3d& q_b,
                            const Vector2d& p_BS = Vector2d(kFrontLaserX_B, 0.0),
                            double yaw_BS = 0.0);

enum class ExtractionMethod {
  kBuckets,   ///< the authors' nearest return per angular bucket
  kClusters,  ///< clusters fitted with circles (default)
};

/// The authors' method; defaults are theirs (extract.py: N_BUCKETS, MAX_DIST, MIN_ANGLE,
/// MAX_ANGLE; publish_obstacles.py: RADIUS).
///
/// Definition, exactly: the window is the beams whose angle lies in [angle_min_rad,
/// angle_max_rad] (1e-9 rad tolerance), n consecutive beams i0 .. i0 + n - 1. Bucket b (0 ..
/// num_buckets - 1) holds beams i0 + floor(b n / N) .. i0 + floor((b + 1) n / N) - 1. A
/// return is valid if finite and in [range_min, range_max]. In each bucket the valid return
/// p_S = r (cos a, sin a) with the least |p_S - reference_S| (the first on ties) gives an
/// obstacle at p_S (in the world) of radius obstacle_radius_m if that distance is strictly less
/// than max_distance_m. Obstacles come out in bucket order (beam order: from the right,
/// counter-clockwise).
///
/// The authors reshape the window into (10, -1), which needs n divisible by 10: on the real
/// sensor's float32 LaserScan angles their exact test keeps 720 beams (181 .. 900; float32
/// rounding puts beam 180 a hair below -pi/2), here exact angles keep 721 (180 .. 900). The
/// floor split above equals their reshape whenever n is divisible.
struct BucketExtractionConfig {
  double angle_min_rad = -1.5707963267948966;  ///< < angle_max_rad
  double angle_max_rad = 1.5707963267948966;
  int num_buckets = 10;             ///< >= 1
  double max_distance_m = 2.0;      ///< > 0, from ObstacleExtractionConfig::reference_S
  double obstacle_radius_m = 0.05;  ///< >= 0
};

/// The cluster method. Choices, for the UST-10LX (0.25 deg, sigma 0.03 m) and the paper's
/// dampers (d_i = 1 m, r_b = 0.5 m):
struct ClusterExtractionConfig {
  /// The whole scan by default, not the authors' 180 deg: an obstacle the base is passing
  /// lies beside the laser (bearing beyond +-90 deg) while it is still within d_i of the base
  /// circle, and the 180 deg arc would drop it exactly then.
  double angle_min_rad = -std::numeric_limits<double>::infinity();
  double angle_max_rad = std::numeric_limits<double>::infinity();
  /// > 0: obstacles whose nearest surface point (|c - reference| - r) is farther than this are
  /// not reported. The authors' 2.0 m: the damper acts from r_b + d_i = 1.5 m, so 0.5 m to spare.
  double max_distance_m = 2.0;
  /// > 0: neighbouring returns belong to one cluster if they are closer than
  /// gap_m + r dtheta / sin(gap_incidence_rad), r the nearer range. 0.2 m = 4.7 sigma of the
  /// difference of two noisy ranges (sqrt(2) 0.03 m): p ~ 3e-6 per pair, so noise splits a
  /// surface about once in 2000 scans even for a barrel at 0.7 m (190 beams; measured: 4 splits
  /// in 12 000 noisy scans of r 0.1 / 0.28 m cylinders at 0.7 - 5 m, against 1 - 4 % with
  /// 0.15 m). Objects stay apart when a beam passes between them (it returns from farther or
  /// not at all) or when they are more than ~0.2 m apart in depth; nearer in depth and
  /// overlapping in bearing, they merge into one circle.
  double gap_m = 0.2;
  /// (0, pi/2): the second term admits the spacing of consecutive points on a surface seen at
  /// up to 90 deg - 10 deg = 80 deg incidence (0.05 m at 2 m range, 0.25 m at 10 m).
  double gap_incidence_rad = 0.17453292519943295;
  /// > 0: a cluster whose points span at most this (m) is one object, fitted with one circle of
  /// radius <= max_object_size_m / 2. 0.6 m takes the barrel (r 0.28 m) and the slalom posts;
  /// anything larger is treated as a wall.
  double max_object_size_m = 0.6;
  /// > 0: a larger cluster is cut into chunks whose points lie within this of the chunk's first
  /// point, each covered by the circle about the chunk's end-point midpoint that encloses its
  /// points. The circles bulge up to chunk_length_m / 2 = 0.1 m in front of a wall (on the safe
  /// side, like d_s = 0.1 m) and a 2 m stretch of wall costs about 10 circles.
  double chunk_length_m = 0.2;
  /// >= 0: no circle is smaller (a one-beam return is an obstacle of this radius). The
  /// authors' 0.05 m.
  double radius_min_m = 0.05;
};

struct ObstacleExtractionConfig {
  ExtractionMethod method = ExtractionMethod::kClusters;
  /// Distances (max_distance_m, which obstacles to keep when out of room) are measured from
  /// this point in the sensor frame (m): the base centre, (-kFrontLaserX_B, 0), as the
  /// authors' code measures from the base.
  Vector2d reference_S = Vector2d(-kFrontLaserX_B, 0.0);
  BucketExtractionConfig buckets;
  ClusterExtractionConfig clusters;
};

/// The scenario file's lidar.method names.
const std::vector<std::pair<std::string, ExtractionMethod>>& ExtractionChoices();

/// "" when min_rad < max_rad (the window is not empty), else the error at angle_min_rad.
RuleError WindowIncreases(double min_rad, double max_rad);

// The specs of the fields the scenario's lidar section holds too (lidar.max_distance_m, ...):
// declared once, here.
inline const NumberSpec kMaxDistanceSpec{kPositive, "m",
                                         "farther obstacles are not reported (both methods)"};
inline const NumberSpec kGapSpec{kPositive, "m", "clusters: gap that splits a cluster"};
inline const NumberSpec kMaxObjectSizeSpec{kPositive, "m",
                                           "clusters: larger clusters are not obstacles"};
/// At most one bucket per beam of the UST-10LX's 1081.
inline const IntSpec kNumBucketsSpec{1, 1081, "buckets: angular buckets"};
inline const NumberSpec kBucketRadiusSpec{kNonNegative, "m",
                                          "buckets: radius given to each return"};

/// The declarations (fields.h). The windows' angles take any value below the other (the
/// clusters' default is the whole scan, -inf to +inf): a rule checks them.
template <class A>
void Fields(A& a, BucketExtractionConfig& b) {
  a.Integer("num_buckets", &b.num_buckets, kNumBucketsSpec);
  a.Number("max_distance_m", &b.max_distance_m, kMaxDistanceSpec);
  a.Number("obstacle_radius_m", &b.obstacle_radius_m, kBucketRadiusSpec);
  a.Rule("angle_min_rad < angle_max_rad",
         [&] { return WindowIncreases(b.angle_min_rad, b.angle_max_rad); });
}

template <class A>
void Fields(A& a, ClusterExtractionConfig& c) {
  a.Number("max_distance_m", &c.max_distance_m, kMaxDistanceSpec);
  a.Number("gap_m", &c.gap_m, kGapSpec);
  a.Number("gap_incidence_rad", &c.gap_incidence_rad,
           {Range{0.0, 1.5707963267948966, true, true, false}, "rad", "steepest surface kept whole"});
  a.Number("max_object_size_m", &c.max_object_size_m, kMaxObjectSizeSpec);
  a.Number("chunk_length_m", &c.chunk_length_m, {kPositive, "m", "a wall's circles' spacing"});
  a.Number("radius_min_m", &c.radius_min_m, {kNonNegative, "m", "no circle is smaller"});
  a.Rule("angle_min_rad < angle_max_rad",
         [&] { return WindowIncreases(c.angle_min_rad, c.angle_max_rad); });
}

template <class A>
void Fields(A& a, ObstacleExtractionConfig& x) {
  a.Enum("method", &x.method, "an extraction method", ExtractionChoices(), "scan to circles");
  a.template Vector<2>("reference_S", &x.reference_S,
                       {kAny, "m", "distances are measured from it (sensor frame)"});
  a.Section("buckets", "the authors' method", [&](auto& b) { Fields(b, x.buckets); });
  a.Section("clusters", "clusters fitted with circles", [&](auto& c) { Fields(c, x.clusters); });
}

/// Throws std::invalid_argument naming the field ("ObstacleExtractionConfig.clusters.gap_m:
/// expected a finite number > 0 (m), found -1") unless the config satisfies its declaration.
void Validate(const ObstacleExtractionConfig& config);

/// What one Extract call saw.
struct ExtractionInfo {
  bool scan_ok = false;    ///< false: null ranges, no beams, or a zero/non-finite angle step
  int num_returns = 0;     ///< valid returns in the window
  int num_groups = 0;      ///< clusters (kClusters) or buckets with a valid return (kBuckets)
  int num_candidates = 0;  ///< obstacles within max_distance_m
  int num_dropped = 0;     ///< candidates left out for lack of room (the farthest ones)
};

class ObstacleExtractor {
 public:
  explicit ObstacleExtractor(const ObstacleExtractionConfig& config = {});  ///< validates
  static constexpr std::string_view name() { return "obstacle_extraction"; }
  const ObstacleExtractionConfig& config() const { return config_; }

  /// Writes up to `capacity` world-frame obstacles into out[0 ..) and returns how many. When
  /// more are found than fit, the nearest to the reference point are kept (the dampers need
  /// the nearest most; ObstacleDamper sorts them itself). Otherwise they come out in beam
  /// order. A bad scan gives 0 (info->scan_ok = false). No allocation.
  int Extract(const ScanView& scan, CircleObstacle* out, int capacity,
              ExtractionInfo* info = nullptr) const;

 private:
  ObstacleExtractionConfig config_;
};

}  // namespace mm::control
