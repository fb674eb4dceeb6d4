// Frames/s of the off-screen renderer (OSMesa, llvmpipe) at each video quality level
// (`--quality`), in the robot's world with four slalom posts and the overlay of a slalom run
// half-way (the desired path, the EE and base trails, obstacle circles, lidar returns, the
// force arrow, the caption); and of handing those frames to ffmpeg (x264, one thread).
//
// The renders' own threads come from LP_NUM_THREADS (read once per process): run it as
//   LP_NUM_THREADS=0 sim_render_bench     rasterised in the benchmark's thread: as each of the
//                                         two parallel runs of `reproduce --video` on 2 cores
//   LP_NUM_THREADS=2 sim_render_bench     one render on two rasteriser threads (`mmsim run`)
// Counter frames_per_s: frames per wall-clock second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "mm/sim/render_quality.h"
#include "mm/sim/video.h"
#include "mm/sim/world.h"
#ifdef MMSIM_HAVE_RENDERER
#include "mm/sim/renderer.h"
#endif

namespace mm::sim {
namespace {

#ifdef MMSIM_HAVE_RENDERER

WorldConfig SlalomWorld() {
  WorldConfig config;
  for (const char* xy : {"1.5 0.3", "2.5 -0.3", "3.5 0.3", "4.5 -0.3"}) {
    config.scene_xml += std::string("<geom type='cylinder' pos='") + xy + " 0.5' size='0.1 0.5'/>";
  }
  return config;
}

control::Vector9d HalfWay() {
  control::Vector9d q;
  q << 2.0, 0.1, 0.2, 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  return q;
}

// What the video observer draws half-way through a Fig. 8 slalom.
SceneOverlay SlalomOverlay(const World& world) {
  SceneOverlay o;
  const Eigen::Vector3d ee = world.TrueEePose().p;
  for (int i = 0; i <= 750; ++i) {
    o.desired_path.push_back(ee + Eigen::Vector3d(4.0 * i / 750 - 2.0, 0.0, 0.0));
  }
  for (int i = 0; i <= 200; ++i) {
    const double s = i / 200.0;
    o.actual_path.push_back(ee + Eigen::Vector3d(2.0 * (s - 1.0), 0.02 * std::sin(10 * s), 0.0));
    o.base_path.emplace_back(2.0 * s, 0.3 * std::sin(3 * s), 0.012);
  }
  for (const double x : {2.5, 3.5}) o.obstacles.emplace_back(x, x < 3 ? -0.3 : 0.3, 0.45);
  for (int i = 0; i < 270; ++i) {
    const double a = -2.35 + 4.7 * i / 270;
    o.points.emplace_back(2.0 + 2.0 * std::cos(a), 0.1 + 2.0 * std::sin(a), 0.4);
  }
  o.has_target = true;
  o.target = ee;
  o.has_force = true;
  o.force_origin = ee;
  o.force = Eigen::Vector3d(0.0, 25.0, -10.0);
  o.caption = "fig8_slalom\nt\n|f|";
  o.caption_values = "\n8.50 s\n26.9 N";
  return o;
}

CameraView Follow(const World& world) {
  SceneBounds bounds;
  return ResolveCamera("follow", world.model(), bounds, world.TrueQ().head<3>(), 16.0 / 9.0);
}

void BM_RenderFrame(benchmark::State& state) {
  const auto quality = static_cast<RenderQuality>(state.range(0));
  World world(SlalomWorld());
  world.Reset(HalfWay());
  Renderer renderer(world.model(), RendererConfigFor(quality));
  SceneOverlay overlay = SlalomOverlay(world);
  if (state.range(1) == 0) overlay.points.clear();  // no lidar: most scenarios
  const CameraView camera = Follow(world);
  for (auto _ : state) {
    renderer.Render(world.data(), camera, overlay);
    benchmark::DoNotOptimize(renderer.rgb().data());
  }
  // The reference figure (tests/bench/README.md; 2-vCPU Xeon, llvmpipe): 13 frames/s at 640x480,
  // shadows and 4x AA.
  state.SetLabel(RenderQualityName(quality) + " " + std::to_string(renderer.width()) + "x" +
                 std::to_string(renderer.height()) +
                 (quality == RenderQuality::kHigh ? "; reference: 13 frames/s at "
                                                    "640x480 with shadows and 4x AA"
                                                  : ""));
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)
    ->ArgNames({"quality", "lidar"})  // quality 0 draft, 1 standard, 2 high; lidar 1: 270 returns
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->UseRealTime();

// The settings between the levels, to place them: height (16:9), multisampling, shadow map
// texels a side (0: no shadows); the full slalom overlay without lidar returns.
void BM_RenderSettings(benchmark::State& state) {
  RendererConfig config;
  config.height = static_cast<int>(state.range(0));
  config.width = config.height * 16 / 9 / 2 * 2;
  config.samples = static_cast<int>(state.range(1));
  config.shadows = state.range(2) > 0;
  if (config.shadows) config.shadow_size = static_cast<int>(state.range(2));
  World world(SlalomWorld());
  world.Reset(HalfWay());
  Renderer renderer(world.model(), config);
  SceneOverlay overlay = SlalomOverlay(world);
  overlay.points.clear();
  const CameraView camera = Follow(world);
  for (auto _ : state) {
    renderer.Render(world.data(), camera, overlay);
    benchmark::DoNotOptimize(renderer.rgb().data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderSettings)
    ->ArgNames({"height", "samples", "shadow"})
    ->Args({540, 0, 0})
    ->Args({540, 0, 512})
    ->Args({540, 0, 1024})
    ->Args({540, 2, 0})
    ->Args({720, 0, 0})
    ->Args({720, 0, 1024})
    ->Args({720, 2, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();

// x264 at the preset the videos use, one thread, on a rendered frame (a still: x264's cost
// per frame of a moving camera is higher, so this is a lower bound).
void BM_EncodeFrame(benchmark::State& state) {
  if (FindExecutable("ffmpeg").empty()) {
    state.SkipWithError("ffmpeg not on PATH");
    return;
  }
  const auto quality = static_cast<RenderQuality>(state.range(0));
  World world(SlalomWorld());
  world.Reset(HalfWay());
  Renderer renderer(world.model(), RendererConfigFor(quality));
  renderer.Render(world.data(), Follow(world), SlalomOverlay(world));
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("sim_render_bench_" + std::to_string(getpid()) + ".mp4"))
                               .string();
  VideoConfig video;
  video.path = path;
  video.width = renderer.width();
  video.height = renderer.height();
  video.threads = 1;
  {
    VideoWriter writer(video);
    for (auto _ : state) writer.AddFrame(renderer.rgb().data());
    writer.Close();
  }
  std::filesystem::remove(path);
  state.SetLabel(RenderQualityName(quality));
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EncodeFrame)
    ->ArgName("quality")
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();

#endif  // MMSIM_HAVE_RENDERER

}  // namespace
}  // namespace mm::sim
