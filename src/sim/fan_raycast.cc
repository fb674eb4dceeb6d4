#include "fan_raycast.h"

#include <algorithm>
#include <cmath>

namespace mm::sim::detail {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Relative slack on every cull: a ray is skipped only when it misses by more than rounding.
constexpr double kSlack = 1e-9;

// MuJoCo 2.2's ray_eliminate with flg_static = 1: geoms mj_ray does not test at all.
bool Eliminated(const mjModel* m, int g, const mjtByte* geomgroup, int bodyexclude) {
  if (m->geom_bodyid[g] == bodyexclude) return true;
  const int mat = m->geom_matid[g];
  if (mat < 0 && m->geom_rgba[4 * g + 3] == 0) return true;    // invisible geom
  if (mat >= 0 && m->mat_rgba[4 * mat + 3] == 0) return true;  // invisible material
  if (geomgroup == nullptr) return false;
  const int group = std::clamp(m->geom_group[g], 0, mjNGROUP - 1);
  return geomgroup[group] == 0;
}

bool Primitive(int type) {
  return type == mjGEOM_PLANE || type == mjGEOM_SPHERE || type == mjGEOM_CAPSULE ||
         type == mjGEOM_ELLIPSOID || type == mjGEOM_CYLINDER || type == mjGEOM_BOX;
}

double Dot3(const mjtNum* a, const mjtNum* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The rays whose angle lies in [lo, hi] (rad, any branch), as index ranges: at most two per
// branch of 2 pi, with one ray of margin on each side.
template <typename F>
void ForRaysInArc(const Fan& fan, double lo, double hi, F&& cast) {
  const int last = fan.num_rays - 1;
  for (int k = -1; k <= 1; ++k) {
    const double shift = k * kTwoPi - fan.angle_min;
    const double first = std::ceil((lo + shift) / fan.angle_increment) - 1;
    const double end = std::floor((hi + shift) / fan.angle_increment) + 1;
    if (end < 0 || first > last) continue;
    const int i0 = static_cast<int>(std::max(first, 0.0));
    const int i1 = static_cast<int>(std::min(end, static_cast<double>(last)));
    for (int i = i0; i <= i1; ++i) cast(i);
  }
}

}  // namespace

bool CastFan(const mjModel* m, const mjData* d, const Fan& fan, const mjtByte* geomgroup,
             int bodyexclude, mjtNum* dist, int* geom) {
  const double reach = fan.max_distance * (1 + kSlack) + kSlack;
  const mjtNum* o = fan.origin;
  for (int g = 0; g < m->ngeom; ++g) {  // before casting anything: is this our case?
    if (!Eliminated(m, g, geomgroup, bodyexclude) && !Primitive(m->geom_type[g])) return false;
  }
  std::fill(dist, dist + fan.num_rays, -1.0);
  std::fill(geom, geom + fan.num_rays, -1);
  // Geoms in id order and a strictly nearer hit replaces: mj_ray's rule for ties.
  for (int g = 0; g < m->ngeom; ++g) {
    if (Eliminated(m, g, geomgroup, bodyexclude)) continue;
    const int type = m->geom_type[g];
    const mjtNum* pos = d->geom_xpos + 3 * g;
    auto cast = [&](int i) {
      const mjtNum* dir = fan.dirs + 3 * i;
      const mjtNum x = mju_rayGeom(pos, d->geom_xmat + 9 * g, m->geom_size + 3 * g, o, dir, type);
      if (x >= 0 && (dist[i] < 0 || x < dist[i])) {
        dist[i] = x;
        geom[i] = g;
      }
    };
    const mjtNum v[3] = {pos[0] - o[0], pos[1] - o[1], pos[2] - o[2]};
    const double rb = m->geom_rbound[g];
    if (type == mjGEOM_PLANE) {
      // Ray i meets the plane at t = h / (n . dir_i), with n . dir_i = A cos(a_i - psi): none
      // is within reach if |h| / A is not.
      const mjtNum* mat = d->geom_xmat + 9 * g;
      const mjtNum n[3] = {mat[2], mat[5], mat[8]};
      const double h = Dot3(v, n);
      const double nx = Dot3(n, fan.x_axis), ny = Dot3(n, fan.y_axis);
      const double a = std::hypot(nx, ny);
      if (std::abs(h) > reach * a * (1 + kSlack)) continue;
      for (int i = 0; i < fan.num_rays; ++i) cast(i);
      continue;
    }
    if (!(rb > 0.0)) {  // no bounding sphere to cull with
      for (int i = 0; i < fan.num_rays; ++i) cast(i);
      continue;
    }
    const double dd = Dot3(v, v);
    const double reach_rb = reach + rb;
    if (dd > reach_rb * reach_rb * (1 + kSlack)) continue;  // farther than the range
    const double inside = dd - rb * rb;
    if (inside <= kSlack * (dd + rb * rb)) {  // the laser is inside the bounding sphere
      for (int i = 0; i < fan.num_rays; ++i) cast(i);
      continue;
    }
    // A ray at angle a meets the sphere only if cos(a - phi) >= sqrt(dd - rb^2) / rho, with
    // (rho, phi) the centre's polar coordinates in the fan's plane.
    const double vx = Dot3(v, fan.x_axis), vy = Dot3(v, fan.y_axis);
    const double rho = std::hypot(vx, vy);
    const double c0 = std::sqrt(inside) / rho;
    if (!(c0 <= 1.0 + kSlack)) continue;  // the sphere does not reach the fan's plane
    const double half = std::acos(std::min(c0, 1.0)) + kSlack;
    const double phi = std::atan2(vy, vx);
    ForRaysInArc(fan, phi - half, phi + half, cast);
  }
  return true;
}

}  // namespace mm::sim::detail
