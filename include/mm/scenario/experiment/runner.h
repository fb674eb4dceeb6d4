// The lock-step experiment loop: each 8 ms, measure, call mm::control, apply, step. The run
// itself is an Experiment (experiment.h); RunScenario drives one to its end.
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mm/control/controller.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/metrics/named_metrics.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/lidar.h"
#include "mm/sim/world.h"

namespace mm::scenario {

/// What one control tick saw and did, for observers (video, live plots). Valid during OnTick.
struct TickView {
  double t = 0.0;                                        ///< s
  const sim::World* world = nullptr;                     ///< state at t, before the step
  const control::TrajectorySample* reference = nullptr;  ///< desired pose and twist at t
  /// What the controller measured at t, after any injected fault (scenario.h, faults:).
  const sim::Measurement* measurement = nullptr;
  const control::ControllerInput* input = nullptr;  ///< incl. the obstacles the controller used
  const control::ControllerOutput* output = nullptr;
  /// The latest lidar scan (true sensor pose), or null when the run has no lidar.
  const sim::LidarScan* scan = nullptr;
};

/// Watches a run without changing it: observers get const views only, so a run's CSVs are the
/// same with and without them.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void OnStart(const Scenario& /*scenario*/, const sim::World& /*world*/) {}
  virtual void OnTick(const TickView& view) = 0;
  virtual void OnFinish() {}
};

struct RunOptions {
  /// Folder for this run's outputs (created; written via temporary names then renamed).
  /// Empty: write nothing (tests, benchmarks).
  std::string out_dir;
  /// Called about 10 times per simulated second with (t, duration), for a progress line.
  std::function<void(double, double)> progress;
  /// Optional, not owned; called every tick.
  RunObserver* observer = nullptr;
  /// Optional, not owned: when it reads true at the end of a tick, the run stops there and
  /// RunScenario throws RunInterrupted. The library only reads it (once per tick, relaxed, no
  /// allocation); whoever owns it sets it, e.g. the CLI's SIGINT/SIGTERM handler. mm::scenario
  /// installs no signal handlers.
  const std::atomic<bool>* stop = nullptr;
};

/// RunScenario stopped early because RunOptions::stop was set. Not a failure of the run: the
/// caller decides what an interruption means (the CLI discards the run's outputs). The
/// output files under way (*.tmp) are removed before this propagates.
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(std::string scenario, double t_s, double duration_s);
  const std::string& scenario() const { return scenario_; }
  double t_s() const { return t_s_; }                ///< simulated time reached (s)
  double duration_s() const { return duration_s_; }  ///< the scenario's duration (s)

 private:
  std::string scenario_;
  double t_s_, duration_s_;
};

struct RunSummary {
  std::string name;     ///< scenario name
  std::string out_dir;  ///< where the outputs went ("" if none)
  Metrics metrics;      ///< also written to metrics.csv
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long ticks = 0;
  long qp_failures = 0;     ///< ticks on which QP1 was solved and failed (controller_health.h)
  long watchdog_stops = 0;  ///< ticks on which the watchdog braked the robot (no QP solved)
  /// "ok", or the worst the controller did (ControllerHealth::Status): "qp_failures",
  /// "watchdog_stop", ...
  std::string status = "ok";
};

/// The scenario's simulated world: its sim section with the scene's MJCF inserted, not yet
/// reset to the robot's start (RunScenario does that). A model MuJoCo refuses
/// (sim.model_path, sim.scene_xml, a scene part such as a barrel too small to have a mass)
/// or a sim section World refuses is the scenario's ScenarioError, not the program's.
sim::World MakeWorld(const Scenario& scenario);
/// The same from the scenario's configs derived already (DeriveRunConfigs): a named robot's
/// file is then read once for the run, not once more for its world.
sim::World MakeWorld(const Scenario& scenario, const sim::WorldConfig& config);

/// The names of the timeseries.csv columns a run of `scenario` writes (its optional groups
/// follow the parts the scenario enables: table, barrel, human, obstacles).
std::vector<std::string> TimeseriesColumnNames(const Scenario& scenario);

/// Runs every scenario to its end without writing files, on `threads` threads (each run is
/// independent and deterministic); result i is scenarios[i]'s metrics whatever the thread
/// count. The first run that throws stops the handing out of runs, and is rethrown once the
/// runs under way have ended. For ensembles and studies (ensemble.h, study_run.h).
std::vector<Metrics> RunAllMetrics(const std::vector<Scenario>& scenarios, int threads);

/// Runs the scenario to its end (or until options.stop: RunInterrupted). Throws std::runtime_error
/// on a set-up problem (model file, output folder); per-tick problems are counted, never thrown.
RunSummary RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace mm::scenario
