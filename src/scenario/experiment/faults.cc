#include "mm/scenario/experiment/faults.h"

#include <array>
#include <utility>

namespace mm::scenario {
namespace {

// Alternative 1 + i of FaultParams, default-constructed.
template <std::size_t... I>
FaultParams Nth(std::size_t i, std::index_sequence<I...>) {
  static const std::array<FaultParams, sizeof...(I)> defaults = {
      FaultParams(std::in_place_index<I + 1>)...};
  return defaults[i];
}

}  // namespace

std::string_view ToString(FaultType type) { return kFaultTypeNames.ToString(type); }

FaultParams DefaultParams(FaultType type) {
  return Nth(static_cast<std::size_t>(type), std::make_index_sequence<kNumFaultTypes>());
}

}  // namespace mm::scenario
