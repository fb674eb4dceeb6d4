#include "mm/scenario/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "mm/control/controller.h"
#include "mm/control/kinematics.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/csv.h"
#include "mm/scenario/force_metrics.h"
#include "mm/scenario/metrics.h"
#include "mm/scenario/push_metrics.h"
#include "mm/scenario/run_configs.h"
#include "mm/sim/human.h"
#include "mm/sim/lidar.h"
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
  bool table = false, barrel = false, human = false, obstacles = false;
};

// The groups of a scenario, from its configuration: the scene builds a table or a barrel
// exactly when the configuration enables one. The runner and the output estimate share it.
ColumnGroups GroupsOf(const Scenario& scenario) {
  return ColumnGroups{scenario.environment.table.enabled, scenario.environment.barrel.enabled,
                      scenario.human.enabled, !scenario.environment.obstacles.empty()};
}

std::vector<std::string> TimeseriesColumns(const ColumnGroups& groups) {
  std::vector<std::string> c = {"t_s"};
  const char* q[] = {"q_base_x_m",  "q_base_y_m",   "q_base_yaw_rad", "q_pan_rad",   "q_lift_rad",
                     "q_elbow_rad", "q_wrist1_rad", "q_wrist2_rad",   "q_wrist3_rad"};
  const char* u[] = {"u_base_vx_mps",  "u_base_vy_mps",  "u_base_wz_radps",
                     "u_pan_radps",    "u_lift_radps",   "u_elbow_radps",
                     "u_wrist1_radps", "u_wrist2_radps", "u_wrist3_radps"};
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
  // Obstacle posts: the ground-truth clearance of the base circle to the nearest post and how
  // many obstacles the controller was given (from the lidar) this tick.
  if (groups.obstacles) {
    for (const char* name : {"clearance_m", "obstacles_seen"}) c.emplace_back(name);
  }
  if (groups.human) {
    for (const char* name :
         {"human_fx_N", "human_fy_N", "human_fz_N", "leader_x_m", "leader_y_m", "leader_z_m"}) {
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

// A blown-up simulation is no result: MuJoCo resets a state it finds non-finite or huge (and
// warns), so the run would go on from the reset pose. Stop it with what happened instead.
void CheckStable(const sim::World& world, double t) {
  const mjData* d = world.data();
  const bool bad = d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
                   d->warning[mjWARN_BADQACC].number > 0 || !AllFinite(world.model(), d);
  if (!bad) return;
  char when[64];
  std::snprintf(when, sizeof when, "%.3f", t);
  throw std::runtime_error(std::string("the simulation became unstable at t = ") + when +
                           " s (MuJoCo found a non-finite or huge state); check the scenario's "
                           "sim section, scene sizes and the robot's start");
}

// Status codes in the CSV: the enums' values (0 = optimal / none).
double Code(control::QpStatus s) { return static_cast<double>(static_cast<int>(s)); }
double Code(control::Fallback f) { return static_cast<double>(static_cast<int>(f)); }

// A short-term memory of static obstacles for a single front laser, which cannot see what the
// base is passing. Fixed capacity; no allocation after construction.
struct ObstacleMemory {
  explicit ObstacleMemory(int capacity_)
      : capacity(capacity_),
        obstacles(static_cast<std::size_t>(capacity_)),
        seen_t(static_cast<std::size_t>(capacity_)) {}
  int capacity;
  int size = 0;
  std::vector<control::CircleObstacle> obstacles;
  std::vector<double> seen_t;  // when last seen (s)
};

// Updates the memory with one scan's obstacles and returns its size (the obstacles to use):
// (1) remembered obstacles whose centre lies at a bearing beyond +-half_angle from the sensor's
// x axis and that were seen within memory_s are kept, the others dropped (the scan sees them,
// or they are gone); (2) each fresh obstacle that overlaps a kept one (centres closer than the
// larger radius) refreshes it, replacing it unless it is smaller (a partial view); the others
// are added. memory_s <= 0: the fresh obstacles only.
int UpdateObstacleMemory(const control::CircleObstacle* fresh, int num_fresh,
                         const control::Vector3d& sensor_W, double t, double half_angle,
                         double memory_s, ObstacleMemory* mem) {
  const double c = std::cos(sensor_W.z()), s = std::sin(sensor_W.z());
  int kept = 0;
  if (memory_s > 0.0) {
    for (int i = 0; i < mem->size; ++i) {
      const Eigen::Vector2d d = mem->obstacles[i].p_W - sensor_W.head<2>();
      const double bearing = std::atan2(-s * d.x() + c * d.y(), c * d.x() + s * d.y());
      if (std::abs(bearing) > half_angle && t - mem->seen_t[i] <= memory_s) {
        mem->obstacles[kept] = mem->obstacles[i];
        mem->seen_t[kept] = mem->seen_t[i];
        ++kept;
      }
    }
  }
  const int num_kept = kept;
  for (int j = 0; j < num_fresh; ++j) {
    const control::CircleObstacle& f = fresh[j];
    int match = -1;
    for (int i = 0; i < num_kept && match < 0; ++i) {
      const control::CircleObstacle& m = mem->obstacles[i];
      if ((m.p_W - f.p_W).norm() < m.r + f.r) match = i;
    }
    if (match >= 0) {
      if (f.r >= mem->obstacles[match].r) mem->obstacles[match] = f;
      mem->seen_t[match] = t;
    } else if (kept < mem->capacity) {
      mem->obstacles[kept] = f;
      mem->seen_t[kept] = t;
      ++kept;
    }
  }
  mem->size = kept;
  return kept;
}

control::Pose StartPose(const control::RobotModel& model, const Vector9d& q0) {
  control::KinematicsData kin;
  control::ComputeKinematics(model, q0, &kin);
  return kin.X_WE;
}

}  // namespace

RunInterrupted::RunInterrupted(std::string scenario, double t_s, double duration_s)
    : std::runtime_error([&] {
        char text[128];
        std::snprintf(text, sizeof text, "interrupted at t = %.3f s of %g s", t_s, duration_s);
        return scenario + ": " + text;
      }()),
      scenario_(std::move(scenario)),
      t_s_(t_s),
      duration_s_(duration_s) {}

std::vector<std::string> TimeseriesColumnNames(const Scenario& scenario) {
  return TimeseriesColumns(GroupsOf(scenario));
}

sim::World MakeWorld(const Scenario& scenario) {
  try {
    return sim::World(DeriveRunConfigs(scenario).world);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(scenario.source + ": sim: " + e.what(), scenario.source, 0, 0, "sim");
  } catch (const std::runtime_error& e) {
    throw ScenarioError(scenario.source +
                            ": the MuJoCo model of this scenario did not load (sim.model_path, "
                            "sim.scene_xml, environment): " +
                            e.what(),
                        scenario.source, 0, 0, "sim");
  }
}

RunSummary RunScenario(const Scenario& scenario, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();

  const control::RobotModel model = control::RobotModel::FromUrdfFile(
      control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame);
  sim::World world = MakeWorld(scenario);
  Vector9d q0;
  q0 << scenario.robot.base, scenario.robot.arm;
  world.Reset(q0);
  const sim::Scene scene(scenario.environment, world);
  std::optional<sim::VirtualHuman> human;
  if (scenario.human.enabled) human.emplace(scenario.human, world, scenario.seed);

  const RunConfigs configs = DeriveRunConfigs(scenario);
  control::WholeBodyController controller(model, configs.controller);
  // The trajectory is relative to the EE's start pose, as in the authors' scripts.
  const control::Trajectory trajectory(scenario.task.trajectory, StartPose(model, q0));
  const double dt = configs.world.control_period_s;

  // Experiment metrics, enabled by what the scenario holds: a table and a desired force give
  // the force-step figures (EE holding a point, Fig. 6) or the per-lap surface figures (EE on
  // a path, Fig. 7); a barrel gives the pushing figures (Fig. 11).
  const ColumnGroups groups = GroupsOf(scenario);
  const std::vector<std::string> columns = TimeseriesColumns(groups);

  // The lidar and the extraction (FACTS 3): a scan every 25 ms, its obstacles held until the
  // next one. The sensor pose comes from the measured base pose, as on the robot.
  std::optional<sim::Lidar> lidar;
  std::optional<control::ObstacleExtractor> extractor;
  const int capacity = scenario.lidar.capacity;
  // The extraction's output, the short-term obstacle memory, and what the controller gets.
  std::vector<control::CircleObstacle> fresh_buf(static_cast<std::size_t>(capacity));
  ObstacleMemory memory(2 * capacity);
  std::vector<control::CircleObstacle> seen(2 * static_cast<std::size_t>(capacity));
  int num_seen = 0;
  // Remembered obstacles are kept where the scan cannot see them whole: beyond the field of
  // view, or within 30 deg of its edge (a post cut by the edge gives a small circle at the
  // wrong place).
  const double memory_half_angle = 0.5 * configs.lidar.fov_rad - 30.0 * sim::kDeg;
  long last_scan = -1, scans = 0;
  double sum_seen = 0.0;
  if (configs.lidar_enabled) {
    const sim::LidarConfig& lidar_config = configs.lidar;
    lidar.emplace(world.model(), world.lidar_site_id(), lidar_config);
    lidar->Reset();
    extractor.emplace(scenario.lidar.extraction);
  }
  // Ground-truth clearance d_o = |p_o - p_b| - r_o - r_b of every post (the sim's, not the
  // lidar's), its minimum over the run, and the ticks below d_s.
  const std::vector<sim::ObstacleConfig>& posts = scenario.environment.obstacles;
  const double r_base = configs.controller.obstacles.base_radius;
  const double d_safe = configs.controller.obstacles.safety_distance;
  std::vector<double> min_clearance(posts.size(), std::numeric_limits<double>::infinity());
  long violation_ticks = 0;
  // The same for the chassis box itself (geom "chassis", its x-y half extents about the base
  // frame's origin), which reaches farther than r_b at its corners: < 0 means it touched a post.
  const int chassis = mj_name2id(world.model(), mjOBJ_GEOM, "chassis");
  const Eigen::Vector2d chassis_half =
      chassis >= 0 ? Eigen::Vector2d(world.model()->geom_size[3 * chassis],
                                     world.model()->geom_size[3 * chassis + 1])
                   : Eigen::Vector2d::Zero();
  double min_chassis_clearance = std::numeric_limits<double>::infinity();
  // Base travel and the human's force (Fig. 9).
  double base_distance = 0.0, sum_human_force = 0.0;
  Eigen::Vector2d base_start = q0.head<2>(), base_prev = base_start;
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
    push_metrics.emplace(configs.controller.push.goal_xy, configs.controller.push.f_threshold,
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
      timeseries.emplace((fs::path(options.out_dir) / "timeseries.csv").string(), columns);
      timing.emplace((fs::path(options.out_dir) / "timing.csv").string(),
                     std::vector<std::string>{"t_s", "solve_time_us"});
    }
  }
  std::vector<double> row(columns.size());

  const long ticks = std::lround(scenario.duration_s / dt);
  const long progress_every = std::max<long>(1, std::lround(0.1 / dt));
  TrackingMetrics metrics;
  control::ControllerInput in;

  if (options.observer) options.observer->OnStart(scenario, world);
  for (long k = 0; k < ticks; ++k) {
    const double t = k * dt;
    const sim::Measurement& m = world.Measure();
    if (lidar) {
      const sim::LidarScan& scan = lidar->Update(world.model(), world.data(), t);
      if (scan.sequence != last_scan) {
        last_scan = scan.sequence;
        ++scans;
        control::ScanView view = sim::ToScanView(scan);
        view.sensor_pose_W = control::SensorPoseFromBase(m.q.head<3>());
        const int fresh = extractor->Extract(view, fresh_buf.data(), capacity);
        for (int i = 0; i < fresh; ++i) fresh_buf[i].r += scenario.lidar.inflation_m;
        num_seen = UpdateObstacleMemory(fresh_buf.data(), fresh, view.sensor_pose_W, t,
                                        memory_half_angle, scenario.lidar.memory_s, &memory);
        for (int i = 0; i < num_seen; ++i) seen[i] = memory.obstacles[i];
      }
      in.obstacles = seen.data();
      in.num_obstacles = num_seen;
      sum_seen += num_seen;
    }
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
    non_finite_ticks += !out.u.allFinite();  // a non-finite state stops the run (CheckStable)

    // Ground truth at the tick's time: clearance to the posts, base travel.
    const Vector9d q_now = world.TrueQ();
    const Eigen::Vector2d p_base = q_now.head<2>();
    const double cos_b = std::cos(q_now[2]), sin_b = std::sin(q_now[2]);
    double clearance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < posts.size(); ++i) {
      const Eigen::Vector2d d_W = posts[i].position_m - p_base;
      const double d = d_W.norm() - posts[i].radius_m - r_base;
      min_clearance[i] = std::min(min_clearance[i], d);
      clearance = std::min(clearance, d);
      // The post's centre in the base frame, its distance to the box, minus its radius.
      const Eigen::Vector2d d_B(cos_b * d_W.x() + sin_b * d_W.y(),
                                -sin_b * d_W.x() + cos_b * d_W.y());
      const Eigen::Vector2d outside = (d_B.cwiseAbs() - chassis_half).cwiseMax(0.0);
      min_chassis_clearance = std::min(min_chassis_clearance, outside.norm() - posts[i].radius_m);
    }
    violation_ticks += clearance < d_safe;
    base_distance += (p_base - base_prev).norm();
    base_prev = p_base;
    sum_human_force += f_human.norm();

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
      if (groups.obstacles) {
        row[c++] = clearance;
        row[c++] = num_seen;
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
      options.observer->OnTick(
          TickView{t, &world, &ref, &m, &in, &out, lidar ? &lidar->scan() : nullptr});
    }
    world.Step();
    CheckStable(world, t + dt);
    if (options.progress && k % progress_every == 0) options.progress(t, scenario.duration_s);
    // At the end of the tick, so the run stops in a consistent state. Throwing unwinds the
    // CSV writers, which remove their temporary files.
    if (options.stop != nullptr && options.stop->load(std::memory_order_relaxed)) {
      throw RunInterrupted(scenario.name, (k + 1) * dt, scenario.duration_s);
    }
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
  if (!posts.empty()) {
    double worst = std::numeric_limits<double>::infinity();
    for (double d : min_clearance) worst = std::min(worst, d);
    summary.metrics.emplace_back("min_clearance_m", worst);
    for (std::size_t i = 0; i < posts.size(); ++i) {
      summary.metrics.emplace_back("min_clearance_" + std::to_string(i) + "_m", min_clearance[i]);
    }
    summary.metrics.emplace_back("clearance_violation_ticks", static_cast<double>(violation_ticks));
    summary.metrics.emplace_back("min_chassis_clearance_m", min_chassis_clearance);
  }
  if (lidar) {
    summary.metrics.emplace_back("lidar_scans", static_cast<double>(scans));
    summary.metrics.emplace_back("mean_obstacles_seen", ticks > 0 ? sum_seen / ticks : 0.0);
  }
  if (!posts.empty() || human) {
    // Where the EE ended relative to the reference's end, and how far the base went.
    const control::Pose X_end = world.TrueEePose();
    const control::Pose ref_end = trajectory.Evaluate(ticks * dt).pose;
    summary.metrics.emplace_back("final_pos_err_mm", 1e3 * (ref_end.p - X_end.p).norm());
    summary.metrics.emplace_back("final_ee_x_m", X_end.p.x());
    const Eigen::Vector2d p_end = world.TrueQ().head<2>();
    summary.metrics.emplace_back("base_distance_m", base_distance);
    summary.metrics.emplace_back("base_dx_m", p_end.x() - base_start.x());
  }
  if (human) {
    summary.metrics.emplace_back("mean_human_force_N", ticks > 0 ? sum_human_force / ticks : 0.0);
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
