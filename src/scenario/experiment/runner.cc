#include "mm/scenario/experiment/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "mm/scenario/experiment/experiment.h"
#include "mm/scenario/experiment/run_configs.h"
#include "mm/scenario/output/timeseries.h"

namespace mm::scenario {

RunInterrupted::RunInterrupted(std::string scenario, double t_s, double duration_s)
    : std::runtime_error([&] {
        char text[128];
        std::snprintf(text, sizeof text, "interrupted at t = %.3f s of %g s", t_s, duration_s);
        return scenario + ": " + text;
      }()),
      scenario_(std::move(scenario)),
      t_s_(t_s),
      duration_s_(duration_s) {}

std::vector<std::string> TimeseriesColumnNames(const Scenario& scenario) {
  std::vector<std::string> names;
  for (TimeseriesColumn& c : TimeseriesColumns(PartsOf(scenario)))
    names.push_back(std::move(c.name));
  return names;
}

sim::World MakeWorld(const Scenario& scenario) {
  return MakeWorld(scenario, DeriveRunConfigs(scenario).world);
}

sim::World MakeWorld(const Scenario& scenario, const sim::WorldConfig& config) {
  try {
    return sim::World(config);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(scenario.source + ": sim: " + e.what(), scenario.source, 0, 0, "sim");
  } catch (const std::runtime_error& e) {
    throw ScenarioError(scenario.source +
                            ": the MuJoCo model of this scenario did not load (sim.model_path, "
                            "sim.scene_xml, environment): " +
                            e.what(),
                        scenario.source, 0, 0, "sim");
  }
}

RunSummary RunScenario(const Scenario& scenario, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  Experiment experiment(scenario, options.out_dir);
  const double dt = experiment.dt();
  const long progress_every = std::max<long>(1, std::lround(0.1 / dt));
  if (options.observer) options.observer->OnStart(scenario, experiment.world());
  while (!experiment.done()) {
    const long k = experiment.tick();
    experiment.Tick(options.observer);
    if (options.progress && k % progress_every == 0) options.progress(k * dt, scenario.duration_s);
    // At the end of the tick, so the run stops in a consistent state. Throwing unwinds the
    // experiment, whose CSV writers remove their temporary files.
    if (options.stop != nullptr && options.stop->load(std::memory_order_relaxed)) {
      throw RunInterrupted(scenario.name, (k + 1) * dt, scenario.duration_s);
    }
  }
  if (options.observer) options.observer->OnFinish();
  RunSummary summary = experiment.Finish();
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (options.progress) options.progress(summary.sim_time_s, scenario.duration_s);
  return summary;
}

}  // namespace mm::scenario
