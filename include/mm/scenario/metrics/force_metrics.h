// Metrics of the contact experiments on the table (Section IV-D): force regulation against a
// stepped desired force (Fig. 6) and surface tracking, an x-y path followed while pressing
// (Fig. 7). Forces are pressing forces f = -w_z (N, > 0 when pressing down; the convention of
// control/tasks.h has w_z < 0 then). Each is given twice per tick: as the controller measured
// it (FT 300 reading: noise, zeroed bias) and as it truly is (the contact normal force in
// MuJoCo). Both accumulators preallocate at construction; Add() never allocates.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mm/scenario/metrics/metric_accumulator.h"

namespace mm::scenario {

/// Per-step figures of a piecewise-constant desired force.
class ForceStepMetrics : public MetricAccumulator {
 public:
  /// Steady state: the mean over the last steady_window_s of each step. Settling: the time
  /// from the step's start until the true force enters the band |f - f_d| <= band_N for good
  /// (within the step). step_start_s strictly increasing, step_force_N the desired pressing
  /// force of each, end_s the end of the last step.
  ForceStepMetrics(std::vector<double> step_start_s, std::vector<double> step_force_N, double end_s,
                   double steady_window_s = 1.5, double band_N = 1.0);

  /// One tick at time t (s): the desired, measured and true (table) pressing forces (N).
  void Add(const TickRecord& tick) override;

  /// step<i>_fd_N, step<i>_ss_err_N (measured mean - desired), step<i>_ss_err_true_N,
  /// step<i>_settle_s (NaN if never settled), step<i>_overshoot_N (beyond the desired value in
  /// the direction of the step, >= 0), then max_abs_ss_err_N, rms_force_err_N (measured, from
  /// the first contact on) and rms_force_err_true_N.
  void Write(Metrics* out) const override;

  int num_steps() const { return static_cast<int>(start_.size()); }

 private:
  struct Step {
    double sum_meas = 0.0, sum_true = 0.0;
    long n_window = 0;
    double inside_since_t = -1.0;  // in the band since this tick (-1: outside now)
    double overshoot = 0.0;
  };
  int StepAt(double t) const;

  std::vector<double> start_, force_;
  double end_s_, window_s_, band_N_;
  std::vector<Step> steps_;
  bool contact_ = false;
  double sum_sq_meas_ = 0.0, sum_sq_true_ = 0.0;
  long n_rms_ = 0;
};

/// Per-lap figures of surface tracking: force errors and x-y path errors.
class SurfaceMetrics : public MetricAccumulator {
 public:
  /// lap_s: duration of one lap; laps: how many; desired_path_xy: the lap's desired x-y path
  /// (closed polyline, world frame, >= 2 points) for the geometric path error.
  SurfaceMetrics(double lap_s, int laps, std::vector<Eigen::Vector2d> desired_path_xy);

  /// The pressing forces as ForceStepMetrics, and the x-y of the true and the desired EE
  /// position at this tick.
  void Add(const TickRecord& tick) override;

  /// lap<i>_fd_N (mean desired), lap<i>_rms_force_err_N (measured), lap<i>_rms_force_err_true_N,
  /// lap<i>_rms_path_err_mm (distance to the desired path, whatever the timing),
  /// lap<i>_rms_xy_track_err_mm (to the desired point of the tick), max_lap_rms_force_err_N,
  /// max_lap_rms_path_err_mm.
  void Write(Metrics* out) const override;

  /// Distance (m) from p to the closed polyline.
  double PathDistance(const Eigen::Vector2d& p) const;

 private:
  struct Lap {
    double sum_fd = 0.0, sq_meas = 0.0, sq_true = 0.0, sq_path = 0.0, sq_track = 0.0;
    long n = 0;
  };
  double lap_s_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<Lap> laps_;
};

}  // namespace mm::scenario
