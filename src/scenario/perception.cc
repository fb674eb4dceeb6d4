#include "mm/scenario/perception.h"

#include <algorithm>

namespace mm::scenario {

Perception::Perception(const PerceptionConfig& config, const sim::World& world)
    : config_(config),
      lidar_(world.MakeLidar(config.sensor)),
      extractor_(config.extraction),
      fresh_(static_cast<std::size_t>(config.capacity)),
      memory_(2 * config.capacity),
      memory_half_angle_(0.5 * config.sensor.fov_rad - 30.0 * sim::kDeg),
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
  memory_.Update(fresh_.data(), fresh, view.sensor_pose_W, t, memory_half_angle_, config_.memory_s);
  return true;
}

}  // namespace mm::scenario
