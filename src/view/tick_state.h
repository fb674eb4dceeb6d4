// What the window shows of a run, taken from each control tick (a RunObserver: const views
// only, so a viewed run computes what `mmsim run` computes): the overlay's geometry, as the
// videos draw it (video_observer.cc), and the values of the text panel.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mm/control/controller.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/sim/renderer.h"
#include "view/layers.h"
#include "view/plots.h"
#include "view/tick_overlay.h"

namespace mm::scenario {
class Experiment;
}  // namespace mm::scenario

namespace mm::view {

class TickState : public scenario::RunObserver {
 public:
  /// The whole desired path and the box the fixed and top cameras frame, for `experiment`
  /// at its start; clears the trails.
  void Start(const scenario::Experiment& experiment);
  void OnTick(const scenario::TickView& view) override;

  /// A recorded tick in place of OnTick's (a replay); manipulability_ref: the run's first
  /// tick's m(q).
  void Restore(const scenario::StateTick& tick, double manipulability_ref);
  void ClearTrails();
  /// A point of the EE's and the base's trails (a replay's ticks).
  void AddTrailPoint(const Eigen::Vector3d& ee, const Eigen::Vector3d& base);

  /// The overlay of the state after the last tick (ee: the true EE position, base: the true
  /// (x, y, yaw), now), the layers that are on. Appends to the trails: call once a frame.
  void FillOverlay(const Eigen::Vector3d& ee, const Eigen::Vector3d& base, const LayerSet& layers,
                   sim::SceneOverlay* overlay);
  const sim::SceneBounds& bounds() const { return bounds_; }

  bool have_tick() const { return tick_.have_tick; }
  const control::ControllerOutput& output() const { return output_; }
  const Eigen::Vector3d& force() const { return tick_.force; }
  const Eigen::Vector3d& desired_force() const { return desired_force_; }
  /// m: the footprint's nearest obstacle this tick (+inf: none).
  double base_clearance_m() const { return base_clearance_m_; }
  /// The last seconds of the EE error, the force and the clearances.
  Plots& plots() { return plots_; }

 private:
  void Derive(double t);

  std::vector<Eigen::Vector3d> desired_path_, ee_trail_, base_trail_;
  sim::SceneBounds bounds_;
  TickOverlay tick_;
  control::ControllerOutput output_;
  control::ObstacleDamperConfig footprint_;
  Eigen::Vector3d base_ = Eigen::Vector3d::Zero();  // the controller's (x, y, yaw)
  Eigen::Vector3d desired_force_ = Eigen::Vector3d::Zero();
  double base_clearance_m_ = 0.0;
  double manipulability_ref_ = 0.0;  // m(q) at the first tick
  Plots plots_;
};

}  // namespace mm::view
