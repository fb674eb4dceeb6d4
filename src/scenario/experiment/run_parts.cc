#include "mm/scenario/run_parts.h"

namespace mm::scenario {

RunParts PartsOf(const Scenario& s) {
  RunParts p;
  p.table = s.environment.table.enabled;
  p.barrel = s.environment.barrel.enabled;
  p.posts = !s.environment.obstacles.empty();
  p.human = s.human.enabled;
  p.faults = !s.faults.empty();
  p.lidar = s.lidar.explicit_enabled.value_or(p.posts);
  return p;
}

}  // namespace mm::scenario
