// Metrics of the pushing experiment (Section IV-G, Fig. 11): where the barrel ends up, how it
// strays after the scripted perturbation, and how the EE keeps, loses and regains contact.
// Contact is what the controller sees: |f_xy| >= f_T on the measured EE force, as in (13).
// Add() never allocates.
#pragma once

#include <Eigen/Core>

#include "mm/scenario/metrics/metric_accumulator.h"

namespace mm::scenario {

class PushMetrics : public MetricAccumulator {
 public:
  /// goal_xy: the push target (m, world); f_threshold_N: f_T; perturbation_s: the start of the
  /// perturbation pulse, or a negative number when there is none.
  PushMetrics(const Eigen::Vector2d& goal_xy, double f_threshold_N, double perturbation_s);

  /// Reads the x-y of the true barrel and EE positions and of the measured EE force (N).
  void Add(const TickRecord& tick) override;

  /// arrival_s (when the EE first reaches the end of the target line: its progress along the
  /// start-to-goal direction passes the goal; NaN if never) and barrel_goal_dist_at_arrival_m
  /// (barrel centre to the goal then: the law (13)-(15) has no stop, and once the EE is past
  /// the goal it turns back and circles it, so the run's last sample says little about the
  /// push), barrel_min_goal_dist_m,
  /// barrel_final_x_m, barrel_final_y_m, barrel_goal_dist_m (barrel centre to the goal),
  /// ee_goal_dist_m, barrel_travel_m, contact_fraction, max_lateral_after_perturbation_m (max
  /// barrel y offset after the perturbation, signed toward the push), contact_lost_after_s and
  /// regain_contact_s (after the perturbation's start: when contact was first lost, and when
  /// it was next regained; 0 and 0 if not lost within 3 s of it, NaN if not regained), recrossed_y0
  /// (1 if the barrel, once pushed off y = 0 by more than 1 cm, came back across it).
  void Write(Metrics* out) const override;

 private:
  Eigen::Vector2d goal_;
  double f_threshold_;
  double perturbation_s_;
  long ticks_ = 0, contact_ticks_ = 0;
  Eigen::Vector2d barrel_start_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d line_dir_ = Eigen::Vector2d::UnitX();  // EE start to goal, unit
  double arrival_s_ = -1.0, arrival_dist_ = 0.0;
  double min_dist_ = 0.0;
  Eigen::Vector2d barrel_ = Eigen::Vector2d::Zero(), ee_ = Eigen::Vector2d::Zero();
  double max_offset_ = 0.0;  // max offset from y = goal_y after the perturbation, signed
                             // by the side of its first excursion
  double offset_sign_ = 0.0;
  double lost_t_ = -1.0, regained_t_ = -1.0;
  bool recrossed_ = false;
};

}  // namespace mm::scenario
