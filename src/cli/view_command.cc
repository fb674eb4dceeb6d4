// mmsim view FILE: the scenario in a window, in lock-step with its controller (src/view/).
// The command line is checked, the display looked for and the window opened before anything
// is written; with --out, the run's folder is committed as `mmsim run` commits it once the run
// reaches its end (a window closed earlier leaves nothing).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "common_flags.h"
#include "exit_codes.h"
#include "interrupt.h"
#include "mm/sim/render_quality.h"
#include "output_space.h"
#include "run_dir.h"
#include "video_flags.h"
#include "video_observer.h"
#ifdef MMSIM_HAVE_VIEW
#include "view/replay.h"
#include "view/script.h"
#include "view/viewer.h"
#include "view/window.h"
#endif

namespace mm::cli {
namespace {

struct ViewArgs {
  std::string file;
  std::string out_dir;  // empty: write nothing
  std::vector<std::string> overrides;
  std::string size;  // empty: the quality's
  std::string quality = "standard";
  std::string camera = "follow";
  std::string speed = "1";
  bool paused = false;
  std::string script;
  double exit_after_s = 0.0;
  std::string record;  // --record FILE.mp4
  std::string replay;  // --replay RUN_DIR
};

#ifdef MMSIM_HAVE_VIEW

// The window's options from the flags (a bad flag is a usage error, exit 2).
view::ViewOptions WindowOptions(const ViewArgs& args) {
  view::ViewOptions options;
  try {
    const sim::RendererConfig look = sim::RendererConfigFor(sim::ParseRenderQuality(args.quality));
    options.look = look;
    options.width = look.width;
    options.height = look.height;
    if (!args.size.empty()) ParseSize(args.size, &options.width, &options.height);
    options.speed = view::Speed::Parse(args.speed);
    if (!args.script.empty()) options.script = view::LoadScript(args.script);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  options.camera = args.camera;
  options.start_paused = args.paused;
  options.exit_after_s = args.exit_after_s;
  options.record = args.record;
  if (!options.record.empty()) CheckVideoSupport();  // ffmpeg, before a window opens
  return options;
}

// --replay RUN_DIR: the run's files, no simulation; writes nothing but --record's video.
int ReplayCommand(const ViewArgs& args) {
  if (!args.file.empty() || !args.overrides.empty() || !args.out_dir.empty()) {
    throw UsageError("--replay RUN_DIR plays a finished run: give no FILE, --set or --out");
  }
  const view::ViewOptions options = WindowOptions(args);
  std::unique_ptr<view::Replay> replay;
  try {
    view::CheckDisplay();
    replay = std::make_unique<view::Replay>(args.replay, options);
  } catch (const view::NoDisplayError& e) {
    throw UsageError(e.what());
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--replay: ") + e.what());  // a missing or bad states.bin
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());  // --camera
  }
  replay->Run(StopFlag());
  if (Interrupted()) return InterruptExitCode();
  return kExitOk;
}

int ViewCommand(const ViewArgs& args) {
  if (!args.replay.empty()) return ReplayCommand(args);
  if (args.file.empty()) throw UsageError("view: give a scenario FILE or --replay RUN_DIR");
  const scenario::Scenario s = scenario::LoadScenarioFile(args.file, args.overrides);
  view::ViewOptions options = WindowOptions(args);
  options.reload = [file = args.file, overrides = args.overrides] {
    return scenario::LoadScenarioFile(file, overrides);
  };
  CheckCameraOrThrowUsage(options.camera, s);
  if (!args.out_dir.empty()) CheckOutputSpace(s.name, RunBytesBound(s, nullptr), args.out_dir);

  std::unique_ptr<view::Viewer> viewer;
  try {
    view::CheckDisplay();
    viewer = std::make_unique<view::Viewer>(s, options);
  } catch (const view::NoDisplayError& e) {
    throw UsageError(e.what());  // exit 2, and nothing has been written
  }
  std::unique_ptr<RunDir> dir;
  if (!args.out_dir.empty()) dir = std::make_unique<RunDir>(args.out_dir, s);
  bool saved = false;
  const long ticks = viewer->Run(
      dir ? dir->temp_dir() : std::string(),
      [&](const scenario::RunSummary& summary) {
        if (!dir) return;
        dir->Commit();
        saved = true;
        std::printf("view: %s: %.1f s simulated, %ld ticks, %ld QP failures; outputs: %s/\n",
                    summary.name.c_str(), summary.sim_time_s, summary.ticks, summary.qp_failures,
                    dir->final_dir().c_str());
        std::fflush(stdout);
      },
      StopFlag());
  if (dir && !saved) {
    std::printf("view: closed at tick %ld, before the run's end: nothing written to %s\n", ticks,
                dir->final_dir().c_str());
  }
  if (Interrupted()) return InterruptExitCode();
  return kExitOk;
}

#else  // built without GLFW

int ViewCommand(const ViewArgs&) {
  throw std::runtime_error(
      "view: this mmsim was built without the viewer (it needs GLFW 3.3, libglfw3-dev, and "
      "OSMesa); use mmsim run FILE --video OUT.mp4");
}

#endif  // MMSIM_HAVE_VIEW

}  // namespace

int ViewScenarioFile(const std::string& file) {
  ViewArgs args;
  args.file = file;
  return ViewCommand(args);
}

Subcommand RegisterViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* view = app.add_subcommand(
      "view", "Run one scenario in a window: pause, step, change speed, move the camera");
  view->add_option("FILE", args->file, "Scenario YAML file (or --replay RUN_DIR)");
  AddSetOption(view, &args->overrides, "");
  view->add_option("--out,-o", args->out_dir,
                   "Also write the run into OUT/<name>/ as `mmsim run` does, once it reaches "
                   "its end (default: write nothing)");
  view->add_option("--size", args->size, "Window size WIDTHxHEIGHT (default: the quality's)");
  view->add_option("--quality", args->quality, "Look: draft, standard or high (as --video)")
      ->capture_default_str();
  view->add_option("--camera", args->camera,
                   "Camera preset (fixed, follow, top) or a camera of the model")
      ->capture_default_str();
  view->add_option("--speed", args->speed, "Speed at the start: 1/8, 1/4, 1/2, 1, 2, 4, 8, max")
      ->capture_default_str();
  view->add_flag("--paused", args->paused, "Start paused");
  view->add_option("--script", args->script,
                   "Timed input: lines 'TIME ACTION [ARG]' (docs/viewer.md)");
  view->add_option("--replay", args->replay,
                   "Play a finished run's folder (written with outputs.states: true)");
  view->add_option("--record", args->record,
                   "Record what the window shows as an MP4 (30 frames/s of wall time)");
  view->add_option("--exit-after", args->exit_after_s, "Close the window after S wall seconds")
      ->check(CLI::PositiveNumber);
  return {view, [args] { return ViewCommand(*args); }};
}

}  // namespace mm::cli
