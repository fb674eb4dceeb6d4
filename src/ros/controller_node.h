// `mmsim ros controller`: mm::control's WholeBodyController as a ROS node. It takes the
// topics `mmsim ros sim` (or the robot's drivers, docs/ros.md) publish, builds the controller's
// input exactly as the Experiment does (the reference from the scenario's task, the stamps from
// the messages) and answers each tick with the commands and its status (controller_status.h).
#pragma once

#include <atomic>

#include "mm/scenario/scenario.h"

namespace mm::ros {

struct ControllerNodeOptions {
  double connect_timeout_s = 60.0;  ///< wall s to wait for the sensor topics' publishers
  /// A fault for tests and studies: each answer is sent only once this many later ticks
  /// have come in (so it reaches a free-running sim that many ticks late). 0: at once.
  int delay_ticks = 0;
  /// false: lock-step, one answer per tick of the sim's messages. true: free-running, as on
  /// the real robot: an answer every control period of ROS time (sim time when /use_sim_time
  /// is set) from the latest message of each topic; the reference starts at the first.
  bool free_running = false;
};

/// Runs until the sim (the publisher of the clock) goes away after having connected (lock-step
/// only), ROS shuts down, or `stop` turns true; returns the ticks answered. ros::init done by the caller.
/// Throws std::runtime_error for a scenario the node cannot run (a lidar: obstacles from the
/// scan are not taken yet), a sensor that never connects or a malformed message, and
/// TopicTypeError for a topic of the wrong type.
long RunControllerNode(const scenario::Scenario& scenario, const ControllerNodeOptions& options,
                       const std::atomic<bool>* stop);

}  // namespace mm::ros
