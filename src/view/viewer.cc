#include "view/viewer.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <iostream>

#include "mm/scenario/experiment/experiment.h"
#include "view/layers.h"
#include "view/mouse_camera.h"
#include "view/panel.h"
#include "view/png.h"
#include "view/recorder.h"
#include "view/teleop.h"
#include "view/time_bar.h"
#include "view/tick_state.h"
#include "view/view_keys.h"
#include "view/window.h"

namespace mm::view {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

constexpr double kFramePeriodS = 1.0 / 60.0;  // the most frames a second worth drawing
constexpr double kIdleWaitS = 0.25;           // paused: wake this often at the least

// "lidar_blackout, base_drift": the types of the scenario's faults active now.
std::string FaultNames(const scenario::Scenario& s, std::uint64_t bits) {
  std::string out;
  for (std::size_t i = 0; i < s.faults.size() && i < 64; ++i) {
    if (((bits >> i) & 1u) == 0 || !s.faults[i].has_type()) continue;
    out += (out.empty() ? "" : ", ") + std::string(scenario::ToString(s.faults[i].type()));
  }
  return out;
}

}  // namespace

// The state of one Run: the experiment on screen and what drives it.
struct Viewer::Loop {
  scenario::Scenario scenario;  // a reload replaces it
  const ViewOptions& options;
  Window& window;
  std::unique_ptr<scenario::Experiment> experiment;
  std::unique_ptr<sim::Renderer> renderer;
  std::unique_ptr<Recorder> recorder;  // --record
  TickState state;
  MouseCamera mouse;
  Speed speed;
  TickPacer pacer{0.008};
  bool paused = false, finished = false, quit = false;
  bool help = false;   // F1
  LayerSet layers;     // the overlays on (keys 1..7)
  Teleop teleop;       // shift / ctrl + left drag, a script's drag
  bool plots = false;  // g
  bool saving = true;  // this run writes its outputs (the first one, until a reset or reload)
  long steps_left = 0;
  std::size_t next_event = 0;
  Clock::time_point wait_until = Clock::now();
  std::string message;
  std::vector<std::uint8_t> pixels;
  std::vector<std::uint8_t> frame;  // the renderer's picture with the time bar
  long frames = 0;  // drawn since the start, for the frame rate in a report
  double draw_cpu_s = 0.0;  // this thread's CPU time in Draw (all of it with LP_NUM_THREADS=0)
  Clock::time_point started = Clock::now();

  Loop(const scenario::Scenario& s, const ViewOptions& o, Window& w)
      : scenario(s), options(o), window(w), speed(o.speed), paused(o.start_paused) {}

  void OnKey(Key key);
  long TickFrame(double wall, const std::function<void(const scenario::RunSummary&)>& on_finish);
  double WaitTimeout(Clock::time_point frame_start, Clock::time_point start) const;

  void Start(const std::string& out_dir) {
    experiment.reset();  // its unfinished output files go with it
    experiment = std::make_unique<scenario::Experiment>(scenario, out_dir);
    state.Start(*experiment);
    teleop.Reset();
    pacer = TickPacer(experiment->dt());
    finished = false;
    steps_left = 0;
    if (!renderer) renderer = MakeRenderer(*experiment);
  }

  std::unique_ptr<sim::Renderer> MakeRenderer(const scenario::Experiment& e) const {
    sim::RendererConfig config = options.look;
    config.width = options.width;
    config.height = options.height;
    return std::make_unique<sim::Renderer>(e.world().model(), config);
  }

