#include "mm/scenario/experiment/perception.h"

#include <algorithm>

namespace mm::scenario {

control::ObstacleMemoryConfig MemoryOf(const PerceptionConfig& p) {
  control::ObstacleMemoryConfig m;
  m.capacity = 2 * p.capacity;
  m.memory_s = p.memory_s;
  // Remembered obstacles are kept where the scan cannot see them whole: beyond the field of
  // view, or within 30 deg of its edge (a post cut by the edge gives a small circle at the
  // wrong place).
  m.half_angle_rad = 0.5 * p.sensor.fov_rad - 30.0 * sim::kDeg;
  m.confirm_scans = p.confirm_scans;
  m.keep_within_m = p.keep_within_m;
  m.tracking = p.tracking;
  return m;
}

Perception::Perception(const PerceptionConfig& config, const sim::World& world)
    : config_(config),
      lidar_(world.MakeLidar(config.sensor)),
      extractor_(config.extraction),
      fresh_(static_cast<std::size_t>(config.capacity)),
      memory_(MemoryOf(config)),
      ranges_(static_cast<std::size_t>(lidar_.num_beams())) {
  lidar_.Reset();
}

bool Perception::Update(sim::World* world, const control::Vector3d& q_b, double t,
                        FaultInjector* faults) {
  const sim::LidarScan& scan = world->UpdateLidar(&lidar_, t);
  if (scan.sequence == last_scan_) return false;
  last_scan_ = scan.sequence;
  if (faults && faults->LidarBlackout()) return false;
  control::ScanView view = sim::ToScanView(scan);
  if (faults && faults->AltersScan()) {
    std::copy(scan.ranges.begin(), scan.ranges.end(), ranges_.begin());
    faults->ApplyToScan(scan, ranges_.data());
    view.ranges = ranges_.data();
  }
  stamp_ = scan.t;
  view.sensor_pose_W = control::SensorPoseFromBase(q_b);
  const int fresh = extractor_.Extract(view, fresh_.data(), config_.capacity);
  for (int i = 0; i < fresh; ++i) fresh_[i].r += config_.inflation_m;
  memory_.Update(fresh_.data(), fresh, view.sensor_pose_W, q_b.head<2>(), t);
  return true;
}

}  // namespace mm::scenario
