#include "mm/control/damper_gains.h"

namespace mm::control {

RuleError SafetyInsideInfluence(const DamperGains& g) {
  if (g.safety_m < g.influence_m) return {};
  return {"safety_m", "expected safety_m < influence_m = " + FormatNumber(g.influence_m) +
                          ", found " + FormatNumber(g.safety_m)};
}

}  // namespace mm::control
