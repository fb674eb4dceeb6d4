#include "ros/sim_node.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include <ros/callback_queue.h>
#include <ros/message_traits.h>
#include <ros/ros.h>

#include "mm/scenario/experiment/experiment.h"
#include "mm/scenario/output/csv.h"
#include "ros/bag_writer.h"
#include "ros/command_hold.h"
#include "ros/command_inbox.h"
#include "ros/controller_status.h"
#include "ros/sensor_publishers.h"
#include "ros/topic_types.h"
#include "ros/topics.h"

namespace mm::ros {
namespace {

constexpr const char* kNode = "mmsim ros sim";
// Joint rates (m/s, rad/s) below which the robot is at rest after braking.
constexpr double kRestSpeed = 1e-3;
// Wall s to wait for the links of every subscriber the master lists, once the controller is
// there: a link takes milliseconds; a node that died earlier stays listed and never links.
constexpr double kLinkGraceS = 3.0;

using WallClock = std::chrono::steady_clock;

double WallSince(WallClock::time_point start) {
  return std::chrono::duration<double>(WallClock::now() - start).count();
}

TopicTypes CommandTypes(const CommandInbox& inbox) {
  using ::ros::message_traits::datatype;
  return {{inbox.twist_sub().getTopic(), datatype<geometry_msgs::Twist>()},
          {inbox.arm_sub().getTopic(), datatype<std_msgs::Float64MultiArray>()},
          {inbox.status_sub().getTopic(), datatype<std_msgs::Float64MultiArray>()}};
}

// What one run of the node keeps between ticks.
struct Node {
  Node(const scenario::Scenario& s, const std::string& out_dir, const SimNodeOptions& o)
      : options(o), experiment(s, out_dir), hold(o.hold_s) {
    nh.setCallbackQueue(&queue);
    if (!o.bag_path.empty()) bag.emplace(o.bag_path);
    publishers.emplace(nh, ModelOf(), bag ? &*bag : nullptr);
    inbox.emplace(nh);
  }
  static const control::RobotModel& ModelOf();

  void WaitForController();
  bool WaitForAnswer(double t);
  bool SpinUntil(WallClock::time_point deadline, double t);
  void CheckTypes() const;
  void Step(double t, bool on_time);
  void RecordAnswer(const Command& answer, double t);
  scenario::RunSummary Finish();

