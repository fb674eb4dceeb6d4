#include "mm/scenario/experiment/experiment.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "mm/control/kinematics.h"
#include "mm/scenario/robot/robot_runtime.h"
#include "mm/scenario/output/csv.h"
#include "mm/scenario/metrics/contact_metrics.h"
#include "mm/scenario/metrics/fault_metrics.h"
#include "mm/scenario/metrics/force_metrics.h"
#include "mm/scenario/metrics/obstacle_metrics.h"
#include "mm/scenario/metrics/push_metrics.h"
#include "mm/scenario/metrics/travel_metrics.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using control::VectorNd;

sim::World StartedWorld(const Scenario& scenario, const RunConfigs& configs) {
  sim::World world = MakeWorld(scenario, configs.world);
  world.Reset(StartConfiguration(scenario, world.dims()));
  return world;
}

control::Pose StartPose(const control::RobotModel& model, const VectorNd& q0) {
  control::KinematicsData kin;
  control::ComputeKinematics(model, q0, &kin);
  return kin.X_WE;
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

// The metrics of the table: force steps while the EE holds a point (Fig. 6), or per-lap
// force and path errors while it follows a path (Fig. 7).
std::unique_ptr<MetricAccumulator> TableMetrics(const Scenario& scenario,
                                                const control::Trajectory& trajectory) {
  const control::TrajectoryConfig& path_config = scenario.task.trajectory;
  if (path_config.type == control::TrajectoryType::kPoint) {
    std::vector<double> start, force;
    ForceSteps(scenario.task, &start, &force);
    return std::make_unique<ForceStepMetrics>(start, force, scenario.duration_s);
  }
  // The lap's desired x-y path, sampled finely (2000 points: < 0.02 mm chord error on the
  // paper's ellipse), for the geometric path error.
  std::vector<Eigen::Vector2d> path(2000);
  const double lap = path_config.duration_s;
  for (std::size_t i = 0; i < path.size(); ++i) {
    path[i] = trajectory.Evaluate(lap * static_cast<double>(i) / path.size()).pose.p.head<2>();
  }
  return std::make_unique<SurfaceMetrics>(lap, path_config.laps, std::move(path));
}

}  // namespace

PerceptionConfig PerceptionOf(const Scenario& scenario, const RunConfigs& configs) {
  PerceptionConfig p;
  p.sensor = configs.lidar;
  p.extraction = scenario.lidar.extraction;
  p.capacity = scenario.lidar.capacity;
  p.memory_s = scenario.lidar.memory_s;
  p.inflation_m = scenario.lidar.inflation_m;
  p.confirm_scans = scenario.lidar.confirm_scans;
  p.tracking = scenario.lidar.tracking;
  // Never forget what the dampers (8) act on: an edge within d_i of the base's footprint.
  const control::ObstacleDamperConfig& damper = configs.controller.obstacles;
  p.keep_within_m = damper.gains.influence_m + damper.footprint.Reach();
  return p;
}

Experiment::Experiment(const Scenario& scenario, const std::string& out_dir)
    : scenario_(scenario),
      parts_(PartsOf(scenario_)),
      out_dir_(out_dir),
      model_(ScenarioRobotModel(scenario_)),
      configs_(DeriveRunConfigs(scenario_)),
      world_(StartedWorld(scenario_, configs_)),
      scene_(scenario_.environment, world_),
      controller_(model_, configs_.controller),
      trajectory_(scenario_.task.trajectory,
                  StartPose(model_, StartConfiguration(scenario_, model_.dims()))),
      dt_(configs_.world.control_period_s),
      num_ticks_(std::lround(scenario_.duration_s / dt_)),
      base_estimator_(configs_.controller.watchdog, model_.dims()),
      last_u_(VectorNd::Zero(model_.n_u())) {
  if (parts_.human) human_.emplace(scenario_.human, world_, scenario_.seed);
  if (parts_.lidar) perception_.emplace(PerceptionOf(scenario_, configs_), world_);
  if (parts_.contacts()) contacts_.emplace(world_);
  if (parts_.posts) {
    // The chassis box (its x-y half extents about the base frame's origin).
    const std::optional<Eigen::Vector3d> chassis = world_.GeomSize("chassis");
    clearances_.emplace(scenario_.environment.obstacles,
                        configs_.controller.obstacles.footprint.base_radius_m,
                        chassis ? Eigen::Vector2d(chassis->head<2>()) : Eigen::Vector2d::Zero());
  }
  solids_.reserve(2);
  UpdateSolids();
  if (parts_.faults) {
    faults_.emplace(scenario_.faults, scenario_.seed,
                    configs_.controller.obstacles.gains.influence_m);
  }
  AddMetrics();
  OpenOutputs();
}

