// mmsim ros sim with mmsim ros controller (and against a wrong publisher) over a real ROS
// master: the lock-step bridge scores a run exactly as `mmsim run` does, a controller killed
// mid-run makes the robot brake to rest, a topic of the wrong type stops with a clear error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "common/files.h"
#include "ros_master.h"

namespace mm::test {
namespace {

using ::testing::HasSubstr;

// metrics.csv as name -> the text of its value (exact comparison, to the last digit).
std::map<std::string, std::string> MetricsText(const std::filesystem::path& path) {
  const std::vector<std::string> lines = SplitLines(ReadFile(path));
  std::map<std::string, std::string> row;
  if (lines.size() < 2) return row;
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i) {
      if (i == line.size() || line[i] == ',') {
        cells.push_back(line.substr(start, i - start));
        start = i + 1;
      }
    }
    return cells;
  };
  const std::vector<std::string> names = split(lines[0]), values = split(lines[1]);
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) row[names[i]] = values[i];
  return row;
}

class SimNodeTest : public RosTest {
 public:
  std::string Scenario(const std::string& rel) const {
    return (source_ / "scenarios" / rel).string();
  }
  using RosTest::StartRos;
  ProcessResult RunMmsim(const std::string& args) const { return Mmsim(args); }
  const std::filesystem::path& dir() const { return dir_; }
};

// The whole run through ROS against `mmsim run`: every metric to the last digit. (On
// Table I's figure 8 timeseries.csv differs in the 9th digit on some ticks: the base yaw's
// trip through the motion capture's quaternion, measured in docs/ros.md.)
//
// rel_tol > 0 (a scenario with a lidar): sensor_msgs/LaserScan carries the ranges as float32,
// so the ROS controller extracts its obstacles from ranges rounded to 7 digits; a metric may
// then differ by rel_tol of its value, a count not at all. (Measured in docs/ros.md: with
// `mmsim run`'s extraction also taking float32 ranges, a test build, every metric is equal.)
void ExpectSameMetrics(SimNodeTest* test, const std::string& rel, const std::string& name,
                       const std::string& ticks, double rel_tol = 0.0) {
  const std::string file = test->Scenario(rel);
  auto sim = test->StartRos("sim", {"ros", "sim", file, "--out", "ros_out"});
  auto controller = test->StartRos("controller", {"ros", "controller", file});
  ASSERT_TRUE(sim->Wait(150.0)) << "the sim did not finish\n" << RosTest::Describe(*sim);
  ASSERT_TRUE(controller->Wait(30.0)) << RosTest::Describe(*controller);
  ASSERT_EQ(sim->code(), 0) << RosTest::Describe(*sim);
  ASSERT_EQ(controller->code(), 0) << RosTest::Describe(*controller);
  const ProcessResult run = test->RunMmsim("run '" + file + "' --out run_out --no-progress");
  ASSERT_EQ(run.code, 0) << run.err;

  const auto ours = MetricsText(test->dir() / "run_out" / name / "metrics.csv");
  const auto theirs = MetricsText(test->dir() / "ros_out" / name / "metrics.csv");
  ASSERT_FALSE(ours.empty());
  for (const auto& [metric, value] : ours) {
    ASSERT_TRUE(theirs.count(metric)) << metric << " missing from the ROS run's metrics.csv";
    const bool count = value.find_first_of(".en") == std::string::npos;  // nan, 1e-05, 0.5
    if (rel_tol == 0.0 || count) {
      EXPECT_EQ(theirs.at(metric), value) << metric;
    } else {
      EXPECT_NEAR(std::stod(theirs.at(metric)), std::stod(value),
                  rel_tol * std::abs(std::stod(value)))
          << metric;
    }
  }
  EXPECT_EQ(theirs.at("ros_missing_ticks"), "0");
  EXPECT_EQ(theirs.at("ros_late_answers"), "0");
  EXPECT_EQ(theirs.at("ros_answers"), ticks);
}

