// A short-term memory of static obstacles for a single front laser, which cannot see what the
// base is passing, and which must ride through scans that are lost or wrong. Obstacles are
// kept in the world frame, so while no scan arrives they stay put relative to the base pose
// estimate (odometry through a motion-capture loss, watchdog.h). Fixed capacity; no allocation
// after construction.
//
// Two rules make it safe through lidar faults, each with a price:
// - Persistence: a return becomes an obstacle only once it is seen in confirm_scans successive
//   scans at the same place (within confirm_gate_m). A spurious return (a ghost) at a random
//   bearing and range almost never repeats there; but ghosts are dense near the sensor (a
//   uniform range over a fan puts them densest there), and with 8 ghosts per
//   scan 3 scans still let a few through in 4 s on scenarios/faults/lidar_ghosts.yaml, 4 none;
//   5 leaves a margin. The price: a real obstacle enters the memory confirm_scans - 1 scans
//   late (100 ms at 40 Hz: 50 mm of approach at 0.5 m/s, small beside the 1 m influence
//   distance at which the dampers start to act).
// - No forgetting up close: an obstacle whose edge lies within keep_within_m of the base
//   centre is kept even when a scan does not show it (an occluded sector, a blackout, an
//   extraction that missed it). The price: an obstacle that really left stays as a phantom
//   until the base moves away from where it was.
//
// Moving obstacles (tracking.enabled, off by default): the memory then keeps TRACKS. Each scan's
// circles are associated one-to-one with the tracks' predicted centres (gated nearest
// neighbour, the globally nearest pair first), each track runs a constant-velocity Kalman
// filter on its centre, writes its velocity into CircleObstacle::v_W (which the damper (8)
// subtracts), and a track out of view is predicted by its velocity. Nothing is merged: a
// fresh circle that overlaps a track but is not its match starts its own candidate, so two
// posts passing close stay two. Off by default because the paper's posts are static: there
// the filter could only add velocity noise to the dampers, and the paper's figures (and the
// tests that pin them) are reproduced byte for byte with it off.
#pragma once

#include <vector>

#include "mm/control/obstacle_extraction.h"

namespace mm::control {

/// The tracker of moving obstacles (the top of the file).
struct ObstacleTrackingConfig {
  bool enabled = false;  ///< off: the static memory above, v_W = 0 (the paper's posts)
  /// m: a fresh centre farther than this from a track's prediction is not that track. A post
  /// at 2 m/s moves 5 cm between scans at 40 Hz and a fit errs by ~1 cm; 0.25 m also rides
  /// through ~0.1 s of lost scans at 2 m/s, and stays below the 0.4 m between two posts of
  /// radius 0.1 m that nearly touch (the nearest pair is associated first in any case).
  double gate_m = 0.25;
  /// m: std dev of a fitted centre, the filter's measurement noise. ~1 cm: the fit's scatter
  /// for a 0.1 m post at 1-2 m under the UST-10LX's range noise (obstacle_extraction.h).
  double noise_m = 0.01;
  /// m/s^2: std dev of the obstacle's acceleration, the filter's process noise. 0.3: a cart
  /// changing pace, or a path's corner, is followed within ~0.5 s, while a still post's
  /// velocity estimate stays within 5 cm/s under 1 cm of fit noise (obstacle_memory_test.cc;
  /// 0.5 let it reach 6 cm/s).
  double accel_mps2 = 0.3;
  /// m/s: estimates are clamped to this speed; a new track starts at rest, its velocity std
  /// dev half this.
  /// 2 m/s: beyond a walking person, and beyond what a wrong association could make it.
  double max_speed_mps = 2.0;
  /// s: a track out of view is moved by its velocity for at most this long after it was last
  /// seen, then held (v_W = 0): a few cm/s of estimate noise over the 30 s memory would drift
  /// a post behind the base by a metre; 2 s carries a post across the blind sector.
  double predict_s = 2.0;
};

/// The declaration (fields.h): the scenario's lidar.track_* keys, in their order.
template <class A>
void Fields(A& a, ObstacleTrackingConfig& k) {
  a.Bool("track_velocity", &k.enabled,
         "track moving obstacles: association, velocity estimate for the dampers, prediction");
  a.Number("track_gate_m", &k.gate_m,
           {kPositive, "m", "a fresh centre farther from a track's prediction is not it"});
  a.Number("track_noise_m", &k.noise_m, {kPositive, "m", "std dev of a fitted centre"});
  a.Number("track_accel_mps2", &k.accel_mps2,
           {kNonNegative, "m/s^2", "std dev of an obstacle's acceleration (process noise)"});
  a.Number("track_max_speed_mps", &k.max_speed_mps,
           {kPositive, "m/s", "velocity estimates are clamped to this speed"});
  a.Number("track_predict_s", &k.predict_s,
           {kNonNegative, "s", "a track out of view moves by its velocity so long, then holds"});
}

struct ObstacleMemoryConfig {
  int capacity = 64;       ///< the most obstacles held (>= 0); fresh ones beyond it are dropped
  double memory_s = 30.0;  ///< s: how long an obstacle out of view is remembered (<= 0: not)
  /// rad: obstacles at bearings beyond +-half_angle_rad from the sensor's x axis are out of view.
  double half_angle_rad = 1.5707963267948966;
  int confirm_scans = 5;  ///< >= 1; 1: every fresh return is an obstacle at once
  /// m: a candidate is seen again when a fresh centre lies this near its last one. Tight: a
  /// post's fit moves by ~1 cm between scans (world frame, so the base motion cancels), while
  /// ghosts land anywhere in the ~2.4 m^2 the lidar sees within d_i.
  double confirm_gate_m = 0.05;
  double keep_within_m = 0.0;  ///< m, >= 0; 0: off