Experiment::~Experiment() = default;

// Metrics enabled by what the scenario holds, in the order of metrics.csv's columns.
void Experiment::AddMetrics() {
  auto tracking = std::make_unique<TrackingMetrics>();
  tracking_ = tracking.get();
  metrics_.push_back(std::move(tracking));
  if (parts_.table) metrics_.push_back(TableMetrics(scenario_, trajectory_));
  if (parts_.barrel) {
    const sim::PerturbationConfig& p = scenario_.environment.perturbation;
    metrics_.push_back(std::make_unique<PushMetrics>(configs_.controller.push.goal_xy_m,
                                                     configs_.controller.push.f_threshold_N,
                                                     p.enabled ? p.time_s : -1.0));
  }
  if (clearances_) {
    metrics_.push_back(std::make_unique<ClearanceMetrics>(
        clearances_->num_posts(), configs_.controller.obstacles.gains.safety_m));
  }
  if (contacts_) metrics_.push_back(std::make_unique<ContactMetrics>(contacts_->num_posts() > 0));
  if (perception_) metrics_.push_back(std::make_unique<PerceptionMetrics>());
  if (parts_.posts || parts_.human) {
    metrics_.push_back(std::make_unique<TravelMetrics>(scenario_.robot.base.head<2>()));
  }
  if (human_) metrics_.push_back(std::make_unique<HumanForceMetrics>());
  if (faults_) {
    metrics_.push_back(
        std::make_unique<FaultMetrics>(scenario_.faults, configs_.controller.bounds));
  }
  metrics_.push_back(std::make_unique<SimHealthMetrics>());
}

void Experiment::OpenOutputs() {
  if (out_dir_.empty()) return;
  fs::create_directories(out_dir_);
  if (scenario_.outputs.states) {
    states_ = std::make_unique<StateRecordWriter>((fs::path(out_dir_) / "states.bin").string(), world_);
  }
  if (!scenario_.outputs.timeseries) return;
  timeseries_.emplace((fs::path(out_dir_) / "timeseries.csv").string(),
                      TimeseriesColumns(parts_));
  timing_.emplace((fs::path(out_dir_) / "timing.csv").string(), TimingColumns());
}

void Experiment::Tick(RunObserver* observer) {
  Sense();
  Act(controller_.Update(input_), observer);
}

