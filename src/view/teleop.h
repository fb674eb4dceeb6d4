// Teleoperation: the EE target moved by the mouse (or a script's `drag`), and the run's ticks
// from then on with the reference at that target. The pose-tracking law, the dampers and the
// limits are the run's own: a WholeBodyController made from the scenario's configs
// (DeriveRunConfigs), given each tick the input the run senses with the desired pose replaced
// by the target and no feed-forward twist. A run that was dragged is not the scenario's run:
// the viewer does not save it.
#pragma once

#include <memory>

#include "mm/control/controller.h"
#include "mm/control/robot_model.h"
#include "mm/scenario/experiment/experiment.h"
#include "mm/sim/renderer.h"

namespace mm::view {

class Teleop {
 public:
  /// Forgets the target (a restart or a reload): the run follows its trajectory again.
  void Reset();
  bool active() const { return active_; }
  /// The target now (valid when active()).
  const control::Pose& target() const { return target_; }

  /// Takes over at the run's present reference, if not yet active; `experiment` must live
  /// until the next Reset.
  void Begin(scenario::Experiment& experiment);
  /// Moves the target by `dp` (m, world) and turns it by `dr` (rad, world axis-angle).
  void Nudge(const Eigen::Vector3d& dp, const Eigen::Vector3d& dr);
  /// A script's `drag X Y Z over S`: the target's position from where it is to `to` in
  /// `seconds` of simulated time, linearly.
  void DragTo(const Eigen::Vector3d& to, double seconds, double t_now);

  /// One control tick of `experiment` toward the target (the drag's point at its time).
  void Tick(scenario::Experiment& experiment, scenario::RunObserver* observer);

 private:
  bool active_ = false;
  control::Pose target_;
  Eigen::Vector3d drag_from_ = Eigen::Vector3d::Zero(), drag_to_ = Eigen::Vector3d::Zero();
  double drag_t0_ = 0.0, drag_s_ = 0.0;
  bool dragging_ = false;
  std::unique_ptr<control::RobotModel> model_;
  std::unique_ptr<control::WholeBodyController> controller_;
  control::ControllerInput input_;
};

/// The world displacement of a mouse move of (dx, dy) pixels in the plane of view through a
/// point `depth_m` in front of the camera (free cameras; +dx right, +dy down, as GLFW's).
Eigen::Vector3d ViewPlaneMove(const sim::CameraView& camera, double fovy_deg, int height_px,
                              double depth_m, double dx, double dy);
/// The rotation (world axis-angle, rad) of a ctrl+drag of (dx, dy) pixels: about the view's
/// up axis for dx and its right axis for dy, 0.5 degrees a pixel.
Eigen::Vector3d ViewPlaneTurn(const sim::CameraView& camera, double dx, double dy);

}  // namespace mm::view
