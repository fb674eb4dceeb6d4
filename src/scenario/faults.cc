#include "mm/scenario/faults.h"

namespace mm::scenario {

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

}  // namespace mm::scenario
