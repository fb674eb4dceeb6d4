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

namespace {

// ---- the segment against a finite upright cylinder, by cases ------------------------------
//
// Along the segment x(s) = a + s (b - a), in the cylinder's frame, rho(s)^2 = q(s) is a quadratic
// and z(s) is linear. Between the breakpoints below, the signed distance f is one smooth piece
// (BoxDistance<2>'s case is fixed): rho - R (beside the post), |z| - H (over a cap), their
// maximum (inside), or the distance to a rim circle. f is convex, so its minimum is at a
// breakpoint, at an end, or at the minimum of the piece it lies in: a short list of candidates,
// each evaluated exactly, replaces the search.

// Room for every candidate: the ends, 3 plane crossings, 2 radius crossings, 4 crossings of
// rho - R = +-z - H, the radial closest approach and one rim minimum per interval.
constexpr int kMaxCandidates = 32;

struct Candidates {
  double s[kMaxCandidates];
  int n = 0;
  void Add(double x) {
    if (x > 0.0 && x < 1.0 && n < kMaxCandidates) s[n++] = x;
  }
};

// The real roots of c2 s^2 + c1 s + c0 in (0, 1), computed without cancellation.
void AddQuadraticRoots(double c2, double c1, double c0, Candidates* out) {
  if (c2 == 0.0) {
    if (c1 != 0.0) out->Add(-c0 / c1);
    return;
  }
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0.0) return;
  const double k = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  out->Add(k / c2);
  if (k != 0.0) out->Add(c0 / k);
}

// The segment in the cylinder's frame: xy offset A + s B from the axis, height z0 + s dz.
struct AxialSegment {
  Eigen::Vector2d A, B;
  double z0, dz;
  double Rho(double s) const { return (A + s * B).norm(); }
  double Z(double s) const { return z0 + s * dz; }
};

// The minimum on [lo, hi] of the squared distance to the rim circle at height sigma H,
//   F(s) = (rho - R)^2 + (sigma z - H)^2,
// convex there (the square of the convex, positive f): the root of F' by Newton's method,
// kept inside a shrinking bracket (bisection when a step leaves it), to rounding.
double RimPieceMinimum(const AxialSegment& g, double R, double H, double sigma, double lo,
                       double hi) {
  auto slope = [&](double s, double* curvature) {
    const Eigen::Vector2d xy = g.A + s * g.B;
    const double rho = xy.norm();
    const double rho_d = xy.dot(g.B) / rho;                           // d rho / ds
    const double rho_dd = (g.B.squaredNorm() - rho_d * rho_d) / rho;  // d^2 rho / ds^2
    const double h = sigma * g.Z(s) - H;
    *curvature = 2.0 * (rho_d * rho_d + (rho - R) * rho_dd + g.dz * g.dz);
    return 2.0 * ((rho - R) * rho_d + sigma * g.dz * h);
  };
  double curvature;
  if (slope(lo, &curvature) >= 0.0) return lo;
  if (slope(hi, &curvature) <= 0.0) return hi;
  double s = 0.5 * (lo + hi);
  for (int i = 0; i < 100; ++i) {
    const double d = slope(s, &curvature);
    if (d == 0.0) break;
    (d < 0.0 ? lo : hi) = s;
    double next = s - d / curvature;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) <= 1e-15 || hi - lo <= 1e-15) return next;
    s = next;
  }
  return s;
}

// The minimizing s of the signed distance to a finite upright cylinder along [a, b] (a != b).
double FiniteCylinderMinimum(const Vector3d& a, const Vector3d& ab, const SolidObstacle& o) {
  const double R = o.half.x(), H = o.half.z();
  const AxialSegment g{(a - o.p_W).head<2>(), ab.head<2>(), a.z() - o.p_W.z(), ab.z()};
  const double bb = g.B.squaredNorm(), ab_ = g.A.dot(g.B), aa = g.A.squaredNorm();
  Candidates c;
  if (g.dz != 0.0) {  // the planes z = -H, 0, H
    for (const double z : {-H, 0.0, H}) c.Add((z - g.z0) / g.dz);
  }
  AddQuadraticRoots(bb, 2.0 * ab_, aa - R * R, &c);  // rho = R
  // rho - R = sigma z - H, i.e. q(s) = (R - H + sigma z(s))^2: where the inside's two faces
  // tie (the spurious roots of the squaring only add candidates).
  for (const double sigma : {-1.0, 1.0}) {
    const double k0 = R - H + sigma * g.z0, k1 = sigma * g.dz;
    AddQuadraticRoots(bb - k1 * k1, 2.0 * (ab_ - k0 * k1), aa - k0 * k0, &c);
  }
  if (bb > 0.0) c.Add(-ab_ / bb);  // the radial closest approach: the minimum of rho
  // The rim pieces: intervals between the breakpoints that lie beyond both the radius and a
  // cap, where the minimum may be inside the interval.
  std::sort(c.s, c.s + c.n);
  const int num_breaks = c.n;
  for (int i = 0; i <= num_breaks; ++i) {
    const double lo = i == 0 ? 0.0 : c.s[i - 1], hi = i == num_breaks ? 1.0 : c.s[i];
    const double mid = 0.5 * (lo + hi), z = g.Z(mid);
    if (hi > lo && g.Rho(mid) > R && std::abs(z) > H) {
      c.Add(RimPieceMinimum(g, R, H, z < 0.0 ? -1.0 : 1.0, lo, hi));
    }
  }
  // The exact value at each candidate; the first (smallest s) of equal minima.
  Vector3d n;
  double best = 0.0, f_best = SignedDistance(o, a, &n);
  auto consider = [&](double s) {
    const double f = SignedDistance(o, a + s * ab, &n);
    if (f < f_best || (f == f_best && s < best)) {
      best = s;
      f_best = f;
    }
  };
  for (int i = 0; i < c.n; ++i) consider(c.s[i]);
  consider(1.0);
  return best;
}

}  // namespace

SegmentClosest ClosestOnSegment(const Vector3d& a_W, const Vector3d& b_W,
                                const SolidObstacle& obstacle) {
  const Vector3d ab = b_W - a_W;
  Vector3d n;
  SegmentClosest out;
  const double ab_xy = ab.head<2>().squaredNorm();
  const bool cylinder = obstacle.shape == SolidObstacle::Shape::kUprightCylinder;
  if (cylinder && std::isinf(obstacle.half.z())) {
    // An infinitely tall post (the lidar's): the 2D distance of the axis to the segment's
    // projection, in closed form (the most common pair, and the cheapest).
    if (ab_xy > 0.0) {
      const double s = (obstacle.p_W.head<2>() - a_W.head<2>()).dot(ab.head<2>()) / ab_xy;
      out.s = std::clamp(s, 0.0, 1.0);
    }
  } else if (ab.squaredNorm() > 0.0) {
    out.s = cylinder ? FiniteCylinderMinimum(a_W, ab, obstacle)
                     : GoldenMinimum(
                           [&](double s) { return SignedDistance(obstacle, a_W + s * ab, &n); },
                           0.0, 1.0, 1e-10);
  }
  out.p_W = a_W + out.s * ab;
  out.distance = SignedDistance(obstacle, out.p_W, &out.n_W);
  return out;
}

}  // namespace mm::control