  // F5: the file again. Everything new is built before anything old is dropped, so that a
  // file with an error (or a model MuJoCo refuses) leaves the old run as it was.
  void Reload() {
    if (!options.reload) return;
    try {
      scenario::Scenario fresh = options.reload();
      sim::CheckCameraName(options.camera, scenario::MakeWorld(fresh).model());
      auto fresh_experiment = std::make_unique<scenario::Experiment>(fresh, "");
      auto fresh_renderer = MakeRenderer(*fresh_experiment);
      scenario = std::move(fresh);
      experiment = std::move(fresh_experiment);
      renderer = std::move(fresh_renderer);
      state.Start(*experiment);
      teleop.Reset();
      pacer = TickPacer(experiment->dt());
      finished = false;
      steps_left = 0;
      saving = false;
      message = "reloaded (this run is not saved)";
    } catch (const std::exception& e) {
      std::string what = e.what();
      std::fprintf(stderr, "view: reload failed, the old run goes on: %s\n", what.c_str());
      if (const auto nl = what.find('\n'); nl != std::string::npos) what.erase(nl);
      if (what.size() > 110) what = what.substr(0, 107) + "...";
      message = "reload failed: " + what;
    }
  }

  double t() const { return experiment->tick() * experiment->dt(); }

  bool EventDue() const {
    if (next_event >= options.script.size() || Clock::now() < wait_until) return false;
    const ScriptEvent& e = options.script[next_event];
    // The events at the time of the last one fired follow it in order, also when a reset or
    // reload has taken the run's time back.
    if (next_event > 0 && e.t_s <= options.script[next_event - 1].t_s) return true;
    return e.t_s == kAtEnd ? experiment->done() : t() >= e.t_s - 1e-9;
  }

  // One control tick; the end of the run commits its outputs.
  void Tick(const std::function<void(const scenario::RunSummary&)>& on_finish) {
    if (experiment->done()) return;
    if (teleop.active()) {
      teleop.Tick(*experiment, &state);
    } else {
      experiment->Tick(&state);
    }
    if (experiment->done() && !finished) {
      finished = true;
      const scenario::RunSummary summary = experiment->Finish();
      if (saving && on_finish) on_finish(summary);
      saving = false;
    }
  }

  sim::CameraView Camera() {
    const sim::World& world = experiment->world();
    const sim::CameraView preset =
        sim::ResolveCamera(options.camera, world.model(), state.bounds(), world.TrueQ().head<3>(),
                           static_cast<double>(options.width) / options.height);
    return mouse.Adjust(preset);
  }

  // The first drag of the target takes the run over from its trajectory (teleop.h).
  void BeginTeleop() {
    if (teleop.active()) return;
    teleop.Begin(*experiment);
    saving = false;
    message = "teleoperated (this run is not saved)";
  }

  // Shift / ctrl + left drag: the target moves in the plane of view / turns.
  void DragTarget(const MouseDrag& drag) {
    BeginTeleop();
    sim::CameraView camera = Camera();
    if (camera.kind != sim::CameraView::Kind::kFree) camera = sim::CameraView();
    const double fovy = experiment->world().model()->vis.global.fovy;
    teleop.Nudge(ViewPlaneMove(camera, fovy, options.height, camera.distance, drag.move_dx,
                               drag.move_dy),
                 ViewPlaneTurn(camera, drag.turn_dx, drag.turn_dy));
  }

  // `shown`: also read back what the window shows.
  void Draw(std::vector<std::uint8_t>* shown = nullptr) {
    const double cpu_start = ThreadCpuSeconds();
    sim::SceneOverlay overlay;
    const sim::World& world = experiment->world();
    state.FillOverlay(world.TrueEePose().p, world.TrueQ().head<3>(), layers, &overlay);
    if (teleop.active()) overlay.target = teleop.target().p;
    if (plots) state.plots().AddTo(options.width, options.height, &overlay);
    PanelStatus status;
    status.name = scenario.name;
    status.t_s = t();
    status.duration_s = scenario.duration_s;
    status.speed = speed.label();
    status.paused = paused || steps_left > 0;
    status.done = experiment->done();
    status.active_faults = experiment->active_faults();
    status.fault_names = FaultNames(scenario, status.active_faults);
    status.layers = layers;
    status.plots = plots;
    status.message = message;
    status.help = help;
    FillPanel(status, state, &overlay);
    renderer->Render(world.data(), Camera(), overlay);
    frame = renderer->rgb();
    DrawTimeBar(t() / scenario.duration_s, options.width, options.height, frame.data());
    window.Present(frame.data(), shown);
    if (recorder) recorder->Show(frame.data());
    ++frames;
    draw_cpu_s += ThreadCpuSeconds() - cpu_start;
  }

