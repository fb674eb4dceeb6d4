#include "mm/scenario/runner.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include "mm/control/controller.h"
#include "mm/control/kinematics.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/csv.h"
#include "mm/scenario/metrics.h"
#include "mm/sim/world.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using control::Vector9d;

// Columns of timeseries.csv. Everything in it is a function of the scenario and its seed, so
// the same scenario gives a byte-identical file; wall-clock times go to timing.csv instead.
std::vector<std::string> TimeseriesColumns() {
  std::vector<std::string> c = {"t_s"};
  const char* q[] = {"q_base_x_m", "q_base_y_m", "q_base_yaw_rad", "q_pan_rad", "q_lift_rad",
                     "q_elbow_rad", "q_wrist1_rad", "q_wrist2_rad", "q_wrist3_rad"};
  const char* u[] = {"u_base_vx_mps", "u_base_vy_mps", "u_base_wz_radps", "u_pan_radps",
                     "u_lift_radps", "u_elbow_radps", "u_wrist1_radps", "u_wrist2_radps",
                     "u_wrist3_radps"};
  for (const char* name : q) c.emplace_back(name);
  for (const char* name : u) c.emplace_back(name);
  for (const char* prefix : {"ee_des", "ee"}) {
    for (const char* axis : {"x_m", "y_m", "z_m"}) c.push_back(std::string(prefix) + "_" + axis);
    for (const char* axis : {"qw", "qx", "qy", "qz"}) c.push_back(std::string(prefix) + "_" + axis);
  }
  for (const char* name : {"ee_pos_err_m", "ee_ori_err_rad", "fx_N", "fy_N", "fz_N",
                           "manipulability", "qp1_status", "qp1_iterations", "qp2_status",
                           "qp2_iterations", "active_constraints", "obstacle_rows", "fallback"}) {
    c.emplace_back(name);
  }
  return c;
}

// Status codes in the CSV: the enums' values (0 = optimal / none).
double Code(control::QpStatus s) { return static_cast<double>(static_cast<int>(s)); }
double Code(control::Fallback f) { return static_cast<double>(static_cast<int>(f)); }

control::Pose StartPose(const control::RobotModel& model, const Vector9d& q0) {
  control::KinematicsData kin;
  control::ComputeKinematics(model, q0, &kin);
  return kin.X_WE;
}

}  // namespace

RunSummary RunScenario(const Scenario& scenario, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();

  const control::RobotModel model = control::RobotModel::FromUrdfFile(
      control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame);
  sim::World world(scenario.world);
  Vector9d q0;
  q0 << scenario.robot.base, scenario.robot.arm;
  world.Reset(q0);

  control::ControllerConfig controller_config = scenario.controller;
  controller_config.task = scenario.task.mode;
  controller_config.dt = scenario.world.control_period_s;
  control::WholeBodyController controller(model, controller_config);
  // The trajectory is relative to the EE's start pose, as in the authors' scripts.
  const control::Trajectory trajectory(scenario.task.trajectory, StartPose(model, q0));

  RunSummary summary;
  summary.name = scenario.name;
  std::optional<CsvWriter> timeseries, timing;
  if (!options.out_dir.empty()) {
    fs::create_directories(options.out_dir);
    summary.out_dir = options.out_dir;
    if (scenario.outputs.timeseries) {
      timeseries.emplace((fs::path(options.out_dir) / "timeseries.csv").string(), TimeseriesColumns());
      timing.emplace((fs::path(options.out_dir) / "timing.csv").string(),
                     std::vector<std::string>{"t_s", "solve_time_us"});
    }
  }
  std::vector<double> row(TimeseriesColumns().size());

  const double dt = scenario.world.control_period_s;
  const long ticks = std::lround(scenario.duration_s / dt);
  const long progress_every = std::max<long>(1, std::lround(0.1 / dt));
  TrackingMetrics metrics;
  control::ControllerInput in;
  in.w_d = scenario.task.wrench_d;

  if (options.observer) options.observer->OnStart(scenario, world);
  for (long k = 0; k < ticks; ++k) {
    const double t = k * dt;
    const sim::Measurement& m = world.Measure();
    const control::TrajectorySample ref = trajectory.Evaluate(t);
    in.q = m.q;
    in.w_ee = m.w_ee;
    in.desired = ref.pose;
    in.V_d = ref.twist;
    const control::ControllerOutput& out = controller.Update(in);
    world.SetCommand(out.u);

    // Errors from the ground truth at the tick's time (the paper used Vicon and encoders).
    const control::Pose X_WE = world.TrueEePose();
    const double pos_err = (ref.pose.p - X_WE.p).norm();
    const double ori_err = RotationAngle(ref.pose.q, X_WE.q);
    metrics.Add(pos_err, ori_err, out);

    if (timeseries && k % scenario.outputs.timeseries_every == 0) {
      const Vector9d q_true = world.TrueQ();
      size_t c = 0;
      row[c++] = t;
      for (int i = 0; i < control::kNumJoints; ++i) row[c++] = q_true[i];
      for (int i = 0; i < control::kNumJoints; ++i) row[c++] = out.u[i];
      for (const control::Pose* pose : {&ref.pose, &X_WE}) {
        for (int i = 0; i < 3; ++i) row[c++] = pose->p[i];
        row[c++] = pose->q.w();
        row[c++] = pose->q.x();
        row[c++] = pose->q.y();
        row[c++] = pose->q.z();
      }
      row[c++] = pos_err;
      row[c++] = ori_err;
      for (int i = 0; i < 3; ++i) row[c++] = m.w_ee[i];
      row[c++] = out.manipulability;
      row[c++] = Code(out.qp1_status);
      row[c++] = out.qp1_iterations;
      row[c++] = out.qp2_solved ? Code(out.qp2_status) : -1.0;
      row[c++] = out.qp2_iterations;
      row[c++] = out.num_active;
      row[c++] = out.num_obstacle_rows;
      row[c++] = Code(out.fallback);
      timeseries->AppendRow(row.data(), c);
      timing->AppendRow({t, 1e6 * out.solve_time_s});
    }
    if (options.observer) {
      options.observer->OnTick(TickView{t, &world, &ref, &m, &in, &out});
    }
    world.Step();
    if (options.progress && k % progress_every == 0) options.progress(t, scenario.duration_s);
  }

  if (options.observer) options.observer->OnFinish();
  summary.metrics = metrics.Finish();
  // MuJoCo counts its warnings per mjData: this run's own, even when a suite runs in parallel.
  long warnings = 0;
  for (int i = 0; i < mjNWARNING; ++i) warnings += world.data()->warning[i].number;
  summary.metrics.emplace_back("mujoco_warnings", static_cast<double>(warnings));
  summary.ticks = metrics.ticks();
  summary.qp_failures = metrics.qp_failures();
  summary.sim_time_s = ticks * dt;
  if (timeseries) {
    timeseries->Commit();
    timing->Commit();
  }
  if (!options.out_dir.empty() && scenario.outputs.metrics) {
    WriteMetricsCsv((fs::path(options.out_dir) / "metrics.csv").string(), summary.metrics);
  }
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (options.progress) options.progress(summary.sim_time_s, scenario.duration_s);
  return summary;
}

}  // namespace mm::scenario
