// Applies a scenario's faults (faults.h) to what the controller sees and sends, one control
// tick at a time: the measurement and its stamps, the lidar scan (through Perception), and the
// command. Ground truth is never touched. Each fault draws from its own stream, seeded from the
// scenario's seed, a constant and its list index, so its draws are the same whatever else runs.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "mm/control/controller.h"
#include "mm/scenario/experiment/faults.h"
#include "mm/sim/lidar.h"
#include "mm/sim/world.h"

namespace mm::scenario {

/// Allocates at construction; the per-tick calls never do.
class FaultInjector {
 public:
  /// `faults`: at most kMaxFaults, each with a type (throws std::invalid_argument otherwise).
  /// influence_m: the obstacle dampers' influence distance (m), the range band of lidar_ghosts'
  /// returns beyond the lidar's range_min.
  FaultInjector(std::vector<FaultSpec> faults, std::uint64_t seed, double influence_m);

  /// Starts the tick at time t (s): which faults are active. Call first, once per tick.
  void BeginTick(double t);

  /// Bit i: faults[i] is active this tick (0: none).
  std::uint64_t active() const { return active_; }
  bool empty() const { return faults_.empty(); }
  const std::vector<FaultSpec>& faults() const { return faults_; }

  /// The sensor faults on a copy of this tick's measurement and on the stamps (which the
  /// caller sets from it first: base = joints = m.t, wrench = m.t_ft). Holds repeat the value
  /// delivered at the previous tick.
  void ApplyToMeasurement(sim::Measurement* m, control::InputStamps* stamp);

  /// lidar_blackout active: no scan reaches the controller.
  bool LidarBlackout() const { return (active_ & blackout_mask_) != 0; }
  /// lidar_ghosts or lidar_occlusion active: ApplyToScan changes the ranges.
  bool AltersScan() const { return (active_ & scan_mask_) != 0; }
  /// `ranges` (scan.num_beams, a copy of scan.ranges) with the active scan faults applied.
  void ApplyToScan(const sim::LidarScan& scan, double* ranges);

  /// command_drop: whether this tick's command is lost (one draw per active fault and tick).
  bool DropCommand();
  /// latency_jitter: the delay (ticks) of this tick's command, drawn in [1, max_ticks];
  /// `nominal` when no jitter is active.
  int LatencyTicks(int nominal);

 private:
  double Uniform(int i);  // [0, 1) from fault i's stream
  void ApplySpike(std::size_t i, const FtSpikeParams& spike, sim::Measurement* m);

  std::vector<FaultSpec> faults_;
  std::vector<std::mt19937_64> streams_;  // one per fault
  std::vector<double> spike_next_t_;      // ft_spike: the next sample time to spike at
  std::vector<double> spike_stamp_;       // ft_spike: stamp of the sample spiked now (NaN: none)
  double influence_m_;
  double t_ = 0.0;
  std::uint64_t active_ = 0;
  std::uint64_t blackout_mask_ = 0, scan_mask_ = 0;
  // What the previous tick delivered, for the holds.
  bool delivered_ = false;
  control::VectorNd last_q_ = control::VectorNd::Zero(control::kNumJoints);  // n_q
  control::Vector6d last_w_ = control::Vector6d::Zero();
  double last_base_stamp_ = 0.0;
};

}  // namespace mm::scenario
