// A planar fan of rays cast geom by geom instead of ray by ray (internal to mm::sim). mj_ray
// tests every geom of the model for every one of a scan's 1081 beams; but a post seen from
// the laser covers a few degrees of the fan, and a geom farther than the range covers none.
// CastFan visits each geom once, works out from its bounding sphere which beams can reach it,
// and casts only those with MuJoCo's own mju_rayGeom: the same geoms, the same arithmetic and
// the same tie rule as mj_ray, so every distance within range and every hit geom is mj_ray's
// to the last bit (tests/sim/fan_raycast_test.cc).
#pragma once

#include <mujoco/mujoco.h>

namespace mm::sim::detail {

/// The fan: ray i leaves `origin` along dirs[3i..3i+2] = cos(a_i) x_axis + sin(a_i) y_axis,
/// a_i = angle_min + i angle_increment, for unit, orthogonal x_axis and y_axis.
struct Fan {
  const mjtNum* origin = nullptr;
  const mjtNum* x_axis = nullptr;
  const mjtNum* y_axis = nullptr;
  const mjtNum* dirs = nullptr;  // 3 num_rays
  int num_rays = 0;
  double angle_min = 0.0, angle_increment = 0.0;
  double max_distance = 0.0;  ///< where the nearest hit is beyond it, see CastFan
};

/// For every ray, what mj_ray(m, d, origin, dir_i, geomgroup, 1, bodyexclude, &geom) returns
/// (the distance, or -1, in dist[i]; the geom, or -1, in geom[i]), except where that nearest
/// hit is farther than fan.max_distance: then dist[i] is -1 or also beyond it (geoms out of
/// reach are not cast). Returns false, with dist and geom
/// undefined, if a geom mj_ray would test is not a primitive (mesh, height field): then call
/// mj_ray. Never allocates.
bool CastFan(const mjModel* m, const mjData* d, const Fan& fan, const mjtByte* geomgroup,
             int bodyexclude, mjtNum* dist, int* geom);

}  // namespace mm::sim::detail
