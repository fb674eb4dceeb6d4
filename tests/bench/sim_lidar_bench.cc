// Cost of one full UST-10LX scan (1081 mj_ray calls) in the robot's world with four slalom
// posts, noise on; and of turning that scan into obstacles (both extraction methods).
// Counters: rays_per_s (beams cast per wall-clock second), scans_per_s. At 40 Hz a real-time
// run needs 43 240 rays/s; the 125 Hz loop's budget is what remains of 8 ms per tick.
#include <benchmark/benchmark.h>

#include <string>

#include "mm/control/obstacle_extraction.h"
#include "mm/sim/lidar.h"
#include "mm/sim/world.h"

namespace mm::sim {
namespace {

// Four posts of radius 0.1 m ahead of the robot, as in a slalom, and the robot at its
// standard home facing them.
WorldConfig SlalomWorld() {
  WorldConfig config;
  for (const char* xy : {"1.5 0.3", "2.5 -0.3", "3.5 0.3", "4.5 -0.3"}) {
    config.scene_xml += std::string("<geom type='cylinder' pos='") + xy + " 0.5' size='0.1 0.5'/>";
  }
  return config;
}

control::Vector9d StandardHome() {
  control::Vector9d q;
  q << 0.0, 0.0, 0.0, 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  return q;
}

void BM_FullScan(benchmark::State& state) {
  World world(SlalomWorld());
  world.Reset(StandardHome());
  Lidar lidar(world.model(), world.lidar_site_id());
  double t = 0.0;
  for (auto _ : state) {
    const LidarScan& s = lidar.Update(world.model(), world.data(), t);  // one due every call
    benchmark::DoNotOptimize(s.ranges.data());
    t += lidar.period();
  }
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * lidar.num_beams(), benchmark::Counter::kIsRate);
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FullScan)->Unit(benchmark::kMicrosecond);

void BM_Extract(benchmark::State& state) {
  World world(SlalomWorld());
  world.Reset(StandardHome());
  Lidar lidar(world.model(), world.lidar_site_id());
  const LidarScan& s = lidar.Update(world.model(), world.data(), 0.0);
  control::ObstacleExtractionConfig config;
  config.method = state.range(0) == 0 ? control::ExtractionMethod::kClusters
                                      : control::ExtractionMethod::kBuckets;
  const control::ObstacleExtractor extractor(config);
  control::CircleObstacle out[32];
  int n = 0;
  for (auto _ : state) {
    n = extractor.Extract(ToScanView(s), out, 32);
    benchmark::DoNotOptimize(out);
  }
  state.counters["obstacles"] = n;
}
BENCHMARK(BM_Extract)->Arg(0)->Arg(1)->ArgName("buckets")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mm::sim
