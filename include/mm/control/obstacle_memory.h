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
#pragma once

#include <vector>

#include "mm/control/obstacle_extraction.h"

namespace mm::control {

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
};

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
  int Update(const CircleObstacle* fresh, int num_fresh, const Vector3d& sensor_W,
             const Eigen::Vector2d& base_W, double t);

  /// The obstacles to use, size() of them; valid until the next Update.
  const CircleObstacle* obstacles() const { return obstacles_.data(); }
  int size() const { return size_; }
  int capacity() const { return config_.capacity; }
  int num_candidates() const { return num_candidates_; }  ///< seen, not yet confirmed

 private:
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
};

}  // namespace mm::control
