#include "view/tick_state.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mm/scenario/experiment/experiment.h"
#include "mm/sim/world.h"
#include "view/footprint_gap.h"
#include "view/scene_layers.h"

namespace mm::view {
namespace {

// A trail keeps a point only when it has moved this far (m), as the videos' do.
constexpr double kTrailStep = 0.01;

void AppendTrail(std::vector<Eigen::Vector3d>* trail, const Eigen::Vector3d& p) {
  if (trail->empty() || (trail->back() - p).norm() >= kTrailStep) trail->push_back(p);
}

}  // namespace

void TickState::Start(const scenario::Experiment& experiment) {
  const scenario::Scenario& s = experiment.scenario();
  desired_path_.clear();
  ee_trail_.clear();
  base_trail_.clear();
  tick_.have_tick = false;
  footprint_ = s.controller.obstacles;
  manipulability_ref_ = 0.0;
  plots_.Clear();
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
  tick_.Reserve();
  ee_trail_.reserve(4096);
  base_trail_.reserve(4096);
}

// Inside the 125 Hz tick: copies and a fixed ring, no allocation.
void TickState::OnTick(const scenario::TickView& view) {
  CollectTickOverlay(view, &tick_);
  output_ = *view.output;
  base_ = view.input->q.head<3>();
  desired_force_ = view.input->w_d.head<3>();
  if (manipulability_ref_ <= 0.0) manipulability_ref_ = output_.manipulability;
  Derive(view.t);
}

void TickState::Restore(const scenario::StateTick& s, double manipulability_ref) {
  tick_ = s.overlay;
  output_ = s.output;
  base_ = s.base_used;
  desired_force_ = s.desired_force;
  manipulability_ref_ = manipulability_ref;
  Derive(s.t);
}

// What follows from the tick's values: the clearance and the plots' sample.
void TickState::Derive(double t) {
  base_clearance_m_ = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& o : tick_.obstacles) {
    base_clearance_m_ = std::min(base_clearance_m_, NearestGap(footprint_.footprint, base_, o).gap_m);
  }
  PlotSample sample;
  sample.t_s = t;
  sample.ee_error_mm = 1e3 * output_.pose_error.head<3>().norm();
  sample.force_N = tick_.force.norm();
  sample.desired_force_N = desired_force_.norm();
  sample.base_clearance_m = base_clearance_m_;
  sample.arm_clearance_m = output_.min_arm_distance_m;
  plots_.Record(sample);
}

void TickState::ClearTrails() {
  ee_trail_.clear();
  base_trail_.clear();
}

void TickState::AddTrailPoint(const Eigen::Vector3d& ee, const Eigen::Vector3d& base) {
  AppendTrail(&ee_trail_, ee);
  AppendTrail(&base_trail_, Eigen::Vector3d(base.x(), base.y(), 0.012));
}

void TickState::FillOverlay(const Eigen::Vector3d& ee, const Eigen::Vector3d& base,
                            const LayerSet& layers, sim::SceneOverlay* overlay) {
  AddTrailPoint(ee, base);
  if (layers.on(Layer::kPaths)) {
    overlay->desired_path = desired_path_;
    overlay->actual_path = ee_trail_;
    overlay->actual_path.push_back(ee);
    overlay->base_path = base_trail_;
  }
  if (layers.on(Layer::kMemory)) overlay->obstacles = tick_.obstacles;
  if (layers.on(Layer::kLidar)) overlay->points = tick_.scan_points;
  overlay->has_target = tick_.have_tick;
  overlay->target = tick_.target;
  overlay->has_force = false;  // the forces layer draws it, where the tool does not hide it
  LayerInputs in;
  in.tick = &tick_;
  in.output = &output_;
  in.footprint = &footprint_;
  in.base = base_;
  in.ee = ee;
  in.desired_force = desired_force_;
  in.manipulability_ref = manipulability_ref_;
  AddLayers(layers, in, overlay);
}

}  // namespace mm::view
