// The configs of mm::control and mm::sim that a run of a scenario uses, derived in one place.
//
// A Scenario stores each value once (the task mode in task, the seed at the top, the noise
// switch in noise); the controller, the world and the lidar each want their own copy in their
// own config struct. DeriveRunConfigs is the only function that makes those copies, so the
// runner, the video observer and the output estimate cannot disagree about them.
#pragma once

#include "mm/control/controller.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/config.h"
#include "mm/sim/lidar.h"

namespace mm::scenario {

struct RunConfigs {
  control::ControllerConfig controller;  ///< task mode and control period from the scenario
  sim::WorldConfig world;                ///< seed from the scenario; the scene's MJCF appended
  sim::LidarConfig lidar;                ///< seed and noise switch from the scenario
};

/// The configs of a run of `scenario`.
RunConfigs DeriveRunConfigs(const Scenario& scenario);

/// s, the control period of a run of `scenario` (DeriveRunConfigs(s).controller.dt, cheaply).
double ControlPeriodS(const Scenario& scenario);

}  // namespace mm::scenario
