// The mmsim subcommands. Each returns the process exit code; a bad scenario file surfaces as
// mm::scenario::ScenarioError and any other failure as an exception, which main() (the one
// place that catches) turns into exit codes 2 and 1.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "video_observer.h"

namespace mm::cli {

constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;  ///< a run threw (model, output folder, ...)
constexpr int kExitUsage = 2;      ///< bad command line or bad scenario file
// 130 / 143 (128 + SIGINT / SIGTERM): interrupted; see interrupt.h.

/// A command-line mistake found only after parsing (e.g. a --camera the model does not have):
/// main() reports it with exit code 2, like CLI11's own errors.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunArgs {
  std::string file;
  std::string out_dir = "results";
  std::vector<std::string> overrides;  ///< --set key.path=value
  bool progress = true;                ///< draw the progress line (on a terminal only)
  VideoOptions video;                  ///< video.path non-empty: record an MP4 (--video)
};

/// mmsim run: loads FILE, checks the outputs fit on the disk, runs it in a hidden folder with
/// its scenario.yaml, renames that to OUT/<name>/ (run_dir.h), prints a summary. 130 / 143
/// after SIGINT / SIGTERM, with nothing written.
int RunCommand(const RunArgs& args);

struct SuiteArgs {
  std::string dir;
  std::string out_dir = "results";
  int jobs = 0;  ///< worker threads; 0: the hardware's
  std::vector<std::string> overrides;
  bool recursive = false;
  bool progress = true;
  bool video = false;          ///< record OUT/<name>/video.mp4 for every run
  VideoOptions video_options;  ///< fps, size, camera (path unused)
};

/// mmsim suite: every *.yaml in DIR (sorted), run in parallel. A scenario that fails to load
/// or run is reported and the others still run. Exit code: 1 if any run failed, else 2 if
/// any file was bad, else 0.
int SuiteCommand(const SuiteArgs& args);

struct SweepArgs {
  std::string file;
  std::vector<std::string> params;  ///< "key.path=v1,v2,..." (commas inside [] kept)
  std::string out_dir = "results";
  int jobs = 0;
  std::vector<std::string> overrides;  ///< --set, applied before the grid values
  bool progress = true;
};

/// One point of a sweep grid: its run name suffix and its overrides, in --param order.
struct SweepPoint {
  std::vector<std::string> keys, values;
  std::string suffix;  ///< "_weight-5_mode-objective": last key component and value
};

/// A sweep grid has at most this many points, each a run (and a folder): 10000 runs of the
/// paper's 17-30 s scenarios are about a day of a 2-core machine.
constexpr long kMaxSweepPoints = 10000;

/// The Cartesian product of the --param values (the first parameter varies slowest). Throws
/// std::invalid_argument for a parameter without '=' or without values, or a grid of more
/// than kMaxSweepPoints points.
std::vector<SweepPoint> SweepGrid(const std::vector<std::string>& params);

/// mmsim sweep: the grid's runs in parallel into OUT/<name>/<name><suffix>/, then
/// OUT/<name>/sweep.csv (one row per grid point: the parameter values, status, then every
/// metric) and a table on stdout. Exit code as for suite.
int SweepCommand(const SweepArgs& args);

/// reproduce --seeds: at most this many (each seed repeats all 21 Table runs).
constexpr std::size_t kMaxSeeds = 100;

struct ReproduceArgs {
  std::string out_dir = "results";
  std::string scenarios_dir;                     ///< default: <source>/scenarios/paper
  std::vector<std::uint64_t> seeds = {1, 2, 3};  ///< the Table runs, averaged as in the paper
  int jobs = 0;
  std::vector<std::string> overrides;  ///< applied to every run (e.g. duration_s=0.5 for tests)
  bool progress = true;
  bool video = false;  ///< an MP4 for every figure run and the first seed's Table runs
  VideoOptions video_options;
  std::string
      python;  ///< interpreter for tools/report.py; default $MMSIM_PYTHON or /usr/bin/python3
  std::string tools_dir;     ///< default: <source>/tools
  std::string command_line;  ///< for the report
};

/// mmsim reproduce: every scenario under scenarios/paper, the Table ones (folders table*)
/// once per seed into OUT/seed<N>/<name>/, the others (fig*) once into OUT/figures/<name>/, all
/// in one parallel pool; then OUT/runs.csv and, through tools/report.py, OUT/report.md with
/// the plots in OUT/plots/. Exit code as for suite; 1 also if the report could not be made.
int ReproduceCommand(const ReproduceArgs& args);

}  // namespace mm::cli
