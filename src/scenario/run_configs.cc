#include "mm/scenario/run_configs.h"

#include "mm/sim/scene.h"

namespace mm::scenario {

RunConfigs DeriveRunConfigs(const Scenario& scenario) {
  RunConfigs c;
  c.controller = scenario.controller;
  c.controller.task = scenario.task.mode;
  c.controller.dt = ControlPeriodS(scenario);
  c.world = scenario.world;
  c.world.seed = scenario.seed;
  c.world.scene_xml += sim::SceneXml(scenario.environment);
  c.lidar = scenario.lidar.sensor;
  c.lidar.seed = scenario.seed;
  c.lidar.noise_enabled = scenario.lidar.noise;
  return c;
}

double ControlPeriodS(const Scenario& scenario) { return scenario.world.control_period_s; }

}  // namespace mm::scenario
