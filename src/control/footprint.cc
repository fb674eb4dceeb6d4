#include "mm/control/footprint.h"

#include <algorithm>
#include <cmath>

namespace mm::control {

std::string_view ToString(FootprintShape shape) { return kFootprintShapeNames.ToString(shape); }

std::vector<FootprintCircle> RidgebackCoverCircles() {
  const double r = std::hypot(0.16, 0.3965);
  return {{Vector2d(-0.32, 0.0), r}, {Vector2d(0.0, 0.0), r}, {Vector2d(0.32, 0.0), r}};
}

FootprintContact BoxContact(const Vector2d& half, const Vector2d& centre, const Vector2d& c_B,
                            double r) {
  const Vector2d c = c_B - centre;  // the obstacle relative to the box centre
  FootprintContact out;
  const Vector2d nearest = c.cwiseMax(-half).cwiseMin(half);
  const Vector2d gap = c - nearest;
  const double outside = gap.norm();
  if (outside > 0.0) {
    out.distance_m = outside - r;
    out.normal_B = gap / outside;
    out.point_B = centre + nearest;
    return out;
  }
  // Inside: leave through the side of least depth (x on ties, so the result is deterministic).
  const Vector2d depth = half - c.cwiseAbs();
  const int axis = depth.y() < depth.x() ? 1 : 0;
  const double sign = c[axis] < 0.0 ? -1.0 : 1.0;
  out.distance_m = -depth[axis] - r;
  out.normal_B = Vector2d::Zero();
  out.normal_B[axis] = sign;
  out.point_B = centre + c;
  out.point_B[axis] = centre[axis] + sign * half[axis];
  return out;
}

double Footprint::Reach() const {
  switch (shape) {
    case FootprintShape::kCircle:
      return base_radius_m;
    case FootprintShape::kBox:
      return box_offset_m.norm() + 0.5 * box_size_m.norm();
    case FootprintShape::kCircles: {
      double reach = 0.0;
      for (const FootprintCircle& c : circles) {
        reach = std::max(reach, c.centre_m.norm() + c.radius_m);
      }
      return reach;
    }
  }
  return base_radius_m;
}

}  // namespace mm::control
