// Randomized studies: one base scenario, distributions over its keys, and pass/fail predicates
// over each trial's metrics (docs/studies.md). A study file reads
//
//   study: random_courses                  # the output folder's name (default: the file stem)
//   scenario: ../paper/fig8_slalom.yaml    # relative to the study file
//   trials: 1000
//   seed: 1                                # the master seed
//   set: [lidar.noise=true]                # overrides of every trial, as --set
//   vary:                                  # key path: a value in which distributions stand
//     environment.obstacles[*].radius_m: {uniform: [0.05, 0.15]}   # [*]: every item
//     environment.obstacles[0].position_m: [{uniform: [-1.25, -0.75]}, -0.5]
//   pass: {completed: final_pos_err_mm < 100}                       # name: metric OP number
//   metrics: [rms_pos_err_mm]              # quantiles in the summary
//
// A distribution is a map of one key: {uniform: [lo, hi]}, {integer: [lo, hi]} (inclusive),
// {normal: {mean: m, sd: s, min: a, max: b}} (truncated to [a, b] by rejection), or
// {choice: [v1, v2, ...]}, whose options may hold distributions themselves. Anything else is
// a literal, walked for distributions inside lists and maps.
//
// Trial i is a pure function of (study file, master seed, i): its draws come from its own
// mt19937_64 stream (seeded from the master seed and i by std::seed_seq, both fixed by the
// standard), in file order, the scenario's `seed` first. Shards and replays therefore draw
// exactly what a single process does.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mm/scenario/metrics/named_metrics.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {

/// One `vary:` entry: a key path (indices and [*] allowed) and its value with distributions.
struct StudyParameter {
  std::string path;  ///< as written, e.g. "environment.obstacles[*].radius_m"
  YAML::Node value;  ///< validated at load
  int line = 0;      ///< in the study file, for messages
};

/// A pass/fail predicate over one metric: "min_chassis_clearance_m >= 0.1".
struct StudyPredicate {
  enum class Op { kLess, kLessEqual, kGreater, kGreaterEqual, kEqual, kNotEqual };
  std::string name;  ///< its key under pass:
  std::string text;  ///< as written
  std::string metric;
  Op op = Op::kLess;
  double value = 0.0;
  /// Whether the trial's metrics pass: false when the metric is absent or NaN.
  bool Holds(const Metrics& metrics) const;
};

/// Parses "min_chassis_clearance_m >= 0.1" (OP one of < <= > >= == !=, a finite number) into
/// *out, named `name`; false with *error set otherwise.
bool ParseStudyPredicate(const std::string& name, const std::string& text, StudyPredicate* out,
                         std::string* error);

/// An ensemble: trials that are every (variant, seed, start) of one scenario, in that order.
/// A chaotic finding (a slip, a gate passed) is a claim about such an ensemble, not about one
/// trajectory (docs/reproducibility.md). The variants are override sets ("key=value", e.g. a
/// shove's size), the seeds the scenario's (the sensors' noise), and start k > 0 is the file's
/// start moved by a draw in [-perturbation, +perturbation] per coordinate (PerturbStart): 1e-9
/// stands in for the rounding of another machine.
struct StudyEnsemble {
  std::vector<std::uint64_t> seeds = {1};
  std::vector<std::vector<std::string>> variants;  ///< empty: one variant with no overrides
  int starts = 1;                                  ///< starts per (variant, seed)
  double perturbation_m = 1e-9;                    ///< base x, y
  double perturbation_rad = 1e-9;                  ///< base yaw and the arm joints
  /// Its trials: max(1, variants) x seeds x starts.
  int size() const;
};

/// Trial `index` of an ensemble: its variant, seed and start (variant slowest, start fastest).
struct EnsembleMember {
  int variant = 0;
  std::uint64_t seed = 1;
  int start = 0;  ///< 0: the file's own start
};
EnsembleMember MemberOf(const StudyEnsemble& ensemble, int index);

/// Start `index` of `seed`: `start` itself for index 0, else moved by a draw in [-dm, dm]
/// (base x, y) and [-drad, drad] (yaw, arm). The draw uses mt19937_64's raw output (fully
/// specified by the standard), so it is the same with every standard library.
void PerturbStart(std::uint64_t seed, int index, double dm, double drad, RobotStart* start);

struct Study {
  std::string name;
  std::string source;         ///< the study file
  std::string scenario_file;  ///< the base scenario, resolved against the study file's folder
  int trials = 1;
  std::uint64_t seed = 1;
  std::vector<std::string> overrides;  ///< `set:`, then the caller's extra overrides
  std::vector<StudyParameter> parameters;
  std::vector<StudyPredicate> predicates;
  std::vector<std::string> metrics;  ///< whose quantiles the summary gives
  bool timeseries = false;           ///< trials write timeseries.csv only when asked
  /// Trials that are an ensemble's members (then trials == ensemble->size()); the `vary:`
  /// draws, if any, apply on top of each member.
  std::optional<StudyEnsemble> ensemble;
};

/// Loads and checks a study file; `overrides` ("key=value", as --set) are applied to every
/// trial after the file's `set:`. Also draws trial 0 and loads its scenario, so that a bad key
/// path or value is reported now, at the vary: key that wrote it. Throws ScenarioError
/// ("FILE:LINE:COL: key: ...").
Study LoadStudyFile(const std::string& path, const std::vector<std::string>& overrides = {});

/// What trial i drew: its scenario seed and one value per expanded key path.
struct TrialDraw {
  int index = 0;
  std::uint64_t seed = 1;
  /// (key path, value as flow YAML), wildcards expanded, in draw order.
  std::vector<std::pair<std::string, std::string>> values;
  std::vector<int> parameter_of;  ///< the Study::parameters entry that drew each value
  EnsembleMember member;          ///< in an ensemble study: which member the trial is
  /// The overrides that make the trial's scenario from the base file: the study's, the draws',
  /// "seed=N", "name=<study>_<iiiii>" and the outputs the study wants.
  std::vector<std::string> overrides;
};

/// Trial `index` (0 <= index < trials). Throws ScenarioError at the vary: key for a [*] that
/// does not name a list in the (drawn) scenario.
TrialDraw DrawTrial(const Study& study, int index);

/// The trial's effective scenario. Throws ScenarioError.
Scenario TrialScenario(const Study& study, const TrialDraw& draw);

/// "random_courses_00017": the trial's scenario name and folder.
std::string TrialName(const Study& study, int index);

}  // namespace mm::scenario
