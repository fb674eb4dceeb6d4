// `outputs.states: true`: states.bin, every control tick's state as a picture of the run
// needs it (`mmsim view --replay RUN_DIR` plays it without simulating): the MuJoCo positions
// after the tick (qpos, the moving posts' mocap poses), the true EE and base, what the
// overlays draw (the target, the forces, the controller's obstacle circles and their tracked
// velocities, the lidar returns) and the controller's diagnostics.
//
// The file: "MMSTATE1", then int32 nq, nmocap; then per tick a little-endian float64 record
// (see StateTick) whose variable parts (obstacles, scan points) are prefixed by their counts.
// Written under "<path>.tmp" and renamed into place by Commit, as the CSVs are.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "mm/control/controller.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/sim/lidar.h"
#include "mm/sim/world.h"

namespace mm::scenario {

/// What a picture of a run draws from one control tick, collected in one place for the
/// videos, the viewer and the state record.
struct TickOverlay {
  bool have_tick = false;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< m, the reference's EE position
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N, the measured EE force
  std::vector<Eigen::Vector3d> obstacles;            ///< (x, y, r), m, the controller's circles
  std::vector<Eigen::Vector3d> obstacle_velocities;  ///< (vx, vy, 0), m/s, tracked, same order
  std::vector<Eigen::Vector3d> scan_points;          ///< m, world, every kScanStride-th beam

  static constexpr int kScanStride = 4;  // every 4th beam: enough to see the posts, few geoms

  /// Capacity for the 125 Hz loop: CollectTickOverlay then allocates nothing.
  void Reserve() {
    obstacles.reserve(256);
    obstacle_velocities.reserve(256);
    scan_points.reserve(2048);
  }
};

inline void CollectTickOverlay(const TickView& view, TickOverlay* o) {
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

/// One tick of states.bin.
struct StateTick {
  double t = 0.0;                  ///< s, the tick's time (the state is at t + dt)
  std::vector<double> qpos;        ///< nq, after the tick's step
  std::vector<double> mocap_pos;   ///< 3 nmocap
  std::vector<double> mocap_quat;  ///< 4 nmocap
  Eigen::Vector3d ee = Eigen::Vector3d::Zero();    ///< m, the true EE position after the step
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  ///< the true (x, y, yaw) after the step
  TickOverlay overlay;
  Eigen::Vector3d desired_force = Eigen::Vector3d::Zero();  ///< N
  Eigen::Vector3d base_used = Eigen::Vector3d::Zero();      ///< the controller's (x, y, yaw)
  control::ControllerOutput output;  ///< pose_error, manipulability, QP, fallback, watchdog
  std::uint64_t active_faults = 0;
};

class StateRecordWriter {
 public:
  /// Opens "<path>.tmp" for `world`'s model. Throws std::runtime_error naming the path.
  StateRecordWriter(std::string path, const sim::World& world);
  /// Without Commit: removes the temporary file.
  ~StateRecordWriter();
  StateRecordWriter(const StateRecordWriter&) = delete;
  StateRecordWriter& operator=(const StateRecordWriter&) = delete;

  /// One tick, after its step (`view` as the observers saw it, its world stepped). Allocates
  /// nothing unless the tick has more obstacles or returns than any before.
  void Append(const TickView& view, std::uint64_t active_faults);
  /// Flushes and renames into place; throws std::runtime_error naming the path on failure.
  void Commit();

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  int nq_ = 0, nmocap_ = 0;
  TickOverlay overlay_;
  std::vector<double> row_;
};

/// Bytes of a states.bin of `ticks` ticks of a model with `nq` positions and `nmocap` mocap
/// bodies, each tick with at most `max_obstacles` circles and `max_scan_points` returns: an
/// upper bound, exact when every tick has that many (the output estimate's).
std::uint64_t StateRecordBytesBound(std::uint64_t ticks, int nq, int nmocap, int max_obstacles,
                                    int max_scan_points);

/// Reads a whole states.bin. Throws std::runtime_error naming the file and what is wrong.
std::vector<StateTick> ReadStateRecord(const std::string& path);

}  // namespace mm::scenario