  const SimNodeOptions options;
  ::ros::CallbackQueue queue;
  ::ros::NodeHandle nh;
  scenario::Experiment experiment;
  std::optional<BagWriter> bag;
  std::optional<SensorPublishers> publishers;
  std::optional<CommandInbox> inbox;
  CommandHold hold;
  long answers_seen = 0;
  bool silent = false;  // the last wait timed out
  geometry_msgs::Twist twist_msg;  // for the bag
  std_msgs::Float64MultiArray arm_msg, status_msg;
  // The first tick the controller fell silent (a timeout, or no publisher left).
  double lost_s = std::numeric_limits<double>::quiet_NaN();
  double rest_s = std::numeric_limits<double>::quiet_NaN();  // at rest after braking
};

const control::RobotModel& Node::ModelOf() {
  static const control::RobotModel model = control::RobotModel::FromUrdfFile(
      control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame);
  return model;
}

void Node::CheckTypes() const {
  CheckTopicTypes(CommandTypes(*inbox), kNode);
  CheckTopicTypes(publishers->Types(), kNode);
}

// Before tick 0: a controller publishes every command topic, and the per-tick topics have
// their subscribers (a message published before a subscriber's link is up would be lost and
// misalign the controller's FIFOs).
void Node::WaitForController() {
  const auto start = WallClock::now();
  while (!(inbox->all_connected() && publishers->Subscribed())) {
    CheckTypes();
    if (!::ros::ok()) throw std::runtime_error(std::string(kNode) + ": ROS shut down");
    if (WallSince(start) > options.connect_timeout_s) {
      throw std::runtime_error(std::string(kNode) + ": no controller connected within " +
                               std::to_string(options.connect_timeout_s) +
                               " s (waiting for publishers on " + inbox->Describe() +
                               " and subscribers on the sensor topics)");
    }
    queue.callAvailable(::ros::WallDuration(0.01));
  }
  const auto linked = WallClock::now();
  while (!publishers->AllLinked() && WallSince(linked) < kLinkGraceS) {
    queue.callAvailable(::ros::WallDuration(0.01));
  }
  CheckTypes();
}

// Spins until the answer for t is in, or `deadline`, or the controller is gone.
bool Node::SpinUntil(WallClock::time_point deadline, double t) {
  const double dt = experiment.dt();
  while (true) {
    if (inbox->Collect(t, dt)) return true;
    if (!inbox->connected()) {
      if (std::isnan(lost_s)) lost_s = t;
      return false;
    }
    const double left = std::chrono::duration<double>(deadline - WallClock::now()).count();
    if (left <= 0.0) return false;
    queue.callAvailable(::ros::WallDuration(std::min(left, 0.001)));
  }
}

// A controller that stayed silent for a whole timeout is not waited for again until it
// answers: a killed node stays registered with the master, and roscpp keeps its link to
// reconnect, so silence is the only sign that it is gone.
bool Node::WaitForAnswer(double t) {
  const double wait_s = silent ? 0.0 : options.timeout_s;
  const auto deadline = WallClock::now() + std::chrono::duration_cast<WallClock::duration>(
                                               std::chrono::duration<double>(wait_s));
  const bool on_time = SpinUntil(deadline, t);
  if (on_time) {
    silent = false;
    return true;
  }
  if (!silent) {
    if (inbox->connected()) CheckTypes();  // a wrong type shows as silence
    silent = true;
    if (std::isnan(lost_s)) lost_s = t;
  }
  return false;
}

void Node::Step(double t, bool on_time) {
  const bool fresh = inbox->answers() > answers_seen;
  answers_seen = inbox->answers();
  const Command& latest = inbox->latest();
  if (fresh && bag) RecordAnswer(latest, t);
  const control::ControllerOutput& out =
      hold.Next(t, latest.valid ? &latest.out : nullptr, on_time, fresh);
  experiment.Act(out);
  if (!std::isnan(hold.brake_start_s()) && std::isnan(rest_s) &&
      experiment.world().TrueQdot().norm() < kRestSpeed) {
    rest_s = t + experiment.dt();
  }
}

// The answer as the controller sent it, at the tick it was taken (the bag holds the
// commands as well as the sensors).
void Node::RecordAnswer(const Command& answer, double t) {
  ToTwist(answer.out.u, &twist_msg);
  ToArmCommand(answer.out.u, &arm_msg);
  PackStatus(answer.t, answer.out, &status_msg);
  bag->Write(inbox->twist_sub().getTopic(), t, twist_msg);
  bag->Write(inbox->arm_sub().getTopic(), t, arm_msg);
  bag->Write(inbox->status_sub().getTopic(), t, status_msg);
}

scenario::RunSummary Node::Finish() {
  scenario::RunSummary summary = experiment.Finish();
  const auto count = [](long n) { return static_cast<double>(n); };
  summary.metrics.insert(summary.metrics.end(),
                         {{"ros_answers", count(inbox->answers())},
                          {"ros_missing_ticks", count(hold.missing())},
                          {"ros_late_answers", count(inbox->late())},
                          {"ros_hold_ticks", count(hold.held())},
                          {"ros_brake_ticks", count(hold.braked())},
                          {"ros_controller_lost_s", lost_s},
                          {"ros_brake_start_s", hold.brake_start_s()},
                          {"ros_rest_s", rest_s}});
  if (!summary.out_dir.empty() && experiment.scenario().outputs.metrics) {
    scenario::WriteMetricsCsv((std::filesystem::path(summary.out_dir) / "metrics.csv").string(),
                              summary.metrics);
  }
  if (bag) bag->Close();
  return summary;
}

}  // namespace

SimNodeResult RunSimNode(const scenario::Scenario& scenario, const std::string& out_dir,
                         const SimNodeOptions& options, const std::atomic<bool>* stop) {
  auto node = std::make_unique<Node>(scenario, out_dir, options);
  scenario::Experiment& e = node->experiment;
  SimNodeResult result;
  const auto connect_start = WallClock::now();
  node->WaitForController();
  result.connect_s = WallSince(connect_start);
  const auto wall_start = WallClock::now();
  const double dt = e.dt();
  auto next = wall_start;
  const auto period = std::chrono::duration_cast<WallClock::duration>(
      std::chrono::duration<double>(dt));
  double round_trip_sum = 0.0;
  long round_trips = 0;
  while (!e.done()) {
    const double t = e.tick() * dt;
    node->publishers->Publish(e, e.Sense());
    const auto published = WallClock::now();
    bool on_time;
    if (options.realtime) {
      next += period;
      on_time = node->SpinUntil(next, t);
      std::this_thread::sleep_until(next);
      node->queue.callAvailable();
      on_time = on_time || node->inbox->Collect(t, dt);
    } else {
      on_time = node->WaitForAnswer(t);
      if (on_time) {
        const double trip = WallSince(published);
        round_trip_sum += trip;
        result.round_trip_max_s = std::max(result.round_trip_max_s, trip);
        ++round_trips;
      }
    }
    node->Step(t, on_time);
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      throw scenario::RunInterrupted(scenario.name, e.tick() * dt, scenario.duration_s);
    }
  }
  result.summary = node->Finish();
  result.summary.wall_time_s = WallSince(wall_start);
  result.round_trip_mean_s = round_trips > 0 ? round_trip_sum / round_trips : 0.0;
  return result;
}

}  // namespace mm::ros
