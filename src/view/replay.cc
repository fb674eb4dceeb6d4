#include "view/replay.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mm/scenario/experiment/experiment.h"
#include "mm/scenario/output/state_record.h"
#include "view/layers.h"
#include "view/mouse_camera.h"
#include "view/panel.h"
#include "view/png.h"
#include "view/recorder.h"
#include "view/tick_state.h"
#include "view/time_bar.h"
#include "view/view_keys.h"
#include "view/window.h"

namespace mm::view {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
constexpr double kFramePeriodS = 1.0 / 60.0;
constexpr double kIdleWaitS = 0.25;
constexpr double kSeekStepS = 1.0;  // '[' and ']'

}  // namespace

struct Replay::Loop {
  ViewOptions options;
  scenario::Scenario scenario;
  std::vector<scenario::StateTick> ticks;
  std::unique_ptr<scenario::Experiment> start;  // the run's start: model, path, camera box
  mjData* data = nullptr;
  std::unique_ptr<Window> window;
  std::unique_ptr<sim::Renderer> renderer;
  std::unique_ptr<Recorder> recorder;
  TickState state;
  MouseCamera mouse;
  LayerSet layers;
  Speed speed;
  bool paused = false, help = false, plots = false, quit = false;
  long shown = 0;        // ticks shown: the state after tick shown - 1 (0: the start)
  double t_play = 0.0;   // s, the replay's clock while playing
  std::size_t next_event = 0;
  Clock::time_point wait_until = Clock::now();
  std::vector<std::uint8_t> frame, pixels;

  Loop(const std::string& run_dir, ViewOptions o) : options(std::move(o)) {
    const std::filesystem::path dir(run_dir);
    scenario = scenario::LoadScenarioFile((dir / "scenario.yaml").string());
    ticks = scenario::ReadStateRecord((dir / "states.bin").string());
    start = std::make_unique<scenario::Experiment>(scenario, "");
    const mjModel* m = start->world().model();
    for (const scenario::StateTick& s : ticks) {
      if (static_cast<int>(s.qpos.size()) != m->nq || static_cast<int>(s.mocap_pos.size()) != 3 * m->nmocap) {
        throw std::runtime_error((dir / "states.bin").string() +
                                 ": its sizes do not match scenario.yaml's model");
      }
    }
    sim::CheckCameraName(options.camera, m);
    data = mj_makeData(m);
    speed = options.speed;
    paused = options.start_paused;
    state.Start(*start);
    shown = -1;  // Seek(0) below starts from scratch
    window = std::make_unique<Window>(options.width, options.height,
                                      "mmsim view --replay: " + scenario.name);
    sim::RendererConfig config = options.look;
    config.width = options.width;
    config.height = options.height;
    renderer = std::make_unique<sim::Renderer>(m, config);
    if (!options.record.empty()) {
      recorder = std::make_unique<Recorder>(options.record, options.width, options.height);
    }
    Seek(0);
  }
  ~Loop() {
    if (data != nullptr) mj_deleteData(data);
  }

  double dt() const { return start->dt(); }
  long last() const { return static_cast<long>(ticks.size()); }
  double t() const { return shown * dt(); }

  // The state after tick n - 1 (n = 0: the start) into `data` and the overlays' state: the
  // trails from the start, the plots' window of ticks before it.
  void Seek(long n) {
    n = std::clamp(n, 0L, last());
    const double m_ref = ticks.empty() ? 0.0 : ticks.front().output.manipulability;
    if (shown >= 0 && n > shown && n - shown <= Plots::kCapacity) {  // playing on: only the ticks passed
      for (long k = shown; k < n; ++k) Pass(k, m_ref);
    } else {
      state.Start(*start);
      for (long k = 0; k < n; ++k) {
        const scenario::StateTick& s = ticks[static_cast<std::size_t>(k)];
        if (k >= n - Plots::kCapacity) {
          Pass(k, m_ref);
        } else {
          state.AddTrailPoint(s.ee, s.base);
        }
      }
    }
    shown = n;
    t_play = t();
    SetData();
  }

