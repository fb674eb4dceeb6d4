// The viewer's text panel (top left): the run's time and state, the controller's errors and
// the QP's, the fallback and the watchdog, as two columns of MuJoCo's overlay text.
#pragma once

#include <cstdint>
#include <string>

#include "mm/sim/renderer.h"
#include "view/layers.h"
#include "view/tick_state.h"

namespace mm::view {

struct PanelStatus {
  std::string name;           ///< the scenario's
  double t_s = 0.0;           ///< simulated time
  double duration_s = 0.0;
  std::string speed;          ///< "x1", "max", ...
  bool paused = false;
  bool done = false;
  std::uint64_t active_faults = 0;  ///< bits of the scenario's faults active now
  std::string fault_names;          ///< the active faults' types, "lidar_blackout, ..."
  std::string message;              ///< one line for the user ("" for none)
  bool help = false;                ///< F1: the keys instead of the values
  LayerSet layers;                  ///< which overlays are on (for the help)
  bool plots = false;
};

/// Fills overlay->caption and caption_values.
void FillPanel(const PanelStatus& status, const TickState& state, sim::SceneOverlay* overlay);

}  // namespace mm::view
