// Builds the installed testbed's default world (the installed MJCF) through mm::sim, with
// mm::scenario's headers and link interface (yaml-cpp) alongside; exits non-zero on an error.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <exception>

#include "mm/scenario/scenario.h"
#include "mm/sim/world.h"

int main() {
  try {
    const mm::sim::World world{mm::sim::WorldConfig{}};
    std::printf("world: built with MuJoCo %s\n", mj_versionString());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "testbed: error: %s\n", e.what());
    return 1;
  }
}
