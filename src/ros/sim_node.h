// `mmsim ros sim`: the testbed as a ROS robot. Each tick it publishes what the drivers would
// (sensor_publishers.h), takes the controller's answer (command_inbox.h), holds or brakes
// when it is missing (command_hold.h), and steps the same Experiment as `mmsim run`, so the
// run writes the same metrics.csv and timeseries.csv plus the bridge's own counts.
#pragma once

#include <atomic>
#include <string>

#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::ros {

struct SimNodeOptions {
  /// false: lock-step (after publishing tick k, wait for the answer stamped k, then step);
  /// true: free-running at wall-clock 125 Hz, as hardware would.
  bool realtime = false;
  /// s of wall time a lock-step tick waits for its answer before counting it missing (a
  /// controller that has gone away is not waited for).
  double timeout_s = 1.0;
  /// s of sim time the last answer is held before the robot brakes (command_hold.h).
  double hold_s = 0.25;
  /// s of wall time to wait for a controller to connect before tick 0.
  double connect_timeout_s = 60.0;
  std::string bag_path;  ///< non-empty: record every topic into this bag
};

/// What a run of the node measured besides the Experiment's summary (wall-clock figures are not
/// in metrics.csv, which stays a function of the scenario alone).
struct SimNodeResult {
  scenario::RunSummary summary;  ///< wall_time_s: from tick 0 (after the controller connected)
  double connect_s = 0.0;        ///< wall s waiting for the controller before tick 0
  double round_trip_mean_s = 0.0;  ///< lock-step: publish to answer, mean over on-time ticks
  double round_trip_max_s = 0.0;
};

/// Runs `scenario` as a ROS node (ros::init done by the caller) into out_dir (as RunScenario).
/// The summary's metrics end with the bridge's counts (ros_*). Throws std::runtime_error when
/// no controller connects in time, TopicTypeError (topic_types.h) for a topic of the wrong
/// type, scenario::RunInterrupted when `stop` turns true.
SimNodeResult RunSimNode(const scenario::Scenario& scenario, const std::string& out_dir,
                                const SimNodeOptions& options, const std::atomic<bool>* stop);

}  // namespace mm::ros
