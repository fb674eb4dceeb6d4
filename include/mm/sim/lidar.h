// The simulated planar lidar: the Hokuyo UST-10LX at the front of the Ridgeback (docs/sources.md
// §2, §3). One mj_ray per beam from a MuJoCo site, in the site's x-y plane, at the sensor's scan
// rate, with seeded Gaussian range noise. Turn a scan into obstacles with
// mm/control/obstacle_extraction.h (ToScanView below bridges the two).
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "mm/control/fields.h"
#include "mm/control/obstacle_extraction.h"
#include "mm/control/se3.h"
#include "mm/sim/config.h"

namespace mm::sim {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;  ///< rad per degree

/// Defaults: the UST-10LX datasheet (docs/sources.md §3, mmc
/// docs/manuals/hokuyo/hokuyo-ust-10LX.pdf).
struct LidarConfig {
  double fov_rad = 270.0 * kDeg;  ///< (0, 2 pi]: 270 deg, centred on the site's +x
  /// (0, fov_rad]: beam spacing, 0.25 deg (1081 beams); fov_rad / resolution_rad <= 1e6 beams
  /// (the scan's arrays are allocated once, 24 MB at most).
  double resolution_rad = 0.25 * kDeg;
  double range_min_m = 0.06;  ///< >= 0: nearer surfaces give no return
  double range_max_m = 10.0;  ///< > range_min_m: farther surfaces give none
  /// Hz, in [kMinSensorRateHz, kMaxSensorRateHz] = [0.1, 1e4] (config.h): scan period 25 ms.
  /// Update scans at most once per call, so above the caller's rate (125 Hz) scans are skipped.
  double rate_hz = 40.0;
  double noise_std_m = 0.03;  ///< >= 0: repeatability sigma < 30 mm
  bool noise_enabled = true;
  std::uint64_t seed = 1;  ///< the noise stream; use the World's seed for a repeatable episode
  /// Geoms of this group are invisible to the lidar (-1: none). The robot's geoms are in group
  /// 2 (models/ur10_ridgeback.xml) and the laser sits inside the chassis box.
  int robot_geom_group = 2;
};

/// "" when range_max_m > range_min_m, else the error at range_max_m.
control::RuleError RangeBeyondMinimum(double range_max_m, double range_min_m);
/// "" when resolution_rad <= fov_rad and the scan has at most 1e6 beams (its arrays are
/// allocated once), else the error at resolution_rad.
control::RuleError BeamsFit(const LidarConfig& c);

/// The declaration (mm/control/fields.h) of the scan's keys a scenario sets too (its lidar
/// section holds them apart, in LidarSensorSettings): once, for either struct.
template <class A, class Scan>
void ScanFields(A& a, Scan& s) {
  using namespace control;
  a.Number("rate_hz", &s.rate_hz, {kPositive, "Hz", "scan rate", kSensorRate});
  a.Number("noise_std_m", &s.noise_std_m, {kNonNegative, "m", "range noise std dev"});
  a.Number("range_max_m", &s.range_max_m,
           {kPositive, "m", "farther surfaces give no return; > range_min_m = 0.06"});
}

/// The declaration (fields.h) of a lidar's settings; the seed takes any value.
template <class A>
void Fields(A& a, LidarConfig& c) {
  using namespace control;
  a.Number("fov_rad", &c.fov_rad,
           {Range{0.0, 360.0 * kDeg, true, false, false}, "rad", "field of view"});
  a.Number("resolution_rad", &c.resolution_rad, {kPositive, "rad", "beam spacing"});
  a.Number("range_min_m", &c.range_min_m, {kNonNegative, "m", "nearer surfaces give no return"});
  ScanFields(a, c);
  a.Bool("noise_enabled", &c.noise_enabled, "range noise on");
  a.Integer("robot_geom_group", &c.robot_geom_group,
            {-1, mjNGROUP - 1, "geoms of this group are invisible to the lidar (-1: none)"});
  a.Rule("range_max_m > range_min_m",
         [&] { return RangeBeyondMinimum(c.range_max_m, c.range_min_m); });
  a.Rule("resolution_rad <= fov_rad, at most 1e6 beams", [&] { return BeamsFit(c); });
}

/// Throws std::invalid_argument("LidarConfig.<field>: expected ..., found ...") unless the
/// config satisfies its declaration.
void ValidateLidarConfig(const LidarConfig& config);

/// Marks a beam without a return: nothing within [range_min, range_max] along it. +inf, as
/// sensor_msgs/LaserScan allows (REP 117), so `std::isfinite(r)` tells a return.
inline constexpr double kNoReturn = std::numeric_limits<double>::infinity();

/// One scan, in the layout of sensor_msgs/LaserScan.
///
/// Beam i points at angle_min + i * angle_increment in the sensor (site) frame: counter-
/// clockwise about the site's +z, from -fov/2 (-135 deg: right and behind) through 0 (beam 540
/// with the defaults, along the site's +x) to +fov/2 (+135 deg, left). Every beam is cast at
/// the same instant t (the real sensor sweeps in 18.75 ms; at the base's 0.5 m/s that skews a
/// scan by at most 9 mm, below the noise).
struct LidarScan {
  double t = std::numeric_limits<double>::quiet_NaN();  ///< s; NaN until the first scan
  long sequence = -1;  ///< scans taken since construction or Reset, minus one: -1 = none yet
  int num_beams = 0;
  double angle_min = 0.0;                   ///< rad, sensor frame
  double angle_increment = 0.0;             ///< rad, > 0
  double range_min = 0.0, range_max = 0.0;  ///< m, every finite range lies in [min, max]
  /// m, size num_beams (allocated once): range with noise, or kNoReturn.
  std::vector<double> ranges;
  /// (x, y, yaw) of the sensor in the world at time t (m, m, rad): the TRUE site pose. A
  /// controller that must not see ground truth rebuilds it from the measured base pose with
  /// control::SensorPoseFromBase.
  control::Vector3d sensor_pose_W = control::Vector3d::Zero();
};

/// A planar lidar on a MuJoCo site. Construction allocates; Update never does.
class Lidar {
 public:
  /// Only ids are read from `model` (it is not kept); `site_id` is the laser's site (e.g.
  /// World::lidar_site_id()). Throws std::invalid_argument naming the field for a bad config
  /// or a site id outside [0, nsite).
  Lidar(const mjModel* model, int site_id, const LidarConfig& config = {});

