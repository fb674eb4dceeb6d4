// Sensor and actuation faults a scenario can inject (the `faults:` list). Each fault
// acts on what the controller sees or on the command it sends, never on the ground truth the
// run records; FaultInjector (fault_injector.h) applies them, seeded from the scenario's seed.
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "mm/control/enum_names.h"
#include "mm/sim/config.h"

namespace mm::scenario {

enum class FaultType {
  kLidarBlackout,   ///< no new scans: the obstacles keep the last scan's stamp
  kLidarGhosts,     ///< `count` spurious returns per scan, inside the influence distance
  kLidarOcclusion,  ///< beams with a bearing inside sector_rad give no return
  kFtSpike,         ///< force_N added to single FT samples (at t_s, then every spike_every_s)
  kFtFreeze,        ///< the wrench reading holds (its stamp keeps advancing)
  kFtBiasDrift,     ///< drift_N_per_s (t - t_s) added to the force while active
  kMocapDropout,    ///< the base pose and its stamp hold
  kMocapJump,       ///< offset added to the base pose (stamp fresh)
  kEncoderFreeze,   ///< arm joint `joint`'s reading holds (stamp fresh)
  kCommandDrop,     ///< each control period's command is lost with `probability`
  kLatencyJitter,   ///< each command's delay drawn in [1, max_ticks] control periods
};
/// The scenario file's `faults[].type` names.
inline constexpr auto kFaultTypeNames = control::MakeEnumNames<FaultType>(
    "fault type", {{FaultType::kLidarBlackout, "lidar_blackout"},
                   {FaultType::kLidarGhosts, "lidar_ghosts"},
                   {FaultType::kLidarOcclusion, "lidar_occlusion"},
                   {FaultType::kFtSpike, "ft_spike"},
                   {FaultType::kFtFreeze, "ft_freeze"},
                   {FaultType::kFtBiasDrift, "ft_bias_drift"},
                   {FaultType::kMocapDropout, "mocap_dropout"},
                   {FaultType::kMocapJump, "mocap_jump"},
                   {FaultType::kEncoderFreeze, "encoder_freeze"},
                   {FaultType::kCommandDrop, "command_drop"},
                   {FaultType::kLatencyJitter, "latency_jitter"}});
inline constexpr int kNumFaultTypes = static_cast<int>(kFaultTypeNames.size());

/// kFaultTypeNames' name of the type.
std::string_view ToString(FaultType type);

/// One fault: active for t in [t_s, t_s + duration_s). Only the parameters of its type are used.
struct FaultSpec {
  FaultType type = FaultType::kLidarBlackout;
  double t_s = 0.0;         ///< s, >= 0: start
  double duration_s = 1.0;  ///< s, > 0
  int count = 5;            ///< lidar_ghosts: spurious returns per scan
  /// lidar_occlusion: rad, [from, to], from < to: beam bearings in the sensor frame (0: ahead,
  /// counter-clockwise positive, within the lidar's +-135 deg).
  Eigen::Vector2d sector_rad{-0.5, 0.5};
  /// ft_spike: N, world frame, in the convention of sim::Measurement::w_ee.
  Eigen::Vector3d force_N{0.0, 0.0, -50.0};
  double spike_every_s = 0.0;  ///< ft_spike: s, >= 0: one-sample impulse period; 0: only at t_s
  Eigen::Vector3d drift_N_per_s{0.0, 0.0, -2.0};  ///< ft_bias_drift: N/s, world frame
  Eigen::Vector3d offset{0.2, 0.0, 0.0};          ///< mocap_jump: dx (m), dy (m), dyaw (rad)
  int joint = 1;                                  ///< encoder_freeze: arm joint, 1..6
  double probability = 0.5;                       ///< command_drop: per command, in [0, 1]
  int max_ticks = 4;                              ///< latency_jitter: in [1, sim::kMaxLatencyTicks]
  /// s, >= 0: the time the controller is given after the fault ends to be back to its
  /// fault-free tracking (post_fault_pos_rms_mm counts from the latest end + recovery_s).
  double recovery_s = 2.0;

  double t_end_s() const { return t_s + duration_s; }
  bool ActiveAt(double t) const { return t >= t_s - 1e-9 && t < t_end_s() - 1e-9; }
};

/// At most this many faults: fault_active is a bit mask by list index, written to the CSV as a
/// double (exact up to 2^53; 32 is far beyond any experiment).
inline constexpr int kMaxFaults = 32;

}  // namespace mm::scenario
