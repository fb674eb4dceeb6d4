#include "view/scene_layers.h"

#include <algorithm>
#include <cmath>

#include "view/footprint_gap.h"

namespace mm::view {
namespace {

using Rgba = std::array<float, 4>;
// Colours none of the scene's or the videos' overlays use, so that a test can find them.
constexpr Rgba kVelocityRgba = {0.0f, 0.85f, 0.95f, 1.0f};     // cyan
constexpr Rgba kFootprintRgba = {1.0f, 1.0f, 1.0f, 1.0f};      // white
constexpr Rgba kSafetyRgba = {1.0f, 0.9f, 0.0f, 1.0f};         // yellow: d_s
constexpr Rgba kInfluenceRgba = {0.55f, 0.35f, 1.0f, 1.0f};    // violet: d_i
constexpr Rgba kDamperRgba = {0.45f, 1.0f, 0.0f, 1.0f};        // lime
constexpr Rgba kMeasuredForceRgba = {0.9f, 0.1f, 0.8f, 1.0f};  // magenta, as the videos'
constexpr Rgba kDesiredForceRgba = {1.0f, 0.35f, 0.0f, 1.0f};  // orange-red
constexpr Rgba kManipulabilityRgba = {0.0f, 0.6f, 0.5f, 1.0f}; // teal

constexpr double kFloorZ = 0.02;   // m: the rings just above the floor
constexpr double kDamperZ = 0.45;  // m: damper lines above the chassis, not hidden by a post
constexpr double kForceLift = 0.15;        // m: the force arrows end this far above the EE
constexpr double kForceScale = 0.01;       // m per N (40 N: a 0.4 m arrow), as the videos'
constexpr double kMinForce = 2.0;          // N: less is sensor noise, not drawn
constexpr double kVelocityScale = 1.0;     // m per m/s: 1 s of motion ahead
constexpr double kMinSpeed = 0.02;         // m/s: a still obstacle has no arrow
constexpr double kManipulabilityLift = 0.45;  // m above the EE
constexpr double kManipulabilityBar = 0.3;    // m: the bar's length at the reference m(q)

void AddOutline(const std::vector<std::vector<Eigen::Vector3d>>& rings, const Rgba& rgba,
                double width_px, sim::SceneOverlay* overlay) {
  for (const auto& ring : rings) overlay->lines.push_back({ring, rgba, width_px});
}

void AddFootprint(const LayerInputs& in, sim::SceneOverlay* overlay) {
  const control::Footprint& f = in.footprint->footprint;
  const control::DamperGains& gains = in.footprint->gains;
  AddOutline(FootprintOutlines(f, in.base, 0.0, kFloorZ), kFootprintRgba, 3.0, overlay);
  AddOutline(FootprintOutlines(f, in.base, gains.safety_m, kFloorZ), kSafetyRgba, 3.0, overlay);
  AddOutline(FootprintOutlines(f, in.base, gains.influence_m, kFloorZ), kInfluenceRgba, 3.0,
             overlay);
}

// A row per obstacle within d_i (limits.cc), the nearest first, as many as the QP held.
void AddDampers(const LayerInputs& in, sim::SceneOverlay* overlay) {
  const auto& obstacles = in.tick->obstacles;
  std::vector<FootprintGap> gaps;
  for (const Eigen::Vector3d& o : obstacles) {
    const FootprintGap g = NearestGap(in.footprint->footprint, in.base, o);
    if (g.gap_m < in.footprint->gains.influence_m) gaps.push_back(g);
  }
  std::sort(gaps.begin(), gaps.end(),
            [](const FootprintGap& a, const FootprintGap& b) { return a.gap_m < b.gap_m; });
  const std::size_t rows = static_cast<std::size_t>(std::max(0, in.output->num_obstacle_rows));
  for (std::size_t i = 0; i < gaps.size() && i < rows; ++i) {
    const FootprintGap& g = gaps[i];
    const Eigen::Vector3d from(g.on_footprint.x(), g.on_footprint.y(), kDamperZ);
    const Eigen::Vector3d to(g.on_obstacle.x(), g.on_obstacle.y(), kDamperZ);
    overlay->lines.push_back({{from, to}, kDamperRgba, 5.0});
    overlay->balls.push_back({to, 0.04, kDamperRgba});
  }
}

// From the circle's edge, so that the post itself does not hide the arrow.
void AddVelocities(const LayerInputs& in, sim::SceneOverlay* overlay) {
  const auto& obstacles = in.tick->obstacles;
  const auto& velocities = in.tick->obstacle_velocities;
  for (std::size_t i = 0; i < obstacles.size() && i < velocities.size(); ++i) {
    const double speed = velocities[i].norm();
    if (speed < kMinSpeed) continue;
    const Eigen::Vector3d from = Eigen::Vector3d(obstacles[i].x(), obstacles[i].y(), 0.05) +
                                 obstacles[i].z() / speed * velocities[i];
    overlay->arrows.push_back({from, from + kVelocityScale * velocities[i], kVelocityRgba, 0.03});
  }
}

// Both arrows end above the EE and point as the force the EE applies: their tails are on the
// tool's side of the contact and above it, so that neither the tool nor a barrel hides them. A
// thin line ties their heads to the EE.
void AddForces(const LayerInputs& in, sim::SceneOverlay* overlay) {
  const Eigen::Vector3d head = ForceArrowHead(in.ee);
  bool any = false;
  const auto add = [&](const Eigen::Vector3d& f, const Rgba& rgba) {
    if (f.norm() < kMinForce) return;
    overlay->arrows.push_back({head - kForceScale * f, head, rgba, 0.025});
    any = true;
  };
  add(in.tick->force, kMeasuredForceRgba);
  add(in.desired_force, kDesiredForceRgba);
  if (any) overlay->lines.push_back({{in.ee, head}, kMeasuredForceRgba, 1.0});
}

void AddManipulability(const LayerInputs& in, sim::SceneOverlay* overlay) {
  if (!(in.manipulability_ref > 0.0)) return;
  const double ratio = std::clamp(in.output->manipulability / in.manipulability_ref, 0.0, 3.0);
  const Eigen::Vector3d from = in.ee + Eigen::Vector3d(0.0, 0.0, kManipulabilityLift);
  const Eigen::Vector3d to = from + Eigen::Vector3d(0.0, 0.0, kManipulabilityBar * ratio);
  overlay->lines.push_back({{from, to}, kManipulabilityRgba, 10.0});
  overlay->balls.push_back({from, 0.02, kManipulabilityRgba});
}

}  // namespace

Eigen::Vector3d ForceArrowHead(const Eigen::Vector3d& ee) {
  return ee + Eigen::Vector3d(0.0, 0.0, kForceLift);
}

void AddLayers(const LayerSet& layers, const LayerInputs& in, sim::SceneOverlay* overlay) {
  if (in.tick == nullptr || !in.tick->have_tick) return;
  if (layers.on(Layer::kMemory)) AddVelocities(in, overlay);
  if (layers.on(Layer::kFootprint)) AddFootprint(in, overlay);
  if (layers.on(Layer::kDampers)) AddDampers(in, overlay);
  if (layers.on(Layer::kForces)) AddForces(in, overlay);
  if (layers.on(Layer::kManipulability)) AddManipulability(in, overlay);
}

}  // namespace mm::view
