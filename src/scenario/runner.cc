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
#include "mm/scenario/force_metrics.h"
#include "mm/scenario/metrics.h"
#include "mm/scenario/push_metrics.h"
#include "mm/sim/human.h"
#include "mm/sim/scene.h"
#include "mm/sim/world.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using control::Vector9d;

// Columns of timeseries.csv. Everything in it is a function of the scenario and its seed, so
// the same scenario gives a byte-identical file; wall-clock times go to timing.csv instead.
// Which optional column groups a run writes (only for the parts its scenario has, so the
// pose-tracking runs keep their columns).
struct ColumnGroups {
  bool table = false, barrel = false, human = false;
};

std::vector<std::string> TimeseriesColumns(const ColumnGroups& groups) {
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
  // Pressing forces (N, > 0 down): desired, and the true contact normal force on the table.
  if (groups.table) {
    for (const char* name : {"fd_press_N", "f_table_true_N"}) c.emplace_back(name);
  }
  if (groups.barrel) {
    for (const char* name : {"barrel_x_m", "barrel_y_m", "barrel_yaw_rad", "f_barrel_true_N",
                             "push_contact", "n_push_x", "n_push_y", "perturbation_on"}) {
      c.emplace_back(name);
    }
  }
  if (groups.human) {
    for (const char* name : {"human_fx_N", "human_fy_N", "human_fz_N", "leader_x_m",
                             "leader_y_m", "leader_z_m"}) {
      c.emplace_back(name);
    }
  }
  return c;
}

// The desired pressing force (N) of a wrench in the convention of tasks.h.
double PressForce(const control::Vector6d& w) { return -w[2]; }

// The force steps of the task: the schedule, with wrench_d before its first step.
void ForceSteps(const TaskSettings& task, std::vector<double>* start, std::vector<double>* force) {
  if (task.wrench_schedule.empty() || task.wrench_schedule.front().t_s > 0.0) {
    start->push_back(0.0);
    force->push_back(PressForce(task.wrench_d));
  }
  for (const WrenchStep& step : task.wrench_schedule) {
    start->push_back(step.t_s);
    force->push_back(PressForce(step.wrench));
  }
}

