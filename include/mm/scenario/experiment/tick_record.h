// What one control tick measured, commanded and truly did: the one record that the timeseries
// columns (timeseries.h) and the metric accumulators (metric_accumulator.h) read, so that a
// quantity is computed once per tick and every output sees the same value.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>

#include "mm/control/controller.h"
#include "mm/control/se3.h"

namespace mm::scenario {

/// One tick at time t, before the step: ground truth from the sim, what the controller measured
/// and did. Fields of a part the scenario lacks (barrel, posts, human, lidar) keep their defaults.
struct TickRecord {
  double t = 0.0;                                   ///< s, k dt at tick k
  control::VectorNd q = control::VectorNd::Zero(control::kNumJoints);  ///< true [x_b, y_b, theta_b, q_arm], n_q
  /// This tick's command and diagnostics (never null in a record given to Add or a column).
  const control::ControllerOutput* output = nullptr;
  control::Pose ee_desired;  ///< the reference pose at t (world)
  control::Pose ee;          ///< the true EE pose (site tool_tip)
  double pos_err_m = 0.0;    ///< |p_d - p_ee|
  double ori_err_rad = 0.0;  ///< rotation angle between desired and true EE orientation
  /// The FT reading the controller saw as w_ee (N, N m), after any injected fault.
  control::Vector6d w_measured = control::Vector6d::Zero();

  // Pressing forces (N, > 0 down; the convention of control/tasks.h has w_z < 0 then).
  double f_desired_N = 0.0;   ///< desired, -w_d,z
  double f_measured_N = 0.0;  ///< measured (as the controller saw it), -w_ee,z
  double f_table_N = 0.0;     ///< true normal force of the robot on the table (0 without one)

  // The barrel (Fig. 11).
  control::Pose barrel;                              ///< world; identity without a barrel
  double barrel_yaw_rad = 0.0;                       ///< about world z
  double f_barrel_N = 0.0;                           ///< true normal force of the robot on it
  bool push_contact = false;                         ///< the push task's contact flag
  Eigen::Vector2d n_push = Eigen::Vector2d::Zero();  ///< the push task's direction
  bool perturbation_on = false;                      ///< the scripted shove acts now

  // The posts and the lidar (Figs. 8, 9).
  /// m: ground-truth clearance of the base circle to the nearest post (+inf without posts).
  double clearance_m = std::numeric_limits<double>::infinity();
  /// m: ground-truth clearance of the chassis box to the nearest post (+inf without posts).
  double chassis_clearance_m = std::numeric_limits<double>::infinity();
  /// m: the base circle's clearance to each post (the scene's count of entries; null without
  /// posts), valid for this tick.
  const double* post_clearances_m = nullptr;
  int obstacles_seen = 0;  ///< obstacles the controller was given (from the lidar)
  bool new_scan = false;   ///< a lidar scan was taken this tick
  /// Robot-obstacle contacts in MuJoCo's contact list (contact_metrics.h; 0 without obstacles).
  int obstacle_contacts = 0;
  /// m: true clearance of the arm and tool geoms to the nearest post (+inf without posts).
  double arm_clearance_m = std::numeric_limits<double>::infinity();

  /// Injected faults (faults.h): bit i, the scenario's faults[i] is active (0: none).
  std::uint64_t fault_active = 0;

  // The virtual human (Fig. 9).
  Eigen::Vector3d f_human_N = Eigen::Vector3d::Zero();  ///< its force on the EE (world)
  Eigen::Vector3d leader_m = Eigen::Vector3d::Zero();   ///< where it leads the EE (world)
};

/// The state after the last step, for the metrics taken at the end of a run.
struct EndRecord {
  double t = 0.0;                                   ///< s, the run's simulated length
  control::VectorNd q = control::VectorNd::Zero(control::kNumJoints);  ///< true joint positions, n_q
  control::Pose ee;                                 ///< true EE pose
  control::Pose ee_desired;                         ///< the reference pose at t
  long mujoco_warnings = 0;  ///< warnings MuJoCo counted in this run's mjData
};

}  // namespace mm::scenario
