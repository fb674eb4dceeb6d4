// What the controller did on the ticks it did not simply solve QP (4), counted apart: a solver
// that was asked and failed is not a watchdog that stopped the robot on purpose, and neither is
// a QP made feasible by relaxing its obstacle rows. A 3 s mocap dropout is 369 watchdog stops
// and no QP failure.
#pragma once

#include <string_view>

#include "mm/control/controller.h"
#include "mm/scenario/metrics/named_metrics.h"

namespace mm::scenario {

/// Tick counts by what happened. No allocation until Write().
class ControllerHealth {
 public:
  void Add(const control::ControllerOutput& out);

  /// The columns, in this order (all counts of control ticks):
  ///   qp_failures                  QP1 was solved and gave no usable solution: zero command
  ///   fallback_ticks               any fallback below (ControllerOutput::fallback != none)
  ///   relaxed_obstacle_rows_ticks  QP1 infeasible; solved with its rows raised to the box
  ///   stop_toward_obstacles_ticks  ... still infeasible; solved with the rows raised to 0
  ///   watchdog_stop_ticks          a stale or implausible input: braked, no QP solved
  ///   back_away_ticks              the FT froze in contact: the EE backed away (QP solved)
  ///   non_finite_q_ticks           the measured q was not finite: zero command, no QP solved
  void Write(Metrics* out) const;

  long qp_failures() const { return qp_failures_; }
  long watchdog_stops() const { return Count(control::Fallback::kSafeStop); }
  long fallbacks() const { return fallbacks_; }
  long non_finite_q() const { return non_finite_q_; }
  /// Ticks whose ControllerOutput::fallback was `f`.
  long Count(control::Fallback f) const;

  /// "ok" when every tick solved QP1 as posed; else the worst that happened, in this order:
  /// "qp_failures", "non_finite_q", "watchdog_stop", "back_away", "obstacle_fallback" (rows
  /// relaxed or stopped). The counts above say how often.
  std::string_view Status() const;

 private:
  static constexpr std::size_t kKinds = control::kFallbackNames.size();
  long by_fallback_[kKinds] = {};
  long fallbacks_ = 0;
  long qp_failures_ = 0;
  long non_finite_q_ = 0;
};

}  // namespace mm::scenario
