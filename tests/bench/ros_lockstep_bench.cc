// The ROS bridge's lock-step throughput over loopback: `mmsim ros sim`'s node (RunSimNode, in
// this process) against `mmsim ros controller` (the C++ controller node, a child process), on
// a rosmaster of the benchmark's own (a free port of 127.0.0.1, ROS_HOME and logs in a
// temporary folder, killed by its pid at exit, as tests/ros do).
//
// Each iteration is one whole run; its time is the sim's tick loop (after the controller has
// connected). Counters: ticks per wall second, the real-time factor (target >= 10 for Table I
// with the C++ node), the per-tick round trip (the sim publishes tick k -> its answer is in),
// each node's CPU time per tick (the figure a loaded machine does not move), and with --bag
// the bag's size per simulated second. Built only with ROS (MMSIM_BUILD_ROS).
#include <benchmark/benchmark.h>
#include <ros/ros.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/mmsim_process.h"
#include "mm/scenario/scenario.h"
#include "ros/ros_master.h"
#include "ros/sim_node.h"

namespace {

namespace fs = std::filesystem;
using mm::test::ChildProcess;

// The master and the ROS environment, for the whole program; the destructor kills the master.
struct Ros {
  Ros() {
    dir = fs::temp_directory_path() / ("mm_ros_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir / "home");
    fs::create_directories(dir / "log");
    const int port = mm::test::FreePort();
    env = {"ROS_MASTER_URI=http://127.0.0.1:" + std::to_string(port), "ROS_IP=127.0.0.1",
           "ROS_HOME=" + (dir / "home").string(), "ROS_LOG_DIR=" + (dir / "log").string()};
    for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
    master = std::make_unique<ChildProcess>(
        std::vector<std::string>{"/usr/bin/rosmaster", "--core", "-p", std::to_string(port)}, dir,
        std::vector<std::string>{}, dir / "master.out", dir / "master.err");
    up = master->started() &&
         mm::test::WaitFor([&] { return mm::test::Accepts(port) || master->Exited(); }, 30.0) &&
         !master->Exited();
    if (!up) {
      std::fprintf(stderr, "rosmaster did not start:\n%s%s\n", master->Out().c_str(),
                   master->Err().c_str());
      return;
    }
    int argc = 0;
    ::ros::init(argc, nullptr, "mmsim_lockstep_bench", ::ros::init_options::NoSigintHandler);
  }
  ~Ros() {
    if (up) ::ros::shutdown();
    master.reset();  // SIGKILL by pid, reaped
    fs::remove_all(dir);
  }
  fs::path dir;
  std::vector<std::string> env;  // putenv keeps pointers into these
  std::unique_ptr<ChildProcess> master;
  bool up = false;
};

// CPU seconds (user + system) of this process, or of its reaped children.
double CpuSeconds(int who) {
  rusage u{};
  ::getrusage(who, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
         1e-6 * u.ru_stime.tv_usec;
}

Ros& TheRos() {
  static Ros ros;
  return ros;
}

void LockStep(benchmark::State& state, const char* rel, bool bag) {
  Ros& ros = TheRos();
  if (!ros.up) {
    state.SkipWithError("rosmaster did not start (see stderr)");
    return;
  }
  const std::string file = std::string(MMSIM_SOURCE_DIR) + "/scenarios/" + rel;
  const mm::scenario::Scenario scenario = mm::scenario::LoadScenarioFile(file);
  const std::string mmsim = std::string(MMSIM_BINARY_DIR) + "/mmsim";
  double ticks = 0.0, wall = 0.0, trip_sum = 0.0, trip_max = 0.0, bag_bytes = 0.0;
  double sim_cpu = 0.0, controller_cpu = 0.0;
  for (auto _ : state) {
    const double self0 = CpuSeconds(RUSAGE_SELF), children0 = CpuSeconds(RUSAGE_CHILDREN);
    mm::ros::SimNodeOptions options;
    if (bag) options.bag_path = (ros.dir / "run.bag").string();
    ChildProcess controller({mmsim, "ros", "controller", file}, ros.dir, ros.env,
                            ros.dir / "controller.out", ros.dir / "controller.err");
    const mm::ros::SimNodeResult r =
        mm::ros::RunSimNode(scenario, (ros.dir / "out").string(), options, nullptr);
    if (!controller.Wait(60.0) || controller.code() != 0) {
      state.SkipWithError(("the controller node failed: " + controller.Err()).c_str());
      return;
    }
    // Whole runs, start-up and connection included: the machine's load does not change them.
    sim_cpu += CpuSeconds(RUSAGE_SELF) - self0;
    controller_cpu += CpuSeconds(RUSAGE_CHILDREN) - children0;
    state.SetIterationTime(r.summary.wall_time_s);
    const double n = scenario.duration_s / 0.008;
    ticks += n;
    wall += r.summary.wall_time_s;
    trip_sum += r.round_trip_mean_s * n;
    trip_max = std::max(trip_max, r.round_trip_max_s);
    if (bag) bag_bytes += static_cast<double>(fs::file_size(options.bag_path));
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["ticks_per_s"] = ticks / wall;
  state.counters["x_real_time"] = ticks * 0.008 / wall;
  state.counters["round_trip_mean_ms"] = 1e3 * trip_sum / ticks;
  state.counters["round_trip_max_ms"] = 1e3 * trip_max;
  state.counters["sim_cpu_us_per_tick"] = 1e6 * sim_cpu / ticks;
  state.counters["controller_cpu_us_per_tick"] = 1e6 * controller_cpu / ticks;
  if (bag) state.counters["bag_kB_per_sim_s"] = bag_bytes / runs / scenario.duration_s / 1e3;
}

// Table I's figure 8, full pose: 30 s, 3750 ticks.
void BM_LockStepTable1Figure8(benchmark::State& state) {
  LockStep(state, "paper/table1/figure8_pose.yaml", false);
}
void BM_LockStepTable1Figure8Bag(benchmark::State& state) {
  LockStep(state, "paper/table1/figure8_pose.yaml", true);
}
// Fig. 8's wide-gates slalom: the scan (1081 beams) every tick and the controller's obstacles.
void BM_LockStepWideGatesSlalom(benchmark::State& state) {
  LockStep(state, "paper/fig8_slalom_wide_gates.yaml", false);
}

BENCHMARK(BM_LockStepTable1Figure8)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_LockStepTable1Figure8Bag)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_LockStepWideGatesSlalom)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace
