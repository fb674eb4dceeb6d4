// What the input watchdog (watchdog.h) can find wrong with a tick's measurements, as bits of
// ControllerOutput::input_faults.
#pragma once

#include <string_view>

namespace mm::control {

enum InputFault : unsigned {
  kBaseStale = 1u << 0,       ///< no motion-capture pose for longer than its max age
  kBaseJump = 1u << 1,        ///< the pose moved faster than the base can
  kJointsStale = 1u << 2,     ///< no encoder reading for longer than its max age
  kJointFrozen = 1u << 3,     ///< a joint's reading holds while it is commanded to move
  kWrenchStale = 1u << 4,     ///< no FT sample for longer than its max age
  kWrenchSpike = 1u << 5,     ///< a sample jumped faster than a contact force can (rejected)
  kWrenchFrozen = 1u << 6,    ///< successive FT samples are identical: no sensor noise
  kObstaclesStale = 1u << 7,  ///< no scan for longer than its max age
};
inline constexpr int kNumInputFaults = 8;

/// "base_stale", ... for bit i (0 <= i < kNumInputFaults); "?" otherwise.
std::string_view InputFaultName(int bit);

}  // namespace mm::control