  void Screenshot(const std::string& path) {
    Draw(&pixels);
    int w = 0, h = 0;
    window.Size(&w, &h);
    WritePng(path, w, h, pixels.data());
    std::printf("view: screenshot %s (%dx%d, t=%.3f)\n", path.c_str(), w, h, t());
    std::fflush(stdout);
  }

  void Report() {
    int w = 0, h = 0;
    window.Size(&w, &h);
    const double wall = Since(started);
    const Eigen::Vector3d ee = experiment->world().TrueEePose().p;
    const double target_err_mm = teleop.active() ? 1e3 * (ee - teleop.target().p).norm() : -1.0;
    std::printf("view: t=%.3f tick=%ld window=%dx%d %s frames=%ld wall=%.2f fps=%.1f "
                "draw_cpu_ms=%.1f duration=%g ee=%.4f,%.4f,%.4f target_err_mm=%.2f "
                "message=\"%s\"\n",
                t(), experiment->tick(), w, h, paused ? "paused" : "running", frames, wall,
                wall > 0 ? frames / wall : 0.0, frames > 0 ? 1e3 * draw_cpu_s / frames : 0.0,
                scenario.duration_s, ee.x(), ee.y(), ee.z(), target_err_mm, message.c_str());
    std::fflush(stdout);
  }

  void Fire(const ScriptEvent& e) {
    using Action = ScriptEvent::Action;
    switch (e.action) {
      case Action::kPause: paused = true; break;
      case Action::kResume: paused = false; pacer.Reset(); break;
      case Action::kStep: paused = true; steps_left += e.count; break;
      case Action::kSpeed: speed = Speed::Parse(e.text); break;
      case Action::kScreenshot: Screenshot(e.text); break;
      case Action::kReport: Report(); break;
      case Action::kReload: Reload(); break;
      case Action::kWait:
        wait_until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(e.seconds));
        break;
      case Action::kQuit: quit = true; break;
      case Action::kDrag:
        BeginTeleop();
        teleop.DragTo(Eigen::Vector3d(e.point[0], e.point[1], e.point[2]), e.seconds, t());
        break;
      case Action::kSeek: break;  // a replay's
      case Action::kOverlay:
        if (e.text == "plots") {
          plots = !plots;
        } else {
          layers.Toggle(LayerNamed(e.text));
        }
        break;
    }
  }
};

Viewer::Viewer(const scenario::Scenario& scenario, ViewOptions options)
    : scenario_(scenario), options_(std::move(options)) {
  window_ = std::make_unique<Window>(options_.width, options_.height,
                                     "mmsim view: " + scenario_.name);
}

Viewer::~Viewer() = default;

// One key of the window, acted on.
void Viewer::Loop::OnKey(Key key) {
  switch (key) {
    case Key::kPause: paused = !paused; pacer.Reset(); break;
    case Key::kStep: paused = true; ++steps_left; break;
    case Key::kReset:
      Start("");  // a restarted run writes nothing (the first run's folder stays)
      saving = false;
      message = "restarted (this run is not saved)";
      break;
    case Key::kReload: Reload(); break;
    case Key::kScreenshot: {
      char path[96];
      std::snprintf(path, sizeof path, "%s-t%.3f.png", scenario.name.c_str(), t());
      Screenshot(path);
      break;
    }
    default: HandleViewKey(key, {&speed, &mouse, &layers, &help, &plots, &quit}); break;
  }
}

