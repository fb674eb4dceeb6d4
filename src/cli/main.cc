// mmsim: run the paper's experiments from scenario files.
//
//   mmsim run FILE [--out DIR] [--set key.path=value]... [--video OUT.mp4 [--fps F]
//             [--size WxH] [--camera NAME]]
//   mmsim suite DIR [--out DIR] [--jobs N] [--recursive] [--set key.path=value]... [--video]
//   mmsim sweep FILE --param key.path=v1,v2,... [--param ...] [--out DIR] [--jobs N] [--set ...]
//   mmsim reproduce [--out DIR] [--video] [--scenarios DIR] [--seeds 1,2,3] [--jobs N]
//   mmsim study run FILE [--out DIR] [--shard K/N] [--resume] [--jobs N] [--set ...]
//   mmsim study merge DIR... [--out DIR]
//   mmsim study replay FILE --trial I [--out DIR]
//   mmsim schema [--reference]
//   mmsim view FILE [--set ...] [--out DIR] [--script FILE] [--exit-after S]
//   mmsim upgrade FILE... [--check]
//   mmsim ros sim FILE [--set ...] [--out DIR] [--realtime] [--bag FILE.bag] [name:=value]...
//   mmsim ros controller FILE [--set ...] [name:=value]...
//
// MMSIM_PARSE_ONLY=1 (any non-empty value) in the environment: parse the command line, then exit
// 0 without running it. tools/check_docs.py uses it to check the docs' command lines against the
// real flags, which `--help` cannot do (CLI11 stops at --help before looking at the rest).
//
// Exit codes: 0 ok; 1 a run failed; 2 bad command line, scenario file or reproduce plan, or
// outputs that will not fit on the disk; 130 / 143 interrupted by SIGINT / SIGTERM (the runs
// that were under way leave nothing; see interrupt.h and run_dir.h). Each subcommand registers
// its own flags (commands.h); this is the only place that catches exceptions (the layers below
// throw on bad configuration and report per-tick problems as statuses): a
// ScenarioError is printed alone (it already says file, line, key and what was expected),
// anything else as "mmsim: error: ...".
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "interrupt.h"
#include "mm/scenario/scenario.h"

#ifndef MMSIM_VERSION
#define MMSIM_VERSION "0.1.0"  // keep in step with project(VERSION) in CMakeLists.txt
#endif

namespace {

// The command line as the report shows it: "mmsim" and the arguments.
std::string CommandLine(int argc, char** argv) {
  std::string text = "mmsim";
  for (int i = 1; i < argc; ++i) text += " " + std::string(argv[i]);
  return text;
}

// Runs a parsed subcommand; its exceptions become exit codes.
int RunCatching(const mm::cli::Subcommand& command) {
  try {
    return command.run();
  } catch (const mm::scenario::ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return mm::cli::kExitUsage;
  } catch (const mm::cli::UsageError& e) {
    std::fprintf(stderr, "mmsim: error: %s\n", e.what());
    return mm::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mmsim: error: %s\n", e.what());
    return mm::cli::kExitRunFailed;
  }
}

int Main(int argc, char** argv) {
  mm::cli::InstallInterruptHandlers();  // before any output folder exists
  CLI::App app{"mmsim " MMSIM_VERSION
               ": whole-body differential-IK control of a mobile manipulator (UR10 on a "
               "Ridgeback) in MuJoCo, after Heins, Jakob and Schoellig.",
               "mmsim"};
  app.set_version_flag("--version", "mmsim " MMSIM_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 a run failed, 2 bad command line, scenario file or reproduce plan (or "
      "outputs that will not fit on the disk), 130/143 interrupted by SIGINT/SIGTERM.");
  const std::vector<mm::cli::Subcommand> commands = {
      mm::cli::RegisterRunCommand(app),
      mm::cli::RegisterSuiteCommand(app),
      mm::cli::RegisterSweepCommand(app),
      mm::cli::RegisterReproduceCommand(app, CommandLine(argc, argv)),
      mm::cli::RegisterStudyCommand(app),
      mm::cli::RegisterSchemaCommand(app),
      mm::cli::RegisterViewCommand(app),
      mm::cli::RegisterRosCommand(app),
      mm::cli::RegisterUpgradeCommand(app),
      mm::cli::RegisterRobotsCommand(app),
      mm::cli::RegisterRobotCommand(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and "Run with --help for more information."
    return mm::cli::kExitUsage;
  }
  if (const char* parse_only = std::getenv("MMSIM_PARSE_ONLY"); parse_only && *parse_only) {
    return mm::cli::kExitOk;
  }
  for (const mm::cli::Subcommand& command : commands) {
    if (*command.app) return RunCatching(command);
  }
  return mm::cli::kExitUsage;  // not reached: require_subcommand(1)
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {  // e.g. std::bad_alloc while setting up
    std::fprintf(stderr, "mmsim: error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "mmsim: error: unknown exception\n");
  }
  return mm::cli::kExitRunFailed;
}
