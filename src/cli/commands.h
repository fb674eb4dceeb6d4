// The mmsim subcommands. Each returns the process exit code; a bad scenario file surfaces as
// mm::scenario::ScenarioError and any other failure as an exception, which main() (the one
// place that catches) turns into exit codes 2 and 1.
#pragma once

#include <string>
#include <vector>

namespace mm::cli {

constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;  ///< a run threw (model, output folder, ...)
constexpr int kExitUsage = 2;      ///< bad command line or bad scenario file

struct RunArgs {
  std::string file;
  std::string out_dir = "results";
  std::vector<std::string> overrides;  ///< --set key.path=value
  bool progress = true;                ///< draw the progress line (on a terminal only)
};

/// mmsim run: loads FILE, writes OUT/<name>/scenario.yaml, runs it, prints a summary.
int RunCommand(const RunArgs& args);

struct SuiteArgs {
  std::string dir;
  std::string out_dir = "results";
  int jobs = 0;  ///< worker threads; 0: the hardware's
  std::vector<std::string> overrides;
  bool recursive = false;
  bool progress = true;
};

/// mmsim suite: every *.yaml in DIR (sorted), run in parallel. A scenario that fails to load
/// or run is reported and the others still run. Exit code: 1 if any run failed, else 2 if
/// any file was bad, else 0.
int SuiteCommand(const SuiteArgs& args);

}  // namespace mm::cli
