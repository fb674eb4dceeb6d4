#include "mm/scenario/faults.h"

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

std::string_view ToString(FaultType type) {
  switch (type) {
    case FaultType::kLidarBlackout:
      return "lidar_blackout";
    case FaultType::kLidarGhosts:
      return "lidar_ghosts";
    case FaultType::kLidarOcclusion:
      return "lidar_occlusion";
    case FaultType::kFtSpike:
      return "ft_spike";
    case FaultType::kFtFreeze:
      return "ft_freeze";
    case FaultType::kFtBiasDrift:
      return "ft_bias_drift";
    case FaultType::kMocapDropout:
      return "mocap_dropout";
    case FaultType::kMocapJump:
      return "mocap_jump";
    case FaultType::kEncoderFreeze:
      return "encoder_freeze";
    case FaultType::kCommandDrop:
      return "command_drop";
    case FaultType::kLatencyJitter:
      return "latency_jitter";
  }
  return "?";
}

FaultParams DefaultParams(FaultType type) {
  return Nth(static_cast<std::size_t>(type), std::make_index_sequence<kNumFaultTypes>());
}

}  // namespace mm::scenario