  void Pass(long k, double m_ref) {
    const scenario::StateTick& s = ticks[static_cast<std::size_t>(k)];
    state.Restore(s, m_ref);
    state.AddTrailPoint(s.ee, s.base);
  }

  void SetData() {
    const mjModel* m = start->world().model();
    mj_copyData(data, m, start->world().data());
    if (shown == 0) return;
    const scenario::StateTick& s = ticks[static_cast<std::size_t>(shown - 1)];
    std::copy(s.qpos.begin(), s.qpos.end(), data->qpos);
    std::copy(s.mocap_pos.begin(), s.mocap_pos.end(), data->mocap_pos);
    std::copy(s.mocap_quat.begin(), s.mocap_quat.end(), data->mocap_quat);
    data->time = shown * dt();
    mj_kinematics(m, data);  // as World::Step leaves a live run's state
    mj_comPos(m, data);
    mj_camlight(m, data);
  }

  Eigen::Vector3d Ee() const {
    return shown > 0 ? ticks[static_cast<std::size_t>(shown - 1)].ee : start->world().TrueEePose().p;
  }
  Eigen::Vector3d Base() const {
    return shown > 0 ? ticks[static_cast<std::size_t>(shown - 1)].base
                     : Eigen::Vector3d(start->world().TrueQ().head<3>());
  }

  void Draw(std::vector<std::uint8_t>* read_back = nullptr) {
    sim::SceneOverlay overlay;
    state.FillOverlay(Ee(), Base(), layers, &overlay);
    if (plots) state.plots().AddTo(options.width, options.height, &overlay);
    PanelStatus status;
    status.name = scenario.name;
    status.t_s = t();
    status.duration_s = scenario.duration_s;
    status.speed = speed.label();
    status.paused = paused;
    status.done = shown >= last();
    status.active_faults = shown > 0 ? ticks[static_cast<std::size_t>(shown - 1)].active_faults : 0;
    status.help = help;
    status.layers = layers;
    status.plots = plots;
    FillPanel(status, state, &overlay);
    const sim::CameraView preset = sim::ResolveCamera(
        options.camera, start->world().model(), state.bounds(), Base(),
        static_cast<double>(options.width) / options.height);
    renderer->Render(data, mouse.Adjust(preset), overlay);
    frame = renderer->rgb();
    DrawTimeBar(t() / scenario.duration_s, options.width, options.height, frame.data());
    window->Present(frame.data(), read_back);
    if (recorder) recorder->Show(frame.data());
  }

  void Screenshot(const std::string& path) {
    Draw(&pixels);
    WritePng(path, options.width, options.height, pixels.data());
    std::printf("view: screenshot %s (%dx%d, t=%.3f)\n", path.c_str(), options.width,
                options.height, t());
    std::fflush(stdout);
  }

  void OnKey(Key key);
  void Fire(const ScriptEvent& e);
  bool EventDue() const;
  void Advance(double wall);
};

void Replay::Loop::OnKey(Key key) {
  const long second = std::lround(kSeekStepS / dt());
  switch (key) {
    case Key::kPause: paused = !paused; break;
    case Key::kStep: paused = true; Seek(shown + 1); break;
    case Key::kBack: paused = true; Seek(shown - 1); break;
    case Key::kSeekForward: Seek(shown + second); break;
    case Key::kSeekBack: Seek(shown - second); break;
    case Key::kHome:
    case Key::kReset: Seek(0); break;
    case Key::kScreenshot: {
      char path[96];
      std::snprintf(path, sizeof path, "%s-replay-t%.3f.png", scenario.name.c_str(), t());
      Screenshot(path);
      break;
    }
    case Key::kReload: break;  // nothing to reload: the run is what it was
    default: HandleViewKey(key, {&speed, &mouse, &layers, &help, &plots, &quit}); break;
  }
}

