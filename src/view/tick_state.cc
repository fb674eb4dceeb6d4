#include "view/tick_state.h"

#include <algorithm>
#include <cmath>

#include "mm/scenario/experiment/experiment.h"
#include "mm/sim/world.h"

namespace mm::view {
namespace {

// A trail keeps a point only when it has moved this far (m), as the videos' do.
constexpr double kTrailStep = 0.01;
constexpr int kScanStride = 4;  // every 4th lidar beam, as the videos draw them

void AppendTrail(std::vector<Eigen::Vector3d>* trail, const Eigen::Vector3d& p) {
  if (trail->empty() || (trail->back() - p).norm() >= kTrailStep) trail->push_back(p);
}

}  // namespace

void TickState::Start(const scenario::Experiment& experiment) {
  const scenario::Scenario& s = experiment.scenario();
  desired_path_.clear();
  ee_trail_.clear();
  base_trail_.clear();
  obstacles_.clear();
  scan_points_.clear();
  have_tick_ = false;
  // The desired path over the run, from the experiment's own reference.
  const int samples = std::clamp(static_cast<int>(s.duration_s / 0.02), 2, 1500);
  for (int i = 0; i <= samples; ++i) {
    desired_path_.push_back(experiment.ReferenceAt(s.duration_s * i / samples).pose.p);
  }
  const sim::World& world = experiment.world();
  bounds_.lo = bounds_.hi = desired_path_.front();
  for (const auto& p : desired_path_) bounds_.Extend(p);
  const Eigen::Vector3d base = world.TrueQ().head<3>();
  bounds_.Extend(Eigen::Vector3d(base.x(), base.y(), 0.0));
  const auto [scene_lo, scene_hi] = world.SceneExtent(2.0);
  if ((scene_lo.array() <= scene_hi.array()).all()) {
    bounds_.Extend(scene_lo);
    bounds_.Extend(scene_hi);
  }
  if (s.task.mode == control::TaskMode::kPush) {
    const Eigen::Vector2d goal = s.controller.push.goal_xy_m;
    bounds_.Extend(Eigen::Vector3d(goal.x(), goal.y(), 0.0));
  }
  obstacles_.reserve(64);
  scan_points_.reserve(1024);
  ee_trail_.reserve(4096);
  base_trail_.reserve(4096);
}

void TickState::OnTick(const scenario::TickView& view) {
  have_tick_ = true;
  target_ = view.reference->pose.p;
  force_ = view.measurement->w_ee.head<3>();
  output_ = *view.output;
  obstacles_.clear();
  for (int i = 0; i < view.input->num_obstacles; ++i) {
    const control::CircleObstacle& o = view.input->obstacles[i];
    obstacles_.emplace_back(o.p_W.x(), o.p_W.y(), o.r);
  }
  scan_points_.clear();
  if (view.scan != nullptr && view.scan->sequence >= 0) {
    const sim::LidarScan& scan = *view.scan;
    const double z = view.world->LidarSitePosition().z();
    for (int i = 0; i < scan.num_beams; i += kScanStride) {
      const double r = scan.ranges[static_cast<std::size_t>(i)];
      if (!std::isfinite(r)) continue;
      const double a = scan.sensor_pose_W.z() + scan.angle_min + i * scan.angle_increment;
      scan_points_.emplace_back(scan.sensor_pose_W.x() + r * std::cos(a),
                                scan.sensor_pose_W.y() + r * std::sin(a), z);
    }
  }
}

void TickState::FillOverlay(const sim::World& world, sim::SceneOverlay* overlay) {
  const Eigen::Vector3d ee = world.TrueEePose().p;
  const Eigen::Vector3d base = world.TrueQ().head<3>();
  AppendTrail(&ee_trail_, ee);
  AppendTrail(&base_trail_, Eigen::Vector3d(base.x(), base.y(), 0.012));
  overlay->desired_path = desired_path_;
  overlay->actual_path = ee_trail_;
  overlay->actual_path.push_back(ee);
  overlay->base_path = base_trail_;
  overlay->obstacles = obstacles_;
  overlay->points = scan_points_;
  overlay->has_target = have_tick_;
  overlay->target = target_;
  overlay->has_force = have_tick_;
  overlay->force_origin = ee;
  overlay->force = force_;
}

}  // namespace mm::view