TEST_F(SimNodeTest, LockStepFigure8MatchesMmsimRun) {
  ExpectSameMetrics(this, "paper/table1/figure8_pose.yaml", "figure8_pose", "3750");
}

// With contact: the table, the FT sensor's 100 Hz samples and their stamps, the force steps.
TEST_F(SimNodeTest, LockStepForceRegulationMatchesMmsimRun) {
  ExpectSameMetrics(this, "paper/fig6_force_regulation.yaml", "fig6_force_regulation", "5000");
}

// With the lidar: the controller node turns the published scan into obstacles (extraction,
// memory, dampers) as `mmsim run` does; measured, 5 of 36 columns differ in the 9th digit.
TEST_F(SimNodeTest, LockStepWideGatesSlalomMatchesMmsimRun) {
  ExpectSameMetrics(this, "paper/fig8_slalom_wide_gates.yaml", "fig8_slalom_wide_gates", "2125",
                    1e-7);
}

// The controller SIGKILLed mid-run: after one tick's timeout (0.5 s wall) the sim holds its
// last command for the hold time (0.25 s), brakes, reports it, and still writes the run.
TEST_F(SimNodeTest, KilledControllerBrakesTheRobotToRest) {
  const std::string file = Scenario("paper/table1/figure8_pose.yaml");
  // Long enough that no machine ends it in the 1.5 s before the kill (an idle one runs the
  // lock-step at 30-40x real time); after the loss the sim no longer waits and runs it out.
  auto sim = StartRos("sim", {"ros", "sim", file, "--set", "duration_s=300", "--timeout", "0.5",
                                     "--out", "ros_out"});
  auto controller = StartRos("controller", {"ros", "controller", file});
  // Until the run is under way: the sim's run folder exists once the node is up, then wait
  // for answers to flow (a wall second at a few times real time is seconds of sim time).
  ASSERT_TRUE(WaitFor([&] { return std::filesystem::exists(dir_ / "ros_out"); }, 60.0))
      << Describe(*sim);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_FALSE(sim->Exited()) << "the run ended before the kill\n" << Describe(*sim);
  ASSERT_TRUE(controller->Signal(SIGKILL));
  ASSERT_TRUE(controller->Wait(10.0));
  ASSERT_TRUE(sim->Wait(120.0)) << Describe(*sim);
  ASSERT_EQ(sim->code(), 0) << Describe(*sim);
  EXPECT_THAT(sim->Err(), HasSubstr("the controller went away at t = "));

  const auto m = MetricsText(dir_ / "ros_out/figure8_pose/metrics.csv");
  const double lost = std::stod(m.at("ros_controller_lost_s"));
  const double brake = std::stod(m.at("ros_brake_start_s"));
  const double rest = std::stod(m.at("ros_rest_s"));
  std::printf("controller lost at t = %.3f s, braking from %.3f s, at rest at %.3f s\n", lost,
              brake, rest);
  ASSERT_TRUE(std::isfinite(lost)) << "the sim did not see the controller go";
  EXPECT_GT(lost, 0.0);
  EXPECT_LT(lost, 300.0);
  // Held for 0.25 s after the last answer (which came at most a tick before the loss).
  EXPECT_GE(brake, lost);
  EXPECT_LE(brake, lost + 0.25 + 1e-9);
  // At rest soon after: the base at 1 m/s^2 from the figure 8's < 0.3 m/s, the arm at 8 rad/s^2.
  ASSERT_TRUE(std::isfinite(rest)) << "the robot did not come to rest";
  EXPECT_GT(rest, brake);
  EXPECT_LT(rest - brake, 0.5);
  EXPECT_GT(std::stod(m.at("ros_brake_ticks")), 0.0);
  EXPECT_GT(std::stod(m.at("ros_hold_ticks")), 0.0);
}

