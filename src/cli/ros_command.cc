// mmsim ros sim | controller: the testbed as a ROS 1 robot and mm::control's controller as a
// ROS 1 node (src/ros/, docs/ros.md). Arguments with ":=" (remappings such as
// cmd_vel:=/ridgeback/cmd_vel, __name:=, _controller/Q:=50) go to ROS.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "common_flags.h"
#include "exit_codes.h"
#include "interrupt.h"
#include "progress.h"
#include "run_dir.h"
#include "wall_clock.h"

#ifdef MMSIM_HAVE_ROS
#include <ros/ros.h>

#include "ros/controller_node.h"
#include "ros/param_overrides.h"
#include "ros/sim_node.h"
#include "ros/topic_types.h"
#endif

namespace mm::cli {
namespace {

struct RosArgs {
  std::string file;
  std::string out_dir = "results";
  std::vector<std::string> overrides;
  double connect_timeout_s = 60.0;
  // mmsim ros sim (src/ros/sim_node.h: SimNodeOptions); registered in every build, so that a
  // command line means the same with and without ROS.
  bool realtime = false;
  std::string bag_path;
  double timeout_s = 1.0, hold_s = 0.25;
  int delay_ticks = 0;  // mmsim ros controller --delay-ticks
  bool free_running = false;
};

#ifdef MMSIM_HAVE_ROS

// The ROS arguments CLI11 left over; anything else is a mistake.
std::map<std::string, std::string> Remappings(const std::vector<std::string>& extras) {
  std::map<std::string, std::string> remaps;
  for (const std::string& arg : extras) {
    const std::size_t at = arg.find(":=");
    if (at == std::string::npos || at == 0) {
      throw UsageError("ros: unexpected argument '" + arg +
                       "' (ROS arguments have the form name:=value)");
    }
    remaps[arg.substr(0, at)] = arg.substr(at + 2);
  }
  return remaps;
}

// ros::init without its SIGINT handler (mmsim's own turns a signal into a clean stop), then a
// master that answers.
void InitRos(const std::vector<std::string>& extras, const std::string& name) {
  ::ros::init(Remappings(extras), name, ::ros::init_options::NoSigintHandler);
  if (!::ros::master::check()) {
    throw std::runtime_error("ros: no ROS master at " + ::ros::master::getURI() +
                             " (start roscore, or set ROS_MASTER_URI)");
  }
}

int Guarded(const std::function<int()>& run) {
  try {
    const int code = run();
    ::ros::shutdown();
    return code;
  } catch (const mm::ros::TopicTypeError& e) {
    ::ros::shutdown();
    throw UsageError(e.what());
  } catch (...) {
    ::ros::shutdown();
    throw;
  }
}

double MetricOf(const scenario::Metrics& metrics, const std::string& name) {
  for (const auto& [key, value] : metrics) {
    if (key == name) return value;
  }
  return std::nan("");
}

// A controller that went away is the one thing a finished run must say aloud (stderr).
void ReportLostController(const scenario::Metrics& m) {
  const double lost = MetricOf(m, "ros_controller_lost_s");
  if (std::isnan(lost)) return;
  std::fprintf(stderr,
               "mmsim ros sim: the controller went away at t = %.3f s; the robot held its last "
               "command, braked from t = %.3f s and was at rest at t = %.3f s (%g missing "
               "ticks)\n",
               lost, MetricOf(m, "ros_brake_start_s"), MetricOf(m, "ros_rest_s"),
               MetricOf(m, "ros_missing_ticks"));
}

int SimCommand(const RosArgs& args, const std::vector<std::string>& extras) {
  const scenario::Scenario s = scenario::LoadScenarioFile(args.file, args.overrides);
  InitRos(extras, "mmsim_sim");
  return Guarded([&] {
    RunDir dir(args.out_dir, s);
    mm::ros::SimNodeOptions options;
    options.realtime = args.realtime;
    options.bag_path = args.bag_path;
    options.timeout_s = args.timeout_s;
    options.hold_s = args.hold_s;
    options.connect_timeout_s = args.connect_timeout_s;
    mm::ros::SimNodeResult result;
    try {
      result = mm::ros::RunSimNode(s, dir.temp_dir(), options, StopFlag());
    } catch (const scenario::RunInterrupted& e) {
      std::fprintf(stderr, "mmsim: interrupted by %s at t = %.3f s in %s; nothing written\n",
                   StopSignalName(), e.t_s(), s.name.c_str());
      return InterruptExitCode();
    }
    dir.Commit();
    const scenario::RunSummary& r = result.summary;
    ReportLostController(r.metrics);
    std::printf("%s: %.1f s simulated in %.2f s wall (%s real time), %ld ticks, status %s\n",
                r.name.c_str(), r.sim_time_s, r.wall_time_s,
                RealTimeFactor(r.sim_time_s, r.wall_time_s).c_str(), r.ticks, r.status.c_str());
    std::printf("  waited %.2f s for the controller; round trip %.3f ms mean, %.3f ms max\n",
                result.connect_s, 1e3 * result.round_trip_mean_s, 1e3 * result.round_trip_max_s);
    for (const auto& [name, value] : r.metrics) {
      if (name.rfind("ros_", 0) == 0) std::printf("  %s %s\n", name.c_str(), FormatValue(value).c_str());
    }
    std::printf("Outputs: %s/\n", dir.final_dir().c_str());
    return kExitOk;
  });
}

int ControllerCommand(const RosArgs& args, const std::vector<std::string>& extras) {
  InitRos(extras, "mmsim_controller");
  return Guarded([&] {
    std::vector<std::string> overrides = args.overrides;
    for (std::string& o : mm::ros::ParamOverrides()) overrides.push_back(std::move(o));
    const scenario::Scenario s = scenario::LoadScenarioFile(args.file, overrides);
    mm::ros::ControllerNodeOptions options;
    options.connect_timeout_s = args.connect_timeout_s;
    options.delay_ticks = args.delay_ticks;
    options.free_running = args.free_running;
    const long ticks = mm::ros::RunControllerNode(s, options, StopFlag());
    std::printf("%s: answered %ld ticks\n", s.name.c_str(), ticks);
    return Interrupted() ? InterruptExitCode() : kExitOk;
  });
}

#else

[[noreturn]] void NoRos() {
  throw UsageError(
      "ros: this mmsim was built without ROS (it needs Debian's ros-core-dev and "
      "librosbag-dev; MMSIM_BUILD_ROS)");
}
int SimCommand(const RosArgs&, const std::vector<std::string>&) { NoRos(); }
int ControllerCommand(const RosArgs&, const std::vector<std::string>&) { NoRos(); }

#endif  // MMSIM_HAVE_ROS

void AddCommon(CLI::App* app, RosArgs* args) {
  app->add_option("FILE", args->file, "Scenario YAML file")->required();
  AddSetOption(app, &args->overrides, "");
  app->add_option("--connect-timeout", args->connect_timeout_s,
                  "Wall seconds to wait for the other node")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->allow_extras();  // name:=value, for ROS
}

}  // namespace

Subcommand RegisterRosCommand(CLI::App& app) {
  auto args = std::make_shared<RosArgs>();
  CLI::App* ros = app.add_subcommand("ros", "The testbed and the controller as ROS 1 nodes");
  ros->require_subcommand(1);
  CLI::App* sim = ros->add_subcommand(
      "sim", "Run FILE as a ROS robot: sensors out, commands in, lock-step by default");
  AddCommon(sim, args.get());
  sim->add_option("--out,-o", args->out_dir, "Output folder; the run goes to OUT/<name>/")
      ->capture_default_str();
  sim->add_flag("--realtime", args->realtime, "Free-running at wall-clock 125 Hz");
  sim->add_option("--bag", args->bag_path, "Record every topic into this rosbag");
  sim->add_option("--timeout", args->timeout_s,
                  "Lock-step: wall seconds a tick waits for its commands")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sim->add_option("--hold", args->hold_s,
                  "Sim seconds a missing command is held before the robot brakes (the "
                  "Ridgeback's cmd_vel_timeout)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  CLI::App* controller = ros->add_subcommand(
      "controller", "mm::control's controller for FILE as a ROS node (parameters ~controller/)");
  AddCommon(controller, args.get());
  controller
      ->add_option("--delay-ticks", args->delay_ticks,
                   "A fault: send each answer only after this many later ticks came in")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  controller->add_flag("--free-running", args->free_running,
                       "Answer every 8 ms of ROS time from the latest messages (the real "
                       "robot; against mmsim ros sim --realtime set /use_sim_time)");
  return {ros, [args, sim, controller] {
            if (*sim) return SimCommand(*args, sim->remaining());
            return ControllerCommand(*args, controller->remaining());
          }};
}

}  // namespace mm::cli
