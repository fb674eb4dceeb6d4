#include "ros/controller_node.h"

#include <chrono>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <ros/callback_queue.h>
#include <ros/message_traits.h>
#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>

#include "mm/control/controller.h"
#include "mm/control/kinematics.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/experiment/run_configs.h"
#include "mm/scenario/robot/robot_runtime.h"
#include "ros/controller_inputs.h"
#include "ros/controller_status.h"
#include "ros/messages.h"
#include "ros/scan_obstacles.h"
#include "ros/topic_types.h"
#include "ros/topics.h"

namespace mm::ros {
namespace {

constexpr const char* kNode = "mmsim ros controller";
constexpr uint32_t kQueueSize = 10000;

control::VectorNd StartQ(const scenario::Scenario& s, const control::RobotModel& model) {
  return scenario::StartConfiguration(s, model.dims());
}

control::Pose StartPose(const control::RobotModel& model, const control::VectorNd& q0) {
  control::KinematicsData kin;
  control::ComputeKinematics(model, q0, &kin);
  return kin.X_WE;
}

// What the node cannot reproduce of the Experiment's input yet: say so rather than run a
// different controller.
void CheckSupported(const scenario::Scenario& s, const scenario::RunConfigs& configs) {
  const std::string where = s.source + ": " + kNode + ": ";
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const scenario::FaultType type = s.faults[i].type();
    if (configs.lidar_enabled && (type == scenario::FaultType::kLidarBlackout ||
                                  type == scenario::FaultType::kLidarGhosts ||
                                  type == scenario::FaultType::kLidarOcclusion)) {
      throw std::runtime_error(where + "faults[" + std::to_string(i) + "].type " +
                               std::string(scenario::ToString(type)) +
                               ": the sim publishes the scan as the sensor took it, so the "
                               "node would not see the fault (run it with `mmsim run`)");
    }
  }
  if (s.environment.barrel.enabled && s.controller.arm_avoidance.enabled &&
      s.controller.arm_avoids_barrel) {
    throw std::runtime_error(where + "the arm's barrel damper needs the barrel's pose, which "
                                     "no topic carries yet");
  }
}

// The table as the Experiment gives it to the arm's dampers (a static box).
std::vector<control::SolidObstacle> Solids(const scenario::Scenario& s) {
  std::vector<control::SolidObstacle> solids;
  const sim::TableConfig& table = s.environment.table;
  if (s.controller.arm_avoidance.enabled && table.enabled && s.controller.arm_avoids_table) {
    control::SolidObstacle box;
    box.p_W << table.center_m, 0.5 * table.height_m;
    box.half << 0.5 * table.size_m, 0.5 * table.height_m;
    box.tool_target = true;
    solids.push_back(box);
  }
  return solids;
}

struct Node {
  explicit Node(const scenario::Scenario& s)
      : scenario(s),
        configs(scenario::DeriveRunConfigs(s)),
        model(scenario::ScenarioRobotModel(s)),
        controller(model, configs.controller),
        trajectory(s.task.trajectory, StartPose(model, StartQ(s, model))),
        solids(Solids(s)) {
    CheckSupported(s, configs);
    nh.setCallbackQueue(&queue);
    inputs.emplace(nh, model, configs.lidar_enabled);
    if (configs.lidar_enabled) {
      obstacles.emplace(scenario::PerceptionOf(s, configs), configs.controller.watchdog);
    }
  }

  void Connect(double timeout_s, bool need_clock);
  void OnTimer(double dt);
  /// `stamp`: the time the status carries (the tick answered).
  void Answer(const control::ControllerInput& in, double stamp);
  void CheckTypes() const;

