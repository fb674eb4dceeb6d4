// One run of a scenario as an object: built once (robot model, world at the start, scene,
// human, controller, trajectory, perception, metric accumulators, output files), stepped one
// control period at a time, finished into a summary. RunScenario (runner.h) is a short loop
// over it; a caller that wants to drive the run itself (a live view, a debugger) can use it
// directly.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mm/control/controller.h"
#include "mm/control/robot_model.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/experiment/fault_injector.h"
#include "mm/scenario/metrics/metric_accumulator.h"
#include "mm/scenario/metrics/metrics.h"
#include "mm/scenario/experiment/perception.h"
#include "mm/scenario/experiment/run_configs.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/run_parts.h"
#include "mm/scenario/scenario.h"
#include "mm/scenario/experiment/tick_record.h"
#include "mm/scenario/output/state_record.h"
#include "mm/scenario/output/timeseries.h"
#include "mm/sim/clearance_probe.h"
#include "mm/sim/contact_probe.h"
#include "mm/sim/human.h"
#include "mm/sim/scene.h"
#include "mm/sim/world.h"

namespace mm::scenario {

/// Not copyable or movable (the controller refers to the robot model inside it). Tick and the
/// accumulators never allocate; everything is allocated by the constructor.
class Experiment {
 public:
  /// Builds the run of `scenario` (copied). out_dir: the folder for timeseries.csv, timing.csv
  /// and metrics.csv (created now, files written under temporary names until Finish); empty:
  /// write nothing. Throws ScenarioError for a model MuJoCo or World refuses (MakeWorld), and
  /// std::runtime_error / std::invalid_argument for other set-up problems (model file, output
  /// folder, a config mm::control or mm::sim refuses).
  Experiment(const Scenario& scenario, const std::string& out_dir);
  ~Experiment();
  Experiment(const Experiment&) = delete;
  Experiment& operator=(const Experiment&) = delete;

  /// One control period at t = tick() dt: Sense, Update the run's controller, Act on its
  /// output. `observer` (may be null) sees the tick before the step. Throws
  /// std::runtime_error when the simulation becomes unstable; per-tick problems of the
  /// controller are counted.
  void Tick(RunObserver* observer = nullptr);

  /// The first half of a tick, for a caller with its own controller (the Python World):
  /// measure, inject the scenario's faults into what the controller sees, perceive, and build
  /// the controller's input (obstacles, solids, reference). Idempotent within a tick: later
  /// calls return the same input.
  const control::ControllerInput& Sense();
  /// The second half: apply `out.u` (unless a fault drops it), scripted forces and the
  /// human, record (ground truth, and the measurement as the controller saw it), step.
  /// Senses first if the tick was not sensed. `out` must stay valid until the next Act
  /// (last_record() points at it).
  void Act(const control::ControllerOutput& out, RunObserver* observer = nullptr);

  /// This tick's measurement as the controller sees it (after the faults); valid after Sense.
  const sim::Measurement& measured() const { return measured_; }
  /// The latest lidar scan as the sensor took it; null without a lidar.
  const sim::LidarScan* scan() const { return perception_ ? &perception_->scan() : nullptr; }
  /// Bit i: the scenario's fault i is active this tick (after Sense).
  std::uint64_t active_faults() const { return faults_ ? faults_->active() : 0; }
  /// The task's reference at time t: the trajectory's sample and the desired wrench.
  control::TrajectorySample ReferenceAt(double t) const { return trajectory_.Evaluate(t); }
  control::Vector6d DesiredWrenchAt(double t) const { return DesiredWrench(scenario_.task, t); }

  /// The metrics of the ticks so far and the state after the last step; commits the output
  /// files. Call once, normally when done(). wall_time_s is left 0 (the caller times).
  RunSummary Finish();

  bool done() const { return tick_ >= num_ticks_; }
  long tick() const { return tick_; }            ///< ticks taken
  long num_ticks() const { return num_ticks_; }  ///< lround(duration_s / dt)
  double dt() const { return dt_; }              ///< s, the control period
  const Scenario& scenario() const { return scenario_; }
  const sim::World& world() const { return world_; }
  /// The last Tick's row (what timeseries.csv gets), valid until the next Tick: an in-memory
  /// recorder (the Python module) evaluates the column registry on it without a CSV.
  const TickRecord& last_record() const { return record_; }

 private:
  void AddMetrics();
  void OpenOutputs();
  void Record(double t, const sim::Measurement& m, const control::TrajectorySample& ref,
              const control::ControllerOutput& out, const Eigen::Vector3d& f_human);
  void CheckStable(double t) const;

  const Scenario scenario_;
  const RunParts parts_;  // what the run has: every part below follows it
  const std::string out_dir_;
  const control::RobotModel model_;
  const RunConfigs configs_;
  sim::World world_;  // reset to the robot's start
  const sim::Scene scene_;
  std::optional<sim::VirtualHuman> human_;
  control::WholeBodyController controller_;
  const control::Trajectory trajectory_;  // relative to the EE's start pose
  std::optional<Perception> perception_;
  std::optional<FaultInjector> faults_;  // only when the scenario has faults
  // With posts, a table or a barrel.
  std::optional<sim::ContactProbe> contacts_;
  std::optional<sim::ClearanceProbe> clearances_;  // with posts
  // The arm's known obstacles (table, barrel), refreshed each tick: ControllerInput::solids.
  std::vector<control::SolidObstacle> solids_;
  void UpdateSolids();
  const double dt_;
  const long num_ticks_;
  long tick_ = 0;

  std::vector<std::unique_ptr<MetricAccumulator>> metrics_;  // in metrics.csv's order
  const TrackingMetrics* tracking_ = nullptr;                // in metrics_, for the summary
  std::optional<Timeseries> timeseries_, timing_;
  std::unique_ptr<StateRecordWriter> states_;  // outputs.states
  control::ControllerInput input_;
  control::TrajectorySample ref_;  // this tick's reference (Sense)
  // Where perception places the scan: the base pose the controller's watchdog would use
  // (motion capture when fresh and plausible, else odometry). A watchdog of the same config
  // fed the same inputs and commands as the controller's, so that it is the same estimate
  // for our controller and a sensible one for any other (the Python World).
  control::InputWatchdog base_estimator_;
  control::VectorNd last_u_;  // n_u, the command of the last Act
  long sensed_tick_ = -1;          // the tick Sense last ran for
  sim::Measurement measured_;  // what the controller sees: the measurement after the faults
  TickRecord record_;
};

}  // namespace mm::scenario
