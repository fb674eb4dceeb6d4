// What a study trial pays to build its World: compiling the MJCF (a scene no earlier World
// used) against copying the compiled model a previous trial left in the process's cache
// (src/sim/model_cache.h), e.g. trials that vary gains, noise or the foam's stiffness.
#include <benchmark/benchmark.h>

#include <string>

#include "mm/sim/world.h"

namespace mm::sim {
namespace {

// A post at a new place each iteration: a new MJCF text, so every World compiles.
void BM_WorldBuildCompiling(benchmark::State& state) {
  long i = 0;
  for (auto _ : state) {
    WorldConfig config;
    config.scene_xml = "<geom name='post' type='cylinder' size='0.1 0.5' pos='" +
                       std::to_string(2.0 + 1e-6 * static_cast<double>(++i)) + " 1 0.5'/>";
    World world(config);
    benchmark::DoNotOptimize(&world);
  }
}
BENCHMARK(BM_WorldBuildCompiling)->Unit(benchmark::kMillisecond);

// The same scene each time: a copy of the cached model.
void BM_WorldBuildCached(benchmark::State& state) {
  WorldConfig config;
  config.scene_xml = "<geom name='post' type='cylinder' size='0.1 0.5' pos='2 1 0.5'/>";
  { World warm(config); }
  for (auto _ : state) {
    World world(config);
    benchmark::DoNotOptimize(&world);
  }
}
BENCHMARK(BM_WorldBuildCached)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mm::sim
