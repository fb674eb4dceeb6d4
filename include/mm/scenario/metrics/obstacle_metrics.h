// Metrics of the obstacle experiments (Figs. 8, 9): the ground-truth clearance of the base to
// the posts (measured by sim::ClearanceProbe), and what the lidar gave the controller. Both
// preallocate; Add() never allocates.
#pragma once

#include <vector>

#include "mm/scenario/metrics/metric_accumulator.h"

namespace mm::scenario {

/// The clearance of the sim's posts (not the lidar's circles) over the run, from each tick's
/// sim::ClearanceProbe sample (TickRecord::clearance_m, chassis_clearance_m,
/// post_clearances_m).
class ClearanceMetrics : public MetricAccumulator {
 public:
  /// safety_distance_m: d_s of the obstacle dampers.
  ClearanceMetrics(int num_posts, double safety_distance_m);
  void Add(const TickRecord& tick) override;

  /// min_clearance_m, min_clearance_<i>_m per post, clearance_violation_ticks (ticks with the
  /// clearance below d_s), min_chassis_clearance_m (< 0: the box touched a post) and
  /// chassis_violation_ticks (ticks with the box nearer than d_s to a post: what d_s promises
  /// for a box footprint).
  void Write(Metrics* out) const override;

 private:
  double safety_distance_;
  std::vector<double> min_clearance_;  // per post
  double min_chassis_clearance_;
  long violation_ticks_ = 0;
  long chassis_violation_ticks_ = 0;
};

/// What perception delivered: scans taken and obstacles per tick.
class PerceptionMetrics : public MetricAccumulator {
 public:
  void Add(const TickRecord& tick) override;
  /// lidar_scans, mean_obstacles_seen (0 without ticks).
  void Write(Metrics* out) const override;

 private:
  long ticks_ = 0, scans_ = 0;
  double sum_seen_ = 0.0;
};

}  // namespace mm::scenario