void Replay::Loop::Fire(const ScriptEvent& e) {
  using Action = ScriptEvent::Action;
  switch (e.action) {
    case Action::kPause: paused = true; break;
    case Action::kResume: paused = false; break;
    case Action::kStep: paused = true; Seek(shown + e.count); break;
    case Action::kSeek: Seek(std::lround(e.seconds / dt())); break;
    case Action::kSpeed: speed = Speed::Parse(e.text); break;
    case Action::kScreenshot: Screenshot(e.text); break;
    case Action::kReport:
      std::printf("view: t=%.3f tick=%ld window=%dx%d %s replay\n", t(), shown, options.width,
                  options.height, paused ? "paused" : "running");
      std::fflush(stdout);
      break;
    case Action::kWait:
      wait_until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(e.seconds));
      break;
    case Action::kQuit: quit = true; break;
    case Action::kOverlay:
      if (e.text == "plots") {
        plots = !plots;
      } else {
        layers.Toggle(LayerNamed(e.text));
      }
      break;
    case Action::kReload:
    case Action::kDrag: break;  // a replay shows what was computed: nothing to steer
  }
}

bool Replay::Loop::EventDue() const {
  if (next_event >= options.script.size() || Clock::now() < wait_until) return false;
  const ScriptEvent& e = options.script[next_event];
  if (next_event > 0 && e.t_s <= options.script[next_event - 1].t_s) return true;
  return e.t_s == kAtEnd ? shown >= last() : t() >= e.t_s - 1e-9;
}

// Playing: the clock moves by the wall time at the speed (max: 8x the frame's time), and the
// state shown is the last tick it has passed; a due script event holds it at its time.
void Replay::Loop::Advance(double wall) {
  if (paused || shown >= last()) return;
  const double rate = speed.max() ? 8.0 : speed.factor();
  t_play += std::min(wall, 0.25) * rate;
  long target = std::min(last(), static_cast<long>(std::floor(t_play / dt() + 1e-9)));
  if (next_event < options.script.size() && options.script[next_event].t_s != kAtEnd) {
    target = std::min(target, std::lround(std::ceil(options.script[next_event].t_s / dt() - 1e-9)));
  }
  if (target > shown) {
    const double keep = t_play;
    Seek(target);
    t_play = std::max(keep, t_play);
  }
}

Replay::Replay(const std::string& run_dir, ViewOptions options)
    : loop_(std::make_unique<Loop>(run_dir, std::move(options))) {}

Replay::~Replay() = default;

long Replay::Run(const std::atomic<bool>* stop) {
  Loop& loop = *loop_;
  const auto start = Clock::now();
  auto last = Clock::now();
  bool dirty = true;
  while (!loop.quit) {
    for (const Key key : loop.window->TakeKeys()) {
      loop.OnKey(key);
      dirty = true;
    }
    const MouseDrag drag = loop.window->TakeMouse();
    if (drag.clicked && OnTimeBar(drag.click_y, loop.options.height)) {
      loop.Seek(std::lround(drag.click_x / loop.options.width * loop.last()));
    } else if (drag.camera()) {
      loop.mouse.Apply(drag, loop.options.height);
    }
    if (drag.any() || drag.clicked) dirty = true;
    while (!loop.quit && loop.EventDue()) {
      loop.Fire(loop.options.script[loop.next_event++]);
      dirty = true;
    }
    if (loop.window->should_close() || (stop != nullptr && stop->load()) ||
        (loop.options.exit_after_s > 0.0 && Since(start) >= loop.options.exit_after_s)) {
      loop.quit = true;
    }
    if (loop.quit) break;
    const long before = loop.shown;
    loop.Advance(Since(last));
    last = Clock::now();
    if (dirty || loop.shown != before) {
      loop.Draw();
      dirty = false;
    }
    const bool playing = !loop.paused && loop.shown < loop.last();
    double timeout = playing ? kFramePeriodS : kIdleWaitS;
    if (loop.EventDue()) timeout = 0.0;
    loop.window->Poll(timeout);
  }
  if (loop.recorder) loop.recorder->Close();
  return loop.shown;
}

}  // namespace mm::view
