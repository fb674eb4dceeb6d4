// A short-term memory of static obstacles for a single front laser, which cannot see what the
// base is passing. Fixed capacity; no allocation after construction.
#pragma once

#include <vector>

#include "mm/control/obstacle_extraction.h"

namespace mm::control {

class ObstacleMemory {
 public:
  /// capacity: the most obstacles it holds (>= 0); fresh ones beyond it are dropped.
  explicit ObstacleMemory(int capacity);

  /// Updates the memory with one scan's obstacles at time t (s) and returns its size:
  /// (1) remembered obstacles whose centre lies at a bearing beyond +-half_angle_rad from the
  /// sensor's x axis (sensor_W: x, y, yaw in the world) and that were seen within memory_s are
  /// kept, the others dropped (the scan sees them, or they are gone); (2) each fresh obstacle
  /// that overlaps a kept one (centres closer than the sum of the radii) refreshes it,
  /// replacing it unless it is smaller (a partial view); the others are added.
  /// memory_s <= 0: the fresh obstacles only.
  int Update(const CircleObstacle* fresh, int num_fresh, const Vector3d& sensor_W,
             double t, double half_angle_rad, double memory_s);

  /// The obstacles to use, size() of them; valid until the next Update.
  const CircleObstacle* obstacles() const { return obstacles_.data(); }
  int size() const { return size_; }
  int capacity() const { return capacity_; }

 private:
  int capacity_;
  int size_ = 0;
  std::vector<CircleObstacle> obstacles_;
  std::vector<double> seen_t_;  // when last seen (s)
};

}  // namespace mm::control
