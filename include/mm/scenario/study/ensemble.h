// Ensembles in memory: an ensemble study (study.h: StudyEnsemble) of one scenario file, run by
// the study's trial runner, and statistics over its runs for tests and notes. A contact
// experiment is chaotic: whether the EE slips off the barrel after a shove turns on the last
// bits of the state, so another CPU's or libm's rounding can flip it (docs/reproducibility.md).
// Its findings are claims about an ensemble, e.g. "contact was lost in at least half of the
// runs", not about one trajectory. The same ensemble runs from a study file's `ensemble:` key.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mm/scenario/metrics/named_metrics.h"
#include "mm/scenario/scenario.h"
#include "mm/scenario/study/study.h"

namespace mm::scenario {

/// An ensemble and the threads to run it on.
struct EnsembleSpec : StudyEnsemble {
  int threads = 1;  ///< runs in parallel (each run is independent and deterministic)
};

/// One run of an ensemble.
struct EnsembleRun {
  int variant = 0;  ///< index into EnsembleSpec::variants (0 when there are none)
  std::uint64_t seed = 1;
  int perturbation = 0;  ///< the start: 0 is the file's own
  std::string label;     ///< e.g. "force_N=[0,15,0] seed=2 p=1", for messages
  Metrics metrics;
};

/// The study whose trials are `ensemble`'s members of `file` with `overrides`.
Study EnsembleStudy(const std::string& file, const std::vector<std::string>& overrides,
                    const StudyEnsemble& ensemble);

/// Runs every member of the ensemble study of `file` (its trials, RunStudyTrials) without
/// writing files: member = `overrides` + the variant's + its perturbed start + "seed=N".
/// Results are in (variant, seed, start) order whatever `threads` is. Throws ScenarioError for
/// a bad file or override, before any run.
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
