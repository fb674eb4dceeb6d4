// Distances to the known 3D obstacles (SolidObstacle, limit.h): the signed distance of a point
// and the point of a segment nearest the obstacle, for the arm's capsules (arm_collision.h).
//
// Both shapes are convex, so their signed distance f is convex, and so is f along a segment.
// For an upright cylinder its minimum is exact (to rounding): f is smooth between a few
// breakpoints (the crossings of the radius and the cap planes), so the minimum is one of a
// short list of candidates (ClosestOnSegment). For a box, a golden-section search finds it to
// 1e-10 of the segment's length, with no case analysis of which face or edge is nearest. No
// allocation.
#pragma once

#include "mm/control/limit.h"
#include "mm/control/se3.h"

namespace mm::control {

/// The signed distance (m; < 0 inside) from x_W to the obstacle's surface, and in *n_W its unit
/// gradient (the direction that increases it fastest, away from the obstacle).
double SignedDistance(const SolidObstacle& obstacle, const Vector3d& x_W, Vector3d* n_W);

/// The point of a segment nearest to an obstacle.
struct SegmentClosest {
  double s = 0.0;                    ///< in [0, 1]: the point is a + s (b - a)
  Vector3d p_W = Vector3d::Zero();   ///< that point, world
  double distance = 0.0;             ///< m, its signed distance (< 0: the segment is inside)
  Vector3d n_W = Vector3d::UnitX();  ///< unit gradient of the distance at p_W
};

/// The minimum of SignedDistance over the segment [a_W, b_W] (a point when a = b). For an upright
/// cylinder, exact: in closed form when infinitely tall; when finite, the best of the
/// breakpoints (the crossings of z = 0, +-h and of the radius, where the inside's faces tie),
/// the radial closest approach and each rim piece's minimum (Newton's method on a convex
/// piece, to rounding); of equal minima, the smallest s. For a box, to 1e-10 in s.
SegmentClosest ClosestOnSegment(const Vector3d& a_W, const Vector3d& b_W,
                                const SolidObstacle& obstacle);

/// Golden-section minimum of a convex (unimodal) f on [lo, hi], to tol; returns the argument.
template <typename F>
double GoldenMinimum(F&& f, double lo, double hi, double tol) {
  constexpr double kInvPhi = 0.6180339887498949;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > tol) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
  // The ends too: a minimum at an end (the common case for a short link) is then exact.
  double best = 0.5 * (lo + hi), f_best = f(best);
  for (const double x : {lo, hi}) {
    const double fx = f(x);
    if (fx < f_best) {
      best = x;
      f_best = fx;
    }
  }
  return best;
}

}  // namespace mm::control
