// Metrics of the runs that move the base through a scene (Figs. 8, 9): where the EE ended
// relative to the reference's end, how far the base went, and the force of the virtual human.
#pragma once

#include <Eigen/Core>

#include "mm/scenario/metrics/metric_accumulator.h"

namespace mm::scenario {

/// Base travel along the run and the EE's end point.
class TravelMetrics : public MetricAccumulator {
 public:
  /// base_start_xy: the base's start position (m, world), where its travel begins.
  explicit TravelMetrics(const Eigen::Vector2d& base_start_xy);

  void Add(const TickRecord& tick) override;
  void End(const EndRecord& end) override;

  /// final_pos_err_mm (true EE to the reference at the end), final_ee_x_m, base_distance_m
  /// (the path length of the base over the ticks), base_dx_m (end minus start, x).
  void Write(Metrics* out) const override;

 private:
  Eigen::Vector2d start_, previous_;
  double distance_ = 0.0;
  double final_pos_err_ = 0.0, final_ee_x_ = 0.0, final_dx_ = 0.0;
};

/// The mean magnitude of the human's force on the EE.
class HumanForceMetrics : public MetricAccumulator {
 public:
  void Add(const TickRecord& tick) override;
  /// mean_human_force_N (0 without ticks).
  void Write(Metrics* out) const override;

 private:
  long ticks_ = 0;
  double sum_ = 0.0;
};

}  // namespace mm::scenario
