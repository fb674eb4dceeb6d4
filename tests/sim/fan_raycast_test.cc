// CastFan (src/sim/fan_raycast.h) must return mj_ray's hit for every ray of a fan, to the last
// bit, whatever the geoms and wherever the fan: held here against mj_ray itself.
#include "sim/fan_raycast.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "common/quiet_scene.h"
#include "mm/sim/world.h"

namespace mm::sim {
namespace {

using ::mm::test::QuietScene;

// Every primitive mj_ray knows, around the robot: upright and tilted, static and on a free
// body, one invisible (mj_ray skips it), one in group 3, a tilted plane besides the floor.
constexpr const char* kScene = R"(
<geom name="cyl" type="cylinder" pos="1.5 0.4 0.5" size="0.1 0.5"/>
<geom name="tilted_cyl" type="cylinder" pos="-1.2 0.8 0.4" size="0.2 0.4" euler="0.3 0.2 0"/>
<geom name="box" type="box" pos="0.2 -1.4 0.3" size="0.3 0.1 0.3" euler="0 0 0.7"/>
<geom name="sphere" type="sphere" pos="2.5 -0.5 0.3" size="0.25"/>
<geom name="capsule" type="capsule" pos="-2 -1 0.3" size="0.1 0.4" euler="1.2 0 0"/>
<geom name="ellipsoid" type="ellipsoid" pos="0.3 2.2 0.3" size="0.3 0.1 0.2"/>
<geom name="ghost" type="box" pos="1.0 -0.3 0.3" size="0.05 0.05 0.3" rgba="1 0 0 0"/>
<geom name="grouped" type="box" pos="-0.9 -0.2 0.3" size="0.05 0.05 0.3" group="3"/>
<geom name="slope" type="plane" pos="6 0 0" size="3 3 0.1" euler="0 -0.4 0"/>
<body name="crate" pos="-1 -2 0.2"><freejoint/>
  <geom name="crate" type="box" size="0.2 0.2 0.2" euler="0.1 0.2 0.3"/>
</body>
)";

struct FanRays {
  mjtNum origin[3], x_axis[3], y_axis[3];
  std::vector<mjtNum> dirs;
  detail::Fan fan;
};

// A fan of `n` rays over `fov` at `origin`, its plane tilted by (roll, pitch) and turned by yaw.
FanRays MakeFan(const mjtNum origin[3], double yaw, double roll, double pitch, int n, double fov,
                double max_distance) {
  FanRays f;
  for (int k = 0; k < 3; ++k) f.origin[k] = origin[k];
  mjtNum quat[4], q_yaw[4], q_roll[4], q_pitch[4], tmp[4], mat[9];
  const mjtNum z[3] = {0, 0, 1}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0};
  mju_axisAngle2Quat(q_yaw, z, yaw);
  mju_axisAngle2Quat(q_pitch, y, pitch);
  mju_axisAngle2Quat(q_roll, x, roll);
  mju_mulQuat(tmp, q_yaw, q_pitch);
  mju_mulQuat(quat, tmp, q_roll);
  mju_quat2Mat(mat, quat);
  for (int k = 0; k < 3; ++k) {
    f.x_axis[k] = mat[3 * k];
    f.y_axis[k] = mat[3 * k + 1];
  }
  const double inc = fov / (n - 1);
  f.dirs.resize(3 * n);
  for (int i = 0; i < n; ++i) {
    const double a = -0.5 * fov + i * inc;
    for (int k = 0; k < 3; ++k)
      f.dirs[3 * i + k] = std::cos(a) * f.x_axis[k] + std::sin(a) * f.y_axis[k];
  }
  f.fan.origin = f.origin;
  f.fan.x_axis = f.x_axis;
  f.fan.y_axis = f.y_axis;
  f.fan.dirs = f.dirs.data();
  f.fan.num_rays = n;
  f.fan.angle_min = -0.5 * fov;
  f.fan.angle_increment = inc;
  f.fan.max_distance = max_distance;
  return f;
}

TEST(CastFan, EveryRayIsMjRaysHitToTheLastBit) {
  World world(QuietScene(kScene));
  const mjModel* m = world.model();
  const mjData* d = world.data();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  mjtByte no_robot[mjNGROUP] = {1, 1, 0, 1, 1, 1};  // the lidar's mask: robot geoms in group 2
  long hits = 0, rays = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const mjtNum origin[3] = {2.5 * u(rng), 2.5 * u(rng), 0.3 + 0.3 * u(rng)};
    // Level fans like the lidar's, then tilted ones that hit the floor and tops of posts.
    const double tilt = trial < 20 ? 0.0 : 0.4;
    const double fov = trial % 3 == 0 ? 2 * M_PI * (1 - 1e-9) : 4.71238898;
    const FanRays f = MakeFan(origin, M_PI * u(rng), tilt * u(rng), tilt * u(rng), 1081, fov,
                              trial % 2 ? 10.0 : 2.0);
    for (const mjtByte* group :
         {static_cast<const mjtByte*>(no_robot), static_cast<const mjtByte*>(nullptr)}) {
      for (int exclude : {-1, mj_name2id(m, mjOBJ_BODY, "laser")}) {
        std::vector<mjtNum> dist(f.fan.num_rays);
        std::vector<int> geom(f.fan.num_rays);
        ASSERT_TRUE(detail::CastFan(m, d, f.fan, group, exclude, dist.data(), geom.data()));
        for (int i = 0; i < f.fan.num_rays; ++i) {
          int want_geom = -1;
          const mjtNum want =
              mj_ray(m, d, f.origin, f.dirs.data() + 3 * i, group, 1, exclude, &want_geom);
          ++rays;
          // Nearest hit beyond reach: a miss or any farther hit is allowed (the lidar reports
          // no return for both).
          if (want > f.fan.max_distance) {
            EXPECT_TRUE(dist[i] < 0 || dist[i] > f.fan.max_distance) << "trial " << trial;
            continue;
          }
          ASSERT_EQ(dist[i], want) << "trial " << trial << " ray " << i;
          ASSERT_EQ(geom[i], want_geom) << "trial " << trial << " ray " << i;
          hits += want >= 0;
        }
      }
    }
  }
  std::printf("%ld rays, %ld hits\n", rays, hits);
  EXPECT_GT(hits, rays / 10) << "the fans must hit something to compare";
}

TEST(CastFan, AMeshLeavesTheScanToMjRay) {
  World world(QuietScene(
      "</worldbody><asset><mesh name=\"tetra\" vertex=\"0 0 0 0.3 0 0 0 0.3 0 0 0 0.3\"/></asset>"
      "<worldbody><geom name=\"rock\" type=\"mesh\" mesh=\"tetra\" pos=\"2 0 0.1\"/>"));
  const mjtNum origin[3] = {0, 0, 0.25};
  const FanRays f = MakeFan(origin, 0, 0, 0, 11, 1.0, 10.0);
  std::vector<mjtNum> dist(11);
  std::vector<int> geom(11);
  EXPECT_FALSE(
      detail::CastFan(world.model(), world.data(), f.fan, nullptr, -1, dist.data(), geom.data()));
}

}  // namespace
}  // namespace mm::sim