// --realtime against a controller whose answers come 2 ticks late: each is counted late (and
// its tick missing), followed as the robot would (held, not braked), and the EE still tracks.
TEST_F(SimNodeTest, LateAnswersAreCountedInRealTime) {
  const std::string file = Scenario("paper/table1/figure8_pose.yaml");
  auto sim = StartRos("sim", {"ros", "sim", file, "--set", "duration_s=2", "--realtime",
                              "--out", "ros_out"});
  auto controller = StartRos("controller", {"ros", "controller", file, "--delay-ticks", "2"});
  ASSERT_TRUE(sim->Wait(120.0)) << Describe(*sim);
  ASSERT_EQ(sim->code(), 0) << Describe(*sim);
  ASSERT_TRUE(controller->Wait(30.0)) << Describe(*controller);
  const auto m = MetricsText(dir_ / "ros_out/figure8_pose/metrics.csv");
  std::printf("late %s, missing %s, held %s, braked %s, rms_pos_err_mm %s\n",
              m.at("ros_late_answers").c_str(), m.at("ros_missing_ticks").c_str(),
              m.at("ros_hold_ticks").c_str(), m.at("ros_brake_ticks").c_str(),
              m.at("rms_pos_err_mm").c_str());
  EXPECT_GE(std::stod(m.at("ros_late_answers")), 225.0);  // of 250 ticks
  EXPECT_GE(std::stod(m.at("ros_missing_ticks")), 225.0);
  EXPECT_GE(std::stod(m.at("ros_hold_ticks")), 225.0);
  EXPECT_LT(std::stod(m.at("rms_pos_err_mm")), 10.0);
}

// The controller as on the real robot (--free-running: a 125 Hz timer of ROS time, the latest
// message of each topic) against the sim in real time under /use_sim_time: it tracks, and it
// runs until it is stopped.
TEST_F(SimNodeTest, FreeRunningControllerTracksInRealTime) {
  auto param = StartProgram("rosparam", {"/usr/bin/rosparam", "set", "/use_sim_time", "true"});
  ASSERT_TRUE(param->Wait(60.0));
  ASSERT_EQ(param->code(), 0) << Describe(*param);
  const std::string file = Scenario("paper/table1/figure8_pose.yaml");
  auto sim = StartRos("sim", {"ros", "sim", file, "--set", "duration_s=2", "--realtime",
                              "--out", "ros_out"});
  auto controller = StartRos("controller", {"ros", "controller", file, "--free-running"});
  ASSERT_TRUE(sim->Wait(120.0)) << Describe(*sim);
  ASSERT_EQ(sim->code(), 0) << Describe(*sim);
  ASSERT_FALSE(controller->Exited()) << Describe(*controller);
  ASSERT_TRUE(controller->Signal(SIGTERM));
  ASSERT_TRUE(controller->Wait(30.0));
  EXPECT_EQ(controller->code(), 143) << Describe(*controller);
  const auto m = MetricsText(dir_ / "ros_out/figure8_pose/metrics.csv");
  std::printf("answers %s, late %s, missing %s, rms_pos_err_mm %s\n", m.at("ros_answers").c_str(),
              m.at("ros_late_answers").c_str(), m.at("ros_missing_ticks").c_str(),
              m.at("rms_pos_err_mm").c_str());
  EXPECT_GE(std::stod(m.at("ros_answers")), 200.0);  // of 250 ticks
  EXPECT_LT(std::stod(m.at("rms_pos_err_mm")), 10.0);
}

