// What the controller reads each tick: the measurements with their time stamps, and the
// references.
#pragma once

#include "mm/control/limit.h"
#include "mm/control/se3.h"

namespace mm::control {

/// s, when each input was measured, on the clock of ControllerInput::t. A sensor that stops
/// delivering keeps its last stamp; the watchdog (watchdog.h) stops the robot when a stamp
/// grows older than its input's max age. All zero with t = 0: every input fresh.
struct InputStamps {
  double base = 0.0;       ///< motion capture, q[0..2] (a moving base)
  double joints = 0.0;     ///< arm encoders, the arm's entries of q
  double wrench = 0.0;     ///< w_ee (the FT sample's own stamp)
  double obstacles = 0.0;  ///< the scan the obstacles were extracted from
};

/// Measurements and references for one tick. Obstacles are world-frame circles (e.g. from the
/// lidar); the pointer must stay valid during Update().
struct ControllerInput {
  double t = 0.0;                    ///< s, the controller's clock at this tick
  InputStamps stamp;                 ///< when each measurement below was taken
  /// n_q: [x_b, y_b, theta_b (a moving base), q_arm] (m, rad); the default robot's size.
  VectorNd q = VectorNd::Zero(kNumJoints);
  Pose desired;                      ///< P_d, world frame
  Vector6d V_d = Vector6d::Zero();   ///< feed-forward twist, world frame
  Vector6d w_d = Vector6d::Zero();   ///< desired wrench (convention of tasks.h)
  Vector6d w_ee = Vector6d::Zero();  ///< measured wrench the EE applies, world frame
  const CircleObstacle* obstacles = nullptr;
  int num_obstacles = 0;
  /// Known 3D obstacles for the arm's dampers (arm_collision.h); valid during Update().
  const SolidObstacle* solids = nullptr;
  int num_solids = 0;
};

}  // namespace mm::control
