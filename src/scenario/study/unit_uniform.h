// A double in [0, 1) from a generator's raw 64 bits (the top 53, as in any exact uniform
// draw). std::uniform_real_distribution's algorithm is left to the library, so it would give
// other numbers with another standard library; mt19937_64's raw output is fixed by the standard.
#pragma once

#include <random>

namespace mm::scenario {

inline double UnitUniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace mm::scenario