const control::ControllerInput& Experiment::Sense() {
  if (sensed_tick_ == tick_) return input_;
  sensed_tick_ = tick_;
  const double t = tick_ * dt_;
  const sim::Measurement& m = world_.Measure();
  // What the controller sees: the measurement, stamped, after the injected faults.
  measured_ = m;
  input_.t = t;
  input_.stamp.base = m.t;
  input_.stamp.joints = m.t;
  input_.stamp.wrench = m.t_ft;  // obstacles: the scan's, below (no lidar: not checked)
  if (faults_) {
    faults_->BeginTick(t);
    faults_->ApplyToMeasurement(&measured_, &input_.stamp);
  }
  input_.q = measured_.q;
  input_.w_ee = measured_.w_ee;
  record_.new_scan = false;
  if (perception_) {
    // The scan is placed where the controller believes the base is: the motion capture when
    // it is fresh and plausible, else the odometry (mm/control/watchdog.h).
    const control::Vector3d base = base_estimator_.BaseEstimate(input_, last_u_);
    FaultInjector* faults = faults_ ? &*faults_ : nullptr;
    record_.new_scan = perception_->Update(&world_, base, t, faults);
    input_.obstacles = perception_->obstacles();
    input_.num_obstacles = perception_->num_obstacles();
    input_.stamp.obstacles = perception_->stamp();
    base_estimator_.Check(input_, last_u_);  // as the controller's watchdog will
  }
  UpdateSolids();
  ref_ = trajectory_.Evaluate(t);
  input_.desired = ref_.pose;
  input_.V_d = ref_.twist;
  input_.w_d = DesiredWrench(scenario_.task, t);
  return input_;
}

void Experiment::Act(const control::ControllerOutput& out, RunObserver* observer) {
  if (sensed_tick_ != tick_) Sense();
  const double t = tick_ * dt_;
  last_u_ = out.u;
  if (!faults_) {
    world_.SetCommand(out.u);
  } else if (!faults_->DropCommand()) {  // a lost command: the servo keeps the previous one
    world_.SetLatencyTicks(faults_->LatencyTicks(configs_.world.actuation.latency_ticks));
    world_.SetCommand(out.u);
  }
  // Scripted forces for the coming step; the controller knows nothing of them.
  scene_.ApplyDisturbances(t, &world_);
  const Eigen::Vector3d f_human =
      human_ ? human_->Apply(t, dt_, &world_) : Eigen::Vector3d::Zero().eval();

  Record(t, measured_, ref_, out, f_human);
  for (const std::unique_ptr<MetricAccumulator>& metric : metrics_) metric->Add(record_);
  if (timeseries_ && tick_ % scenario_.outputs.timeseries_every == 0) {
    timeseries_->Append(record_);
    timing_->Append(record_);
  }
  if (observer) {
    observer->OnTick(TickView{t, &world_, &ref_, &measured_, &input_, &out,
                              perception_ ? &perception_->scan() : nullptr});
  }
  // Moving posts where they are when the step ends: the physics meets them there, and the
  // next tick's scan and metrics see them there.
  scene_.MoveObstacles(t + dt_, &world_);
  world_.Step();
  if (states_) {
    states_->Append(TickView{t, &world_, &ref_, &measured_, &input_, &out,
                             perception_ ? &perception_->scan() : nullptr},
                    active_faults());
  }
  ++tick_;
  CheckStable(t + dt_);
}

// Ground truth at the tick's time (the paper used Vicon and encoders) beside what the
// controller measured and did.
void Experiment::Record(double t, const sim::Measurement& m, const control::TrajectorySample& ref,
                        const control::ControllerOutput& out, const Eigen::Vector3d& f_human) {
  TickRecord& r = record_;
  r.t = t;
  r.q = world_.TrueQ();
  r.output = &out;
  r.ee_desired = ref.pose;
  r.ee = world_.TrueEePose();
  r.pos_err_m = (ref.pose.p - r.ee.p).norm();
  r.ori_err_rad = RotationAngle(ref.pose.q, r.ee.q);
  r.w_measured = m.w_ee;
  r.f_desired_N = PressForce(input_.w_d);
  r.f_measured_N = PressForce(m.w_ee);
  r.f_table_N = scene_.TableContactForce(world_);
  r.barrel = scene_.BarrelPose(world_);
  if (parts_.barrel) {
    r.barrel_yaw_rad = scene_.BarrelYaw(world_);
    r.f_barrel_N = scene_.BarrelContactForce(world_);
    r.push_contact = out.push_contact;
    r.n_push = out.n_push;
    r.perturbation_on = scene_.PerturbationActive(t);
  }
  if (clearances_) {
    const sim::ClearanceSample& c = clearances_->Measure(r.q.head<3>(), t);
    r.clearance_m = c.nearest_m;
    r.chassis_clearance_m = c.chassis_m;
    r.post_clearances_m = c.per_post_m.data();
  }
  r.obstacles_seen = perception_ ? perception_->num_obstacles() : 0;
  if (contacts_) {
    const sim::ContactSample contact = contacts_->Measure(world_);
    r.obstacle_contacts = contact.contacts;
    r.arm_clearance_m = contact.arm_clearance_m;
  }
  r.fault_active = faults_ ? faults_->active() : 0;
  r.f_human_N = f_human;
  if (human_) r.leader_m = human_->Leader(t);
}

