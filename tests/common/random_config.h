// Seeded random robot configurations for the numerical tests.
#pragma once

#include <random>

#include "mm/control/se3.h"

namespace mm::control::testing {

/// Base anywhere in a 10 m square with any yaw, arm joints within +-pi (wider than the
/// controller's limits, to exercise every quadrant).
inline Vector9d RandomConfiguration(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 5.0), ang(-M_PI, M_PI);
  Vector9d q;
  q[0] = pos(rng);
  q[1] = pos(rng);
  for (int i = 2; i < kNumJoints; ++i) q[i] = ang(rng);
  return q;
}

}  // namespace mm::control::testing