// The ticks of one frame: the steps asked for, or what the speed owes for `wall` seconds since
// the last frame; a script event that falls due stops the batch at its tick. Returns the count.
long Viewer::Loop::TickFrame(double wall,
                             const std::function<void(const scenario::RunSummary&)>& on_finish) {
  long ticked = 0;
  if (steps_left > 0) {
    for (; steps_left > 0 && !experiment->done(); --steps_left, ++ticked) {
      Tick(on_finish);
    }
    steps_left = 0;
  } else if (!paused && !experiment->done()) {
    if (speed.max()) {
      const auto batch_start = Clock::now();
      while (!experiment->done() && !EventDue() &&
             Since(batch_start) < kFramePeriodS) {
        Tick(on_finish);
        ++ticked;
      }
    } else {
      for (long n = pacer.Due(wall, speed);
           n > 0 && !experiment->done() && !EventDue(); --n) {
        Tick(on_finish);
        ++ticked;
      }
    }
  }
  return ticked;
}

// How long to wait for input after a frame drawn at frame_start: until the next frame is due
// while running, else until an event, a script's wait ending or --exit-after.
double Viewer::Loop::WaitTimeout(Clock::time_point frame_start, Clock::time_point start) const {
  const bool running = !paused && !experiment->done();
  double timeout = running ? std::max(0.0, kFramePeriodS - Since(frame_start)) : kIdleWaitS;
  if (EventDue()) timeout = 0.0;
  if (next_event < options.script.size() && !running) {
    const double wait_left = std::chrono::duration<double>(wait_until - Clock::now()).count();
    if (wait_left > 0.0) timeout = std::min(timeout, wait_left);
  }
  if (options.exit_after_s > 0.0) {
    timeout = std::min(timeout, std::max(0.0, options.exit_after_s - Since(start)));
  }
  return std::max(0.0, timeout);
}

long Viewer::Run(const std::string& out_dir,
                 const std::function<void(const scenario::RunSummary&)>& on_finish,
                 const std::atomic<bool>* stop) {
  Loop loop(scenario_, options_, *window_);
  loop.Start(out_dir);
  if (!options_.record.empty()) {
    loop.recorder = std::make_unique<Recorder>(options_.record, options_.width, options_.height);
  }
  const auto start = Clock::now();
  auto last = Clock::now();
  bool dirty = true;
  while (!loop.quit) {
    // Input: the window's keys and mouse, then the script's events that are due.
    for (const Key key : window_->TakeKeys()) {
      loop.OnKey(key);
      dirty = true;
    }
    const MouseDrag drag = window_->TakeMouse();
    if (drag.camera()) loop.mouse.Apply(drag, options_.height);
    if (drag.target()) loop.DragTarget(drag);
    if (drag.any()) dirty = true;
    while (!loop.quit && loop.steps_left == 0 && loop.EventDue()) {
      loop.Fire(options_.script[loop.next_event++]);
      dirty = true;
    }
    if (window_->should_close() || (stop != nullptr && stop->load(std::memory_order_relaxed)) ||
        (options_.exit_after_s > 0.0 && Since(start) >= options_.exit_after_s)) {
      loop.quit = true;
    }
    if (loop.quit) break;

    const double wall = Since(last);
    last = Clock::now();
    const long ticked = loop.TickFrame(wall, on_finish);
    // Drawing: when something changed, at most at the frame rate.
    const auto frame_start = Clock::now();
    if (ticked > 0 || dirty) {
      loop.Draw();
      dirty = false;
    }
    window_->Poll(loop.WaitTimeout(frame_start, start));
  }
  if (loop.recorder) {
    loop.recorder->Close();
    std::printf("view: recorded %s (%ld frames at %g fps)\n", options_.record.c_str(),
                loop.recorder->frames(), Recorder::kFps);
    std::fflush(stdout);
  }
  return loop.experiment->tick();
}

}  // namespace mm::view
