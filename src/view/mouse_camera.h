// The mouse's changes to a camera preset: orbit (left drag), pan (right drag), zoom (scroll),
// kept as offsets from the preset so that "follow" keeps following the base while the user
// looks at it from another side. A camera of the model (kModel) is left as it is.
#pragma once

#include <Eigen/Core>

#include "mm/sim/renderer.h"
#include "view/window.h"

namespace mm::view {

class MouseCamera {
 public:
  /// Adds a drag; `height_px` is the window's height (a drag across it orbits 180 degrees and
  /// pans by the distance to the look-at point).
  void Apply(const MouseDrag& drag, int height_px);
  void Reset() { *this = MouseCamera(); }
  /// The preset `view` moved by the offsets.
  sim::CameraView Adjust(sim::CameraView view);

 private:
  double azimuth_deg_ = 0.0, elevation_deg_ = 0.0;
  double zoom_ = 1.0;  // distance factor
  Eigen::Vector3d pan_W_ = Eigen::Vector3d::Zero();  // accumulated pan (m), world frame
  sim::CameraView last_;                              // the last Adjust's result
};

}  // namespace mm::view
