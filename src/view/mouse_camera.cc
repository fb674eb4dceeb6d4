#include "view/mouse_camera.h"

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>

namespace mm::view {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kZoomStep = 0.9;  // distance factor per scroll step
}  // namespace

void MouseCamera::Apply(const MouseDrag& drag, int height_px) {
  const double h = std::max(1, height_px);
  azimuth_deg_ -= 180.0 * drag.orbit_dx / h;
  elevation_deg_ -= 180.0 * drag.orbit_dy / h;
  zoom_ = std::clamp(zoom_ * std::pow(kZoomStep, drag.zoom), 0.05, 20.0);
  if (drag.pan_dx != 0.0 || drag.pan_dy != 0.0) {
    // The camera's right and up axes at the last drawn view (MuJoCo's free camera: azimuth
    // about world z, elevation below the horizon negative).
    const double az = last_.azimuth * kPi / 180.0, el = last_.elevation * kPi / 180.0;
    const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                  std::sin(el));
    const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d up = right.cross(forward);
    const double scale = last_.distance / h;
    pan_W_ += scale * (-drag.pan_dx * right + drag.pan_dy * up);
  }
}

sim::CameraView MouseCamera::Adjust(sim::CameraView view) {
  if (view.kind == sim::CameraView::Kind::kFree) {
    view.azimuth += azimuth_deg_;
    view.elevation = std::clamp(view.elevation + elevation_deg_, -89.0, 89.0);
    view.distance *= zoom_;
    view.lookat += pan_W_;
  }
  last_ = view;  // the axes the next pan moves along
  return view;
}

}  // namespace mm::view