// --bag: every topic, sensors, /tf and commands, once per tick, read back by `rosbag info`
// (which also checks that /tf is a tf2_msgs/TFMessage it can index).
TEST_F(SimNodeTest, BagRecordsEveryTopicEveryTick) {
  const std::string file = Scenario("paper/table1/line_pose.yaml");
  auto sim = StartRos("sim", {"ros", "sim", file, "--set", "duration_s=2", "--bag", "run.bag",
                              "--out", "ros_out"});
  auto controller = StartRos("controller", {"ros", "controller", file});
  ASSERT_TRUE(sim->Wait(120.0)) << Describe(*sim);
  ASSERT_EQ(sim->code(), 0) << Describe(*sim);
  ASSERT_TRUE(controller->Wait(30.0)) << Describe(*controller);
  auto info = StartProgram("info", {"/usr/bin/rosbag", "info", (dir_ / "run.bag").string()});
  ASSERT_TRUE(info->Wait(60.0));
  ASSERT_EQ(info->code(), 0) << Describe(*info);
  const std::string text = info->Out();
  for (const char* topic : {"/clock", "/joint_states", "/vicon/ridgeback/ridgeback", "/odom",
                            "/robotiq_ft_wrench", "/tf", "/cmd_vel",
                            "/joint_group_vel_controller/command", "/mmsim/controller_status"}) {
    const std::size_t at = text.find(std::string(topic) + " ");
    ASSERT_NE(at, std::string::npos) << topic << " not in the bag:\n" << text;
    EXPECT_NE(text.substr(at, 80).find(" 250 msgs"), std::string::npos)
        << topic << ": " << text.substr(at, 80);
  }
}

// examples/ros's resolved-rate node (no mmsim code in the loop, [t] alone as its status) is
// scored like ours: every tick answered, the line tracked to millimetres.
TEST_F(SimNodeTest, AnotherControllerIsScored) {
  const std::filesystem::path example = binary_.parent_path() / "ros_resolved_rate_example";
  ASSERT_TRUE(std::filesystem::exists(example)) << example << " was not built";
  const std::string file = Scenario("paper/table1/line_pose.yaml");
  auto sim = StartRos("sim", {"ros", "sim", file, "--set", "duration_s=5", "--out", "ros_out"});
  auto controller = StartProgram("example", {example.string()});
  ASSERT_TRUE(sim->Wait(120.0)) << Describe(*sim);
  ASSERT_EQ(sim->code(), 0) << Describe(*sim);
  ASSERT_TRUE(controller->Wait(30.0)) << Describe(*controller);
  const auto m = MetricsText(dir_ / "ros_out/line_pose/metrics.csv");
  EXPECT_EQ(m.at("ros_answers"), "625");
  EXPECT_EQ(m.at("ros_missing_ticks"), "0");
  EXPECT_LT(std::stod(m.at("max_pos_err_mm")), 5.0);
  EXPECT_EQ(m.at("mean_manipulability"), "0");  // it sends no diagnostics
}

// A lidar fault acts on the scan inside `mmsim run`'s perception; the sim publishes the scan
// as the sensor took it, so the node refuses the scenario rather than score another run.
TEST_F(SimNodeTest, ControllerRefusesLidarFaults) {
  const std::string file = Scenario("faults/lidar_blackout.yaml");
  auto controller = StartRos("controller", {"ros", "controller", file});
  ASSERT_TRUE(controller->Wait(60.0)) << Describe(*controller);
  EXPECT_NE(controller->code(), 0) << Describe(*controller);
  EXPECT_THAT(controller->Err(), HasSubstr("lidar_blackout.yaml"));
  EXPECT_THAT(controller->Err(), HasSubstr("faults[0].type lidar_blackout"));
  EXPECT_THAT(controller->Err(), HasSubstr("publishes the scan as the sensor took it"));
}

// A publisher of the wrong type on cmd_vel: exit 2, naming the topic and both types.
TEST_F(SimNodeTest, WrongTopicTypeIsAClearError) {
  auto wrong = StartProgram("rostopic", {"/usr/bin/rostopic", "pub", "-r", "10", "/cmd_vel",
                                         "std_msgs/String", "data: go"});
  const std::string file = Scenario("paper/table1/line_pose.yaml");
  // Until rostopic has advertised (it takes a second or two to start).
  auto sim = StartRos("sim", {"ros", "sim", file, "--connect-timeout", "60"});
  ASSERT_TRUE(sim->Wait(90.0)) << Describe(*sim);
  EXPECT_EQ(sim->code(), 2) << Describe(*sim);
  EXPECT_THAT(sim->Err(), HasSubstr("topic /cmd_vel is advertised as std_msgs/String"));
  EXPECT_THAT(sim->Err(), HasSubstr("takes geometry_msgs/Twist"));
}

}  // namespace
}  // namespace mm::test
