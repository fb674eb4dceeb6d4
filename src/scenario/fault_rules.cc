// The choices and cross-field rules of the `faults:` list (scenario_fields.h, FaultFields),
// apart from the other sections' rules (scenario_rules.cc).
#include <string>
#include <utility>
#include <vector>

#include "scenario_fields.h"

namespace mm::scenario::detail {

const std::vector<std::pair<std::string, FaultType>>& FaultTypeChoices() {
  static const std::vector<std::pair<std::string, FaultType>> choices = [] {
    std::vector<std::pair<std::string, FaultType>> out;
    for (int i = 0; i < kNumFaultTypes; ++i) {
      const FaultType type = static_cast<FaultType>(i);
      out.emplace_back(std::string(ToString(type)), type);
    }
    return out;
  }();
  return choices;
}

RuleError SectorIncreases(const FaultSpec& f) {
  if (f.sector_rad[0] < f.sector_rad[1]) return {};
  return {"sector_rad[1]",
          "expected sector_rad[1] > sector_rad[0] = " + FormatNumber(f.sector_rad[0]) + ", found " +
              FormatNumber(f.sector_rad[1])};
}

}  // namespace mm::scenario::detail
