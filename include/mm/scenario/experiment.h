// One run of a scenario as an object: built once (robot model, world at the start, scene,
// human, controller, trajectory, perception, metric accumulators, output files), stepped one
// control period at a time, finished into a summary. RunScenario (runner.h) is a short loop
// over it; a caller that wants to drive the run itself (a live view, a debugger) can use it
// directly.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mm/control/controller.h"
#include "mm/control/robot_model.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/contact_metrics.h"
#include "mm/scenario/fault_injector.h"
#include "mm/scenario/metric_accumulator.h"
#include "mm/scenario/metrics.h"
#include "mm/scenario/perception.h"
#include "mm/scenario/run_configs.h"
#include "mm/scenario/runner.h"
#include "mm/scenario/scenario.h"
#include "mm/scenario/tick_record.h"
#include "mm/scenario/timeseries.h"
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

  /// One control period at t = tick() dt: measure, inject the scenario's faults into what the
  /// controller sees, perceive, control, apply (unless a fault drops the command), record
  /// (ground truth, and the measurement as the controller saw it), step.
  /// `observer` (may be null) sees the tick before the step. Throws std::runtime_error when
  /// the simulation becomes unstable; per-tick problems of the controller are counted.
  void Tick(RunObserver* observer = nullptr);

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
  const std::string out_dir_;
  const control::RobotModel model_;
  sim::World world_;  // reset to the robot's start
  const RunConfigs configs_;
  const sim::Scene scene_;
  std::optional<sim::VirtualHuman> human_;
  control::WholeBodyController controller_;
  const control::Trajectory trajectory_;  // relative to the EE's start pose
  std::optional<Perception> perception_;
  std::optional<FaultInjector> faults_;  // only when the scenario has faults
  // With posts, a table or a barrel.
  std::optional<ContactProbe> contacts_;
  // The arm's known obstacles (table, barrel), refreshed each tick: ControllerInput::solids.
  std::vector<control::SolidObstacle> solids_;
  void UpdateSolids();
  const double dt_;
  const long num_ticks_;
  long tick_ = 0;

  std::vector<std::unique_ptr<MetricAccumulator>> metrics_;  // in metrics.csv's order
  const TrackingMetrics* tracking_ = nullptr;                // in metrics_, for the summary
  std::optional<Timeseries> timeseries_, timing_;
  control::ControllerInput input_;
  sim::Measurement measured_;  // what the controller sees: the measurement after the faults
  TickRecord record_;
};

}  // namespace mm::scenario
