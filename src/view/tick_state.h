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

  /// The overlay of the state after the last tick (`world`: the experiment's world now).
  /// Appends to the trails: call once a frame.
  void FillOverlay(const sim::World& world, sim::SceneOverlay* overlay);
  const sim::SceneBounds& bounds() const { return bounds_; }

  bool have_tick() const { return have_tick_; }
  const control::ControllerOutput& output() const { return output_; }
  const Eigen::Vector3d& force() const { return force_; }

 private:
  std::vector<Eigen::Vector3d> desired_path_, ee_trail_, base_trail_, obstacles_, scan_points_;
  sim::SceneBounds bounds_;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero(), force_ = Eigen::Vector3d::Zero();
  control::ControllerOutput output_;
  bool have_tick_ = false;
};

}  // namespace mm::view
