#include "mm/control/solid_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mm::control {
namespace {

// Signed distance of the 2D point q (a box's local |x| - half, per axis) from the corner
// region's rule, extended to N dimensions: outside, the norm of the positive part; inside, the
// largest (least negative) component. grad gets the unit gradient in the same coordinates.
template <int N>
double BoxDistance(const Eigen::Matrix<double, N, 1>& q, Eigen::Matrix<double, N, 1>* grad) {
  const Eigen::Matrix<double, N, 1> outside = q.cwiseMax(0.0);
  const double out_norm = outside.norm();
  if (out_norm > 0.0) {
    *grad = outside / out_norm;
    return out_norm;
  }
  Eigen::Index k;
  const double inside = q.maxCoeff(&k);
  grad->setZero();
  (*grad)[k] = 1.0;
  return inside;
}

}  // namespace

double SignedDistance(const SolidObstacle& o, const Vector3d& x_W, Vector3d* n_W) {
  const Vector3d d = x_W - o.p_W;
  if (o.shape == SolidObstacle::Shape::kBox) {
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    const Vector3d x(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());  // box frame
    Vector3d g;
    const double dist = BoxDistance<3>(x.cwiseAbs() - o.half, &g);
    for (int i = 0; i < 3; ++i) g[i] = x[i] < 0.0 ? -g[i] : g[i];
    *n_W = Vector3d(c * g.x() - s * g.y(), s * g.x() + c * g.y(), g.z());
    return dist;
  }
  // Upright cylinder: a 2D box in (radial distance, height). On the axis the radial direction
  // is undefined; x is then picked (only the inside or the caps reach it, where it has no
  // weight unless the radial coordinate is the nearest).
  const double rho = d.head<2>().norm();
  const Eigen::Vector2d radial =
      rho > 0.0 ? Eigen::Vector2d(d.head<2>() / rho) : Eigen::Vector2d::UnitX();
  const double height = std::isinf(o.half.z()) ? -std::numeric_limits<double>::infinity()
                                               : std::abs(d.z()) - o.half.z();
  Eigen::Vector2d g;
  const double dist = BoxDistance<2>(Eigen::Vector2d(rho - o.half.x(), height), &g);
  *n_W = Vector3d(g.x() * radial.x(), g.x() * radial.y(), d.z() < 0.0 ? -g.y() : g.y());
  return dist;
}

SegmentClosest ClosestOnSegment(const Vector3d& a_W, const Vector3d& b_W,
                                const SolidObstacle& obstacle) {
  const Vector3d ab = b_W - a_W;
  Vector3d n;
  SegmentClosest out;
  const double ab_xy = ab.head<2>().squaredNorm();
  if (obstacle.shape == SolidObstacle::Shape::kUprightCylinder && std::isinf(obstacle.half.z())) {
    // An infinitely tall post (the lidar's): the 2D distance of the axis to the segment's
    // projection, in closed form (the most common pair, and the cheapest).
    if (ab_xy > 0.0) {
      const double s = (obstacle.p_W.head<2>() - a_W.head<2>()).dot(ab.head<2>()) / ab_xy;
      out.s = std::clamp(s, 0.0, 1.0);
    }
  } else if (ab.squaredNorm() > 0.0) {
    out.s = GoldenMinimum([&](double s) { return SignedDistance(obstacle, a_W + s * ab, &n); }, 0.0,
                          1.0, 1e-10);
  }
  out.p_W = a_W + out.s * ab;
  out.distance = SignedDistance(obstacle, out.p_W, &out.n_W);
  return out;
}

}  // namespace mm::control
