// mmsim: run the paper's experiments from scenario files.
//
//   mmsim run FILE [--out DIR] [--set key.path=value]... [--video OUT.mp4 [--fps F]
//             [--size WxH] [--camera NAME]]
//   mmsim suite DIR [--out DIR] [--jobs N] [--recursive] [--set key.path=value]... [--video]
//   mmsim sweep FILE --param key.path=v1,v2,... [--param ...] [--out DIR] [--jobs N] [--set ...]
//   mmsim reproduce [--out DIR] [--video] [--scenarios DIR] [--seeds 1,2,3] [--jobs N]
//
// Exit codes: 0 ok; 1 a run failed; 2 bad command line or bad scenario file, or outputs that
// will not fit on the disk; 130 / 143 interrupted by SIGINT / SIGTERM (the runs that were under
// way leave nothing; see interrupt.h and run_dir.h). This is the only
// place that catches exceptions (DESIGN.md): a ScenarioError is printed alone (it already
// says file, line, key and what was expected), anything else as "mmsim: error: ...".
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "commands.h"
#include "interrupt.h"
#include "mm/scenario/scenario.h"

#ifndef MMSIM_VERSION
#define MMSIM_VERSION "0.1.0"  // keep in step with project(VERSION) in CMakeLists.txt
#endif

