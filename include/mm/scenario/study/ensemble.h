// Ensembles: one scenario run over seeds, variants and tiny perturbations of the start.
//
// A contact experiment is chaotic: whether the EE slips off the barrel after a shove turns on
// the last bits of the state, so another CPU's or libm's rounding can flip it
// (docs/reproducibility.md). Its findings are therefore claims about an ensemble, e.g. "contact
// was lost in at least half of the runs", not about one trajectory. A member is the scenario
// file with a variant's overrides (a shove size, a shove time, ...), one seed (the sensors'
// noise), and its start q0 moved by up to perturbation_m / perturbation_rad per coordinate:
// 1e-9 stands in for the rounding of another machine.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mm/scenario/metrics/named_metrics.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {

struct EnsembleSpec {
  std::vector<std::uint64_t> seeds = {1};
  /// Starts per (variant, seed): member 0 starts at the file's q0, members 1.. at q0 plus a
  /// uniform draw in [-perturbation, +perturbation] per coordinate (seeded by seed and index).
  int perturbations = 1;
  double perturbation_m = 1e-9;    ///< base x, y
  double perturbation_rad = 1e-9;  ///< base yaw and the six arm joints
  /// Override sets ("key=value"), one per variant, applied after the common overrides; empty:
  /// a single variant with none.
  std::vector<std::vector<std::string>> variants;
  int threads = 1;  ///< runs in parallel (each run is independent and deterministic)
};

/// One run of an ensemble.
struct EnsembleRun {
  int variant = 0;  ///< index into EnsembleSpec::variants (0 when there are none)
  std::uint64_t seed = 1;
  int perturbation = 0;  ///< 0: the unperturbed start
  std::string label;     ///< e.g. "force_N=[0,15,0] seed=2 p=1", for messages
  Metrics metrics;
};

/// The start of member `index` of `seed`: q0 itself for index 0, else q0 plus a draw in
/// [-dm, dm] (base x, y) and [-drad, drad] (yaw, arm). The draw uses mt19937_64's raw output
/// (fully specified by the standard), so it is the same with every standard library.
void PerturbStart(std::uint64_t seed, int index, double dm, double drad, RobotStart* start);

/// Loads `file` once per (variant, seed) with `overrides` + the variant's + "seed=N", and runs
/// every member without writing files. Results are in (variant, seed, perturbation) order
/// whatever `threads` is. Throws ScenarioError for a bad file or override, before any run.
std::vector<EnsembleRun> RunEnsemble(const std::string& file,
                                     const std::vector<std::string>& overrides,
                                     const EnsembleSpec& spec);

/// Statistics over an ensemble's runs.
struct Spread {
  int n = 0;        ///< runs with a finite value
  int missing = 0;  ///< runs without the metric or with NaN
  double min = 0.0, median = 0.0, max = 0.0, mean = 0.0;
};

/// The metric's finite values over `runs`.
Spread SpreadOf(const std::vector<EnsembleRun>& runs, const std::string& metric);

/// The value of `metric` in `run`, or nullopt when absent.
std::optional<double> MetricOf(const EnsembleRun& run, const std::string& metric);

/// "name: min 0.12  median 0.20  max 0.31  mean 0.21  (n 30)", for test output and notes.
std::string FormatSpread(const std::string& metric, const Spread& spread);

/// The fraction of `runs` for which `predicate` holds (0 for no runs).
double FractionOf(const std::vector<EnsembleRun>& runs,
                  const std::function<bool(const EnsembleRun&)>& predicate);

}  // namespace mm::scenario
