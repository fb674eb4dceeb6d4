#include "mm/scenario/faults.h"

namespace mm::scenario {

std::string_view ToString(FaultType type) { return kFaultTypeNames.ToString(type); }

}  // namespace mm::scenario
