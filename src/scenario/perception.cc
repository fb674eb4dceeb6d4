#include "mm/scenario/perception.h"

namespace mm::scenario {

Perception::Perception(const PerceptionConfig& config, const sim::World& world)
    : config_(config),
      lidar_(world.MakeLidar(config.sensor)),
      extractor_(config.extraction),
      fresh_(static_cast<std::size_t>(config.capacity)),
      memory_(2 * config.capacity),
      memory_half_angle_(0.5 * config.sensor.fov_rad - 30.0 * sim::kDeg) {
  lidar_.Reset();
}

bool Perception::Update(sim::World* world, const control::Vector3d& q_b, double t) {
  const sim::LidarScan& scan = world->UpdateLidar(&lidar_, t);
  if (scan.sequence == last_scan_) return false;
  last_scan_ = scan.sequence;
  control::ScanView view = sim::ToScanView(scan);
  view.sensor_pose_W = control::SensorPoseFromBase(q_b);
  const int fresh = extractor_.Extract(view, fresh_.data(), config_.capacity);
  for (int i = 0; i < fresh; ++i) fresh_[i].r += config_.inflation_m;
  memory_.Update(fresh_.data(), fresh, view.sensor_pose_W, t, memory_half_angle_, config_.memory_s);
  return true;
}

}  // namespace mm::scenario
