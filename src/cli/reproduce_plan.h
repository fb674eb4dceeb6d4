// The plan of `mmsim reproduce`, read from <scenarios folder>/reproduce.yaml: which scenario
// files run, how often (once, or once per --seeds value), over which grid of overrides, into
// which folder, with or without video, and with or without a fault-free twin. The paper's plan
// is scenarios/paper/reproduce.yaml, the fault runs' scenarios/faults/reproduce.yaml; their
// comments document the keys.
#pragma once

#include <string>
#include <vector>

namespace mm::cli {

/// Which seeds a plan entry's files run with.
enum class PlanSeeds {
  kCommandLine,  ///< once per --seeds value N, with the override seed=N (the Tables)
  kScenario,     ///< once, with the scenario's own seed (the figures)
};

/// Which of an entry's runs record a video when reproduce is given --video.
enum class PlanVideo { kAll, kFirstSeed, kNone };

struct PlanEntry {
  std::vector<std::string> files;  ///< fnmatch(3) patterns on the path below the scenarios folder
  std::string group;  ///< runs.csv's group: "table", "figure" or "faults" (the report's part)
  PlanSeeds seeds = PlanSeeds::kScenario;
  std::string out;  ///< folder under OUT; "{seed}" stands for the seed (kCommandLine only)
  PlanVideo video = PlanVideo::kAll;
  /// "key.path=v1,v2,..." as for `mmsim sweep --param`; empty: one run per seed. A grid's runs
  /// are named <file stem><point suffix>.
  std::vector<std::string> grid;
  /// Each run also runs once more with the override faults=[] (its fault-free twin), named
  /// <run name>_fault_free, in the same folder: the report sets the two side by side.
  bool fault_free_twin = false;
};

/// What a fault-free twin's name adds to its run's name.
constexpr const char* kFaultFreeSuffix = "_fault_free";

struct ReproducePlan {
  std::string path;
  std::vector<PlanEntry> entries;

  /// The first entry one of whose patterns matches `rel_path` (a path below the scenarios
  /// folder, '/'-separated), or nullptr: the file is not run.
  const PlanEntry* Match(const std::string& rel_path) const;
};

/// `out` with "{seed}" replaced by `seed`.
std::string PlanOutFolder(const PlanEntry& entry, unsigned long long seed);

/// Reads the plan at `path` strictly: unknown or repeated keys, missing keys and bad values
/// throw UsageError naming path:line:column and the key path ("runs[1].seeds"), what was
/// expected and what was found.
ReproducePlan LoadReproducePlan(const std::string& path);

}  // namespace mm::cli
