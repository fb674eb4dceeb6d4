// A noise-free WorldConfig with `scene` MJCF inserted: the worlds of the sim tests that compare
// the testbed with MuJoCo's own routines, where noise would only hide a difference.
#pragma once

#include <string>

#include "mm/sim/config.h"

namespace mm::test {

inline sim::WorldConfig QuietScene(const std::string& scene) {
  sim::WorldConfig c;
  c.noise.enabled = false;
  c.scene_xml = scene;
  return c;
}

}  // namespace mm::test
