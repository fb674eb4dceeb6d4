// What the base knows of the obstacles: the front lidar (a scan every 25 ms, held until the
// next), the extraction of circles from each scan, and a short-term memory of the obstacles
// the laser can no longer see. As on the robot, the sensor pose comes from the measured base
// pose, not the true one.
#pragma once

#include <memory>
#include <vector>

#include "mm/control/obstacle_extraction.h"
#include "mm/control/obstacle_memory.h"
#include "mm/scenario/experiment/fault_injector.h"
#include "mm/sim/lidar.h"
#include "mm/sim/world.h"

namespace mm::scenario {

struct PerceptionConfig {
  sim::LidarConfig sensor;
  control::ObstacleExtractionConfig extraction;
  int capacity = 32;         ///< obstacles kept per scan; the memory holds twice as many
  double memory_s = 30.0;    ///< how long an obstacle out of view is remembered (<= 0: not)
  double inflation_m = 0.0;  ///< added to every extracted radius
  int confirm_scans = 5;     ///< scans a return must persist in to be an obstacle (obstacle_memory.h)
  double keep_within_m = 0.0;  ///< m: obstacles this near the base are never forgotten
  control::ObstacleTrackingConfig tracking;  ///< moving obstacles (obstacle_memory.h); off
};

struct Scenario;
struct RunConfigs;
/// The scenario's lidar section as the Experiment's perception takes it (also the ROS
/// controller node's, which rebuilds the obstacles from the published scan).
PerceptionConfig PerceptionOf(const Scenario& scenario, const RunConfigs& configs);
/// The obstacle memory Perception keeps for `config`.
control::ObstacleMemoryConfig MemoryOf(const PerceptionConfig& config);

/// Allocates at construction; Update never does.
class Perception {
 public:
  /// A lidar on the world's laser site, reset (throws std::invalid_argument for a bad sensor
  /// or extraction config).
  Perception(const PerceptionConfig& config, const sim::World& world);

  /// At tick time t (s), with the measured base pose q_b (x, y, yaw): when a scan is due,
  /// takes it, extracts its obstacles and updates the memory. Returns whether a new scan reached
  /// the memory. `faults` (may be null; BeginTick already called) alters the scan: through a
  /// lidar_blackout the sensor still scans (its noise stream runs on as without the fault) but
  /// nothing reaches the memory; ghosts and occlusion act on a copy of the ranges.
  bool Update(sim::World* world, const control::Vector3d& q_b, double t,
              FaultInjector* faults = nullptr);

  /// The obstacles for the controller, num_obstacles() of them; valid until the next Update.
  const control::CircleObstacle* obstacles() const { return memory_.obstacles(); }
  int num_obstacles() const { return memory_.size(); }
  /// The latest scan (true sensor pose), as the sensor took it (without injected faults).
  const sim::LidarScan& scan() const { return lidar_.scan(); }
  /// s: the time of the scan the memory last took (ControllerInput::stamp.obstacles).
  double stamp() const { return stamp_; }

 private:
  PerceptionConfig config_;
  sim::Lidar lidar_;
  control::ObstacleExtractor extractor_;
  std::vector<control::CircleObstacle> fresh_;  // one scan's extraction, capacity
  control::ObstacleMemory memory_;
  long last_scan_ = -1;
  double stamp_ = 0.0;
  std::vector<double> ranges_;  // a faulted copy of the scan's ranges, num_beams
};

}  // namespace mm::scenario
