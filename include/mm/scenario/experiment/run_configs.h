// The configs of mm::control and mm::sim that a run of a scenario uses, derived in one place.
//
// A Scenario stores each value once (the task mode in task, the seed at the top, the noise
// switch in noise, one Kp for the three tasks, symmetric speed bounds, no control period: it is
// fixed at sim::kControlPeriodS); the controller, the world and the lidar each want their own
// copy in their own config struct. DeriveRunConfigs is the only function that makes those
// copies and resolves the keys whose default follows another key, so the runner, the video
// observer and the output estimate cannot disagree about them.
#pragma once

#include "mm/control/controller.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/config.h"
#include "mm/sim/lidar.h"

namespace mm::scenario {

struct RunConfigs {
  control::ControllerConfig controller;  ///< task mode and control period from the scenario
  sim::WorldConfig world;                ///< seed and noise; the scene's MJCF appended
  sim::LidarConfig lidar;                ///< seed; noise_enabled: lidar.noise, else noise.enabled
  /// lidar.enabled, else whether environment.obstacles is not empty.
  bool lidar_enabled = false;
};

/// The configs of a run of `scenario`.
RunConfigs DeriveRunConfigs(const Scenario& scenario);

/// s, the control period of a run of `scenario` (DeriveRunConfigs(s).controller.dt, cheaply).
double ControlPeriodS(const Scenario& scenario);

}  // namespace mm::scenario