namespace {

// --fps, --size, --camera for every subcommand that records videos.
struct VideoFlags {
  double fps = 30.0;
  std::string size;
  std::string camera = "follow";
  void Add(CLI::App* app, const std::string& default_size) {
    size = default_size;
    app->add_option("--fps", fps, "Video frames per second (the video clock)")
        ->check(CLI::Range(1.0, 240.0))
        ->capture_default_str();
    app->add_option("--size", size, "Video size WIDTHxHEIGHT (even numbers)")
        ->capture_default_str();
    app->add_option("--camera", camera,
                    "Video camera: fixed (overview), follow (moves with the base), top (from "
                    "above), or a camera of the MJCF (side, overview)")
        ->capture_default_str();
  }
  mm::cli::VideoOptions Options() const {
    mm::cli::VideoOptions v;
    v.fps = fps;
    v.camera = camera;
    mm::cli::ParseSize(size, &v.width, &v.height);
    return v;
  }
};

constexpr const char* kSetHelp =
    "Override a scenario key, applied on top of the file: key.path=value, the value in YAML "
    "(e.g. --set duration_s=5 --set controller.Q=[1,1,1,0,0,0] --set controller.Q[2]=5); "
    "repeatable";

int Main(int argc, char** argv) {
  mm::cli::InstallInterruptHandlers();  // before any output folder exists
  CLI::App app{"mmsim " MMSIM_VERSION
               ": whole-body differential-IK control of a mobile manipulator (UR10 on a "
               "Ridgeback) in MuJoCo, after Heins, Jakob and Schoellig.",
               "mmsim"};
  app.set_version_flag("--version", "mmsim " MMSIM_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 a run failed, 2 bad command line or scenario file (or outputs that "
      "will not fit on the disk), 130/143 interrupted by SIGINT/SIGTERM.");

  mm::cli::RunArgs run_args;
  CLI::App* run = app.add_subcommand("run", "Run one scenario file into OUT/<name>/");
  run->add_option("FILE", run_args.file, "Scenario YAML file")->required();
  run->add_option("--out,-o", run_args.out_dir, "Output folder; the run goes to OUT/<name>/")
      ->capture_default_str();
  run->add_option("--set,-s", run_args.overrides, kSetHelp)->allow_extra_args(false);
  bool run_quiet = false;
  run->add_flag("--no-progress", run_quiet, "Do not draw the progress line");
  std::string run_video;
  run->add_option("--video", run_video,
                  "Also render the run off-screen (OSMesa) into this H.264 MP4 (needs ffmpeg); "
                  "the CSVs are the same with and without it");
  VideoFlags run_video_flags;
  run_video_flags.Add(run, "1280x720");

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
  suite->add_flag("--video", suite_args.video, "Also record OUT/<name>/video.mp4 for every run");
  VideoFlags suite_video_flags;
  suite_video_flags.Add(suite, "640x360");

  mm::cli::SweepArgs sweep_args;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run a scenario over a grid of parameter values, in parallel, into one table");
  sweep->add_option("FILE", sweep_args.file, "Scenario YAML file")->required();
  sweep
      ->add_option("--param,-p", sweep_args.params,
                   "KEY=v1,v2,... : a scenario key path and its values (repeat for a grid; "
                   "commas inside [] stay in one value)")
      ->required()
      ->allow_extra_args(false);
  sweep
      ->add_option("--out,-o", sweep_args.out_dir,
                   "Output folder; runs go to OUT/<name>/<name>_<key>-<value>.../, the table to "
                   "OUT/<name>/sweep.csv")
      ->capture_default_str();
  sweep->add_option("--jobs,-j", sweep_args.jobs, "Worker threads (default: hardware cores)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--set,-s", sweep_args.overrides, kSetHelp + std::string(" (every run)"))
      ->allow_extra_args(false);
  bool sweep_quiet = false;
  sweep->add_flag("--no-progress", sweep_quiet, "Do not draw the progress line");

  mm::cli::ReproduceArgs repro_args;
  CLI::App* repro = app.add_subcommand(
      "reproduce",
      "Run every paper scenario (Tables I and II for each seed, the figures once) in parallel, "
      "then write OUT/report.md with the paper's numbers beside ours, plots and videos");
  repro->add_option("--out,-o", repro_args.out_dir, "Output folder")->capture_default_str();
  repro->add_option("--scenarios", repro_args.scenarios_dir,
                    "Folder of the paper's scenarios (default: the source tree's scenarios/paper)");
  repro->add_option("--seeds", repro_args.seeds, "Noise seeds of the Table runs (averaged)")
      ->delimiter(',')
      ->capture_default_str();
  repro->add_option("--jobs,-j", repro_args.jobs, "Worker threads (default: hardware cores)")
      ->check(CLI::Range(1, 1024));
  repro->add_option("--set,-s", repro_args.overrides, kSetHelp + std::string(" (every run)"))
      ->allow_extra_args(false);
  repro->add_flag("--video", repro_args.video,
                  "Also record video.mp4 for every figure run and the first seed's Table runs");
  VideoFlags repro_video_flags;
  repro_video_flags.Add(repro, "640x360");
  repro->add_option("--python", repro_args.python,
                    "Python 3 with matplotlib for tools/report.py (default: $MMSIM_PYTHON, else "
                    "/usr/bin/python3)");
  bool repro_quiet = false;
  repro->add_flag("--no-progress", repro_quiet, "Do not draw the progress line");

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

  try {  // option values CLI11 cannot check alone
    run_video_flags.Options();
    suite_video_flags.Options();
    repro_video_flags.Options();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mmsim: error: %s\n", e.what());
    return mm::cli::kExitUsage;
  }

  try {
    if (*run) {
      run_args.progress = !run_quiet;
      if (!run_video.empty()) {
        run_args.video = run_video_flags.Options();
        run_args.video.path = run_video;
      }
      return mm::cli::RunCommand(run_args);
    }
    if (*sweep) {
      sweep_args.progress = !sweep_quiet;
      try {
        mm::cli::SweepGrid(sweep_args.params);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "mmsim: error: %s\n", e.what());
        return mm::cli::kExitUsage;
      }
      return mm::cli::SweepCommand(sweep_args);
    }
    if (*repro) {
      repro_args.progress = !repro_quiet;
      repro_args.video_options = repro_video_flags.Options();
      for (int i = 0; i < argc; ++i) {
        repro_args.command_line += (i ? " " : "") + std::string(i ? argv[i] : "mmsim");
      }
      return mm::cli::ReproduceCommand(repro_args);
    }
    suite_args.progress = !suite_quiet;
    suite_args.video_options = suite_video_flags.Options();
    return mm::cli::SuiteCommand(suite_args);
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
