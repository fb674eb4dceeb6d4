// Scenarios from Python: load (with --set style overrides), print, run to the end. The run is
// the scenario layer's Experiment driven exactly as RunScenario drives it (the same metrics
// as `mmsim run`), with the timeseries.csv columns kept in memory instead of written.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "mm/scenario/experiment/experiment.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"
#include "mm/scenario/output/timeseries.h"

namespace mm::python {
namespace {

using scenario::Scenario;

// Calls a Python observer(t, q, u) each tick, with the GIL taken only for the call.
class PyObserver : public scenario::RunObserver {
 public:
  explicit PyObserver(py::object fn) : fn_(std::move(fn)) {}
  void OnTick(const scenario::TickView& view) override {
    py::gil_scoped_acquire gil;
    fn_(view.t, Eigen::VectorXd(view.world->TrueQ()), Eigen::VectorXd(view.output->u));
  }

 private:
  py::object fn_;
};

Result Run(const Scenario& s, py::object observer) {
  std::optional<PyObserver> py_observer;
  if (!observer.is_none()) py_observer.emplace(observer);
  const auto start = std::chrono::steady_clock::now();
  std::optional<TimeseriesRecorder> recorder;
  scenario::RunSummary summary;
  {
    py::gil_scoped_release release;
    scenario::Experiment run(s, "");
    recorder.emplace(s, run.num_ticks());
    while (!run.done()) {
      const long k = run.tick();
      run.Tick(py_observer ? &*py_observer : nullptr);
      recorder->Add(k, run.last_record());
      // Ctrl-C: Python's handler only sets a flag; look at it every simulated second or so.
      if (run.tick() % 128 == 0) {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      }
    }
    summary = run.Finish();
  }
  return recorder->ToResult(
      summary, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

TimeseriesRecorder::TimeseriesRecorder(const Scenario& s, long num_ticks)
    : columns_(scenario::TimeseriesColumns(scenario::PartsOf(s))),
      values_(columns_.size()),
      every_(s.outputs.timeseries_every) {
  for (std::vector<double>& v : values_) v.reserve(num_ticks / every_ + 1);
}

void TimeseriesRecorder::Add(long tick, const scenario::TickRecord& record) {
  if (tick % every_ != 0) return;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    values_[c].push_back(columns_[c].get(record, columns_[c].i));
  }
}

Result TimeseriesRecorder::ToResult(const scenario::RunSummary& summary,
                                    double wall_time_s) const {
  Result r;
  r.wall_time_s = wall_time_s;
  for (const auto& [name, value] : summary.metrics) r.metrics[py::str(name)] = value;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    r.timeseries[py::str(columns_[c].name)] =
        py::array_t<double>(static_cast<py::ssize_t>(values_[c].size()), values_[c].data());
  }
  r.ticks = summary.ticks;
  r.qp_failures = summary.qp_failures;
  r.watchdog_stops = summary.watchdog_stops;
  r.sim_time_s = summary.sim_time_s;
  r.status = summary.status;
  return r;
}

void BindScenario(py::module_& m) {
  // The CLI prints ScenarioError::what() alone: the same text, file:line: key: what was wrong.
  static py::exception<scenario::ScenarioError> error(m, "ScenarioError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scenario::ScenarioError& e) {
      error(e.what());
    }
  });

  py::class_<Scenario>(m, "Scenario",
                       "A scenario: defaults + file + overrides, validated (scenario.h).")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("duration_s", [](const Scenario& s) { return s.duration_s; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.seed; })
      .def("to_yaml", &scenario::ToYaml,
           "The effective scenario as YAML (what a run directory's scenario.yaml holds).")
      .def("timeseries_columns", &scenario::TimeseriesColumnNames,
           "The names of the timeseries.csv columns (Result.timeseries's keys), in order.")
      .def("__repr__", [](const Scenario& s) { return "<mmsim.Scenario '" + s.name + "'>"; });

  m.def("load_scenario", &scenario::LoadScenarioFile, py::arg("path"),
        py::arg("overrides") = std::vector<std::string>{},
        "Loads a scenario file; overrides are 'key.path=value' strings as for `mmsim run --set`. "
        "Raises ScenarioError (file:line: key: message, as the CLI prints it).");
  m.def("load_scenario_string", &scenario::LoadScenarioString, py::arg("yaml"),
        py::arg("source_name") = "<string>", py::arg("overrides") = std::vector<std::string>{},
        "Loads a scenario from YAML text; errors name source_name as the file.");

  py::class_<Result>(m, "Result", "What mmsim.run and World.finish return.")
      .def_readonly("metrics", &Result::metrics, "dict name -> float, as metrics.csv")
      .def_readonly("timeseries", &Result::timeseries,
                    "dict column -> (rows,) float64 array, as timeseries.csv's columns")
      .def_readonly("status", &Result::status,
                    "'ok' when every tick solved the QP as posed; else the worst that happened: "
                    "'qp_failures' (the solver was asked and failed), 'non_finite_q', "
                    "'watchdog_stop' (a stale or implausible input: braked, no QP), 'back_away' "
                    "(the FT froze in contact), 'obstacle_fallback' (obstacle rows relaxed); "
                    "metrics has each count")
      .def_readonly("ticks", &Result::ticks)
      .def_readonly("qp_failures", &Result::qp_failures,
                    "ticks on which the QP was solved and gave no usable solution")
      .def_readonly("watchdog_stops", &Result::watchdog_stops,
                    "ticks on which the watchdog braked the robot (no QP solved)")
      .def_readonly("sim_time_s", &Result::sim_time_s)
      .def_readonly("wall_time_s", &Result::wall_time_s);

  m.def("run", &Run, py::arg("scenario"), py::arg("observer") = py::none(),
        "Runs the scenario to its end (GIL released). observer: None or a callable "
        "observer(t, q, u) called every tick with the true q (9,) and the command u (9,).");
}

}  // namespace mm::python
