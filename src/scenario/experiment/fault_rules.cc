// The choices and cross-field rules of the `faults:` list (scenario_fields.h, FaultFields),
// apart from the other sections' rules (scenario_rules.cc).
#include <string>
#include <utility>
#include <vector>

#include "scenario/schema/scenario_fields.h"

namespace mm::scenario::detail {

std::vector<std::pair<std::string, FaultParams>> FaultTypeChoices(const FaultParams& current) {
  std::vector<std::pair<std::string, FaultParams>> out;
  out.reserve(kNumFaultTypes);
  for (int i = 0; i < kNumFaultTypes; ++i) {
    const FaultType type = static_cast<FaultType>(i);
    const bool own = current.index() == static_cast<std::size_t>(i) + 1;
    out.emplace_back(std::string(ToString(type)), own ? current : DefaultParams(type));
  }
  return out;
}

RuleError SectorIncreases(const FaultSpec& f) {
  const LidarOcclusionParams* p = f.If<LidarOcclusionParams>();
  if (p == nullptr || p->sector_rad[0] < p->sector_rad[1]) return {};
  return {"sector_rad[1]",
          "expected sector_rad[1] > sector_rad[0] = " + FormatNumber(p->sector_rad[0]) +
              ", found " + FormatNumber(p->sector_rad[1])};
}

}  // namespace mm::scenario::detail