bool AllFinite(const mjModel* m, const mjData* d) {
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return false;
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return false;
  }
  return true;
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
  sim::WorldConfig world_config = scenario.world;
  world_config.scene_xml += sim::SceneXml(scenario.environment);
  sim::World world(world_config);
  Vector9d q0;
  q0 << scenario.robot.base, scenario.robot.arm;
  world.Reset(q0);
  const sim::Scene scene(scenario.environment, world);
  std::optional<sim::VirtualHuman> human;
  if (scenario.human.enabled) human.emplace(scenario.human, world, scenario.seed);

  control::ControllerConfig controller_config = scenario.controller;
  controller_config.task = scenario.task.mode;
  controller_config.dt = scenario.world.control_period_s;
  control::WholeBodyController controller(model, controller_config);
  // The trajectory is relative to the EE's start pose, as in the authors' scripts.
  const control::Trajectory trajectory(scenario.task.trajectory, StartPose(model, q0));
  const double dt = scenario.world.control_period_s;

  // Experiment metrics, enabled by what the scenario holds: a table and a desired force give
  // the force-step figures (EE holding a point, Fig. 6) or the per-lap surface figures (EE on
  // a path, Fig. 7); a barrel gives the pushing figures (Fig. 11).
  const ColumnGroups groups{scene.has_table(), scene.has_barrel(), human.has_value()};
  std::optional<ForceStepMetrics> force_metrics;
  std::optional<SurfaceMetrics> surface_metrics;
  std::optional<PushMetrics> push_metrics;
  if (scene.has_table()) {
    if (scenario.task.trajectory.type == control::TrajectoryType::kPoint) {
      std::vector<double> start, force;
      ForceSteps(scenario.task, &start, &force);
      force_metrics.emplace(start, force, scenario.duration_s);
    } else {
      // The lap's desired x-y path, sampled finely (2000 points: < 0.02 mm chord error on the
      // paper's ellipse), for the geometric path error.
      std::vector<Eigen::Vector2d> path(2000);
      const double lap = scenario.task.trajectory.duration_s;
      for (std::size_t i = 0; i < path.size(); ++i) {
        path[i] = trajectory.Evaluate(lap * static_cast<double>(i) / path.size()).pose.p.head<2>();
      }
      surface_metrics.emplace(lap, scenario.task.trajectory.laps, std::move(path));
    }
  }
  if (scene.has_barrel()) {
    const sim::PerturbationConfig& p = scenario.environment.perturbation;
    push_metrics.emplace(controller_config.push.goal_xy, controller_config.push.f_threshold,
                         p.enabled ? p.time_s : -1.0);
  }
  long non_finite_ticks = 0;

  RunSummary summary;
  summary.name = scenario.name;
  std::optional<CsvWriter> timeseries, timing;
  if (!options.out_dir.empty()) {
    fs::create_directories(options.out_dir);
    summary.out_dir = options.out_dir;
    if (scenario.outputs.timeseries) {
      timeseries.emplace((fs::path(options.out_dir) / "timeseries.csv").string(),
                         TimeseriesColumns(groups));
      timing.emplace((fs::path(options.out_dir) / "timing.csv").string(),
                     std::vector<std::string>{"t_s", "solve_time_us"});
    }
  }
  std::vector<double> row(TimeseriesColumns(groups).size());

  const long ticks = std::lround(scenario.duration_s / dt);
  const long progress_every = std::max<long>(1, std::lround(0.1 / dt));
  TrackingMetrics metrics;
  control::ControllerInput in;

  if (options.observer) options.observer->OnStart(scenario, world);
  for (long k = 0; k < ticks; ++k) {
    const double t = k * dt;
    const sim::Measurement& m = world.Measure();
    const control::TrajectorySample ref = trajectory.Evaluate(t);
    in.q = m.q;
    in.w_ee = m.w_ee;
    in.desired = ref.pose;
    in.V_d = ref.twist;
    in.w_d = DesiredWrench(scenario.task, t);
    const control::ControllerOutput& out = controller.Update(in);
    world.SetCommand(out.u);
    // Scripted forces for the coming step; the controller knows nothing of them.
    scene.ApplyDisturbances(t, &world);
    const Eigen::Vector3d f_human = human ? human->Apply(t, dt, &world) : Eigen::Vector3d::Zero();
    non_finite_ticks += !AllFinite(world.model(), world.data());

    // Errors from the ground truth at the tick's time (the paper used Vicon and encoders).
    const control::Pose X_WE = world.TrueEePose();
    const double pos_err = (ref.pose.p - X_WE.p).norm();
    const double ori_err = RotationAngle(ref.pose.q, X_WE.q);
    metrics.Add(pos_err, ori_err, out);
    const double f_desired = PressForce(in.w_d), f_measured = PressForce(m.w_ee);
    const double f_table = scene.TableContactForce(world);
    if (force_metrics) force_metrics->Add(t, f_desired, f_measured, f_table);
    if (surface_metrics) {
      surface_metrics->Add(t, f_desired, f_measured, f_table, X_WE.p.head<2>(),
                           ref.pose.p.head<2>());
    }
    const control::Pose X_barrel = scene.BarrelPose(world);
    if (push_metrics) {
      push_metrics->Add(t, X_barrel.p.head<2>(), X_WE.p.head<2>(), m.w_ee.head<2>());
    }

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
      if (groups.table) {
        row[c++] = f_desired;
        row[c++] = f_table;
      }
      if (groups.barrel) {
        row[c++] = X_barrel.p.x();
        row[c++] = X_barrel.p.y();
        row[c++] = scene.BarrelYaw(world);
        row[c++] = scene.BarrelContactForce(world);
        row[c++] = controller.push_task().in_contact() ? 1.0 : 0.0;
        row[c++] = controller.push_task().n_push().x();
        row[c++] = controller.push_task().n_push().y();
        row[c++] = scene.PerturbationActive(t) ? 1.0 : 0.0;
      }
      if (groups.human) {
        const Eigen::Vector3d leader = human->Leader(t);
        for (int i = 0; i < 3; ++i) row[c++] = f_human[i];
        for (int i = 0; i < 3; ++i) row[c++] = leader[i];
      }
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
  if (force_metrics) {
    for (auto& kv : force_metrics->Finish()) summary.metrics.push_back(std::move(kv));
  }
  if (surface_metrics) {
    for (auto& kv : surface_metrics->Finish()) summary.metrics.push_back(std::move(kv));
  }
  if (push_metrics) {
    for (auto& kv : push_metrics->Finish()) summary.metrics.push_back(std::move(kv));
  }
  summary.metrics.emplace_back("non_finite_ticks", static_cast<double>(non_finite_ticks));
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
