// The validators of the configs whose constructors check them (internal to mm::control);
// config_checks.cc says why they are apart from the classes' code.
#pragma once

#include "mm/control/arm_collision.h"
#include "mm/control/limits.h"

namespace mm::control::detail {

/// Throw std::invalid_argument naming the config and field (validating_archive.h).
void Check(const ObstacleDamperConfig& c);
void Check(const JointLimitDamperConfig& c);
void Check(const ArmCollisionConfig& c);

}  // namespace mm::control::detail
