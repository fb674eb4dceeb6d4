#include "view/footprint_gap.h"

#include <cmath>
#include <limits>

#include "mm/control/footprint.h"

namespace mm::view {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRingPoints = 48;  // a ring's segments: round at any zoom the viewer offers

Eigen::Matrix2d Rotation(double yaw) {
  Eigen::Matrix2d r;
  r << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  return r;
}

FootprintGap CircleGap(const Eigen::Vector2d& centre_W, double radius, const Eigen::Vector3d& o) {
  FootprintGap g;
  const Eigen::Vector2d diff = o.head<2>() - centre_W;
  const double d = diff.norm();
  const Eigen::Vector2d n = d > 0.0 ? Eigen::Vector2d(diff / d) : Eigen::Vector2d::UnitX();
  g.gap_m = d - o.z() - radius;
  g.on_footprint = centre_W + radius * n;
  g.on_obstacle = o.head<2>() - o.z() * n;
  return g;
}

std::vector<Eigen::Vector3d> Ring(const Eigen::Vector2d& centre, double radius, double z) {
  std::vector<Eigen::Vector3d> ring;
  for (int i = 0; i <= kRingPoints; ++i) {
    const double a = 2.0 * kPi * i / kRingPoints;
    ring.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a), z);
  }
  return ring;
}

// A rectangle (half extents, centre, base frame) grown by `offset`: straight sides and
// quarter circles at the corners, in the world.
std::vector<Eigen::Vector3d> RoundedBox(const Eigen::Vector2d& half, const Eigen::Vector2d& centre,
                                        double offset, const Eigen::Vector3d& base, double z) {
  const Eigen::Matrix2d R = Rotation(base.z());
  const Eigen::Vector2d p_b = base.head<2>();
  std::vector<Eigen::Vector3d> out;
  constexpr int kCornerPoints = 8;
  for (int corner = 0; corner < 4; ++corner) {
    const double sx = (corner == 0 || corner == 3) ? 1.0 : -1.0;
    const double sy = corner < 2 ? 1.0 : -1.0;
    const Eigen::Vector2d c = centre + Eigen::Vector2d(sx * half.x(), sy * half.y());
    for (int i = 0; i <= kCornerPoints; ++i) {
      const double a = 0.5 * kPi * (corner + static_cast<double>(i) / kCornerPoints);
      const Eigen::Vector2d p_B = c + offset * Eigen::Vector2d(std::cos(a), std::sin(a));
      const Eigen::Vector2d p_W = p_b + R * p_B;
      out.emplace_back(p_W.x(), p_W.y(), z);
    }
  }
  out.push_back(out.front());
  return out;
}

}  // namespace

FootprintGap NearestGap(const control::Footprint& f, const Eigen::Vector3d& base,
                        const Eigen::Vector3d& obstacle) {
  const Eigen::Matrix2d R = Rotation(base.z());
  const Eigen::Vector2d p_b = base.head<2>();
  switch (f.shape) {
    case control::FootprintShape::kCircle:
      return CircleGap(p_b, f.base_radius_m, obstacle);
    case control::FootprintShape::kCircles: {
      FootprintGap best;
      best.gap_m = std::numeric_limits<double>::infinity();
      for (const control::FootprintCircle& c : f.circles) {
        const FootprintGap g = CircleGap(p_b + R * c.centre_m, c.radius_m, obstacle);
        if (g.gap_m < best.gap_m) best = g;
      }
      return best;
    }
    case control::FootprintShape::kBox: {
      const control::FootprintContact k = control::BoxContact(
          0.5 * f.box_size_m, f.box_offset_m, R.transpose() * (obstacle.head<2>() - p_b),
          obstacle.z());
      FootprintGap g;
      g.gap_m = k.distance_m;
      g.on_footprint = p_b + R * k.point_B;
      g.on_obstacle = g.on_footprint + k.distance_m * (R * k.normal_B);
      return g;
    }
  }
  return {};
}

std::vector<std::vector<Eigen::Vector3d>> FootprintOutlines(const control::Footprint& f,
                                                            const Eigen::Vector3d& base,
                                                            double offset_m, double z) {
  const Eigen::Matrix2d R = Rotation(base.z());
  const Eigen::Vector2d p_b = base.head<2>();
  std::vector<std::vector<Eigen::Vector3d>> out;
  switch (f.shape) {
    case control::FootprintShape::kCircle:
      out.push_back(Ring(p_b, f.base_radius_m + offset_m, z));
      break;
    case control::FootprintShape::kCircles:
      for (const control::FootprintCircle& c : f.circles) {
        out.push_back(Ring(p_b + R * c.centre_m, c.radius_m + offset_m, z));
      }
      break;
    case control::FootprintShape::kBox:
      out.push_back(RoundedBox(0.5 * f.box_size_m, f.box_offset_m, offset_m, base, z));
      break;
  }
  return out;
}

}  // namespace mm::view