  /// Takes a new scan if one is due at time t and returns the latest. Scan k is due at
  /// k / rate_hz: it is taken at the first call with t >= k / rate_hz (so at 125 Hz ticks the
  /// scans are 24 or 32 ms apart, 25 ms on average) and stamped with that t; between scans
  /// the previous one is returned unchanged. Scans that fall between two calls are skipped,
  /// not made up. A t before the latest scan restarts the schedule (as after World::Reset).
  ///
  /// Uses the positions in `data` as they are (site_xpos/xmat, geom_xpos/xmat): call after
  /// mj_kinematics or mj_forward (World::Step and World::Reset leave them consistent with
  /// qpos). Never allocates, never throws.
  const LidarScan& Update(const mjModel* model, const mjData* data, double t);

  /// Forgets the scan, reseeds the noise stream from config.seed, and makes the next Update
  /// take a scan: an episode after Reset repeats exactly.
  void Reset();

  const LidarScan& scan() const { return scan_; }
  const LidarConfig& config() const { return config_; }
  int site_id() const { return site_id_; }
  int num_beams() const { return scan_.num_beams; }
  double period() const { return 1.0 / config_.rate_hz; }
  /// Total rays cast since construction (for benchmarks).
  long rays_cast() const { return rays_cast_; }

 private:
  void Capture(const mjModel* m, const mjData* d, double t);
  // The beam's range (or -1) from its first hit (x, geom) as mj_ray gives it from `origin`,
  // continued past hits on the robot's own tree.
  double CastBeam(const mjModel* m, const mjData* d, const mjtNum origin[3], const mjtNum dir[3],
                  mjtNum x, int geom) const;

  LidarConfig config_;
  int site_id_ = -1;
  int site_body_ = -1;   // the laser's own body: mj_ray skips it
  int robot_root_ = -1;  // root body of the robot's tree: hits on it are cast through
  mjtByte geom_group_[mjNGROUP] = {};
  std::vector<double> cos_, sin_;  // per beam, in the sensor frame
  std::vector<mjtNum> dirs_;       // 3 per beam, in the world, this scan
  std::vector<mjtNum> first_x_;    // per beam: mj_ray's first hit distance, or -1
  std::vector<int> first_geom_;    // and its geom, or -1
  long next_scan_ = 0;             // index k of the next due scan, at k / rate_hz
  long rays_cast_ = 0;
  LidarScan scan_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

/// The scan as the controller library's plain view (no copy; valid while `scan` lives).
inline control::ScanView ToScanView(const LidarScan& scan) {
  control::ScanView v;
  v.ranges = scan.ranges.data();
  v.num_beams = scan.num_beams;
  v.angle_min = scan.angle_min;
  v.angle_increment = scan.angle_increment;
  v.range_min = scan.range_min;
  v.range_max = scan.range_max;
  v.sensor_pose_W = scan.sensor_pose_W;
  return v;
}

}  // namespace mm::sim
