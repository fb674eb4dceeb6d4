// `mmsim view`: a scenario run in lock-step with its controller, in a window. The run is an
// Experiment, the runner's own (experiment.h), ticked by the window's loop instead of
// RunScenario's: with no input, a viewed run computes what `mmsim run` computes, and its
// metrics.csv is the same byte for byte.
//
// The loop draws at the display's rate (at most 60 frames/s) and, between frames, takes as
// many control ticks as the speed asks for (real time by default). Paused, it sleeps in the
// window's event queue until a key, a mouse move or a script's wait wakes it.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/renderer.h"
#include "view/script.h"
#include "view/speed.h"

namespace mm::view {

class Window;

struct ViewOptions {
  int width = 960;   ///< window pixels, even, 16..4096 (the renderer's limits)
  int height = 540;
  std::string camera = "follow";  ///< a preset (fixed, follow, top) or an MJCF camera
  Speed speed;                    ///< at the start
  bool start_paused = false;
  std::vector<ScriptEvent> script;
  double exit_after_s = 0.0;  ///< > 0: close after this many wall seconds
  sim::RendererConfig look;   ///< samples, shadows (width and height are the window's)
  std::string record;         ///< --record: an MP4 of what the window shows ("" for none)
  /// F5: reads the scenario file again (with the same --set). Throws on a bad file: the old
  /// run stays and the panel shows the error. Null: F5 does nothing.
  std::function<scenario::Scenario()> reload;
};

class Viewer {
 public:
  /// Opens the window. Throws NoDisplayError (window.h) without a display, before anything
  /// is written.
  Viewer(const scenario::Scenario& scenario, ViewOptions options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Runs the window until it is closed (window, q / Esc, a script's quit, --exit-after, or
  /// `*stop`). The first run writes its outputs into `out_dir` ("" for none); when it
  /// reaches its end, `on_finish` gets its summary (to commit the folder). A run restarted
  /// with backspace writes nothing. Returns the ticks of the run on screen at the close.
  long Run(const std::string& out_dir,
           const std::function<void(const scenario::RunSummary&)>& on_finish,
           const std::atomic<bool>* stop);

 private:
  struct Loop;
  scenario::Scenario scenario_;
  ViewOptions options_;
  std::unique_ptr<Window> window_;
};

}  // namespace mm::view
