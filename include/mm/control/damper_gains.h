// The gains of a velocity damper (8): the base's obstacle dampers and the arm's capsule dampers
// share them, so they are declared and checked here once. A damper acts within d_i of an
// obstacle and lets the gap close at most at xi (d - d_s) / (d_i - d_s): xi at d_i, 0 at d_s.
#pragma once

#include "mm/control/fields.h"

namespace mm::control {

struct DamperGains {
  double influence_m = 1.0;  ///< d_i, m, > d_s: obstacles nearer than this get a row
  double safety_m = 0.1;     ///< d_s, m, >= 0 (the base's > 0): the gap may not close past it
  double xi = 1.0;           ///< m/s, > 0: the approach speed allowed at d = d_i
};

/// "" when d_s < d_i, else the error at safety_m.
RuleError SafetyInsideInfluence(const DamperGains& g);

/// The declaration (fields.h). `safety` is d_s's range: the base's dampers need d_s > 0, a
/// link may come as near as touching (d_s >= 0).
template <class A>
void Fields(A& a, DamperGains& g, const Range& safety = kNonNegative) {
  a.Number("influence_m", &g.influence_m, {kPositive, "m", "d_i: nearer obstacles get a row"});
  a.Number("safety_m", &g.safety_m, {safety, "m", "d_s: the gap may not close past it"});
  a.Number("xi_mps", &g.xi, {kPositive, "m/s", "approach speed allowed at d_i"});
  a.Rule("safety_m < influence_m", [&] { return SafetyInsideInfluence(g); });
}

}  // namespace mm::control
