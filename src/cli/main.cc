// mmsim: run the paper's experiments from scenario files.
//
//   mmsim run FILE [--out DIR] [--set key.path=value]...
//   mmsim suite DIR [--out DIR] [--jobs N] [--recursive] [--set key.path=value]...
//
// Exit codes: 0 ok; 1 a run failed; 2 bad command line or bad scenario file. This is the only
// place that catches exceptions (DESIGN.md): a ScenarioError is printed alone (it already
// says file, line, key and what was expected), anything else as "mmsim: error: ...".
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "commands.h"
#include "mm/scenario/scenario.h"

#ifndef MMSIM_VERSION
#define MMSIM_VERSION "0.1.0"  // keep in step with project(VERSION) in CMakeLists.txt
#endif

namespace {

constexpr const char* kSetHelp =
    "Override a scenario key, applied on top of the file: key.path=value, the value in YAML "
    "(e.g. --set duration_s=5 --set controller.Q=[1,1,1,0,0,0]); repeatable";

int Main(int argc, char** argv) {
  CLI::App app{"mmsim " MMSIM_VERSION
               ": whole-body differential-IK control of a mobile manipulator (UR10 on a "
               "Ridgeback) in MuJoCo, after Heins, Jakob and Schoellig.",
               "mmsim"};
  app.set_version_flag("--version", "mmsim " MMSIM_VERSION);
  app.require_subcommand(1);
  app.footer("Exit codes: 0 ok, 1 a run failed, 2 bad command line or scenario file.");

  mm::cli::RunArgs run_args;
  CLI::App* run = app.add_subcommand("run", "Run one scenario file into OUT/<name>/");
  run->add_option("FILE", run_args.file, "Scenario YAML file")->required();
  run->add_option("--out,-o", run_args.out_dir, "Output folder; the run goes to OUT/<name>/")
      ->capture_default_str();
  run->add_option("--set,-s", run_args.overrides, kSetHelp)->allow_extra_args(false);
  bool run_quiet = false;
  run->add_flag("--no-progress", run_quiet, "Do not draw the progress line");

  mm::cli::SuiteArgs suite_args;
  CLI::App* suite =
      app.add_subcommand("suite", "Run every *.yaml scenario in a folder, in parallel");
  suite->add_option("DIR", suite_args.dir, "Folder of scenario files")->required();
  suite->add_option("--out,-o", suite_args.out_dir, "Output folder; each run goes to OUT/<name>/")
      ->capture_default_str();
  suite->add_option("--jobs,-j", suite_args.jobs, "Worker threads (default: hardware cores)")
      ->check(CLI::Range(1, 1024));
  suite->add_flag("--recursive,-r", suite_args.recursive, "Also look in sub-folders");
  suite->add_option("--set,-s", suite_args.overrides, kSetHelp + std::string(" (every scenario)"))
      ->allow_extra_args(false);
  bool suite_quiet = false;
  suite->add_flag("--no-progress", suite_quiet, "Do not draw the progress line");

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

  try {
    if (*run) {
      run_args.progress = !run_quiet;
      return mm::cli::RunCommand(run_args);
    }
    suite_args.progress = !suite_quiet;
    return mm::cli::SuiteCommand(suite_args);
  } catch (const mm::scenario::ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return mm::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mmsim: error: %s\n", e.what());
    return mm::cli::kExitRunFailed;
  }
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
