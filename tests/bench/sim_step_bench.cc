// Cost of one control period of the robot alone: Step() (4 physics steps of 2 ms, 2 of 4 ms as
// in the free-motion scenarios of Tables I and II, or 8 of 1 ms) + Measure(), with noise on and
// a moving command so the servo and the base rotation work.
// Counter sim_x_realtime = simulated seconds per wall-clock second (target >= 100 on one core).
#include <benchmark/benchmark.h>

#include <cmath>

#include "mm/sim/world.h"

namespace mm::sim {
namespace {

void BM_ControlPeriod(benchmark::State& state) {
  WorldConfig config;
  config.timestep_s = state.range(0) * 1e-3;
  World world(config);
  control::Vector9d q0;
  q0 << 0.0, 0.0, 0.0, 0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  world.Reset(q0);
  long n = 0;
  for (auto _ : state) {
    // A slow sweep: base forward and turning, two arm joints oscillating, within the limits.
    const double t = world.time();
    control::Vector9d u = control::Vector9d::Zero();
    u[0] = 0.3;
    u[2] = 0.1;
    u[3] = 0.2 * std::sin(t);
    u[4] = 0.1 * std::cos(t);
    const Measurement& y = world.Measure();
    benchmark::DoNotOptimize(y.w_ee.data());
    world.SetCommand(u);
    world.Step();
    if (++n == 12500) {  // 100 s of simulated time: start again, far from any drift
      world.Reset(q0);
      n = 0;
    }
  }
  // The reference figure (tests/bench/README.md), from a 2-vCPU Xeon (Debian 12, g++ 12), before
  // this project sped the simulation up.
  if (state.range(0) == 2) state.SetLabel("reference: 37.7 us (4 x 2 ms), target 2x");
  state.counters["sim_x_realtime"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * config.control_period_s,
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ControlPeriod)->Arg(4)->Arg(2)->Arg(1)->ArgName("timestep_ms")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mm::sim
