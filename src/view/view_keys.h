// The keys the live window and the replay handle alike: speed, camera, help, plots, overlays,
// quit. Each loop handles its own (pause, step, reset, reload, seek, screenshot) first.
#pragma once

#include "view/layers.h"
#include "view/mouse_camera.h"
#include "view/speed.h"
#include "view/window.h"

namespace mm::view {

/// What both loops show and how: the state the shared keys change.
struct ViewKeyState {
  Speed* speed;
  MouseCamera* mouse;
  LayerSet* layers;
  bool* help;
  bool* plots;
  bool* quit;
};

/// Applies `key` if it is one of the shared keys; false otherwise (also for an unknown key).
bool HandleViewKey(Key key, const ViewKeyState& s);

}  // namespace mm::view