  /// Tracking of moving obstacles (the top of the file); off by default.
  ObstacleTrackingConfig tracking;
};

/// The declaration (fields.h) ObstacleMemory checks its config against. The scenario derives
/// the config from its lidar section (perception.cc), whose own keys carry their ranges.
template <class A>
void Fields(A& a, ObstacleMemoryConfig& m) {
  a.Integer("capacity", &m.capacity, {0, 4096, "the most obstacles held"});
  a.Number("memory_s", &m.memory_s,
           {kAny, "s", "an obstacle out of view is kept so long (<= 0: not)"});
  a.Number("half_angle_rad", &m.half_angle_rad,
           {Between(0.0, 3.141592653589793), "rad", "bearings beyond it are out of view"});
  a.Integer("confirm_scans", &m.confirm_scans, {1, 1000, "scans a return must appear in"});
  a.Number("confirm_gate_m", &m.confirm_gate_m,
           {kNonNegative, "m", "a candidate is seen again within this distance"});
  a.Number("keep_within_m", &m.keep_within_m, {kNonNegative, "m", "kept while this near (0: off)"});
  Fields(a, m.tracking);
}

/// Throws std::invalid_argument naming the first field out of its declared range.
void Validate(const ObstacleMemoryConfig& config);

class ObstacleMemory {
 public:
  explicit ObstacleMemory(const ObstacleMemoryConfig& config);

  /// Updates the memory with one scan's obstacles at time t (s) and returns its size.
  /// (1) A remembered obstacle is kept if its edge is within keep_within_m of base_W, or if its
  /// centre lies out of view (sensor_W: x, y, yaw in the world) and it was seen within
  /// memory_s; the others are dropped (the scan sees them, or they are gone). (2) Each fresh
  /// obstacle that overlaps a kept one (centres closer than the sum of the radii) refreshes
  /// it, replacing it unless it is smaller and out of view (a partial view). (3) The other fresh
  /// ones are candidates: one within confirm_gate_m of a candidate of the previous scan counts one
  /// more sighting, and is added once it has confirm_scans (one that overlaps an obstacle of the
  /// memory before this scan is confirmed at once); candidates not seen again are dropped.
  /// With tracking.enabled, (2) is instead the one-to-one association and filter update of the
  /// tracks (predicted to t first), (1) applies to the unmatched ones, and (3) to the unmatched
  /// circles without the overlap shortcut.
  int Update(const CircleObstacle* fresh, int num_fresh, const Vector3d& sensor_W,
             const Eigen::Vector2d& base_W, double t);

  /// The obstacles to use, size() of them; valid until the next Update.
  const CircleObstacle* obstacles() const { return obstacles_.data(); }
  int size() const { return size_; }
  int capacity() const { return config_.capacity; }
  int num_candidates() const { return num_candidates_; }  ///< seen, not yet confirmed

 private:
  // The filter's state of a track (tracking): centre and velocity when last measured,
  // the shared 2x2 covariance of each axis (P00 m^2, P01 m^2/s, P11 m^2/s^2) and the time.
  struct Track {
    Eigen::Vector2d p = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero();
    double P00 = 0.0, P01 = 0.0, P11 = 0.0;
  };
  int UpdateTracks(const CircleObstacle* fresh, int num_fresh, const Vector3d& sensor_W,
                   const Eigen::Vector2d& base_W, double t);
  bool OutOfView(const Eigen::Vector2d& p_W, const Vector3d& sensor_W) const;
  void Predict(int i, double t);  // obstacles_[i] from tracks_[i] at time t
  void Measure(int i, const CircleObstacle& f, const Vector3d& sensor_W, double t);
  void AddCandidate(const CircleObstacle& f, double t);
  enum class Kept { kNo, kOutOfView, kNearInView };
  Kept Keep(int i, const Vector3d& sensor_W, const Eigen::Vector2d& base_W, double t) const;
  // Adds fresh obstacle f unless it refreshes a kept one or is a candidate; kept: the first
  // `num_kept` obstacles (from earlier scans).
  void Add(const CircleObstacle& f, int num_kept, double t);

  struct Candidate {
    CircleObstacle circle;
    int sightings = 0;
  };
  ObstacleMemoryConfig config_;
  int size_ = 0;
  std::vector<CircleObstacle> obstacles_;
  std::vector<double> seen_t_;  // when last seen (s)
  std::vector<Candidate> candidates_, next_candidates_;
  int num_candidates_ = 0, num_next_ = 0;
  std::vector<CircleObstacle> previous_;  // the memory before this scan
  int num_previous_ = 0;
  std::vector<char> in_view_;  // kept for being near although in view: any fresh fit replaces it
  std::vector<Track> tracks_;  // tracking: the filter of obstacles_[i]
  std::vector<int> match_;     // tracking: fresh index matched to track i, or -1
  std::vector<char> used_;     // tracking: fresh j matched
};

}  // namespace mm::control
