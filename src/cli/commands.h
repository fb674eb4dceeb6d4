// The mmsim subcommands. Each registers its own flags on the CLI11 app and returns what runs it
// once the command line is parsed. A run returns the process exit code (exit_codes.h); a bad
// scenario file surfaces as mm::scenario::ScenarioError, a command-line mistake as UsageError
// and any other failure as an exception, which main() (the one place that catches) turns into
// exit codes 2, 2 and 1.
#pragma once

#include <functional>
#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace mm::cli {

struct Subcommand {
  CLI::App* app;             ///< parsed when `*app` is true
  std::function<int()> run;  ///< runs it with the parsed flags
};

/// mmsim run FILE: loads FILE, checks the outputs fit on the disk, runs it in a hidden folder
/// with its scenario.yaml, renames that to OUT/<name>/ (run_dir.h), prints a summary. 130 / 143
/// after SIGINT / SIGTERM, with nothing written.
Subcommand RegisterRunCommand(CLI::App& app);

/// mmsim suite DIR: every *.yaml in DIR (sorted), run in parallel, then suite_summary.csv. A
/// scenario that fails to load or run is reported and the others still run. Exit code: 1 if
/// any run failed, else 2 if any file was bad, else 0.
Subcommand RegisterSuiteCommand(CLI::App& app);

/// mmsim sweep FILE --param ...: the grid's runs in parallel into OUT/<name>/<name><suffix>/,
/// then OUT/<name>/sweep.csv and a table on stdout. Exit code as for suite.
Subcommand RegisterSweepCommand(CLI::App& app);

/// mmsim reproduce: the runs of the scenarios folder's reproduce.yaml (reproduce_plan.h) in one
/// parallel pool, then OUT/runs.csv and, through tools/report.py, OUT/report.md. Exit code as
/// for suite; 1 also if the report could not be made. `command_line` goes into the report.
Subcommand RegisterReproduceCommand(CLI::App& app, const std::string& command_line);

/// mmsim study run | merge | replay: randomized studies (mm/scenario/study.h), sharded with
/// --shard K/N, resumed with --resume, merged into one table byte-identical to one process's.
Subcommand RegisterStudyCommand(CLI::App& app);

/// mmsim schema [--reference]: the JSON Schema of scenario files, or their Markdown reference,
/// on stdout.
Subcommand RegisterSchemaCommand(CLI::App& app);

/// mmsim view FILE: the scenario in a window, ticked by the runner's Experiment (src/view/);
/// exit 2 without a display, with nothing written.
Subcommand RegisterViewCommand(CLI::App& app);
/// `mmsim view FILE` with the window's defaults (for `mmsim study replay --view`).
int ViewScenarioFile(const std::string& file);

/// mmsim ros sim | controller FILE: the testbed as a ROS 1 robot, and mm::control's controller
/// as a ROS 1 node (src/ros/, docs/ros.md); exit 2 in an mmsim built without ROS.
Subcommand RegisterRosCommand(CLI::App& app);

/// mmsim upgrade FILE... [--check]: renamed keys rewritten to today's names, in place
/// (mm/scenario/upgrade.h). Exit code: 2 if any file was bad, else 1 if --check found keys to
/// upgrade, else 0.
Subcommand RegisterUpgradeCommand(CLI::App& app);

/// mmsim robots [--reference]: the robots of models/robots with their sizes (n_q, n_u, arm
/// joints, base type), or the Markdown reference of robot.yaml's keys.
Subcommand RegisterRobotsCommand(CLI::App& app);

/// mmsim robot check DIR | mjcf DIR: validates a robot folder (exit 2 with FILE:LINE:COL: key
/// for a fault), or prints the MJCF generated from it.
Subcommand RegisterRobotCommand(CLI::App& app);

}  // namespace mm::cli
