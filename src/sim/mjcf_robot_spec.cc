// The cross-field rules of the robot file's declaration (mjcf_robot_spec.h).
#include "mm/sim/mjcf_robot_spec.h"

#include <string>

namespace mm::sim::detail {

std::string FootprintRule(const RobotBaseSpec& b) {
  if (b.type == BaseType::kFixed && b.footprint.empty()) return "";
  if (b.footprint.size() < 3) {
    return "expected at least 3 vertices, found " + std::to_string(b.footprint.size());
  }
  // The chassis box is centred on the base frame's origin in x, y: its four corners must lie
  // in the footprint, or the obstacle dampers would let the chassis touch what they avoid.
  const double hx = 0.5 * b.size_m.x(), hy = 0.5 * b.size_m.y();
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy),
                                   Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy)}) {
    if (!PolygonContains(b.footprint, c)) {
      return "the footprint does not enclose the base: chassis corner [" +
             control::FormatNumber(c.x()) + ", " + control::FormatNumber(c.y()) +
             "] (from size_m) is outside it";
    }
  }
  return "";
}

std::string BaseLimitRule(const std::vector<double>& v, BaseType t) {
  const int n = BaseInputs(t);
  if (static_cast<int>(v.size()) == n) return "";
  return "expected " + std::to_string(n) + " values (one per input of a " +
         std::string(ToString(t)) + " base), found " + std::to_string(v.size());
}

}  // namespace mm::sim::detail