// The table (a box from the floor to its top: the arm must not reach under it either) and the
// barrel where it truly is (tracked, as the paper tracks the base), for the arm's dampers.
// Both are the contact tasks' targets: the tool may touch them. No allocation (reserved).
void Experiment::UpdateSolids() {
  const ControllerSettings& c = scenario_.controller;
  if (!c.arm_avoidance.enabled) return;
  solids_.clear();
  const sim::TableConfig& table = scenario_.environment.table;
  if (table.enabled && c.arm_avoids_table) {
    control::SolidObstacle box;
    box.p_W << table.center_m, 0.5 * table.height_m;
    box.half << 0.5 * table.size_m, 0.5 * table.height_m;
    box.tool_target = true;
    solids_.push_back(box);
  }
  const sim::BarrelConfig& barrel = scenario_.environment.barrel;
  if (barrel.enabled && c.arm_avoids_barrel) {
    control::SolidObstacle drum;
    drum.shape = control::SolidObstacle::Shape::kUprightCylinder;
    drum.p_W = scene_.BarrelPose(world_).p;
    drum.half << barrel.radius_m, barrel.radius_m, 0.5 * barrel.height_m;
    drum.tool_target = true;
    solids_.push_back(drum);
  }
  input_.solids = solids_.data();
  input_.num_solids = static_cast<int>(solids_.size());
}

// A blown-up simulation is no result: MuJoCo resets a state it finds non-finite or huge (and
// warns), so the run would go on from the reset pose. Stop it with what happened instead.
void Experiment::CheckStable(double t) const {
  if (!world_.Diverged()) return;
  char when[64];
  std::snprintf(when, sizeof when, "%.3f", t);
  throw std::runtime_error(std::string("the simulation became unstable at t = ") + when +
                           " s (MuJoCo found a non-finite or huge state); check the scenario's "
                           "sim section, scene sizes and the robot's start");
}

RunSummary Experiment::Finish() {
  EndRecord end;
  end.t = tick_ * dt_;
  end.q = world_.TrueQ();
  end.ee = world_.TrueEePose();
  end.ee_desired = trajectory_.Evaluate(end.t).pose;
  end.mujoco_warnings = world_.data_warning_count();
  RunSummary summary;
  summary.name = scenario_.name;
  summary.out_dir = out_dir_;
  for (const std::unique_ptr<MetricAccumulator>& metric : metrics_) {
    metric->End(end);
    metric->Write(&summary.metrics);
  }
  summary.ticks = tracking_->ticks();
  summary.qp_failures = tracking_->health().qp_failures();
  summary.watchdog_stops = tracking_->health().watchdog_stops();
  summary.status = std::string(tracking_->health().Status());
  summary.sim_time_s = end.t;
  if (timeseries_) {
    timeseries_->Commit();
    timing_->Commit();
  }
  if (states_) states_->Commit();
  if (!out_dir_.empty() && scenario_.outputs.metrics) {
    WriteMetricsCsv((fs::path(out_dir_) / "metrics.csv").string(), summary.metrics);
  }
  return summary;
}

}  // namespace mm::scenario
