// Sensor and actuation faults a scenario can inject (the `faults:` list). Each fault acts on
// what the controller sees or on the command it sends, never on the ground truth the run
// records; FaultInjector (fault_injector.h) applies them, seeded from the scenario's seed.
// A FaultSpec holds its window and the parameters of its type only: one struct per type.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <utility>
#include <variant>

#include "mm/control/enum_names.h"
#include "mm/sim/config.h"

namespace mm::scenario {

/// The fault types, in the order of FaultParams' alternatives after std::monostate.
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

// ---- The parameters of each type ------------------------------------------------------------

struct LidarBlackoutParams {
  bool operator==(const LidarBlackoutParams&) const { return true; }
};
struct LidarGhostsParams {
  int count = 5;  ///< spurious returns per scan, >= 1
  bool operator==(const LidarGhostsParams& o) const { return count == o.count; }
};
struct LidarOcclusionParams {
  /// rad, [from, to], from < to: beam bearings in the sensor frame (0: ahead, counter-clockwise
  /// positive, within the lidar's +-135 deg).
  Eigen::Vector2d sector_rad{-0.5, 0.5};
  bool operator==(const LidarOcclusionParams& o) const { return sector_rad == o.sector_rad; }
};
struct FtSpikeParams {
  Eigen::Vector3d force_N{0.0, 0.0, -50.0};  ///< N, world frame, sim::Measurement::w_ee's sign
  double spike_every_s = 0.0;                ///< s, >= 0: one-sample impulse period; 0: only at t_s
  bool operator==(const FtSpikeParams& o) const {
    return force_N == o.force_N && spike_every_s == o.spike_every_s;
  }
};
struct FtFreezeParams {
  bool operator==(const FtFreezeParams&) const { return true; }
};
struct FtBiasDriftParams {
  Eigen::Vector3d drift_N_per_s{0.0, 0.0, -2.0};  ///< N/s, world frame
  bool operator==(const FtBiasDriftParams& o) const { return drift_N_per_s == o.drift_N_per_s; }
};
struct MocapDropoutParams {
  bool operator==(const MocapDropoutParams&) const { return true; }
};
struct MocapJumpParams {
  Eigen::Vector3d offset{0.2, 0.0, 0.0};  ///< dx (m), dy (m), dyaw (rad)
  bool operator==(const MocapJumpParams& o) const { return offset == o.offset; }
};
struct EncoderFreezeParams {
  int joint = 1;  ///< arm joint, 1..6
  bool operator==(const EncoderFreezeParams& o) const { return joint == o.joint; }
};
struct CommandDropParams {
  double probability = 0.5;  ///< per command, in [0, 1]
  bool operator==(const CommandDropParams& o) const { return probability == o.probability; }
};
struct LatencyJitterParams {
  int max_ticks = 4;  ///< in [1, sim::kMaxLatencyTicks]
  bool operator==(const LatencyJitterParams& o) const { return max_ticks == o.max_ticks; }
};

/// A fault's type and parameters: alternative 1 + FaultType. std::monostate is "no type yet"
/// (a default FaultSpec); the reader never leaves it there and FaultInjector refuses it.
using FaultParams =
    std::variant<std::monostate, LidarBlackoutParams, LidarGhostsParams, LidarOcclusionParams,
                 FtSpikeParams, FtFreezeParams, FtBiasDriftParams, MocapDropoutParams,
                 MocapJumpParams, EncoderFreezeParams, CommandDropParams, LatencyJitterParams>;
static_assert(std::variant_size_v<FaultParams> == 1 + kNumFaultTypes);

/// The default parameters of `type`.
FaultParams DefaultParams(FaultType type);

/// One fault: active for t in [t_s, t_s + duration_s).
struct FaultSpec {
  double t_s = 0.0;         ///< s, >= 0: start
  double duration_s = 1.0;  ///< s, > 0
  /// s, >= 0: the time the controller is given after the fault ends to be back to its
  /// fault-free tracking (post_fault_pos_rms_mm counts from the latest end + recovery_s).
  double recovery_s = 2.0;
  FaultParams params;

  bool has_type() const { return params.index() != 0; }
  /// Its type; has_type() must hold.
  FaultType type() const { return static_cast<FaultType>(params.index() - 1); }
  /// Its parameters if it is of that type, else nullptr.
  template <typename P>
  const P* If() const {
    return std::get_if<P>(&params);
  }

  double t_end_s() const { return t_s + duration_s; }
  bool ActiveAt(double t) const { return t >= t_s - 1e-9 && t < t_end_s() - 1e-9; }
};

/// A fault of `params`' type over [t_s, t_s + duration_s) (recovery_s: its default).
template <typename P>
FaultSpec MakeFault(P params, double t_s, double duration_s) {
  FaultSpec f;
  f.t_s = t_s;
  f.duration_s = duration_s;
  f.params = std::move(params);
  return f;
}

/// At most this many faults: fault_active is a bit mask by list index, written to the CSV as a
/// double (exact up to 2^53; 32 is far beyond any experiment).
inline constexpr int kMaxFaults = 32;

}  // namespace mm::scenario
