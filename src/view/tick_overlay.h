// What a picture of a run draws from one control tick, collected in one place for the videos
// (cli/video_observer.cc) and the viewer (view/tick_state.cc): the target, the measured force,
// the obstacle circles the controller used with their tracked velocities, and the latest
// lidar returns. Header-only so that mmsim's --video needs it without the viewer's library.
//
// Called from inside the 125 Hz tick: it only clears and refills vectors whose capacity
// Reserve() set, so it allocates nothing.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

#include "mm/control/controller_input.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/sim/lidar.h"
#include "mm/sim/world.h"

namespace mm::view {

struct TickOverlay {
  bool have_tick = false;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< m, the reference's EE position
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N, the measured EE force
  std::vector<Eigen::Vector3d> obstacles;            ///< (x, y, r), m, the controller's circles
  std::vector<Eigen::Vector3d> obstacle_velocities;  ///< (vx, vy, 0), m/s, tracked, same order
  std::vector<Eigen::Vector3d> scan_points;          ///< m, world, every kScanStride-th beam

  static constexpr int kScanStride = 4;  // every 4th beam: enough to see the posts, few geoms

  void Reserve() {
    obstacles.reserve(256);
    obstacle_velocities.reserve(256);
    scan_points.reserve(2048);
  }
};

inline void CollectTickOverlay(const scenario::TickView& view, TickOverlay* o) {
  o->have_tick = true;
  o->target = view.reference->pose.p;
  o->force = view.measurement->w_ee.head<3>();
  o->obstacles.clear();
  o->obstacle_velocities.clear();
  for (int i = 0; i < view.input->num_obstacles; ++i) {
    const control::CircleObstacle& c = view.input->obstacles[i];
    o->obstacles.emplace_back(c.p_W.x(), c.p_W.y(), c.r);
    o->obstacle_velocities.emplace_back(c.v_W.x(), c.v_W.y(), 0.0);
  }
  // The latest scan's returns at the laser's height.
  o->scan_points.clear();
  if (view.scan == nullptr || view.scan->sequence < 0) return;
  const sim::LidarScan& scan = *view.scan;
  const double z = view.world->LidarSitePosition().z();
  for (int i = 0; i < scan.num_beams; i += TickOverlay::kScanStride) {
    const double r = scan.ranges[static_cast<std::size_t>(i)];
    if (!std::isfinite(r)) continue;
    const double a = scan.sensor_pose_W.z() + scan.angle_min + i * scan.angle_increment;
    o->scan_points.emplace_back(scan.sensor_pose_W.x() + r * std::cos(a),
                                scan.sensor_pose_W.y() + r * std::sin(a), z);
  }
}

}  // namespace mm::view