  const scenario::Scenario scenario;
  const scenario::RunConfigs configs;
  const control::RobotModel model;
  control::WholeBodyController controller;
  const control::Trajectory trajectory;
  const std::vector<control::SolidObstacle> solids;
  ::ros::CallbackQueue queue;
  ::ros::NodeHandle nh;
  std::optional<ControllerInputs> inputs;
  std::optional<ScanObstacles> obstacles;  // a scenario with a lidar
  control::VectorNd last_u = control::VectorNd::Zero(model.n_u());  // the last answer's u
  ::ros::Publisher twist_pub, arm_pub, status_pub;
  struct Outgoing {
    geometry_msgs::Twist twist;
    std_msgs::Float64MultiArray arm, status;
  };
  std::deque<Outgoing> delayed;  // answers not yet sent (delay_ticks)
  int delay_ticks = 0;
  double t0 = -1.0;  // free-running: ROS time (s) of the first answer
  long answered = 0;
};

// Free-running: the latest messages at this period's ROS time; the status carries that time
// (the sim's tick, under /use_sim_time).
void Node::OnTimer(double dt) {
  const double now = Seconds(::ros::Time::now());
  control::ControllerInput in;
  if (!inputs->Latest(t0 < 0.0 ? now : t0, &in)) return;
  if (t0 < 0.0) t0 = now;
  in.t = std::round((now - t0) / dt) * dt;
  Answer(in, now);
  ++answered;
}

void Node::CheckTypes() const {
  using ::ros::message_traits::datatype;
  CheckTopicTypes(inputs->Types(), kNode);
  if (!twist_pub) return;
  CheckTopicTypes({{twist_pub.getTopic(), datatype<geometry_msgs::Twist>()},
                   {arm_pub.getTopic(), datatype<std_msgs::Float64MultiArray>()},
                   {status_pub.getTopic(), datatype<std_msgs::Float64MultiArray>()}},
                  kNode);
}

// The commands are advertised once every sensor topic is connected, so that a sim that sees
// them knows this node is listening.
void Node::Connect(double timeout_s, bool need_clock) {
  const auto start = std::chrono::steady_clock::now();
  while (!inputs->all_connected(need_clock)) {
    CheckTypes();
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!::ros::ok()) throw std::runtime_error(std::string(kNode) + ": ROS shut down");
    if (waited > timeout_s) {
      throw std::runtime_error(std::string(kNode) + ": no publishers on " +
                               inputs->Describe() + " within " + std::to_string(timeout_s) +
                               " s");
    }
    queue.callAvailable(::ros::WallDuration(0.01));
  }
  CheckTypes();
  twist_pub = nh.advertise<geometry_msgs::Twist>(kCmdVelTopic, kQueueSize);
  arm_pub = nh.advertise<std_msgs::Float64MultiArray>(kArmCommandTopic, kQueueSize);
  status_pub = nh.advertise<std_msgs::Float64MultiArray>(kStatusTopic, kQueueSize);
  CheckTypes();
}

// As Experiment::Sense completes the input: the reference and the known solids.
void Node::Answer(const control::ControllerInput& measured, double stamp) {
  control::ControllerInput in = measured;
  const control::TrajectorySample ref = trajectory.Evaluate(in.t);
  in.desired = ref.pose;
  in.V_d = ref.twist;
  in.w_d = scenario::DesiredWrench(scenario.task, in.t);
  in.solids = solids.empty() ? nullptr : solids.data();
  in.num_solids = static_cast<int>(solids.size());
  if (obstacles) obstacles->Update(inputs->scan(), configs.world.control_period_s, last_u, &in);
  const control::ControllerOutput& out = controller.Update(in);
  last_u = out.u;
  Outgoing answer;
  ToTwist(out.u, &answer.twist);
  ToArmCommand(out.u, &answer.arm);
  PackStatus(stamp, out, &answer.status);
  delayed.push_back(std::move(answer));
  while (static_cast<int>(delayed.size()) > delay_ticks) {
    twist_pub.publish(delayed.front().twist);
    arm_pub.publish(delayed.front().arm);
    status_pub.publish(delayed.front().status);
    delayed.pop_front();
  }
}

}  // namespace

long RunControllerNode(const scenario::Scenario& scenario, const ControllerNodeOptions& options,
                       const std::atomic<bool>* stop) {
  Node node(scenario);
  node.delay_ticks = options.delay_ticks;
  node.Connect(options.connect_timeout_s, !options.free_running);
  const double dt = node.configs.world.control_period_s;  // as the Experiment's clock
  ::ros::Timer timer;
  if (options.free_running) {
    timer = node.nh.createTimer(::ros::Duration(dt),
                                [&node, dt](const ::ros::TimerEvent&) { node.OnTimer(dt); });
  }
  control::ControllerInput in;
  while (::ros::ok() && !(stop != nullptr && stop->load(std::memory_order_relaxed))) {
    node.queue.callAvailable(::ros::WallDuration(0.001));
    if (options.free_running) continue;
    while (node.inputs->Next(dt, &in)) {
      node.Answer(in, in.t);
      ++node.answered;
    }
    if (!node.inputs->clock_connected()) break;  // the sim has gone: its run is over
  }
  return node.answered;
}

}  // namespace mm::ros
