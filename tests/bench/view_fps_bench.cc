// Frames per second of `mmsim view` in its window, and whether the simulation keeps real time
// while it draws: the slalom (Fig. 8 with lidar) at real time at 960x540 and 1280x720, at
// standard quality with the overlays on at the start or with every overlay and the plots on,
// and at high quality (shadows, 4x anti-aliasing). The
// window is on an Xvfb server the benchmark starts on a free display and stops by its pid
// (tests/view/xvfb_server.h); the renderer rasterises on the window's thread (LP_NUM_THREADS=0),
// so a frame costs one core.
//
//   build/view_fps_bench                          # 8 simulated seconds a run
//   MMSIM_VIEW_BENCH_SECONDS=20 build/view_fps_bench --benchmark_repetitions=3
//   MMSIM_VIEW_BENCH_MMSIM=/other/build/mmsim build/view_fps_bench   # another build's viewer
//
// One benchmark iteration is one whole `mmsim view` process. Its figures come from the
// script's two `report` lines (the first frame and the end of the run), so start-up is not
// counted. Counters:
//   frames_per_s      frames drawn per wall second (on a busy machine, lower than one core gives)
//   core_frames_per_s 1000 / draw_cpu_ms: the frames per second one free core gives
//   draw_cpu_ms       the window thread's CPU time per frame (render, time bar, present)
//   sim_s_per_wall_s  simulated seconds per wall second: 1 keeps real time
// The target: core_frames_per_s >= 25 at 960x540 with every overlay on, sim_s_per_wall_s 1.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/mmsim_process.h"
#include "view/xvfb_server.h"

namespace {

namespace fs = std::filesystem;

// One server for the whole program; a function static, so it stops (by pid) at exit.
::mm::test::XvfbServer& Server() {
  static ::mm::test::XvfbServer server;
  return server;
}

struct Report {
  double t = 0, wall = 0, draw_cpu_ms = 0;
  long frames = 0;
};

// The script's "view: t=... frames=N wall=W ... draw_cpu_ms=C" lines, in order.
std::vector<Report> Reports(const std::string& out) {
  std::vector<Report> reports;
  const std::regex re(
      "view: t=([0-9.]+) .* frames=([0-9]+) wall=([0-9.]+) fps=[0-9.]+ draw_cpu_ms=([0-9.]+)");
  for (std::sregex_iterator it(out.begin(), out.end(), re), end; it != end; ++it) {
    Report r;
    r.t = std::stod((*it)[1]);
    r.frames = std::stol((*it)[2]);
    r.wall = std::stod((*it)[3]);
    r.draw_cpu_ms = std::stod((*it)[4]);
    reports.push_back(r);
  }
  return reports;
}

std::string Mmsim() {
  const char* s = std::getenv("MMSIM_VIEW_BENCH_MMSIM");
  return s != nullptr && *s != '\0' ? s : MMSIM_BINARY_DIR "/mmsim";
}

double SimulatedSeconds() {
  const char* s = std::getenv("MMSIM_VIEW_BENCH_SECONDS");
  return s != nullptr ? std::atof(s) : 8.0;
}

// Arguments: the window's height (16:9), 1 for every overlay and the plots on, the quality
// (1 standard, 2 high: sim::RenderQuality).
void BM_ViewWindow(benchmark::State& state) {
  if (!Server().running()) {
    state.SkipWithError(Server().error().c_str());
    return;
  }
  const int height = static_cast<int>(state.range(0));
  const std::string size = std::to_string(height * 16 / 9) + "x" + std::to_string(height);
  const fs::path dir = ::mm::test::CleanTempPath("mm_view_bench_", size);
  fs::create_directories(dir);
  std::string script = "0 report\n";
  if (state.range(1) == 1) {
    for (const char* layer : {"footprint", "dampers", "manipulability", "plots"}) {
      script += std::string("0 overlay ") + layer + "\n";
    }
  }
  script += "end report\nend quit\n";
  std::ofstream(dir / "script.txt") << script;
  const std::vector<std::string> argv = {
      Mmsim(), "view", MMSIM_SOURCE_DIR "/scenarios/paper/fig8_slalom.yaml",
      "--set", "duration_s=" + std::to_string(SimulatedSeconds()), "--size", size,
      "--quality", state.range(2) == 2 ? "high" : "standard", "--script", (dir / "script.txt").string(), "--exit-after", "600"};
  std::vector<std::string> env = Server().env();
  env.push_back("LP_NUM_THREADS=0");
  Report first, last;
  for (auto _ : state) {
    ::mm::test::ChildProcess child(argv, dir, env, dir / "out.txt", dir / "err.txt");
    if (!child.Wait(900.0) || child.code() != 0) {
      state.SkipWithError(("mmsim view failed: " + child.Err()).c_str());
      break;
    }
    const std::vector<Report> reports = Reports(child.Out());
    if (reports.size() != 2) {
      state.SkipWithError(("expected two reports, got: " + child.Out()).c_str());
      break;
    }
    first = reports[0];
    last = reports[1];
    state.SetIterationTime(last.wall - first.wall);
  }
  fs::remove_all(dir);
  const double wall = last.wall - first.wall;
  if (wall <= 0) return;
  state.counters["frames_per_s"] = static_cast<double>(last.frames - first.frames) / wall;
  state.counters["draw_cpu_ms"] = last.draw_cpu_ms;
  state.counters["core_frames_per_s"] = last.draw_cpu_ms > 0 ? 1e3 / last.draw_cpu_ms : 0.0;
  state.counters["sim_s_per_wall_s"] = (last.t - first.t) / wall;
  state.SetLabel(size + (state.range(2) == 2 ? " high" : " standard") +
                 (state.range(1) == 1 ? ", every overlay and the plots" : ", overlays at start"));
}
BENCHMARK(BM_ViewWindow)
    ->ArgNames({"height", "all_overlays", "quality"})
    ->ArgsProduct({{540, 720}, {0, 1}, {1}})
    ->Args({540, 0, 2})
    ->Args({720, 0, 2})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace
