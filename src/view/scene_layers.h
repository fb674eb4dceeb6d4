// The viewer's overlays beyond the videos' (layers.h): the footprint and its rings, the
// damper rows, the tracked velocities, the force arrows and the manipulability bar, as shapes
// of a sim::SceneOverlay.
#pragma once

#include <Eigen/Core>

#include "mm/control/controller.h"
#include "mm/sim/renderer.h"
#include "view/layers.h"
#include "view/tick_overlay.h"

namespace mm::view {

struct LayerInputs {
  const TickOverlay* tick = nullptr;
  const control::ControllerOutput* output = nullptr;
  const control::ObstacleDamperConfig* footprint = nullptr;  ///< with d_s, d_i in gains
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  ///< the controller's (x, y, yaw)
  Eigen::Vector3d ee = Eigen::Vector3d::Zero();    ///< m, the true EE position
  Eigen::Vector3d desired_force = Eigen::Vector3d::Zero();  ///< N, the task's
  double manipulability_ref = 0.0;  ///< m(q) that draws a full-length bar (the start's)
};

/// Where the force arrows end: above the EE, so that neither the tool nor a barrel hides
/// them (m, world).
Eigen::Vector3d ForceArrowHead(const Eigen::Vector3d& ee);

void AddLayers(const LayerSet& layers, const LayerInputs& in, sim::SceneOverlay* overlay);

}  // namespace mm::view
