#include "mm/control/input_fault.h"

namespace mm::control {

std::string_view InputFaultName(int bit) {
  static constexpr std::string_view kNames[kNumInputFaults] = {
      "base_stale",   "base_jump",    "joints_stale",  "joint_frozen",
      "wrench_stale", "wrench_spike", "wrench_frozen", "obstacles_stale"};
  return bit >= 0 && bit < kNumInputFaults ? kNames[bit] : "?";
}

}  // namespace mm::control
