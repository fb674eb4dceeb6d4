// The scenario schema, declared once (internal to mm::scenario). Each key is one call on an
// archive `a`, with its name, its C++ member, its range or choices, unit and doc string; the
// cross-field rules of a section are a.Rule calls. Four archives walk this declaration: the
// reader (scenario_loader.h), the writer (ToYaml), the JSON Schema and the reference doc
// (schema.h), as Drake's Serialize(Archive*) does. Adding a key means one call here plus its
// use; the order of the calls is the order of the written file and of "[valid: ...]".
#pragma once

#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "scenario/schema/field_spec.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/config.h"
#include "scenario/schema/scenario_loader_limits.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario::detail {

using control::EnumChoices;

// ---- Cross-field rules (scenario_rules.cc): an empty RuleError when the rule holds ----------

RuleError LapsWithinLongestRun(const control::TrajectoryConfig& t);
RuleError ScheduleTimesIncrease(const std::vector<WrenchStep>& schedule);

// ---- Sections -----------------------------------------------------------------------------------

template <class A>
void RobotFields(A& a, RobotStart& r) {
  // 10 km is far beyond any scene; at 1e12 m MuJoCo found the inertia singular.
  a.String("model", &r.model,
           "a robot of models/robots (mmsim robots lists them); \"\": the UR10 on the Ridgeback "
           "with its curated MJCF");
  a.template Vector<3>("base", &r.base, {Between(-1e4, 1e4), "m, m, rad", "x, y, yaw of the base"});
  a.Arm("arm", &r,
        "a home name of the robot or one joint angle per arm joint (rad; the default robot: "
        "six, DH convention)");
}

// The sections of mm::control's configs: each config declares its own keys next to its struct
// (Fields in its header); a section adds the controller's switch and row budget around them.
template <class A>
void ObstacleDamperFields(A& a, ControllerSettings& c) {
  a.Bool("enabled", &c.avoid_obstacles, "obstacle velocity dampers (8) on");
  control::Fields(a, c.obstacles);
  a.Integer("max_rows", &c.max_obstacle_rows, control::kObstacleRowsSpec);
}

template <class A>
void ArmAvoidanceFields(A& a, ControllerSettings& c) {
  control::Fields(a, c.arm_avoidance);
  a.Bool("table", &c.arm_avoids_table, "the scene's table (the tool may touch it)");
  a.Bool("barrel", &c.arm_avoids_barrel, "the scene's barrel (the tool may touch it)");
  a.Integer("max_rows", &c.max_arm_rows, control::kArmRowsSpec);
}

template <class A>
void JointLimitFields(A& a, ControllerSettings& c) {
  a.Bool("enabled", &c.limit_joints, "arm position dampers on");
  control::Fields(a, c.joint_limits);
}

template <class A>
void ControllerFields(A& a, ControllerSettings& c) {
  a.template Vector<6>("Q", &c.Q_diag, control::kQDiagSpec);
  a.template Vector<9>("R", &c.R_diag, control::kRDiagSpec);
  a.template Vector<6>("Kp", &c.Kp_diag,
                       {kNonNegative, "1/s", "diagonal of Kp (pose, admittance, push)", true});
  a.template Vector<6>("Kf", &c.Kf_diag,
                       {kNonNegative, "(m/s)/N, (rad/s)/(N m)", "diagonal of Kf (7)", true});
  a.Number("max_force_error_N", &c.max_force_error_N, control::kMaxForceErrorSpec);
  a.Number("max_torque_error_Nm", &c.max_torque_error_Nm, control::kMaxTorqueErrorSpec);
  a.Section("bounds", "symmetric velocity bounds, u_min = -u_max", [&](auto& b) {
    b.template Vector<3>("base", &c.bounds.base, {kNonNegative, "m/s, m/s, rad/s", "base"});
    b.template Vector<6>("arm_radps", &c.bounds.arm, {kNonNegative, "rad/s", "arm joints", true});
  });
  a.Section("manipulability", "the secondary objective (11), (12)", [&](auto& m) {
    m.Enum("mode", &c.manipulability, "a manipulability mode",
           EnumChoices<control::ManipulabilityMode, 3>(), "off, in the objective, or a 2nd QP");
    m.Number("weight", &c.manipulability_weight, control::kManipulabilityWeightSpec);
  });
  a.Section("obstacles", "velocity dampers (8)", [&](auto& o) { ObstacleDamperFields(o, c); });
  a.Section("joint_limits", "arm position dampers", [&](auto& j) { JointLimitFields(j, c); });
  a.Section("arm_avoidance", "arm and tool collision dampers (mm/control/arm_collision.h)",
            [&](auto& o) { ArmAvoidanceFields(o, c); });
  a.Section("push", "the pushing task (13)-(15)", [&](auto& p) { control::PushFields(p, c.push); });
  a.Section("qp", "the active-set QP solver", [&](auto& q) {
    q.Integer("max_iterations", &c.qp.max_iterations, {1, 1000000, "active-set changes"});
    q.Bool("warm_start", &c.qp.warm_start, "start from the previous active set");
  });
  a.Section("watchdog", "stale and implausible inputs (mm/control/watchdog.h)",
            [&](auto& w) { control::Fields(w, c.watchdog); });
}

// The trajectory's keys (mm/control/trajectory.h), within the scenario's longest run.
template <class A>
void TrajectoryFields(A& a, control::TrajectoryConfig& t) {
  control::Fields(a, t, kLapDuration);
  a.Rule("laps * duration_s <= 1e6 s", [&] { return LapsWithinLongestRun(t); });
}

template <class A>
void TaskFields(A& a, TaskSettings& t) {
  a.Enum("mode", &t.mode, "a task mode", EnumChoices<control::TaskMode, 3>(),
         "where V_ref comes from");
  a.Section("trajectory", "the desired EE trajectory",
            [&](auto& r) { TrajectoryFields(r, t.trajectory); });
  a.template Vector<6>("wrench_d", &t.wrench_d, {kAny, "N, N m", "desired wrench, world frame"});
  a.List("wrench_schedule", &t.wrench_schedule,
         ListSpec{"steps", "a list of steps {t_s: seconds, wrench: [fx, fy, fz, tx, ty, tz]}",
                  "piecewise-constant w_d(t); empty: wrench_d throughout", kMaxListItems, true},
         [](auto& s, WrenchStep& step) {
           s.Number("t_s", &step.t_s, {kNonNegative, "s", "start of the step", kScheduleTime});
           s.template Vector<6>("wrench", &step.wrench, {kAny, "N, N m", "w_d from t_s on"});
         });
  a.Rule("wrench_schedule times strictly increase",
         [&] { return ScheduleTimesIncrease(t.wrench_schedule); });
}

// The world's timestep, in a scenario always a divisor of the one control period.
inline const NumberSpec kScenarioTimestep = [] {
  NumberSpec s = sim::kTimestepSpec;
  s.check = [](double v) { return sim::DividesPeriod(v, sim::kControlPeriodS); };
  return s;
}();

// The sim section: the world's settings (mm/sim/config.h declares each), flat.
template <class A>
void SimFields(A& a, SimSettings& w) {
  a.Path("model_path", &w.model_path, "MJCF file, relative to the scenario file; \"\": built-in");
  a.String("scene_xml", &w.scene_xml, "extra MJCF inserted before </worldbody>");
  a.Number("timestep_s", &w.timestep_s, kScenarioTimestep);
  sim::Fields(a, w.actuation);
  a.Number("ft_rate_hz", &w.ft_rate_hz, sim::kFtRateSpec);
  a.Number("foam_stiffness_N_per_m", &w.foam_stiffness_N_per_m, sim::kFoamStiffnessSpec);
}

template <class A>
void LidarFields(A& a, Scenario& s) {
  LidarSettings& l = s.lidar;
  control::ObstacleExtractionConfig& x = l.extraction;
  a.OptionalBool("enabled", &l.explicit_enabled, !s.environment.obstacles.empty(),
                 "whether environment.obstacles is not empty", "scan and extract obstacles");
  a.OptionalBool("noise", &l.explicit_noise, s.noise.enabled, "noise.enabled", "range noise on");
  sim::ScanFields(a, l.sensor);
  a.Enum("method", &x.method, "an extraction method", control::ExtractionChoices(),
         "scan to circles");
  NumberSpec max_distance = control::kMaxDistanceSpec;
  max_distance.mirror = &x.buckets.max_distance_m;  // one key sets both methods'
  a.Number("max_distance_m", &x.clusters.max_distance_m, max_distance);
  a.Number("gap_m", &x.clusters.gap_m, control::kGapSpec);
  a.Number("max_object_size_m", &x.clusters.max_object_size_m, control::kMaxObjectSizeSpec);
  a.Integer("num_buckets", &x.buckets.num_buckets, control::kNumBucketsSpec);
  a.Number("bucket_radius_m", &x.buckets.obstacle_radius_m, control::kBucketRadiusSpec);
  a.Integer("capacity", &l.capacity, {1, 256, "obstacles kept per scan (the nearest)"});
  a.Number("memory_s", &l.memory_s, {kNonNegative, "s", "obstacles behind the base kept so long"});
  a.Number("inflation_m", &l.inflation_m, {kNonNegative, "m", "added to every extracted radius"});
  a.Integer("confirm_scans", &l.confirm_scans,
            {1, 100, "successive scans a return must appear in to become an obstacle"});
  control::Fields(a, l.tracking);
  a.Rule("range_max_m > range_min_m = 0.06", [&] {
    return sim::RangeBeyondMinimum(l.sensor.range_max_m, sim::LidarConfig{}.range_min_m);
  });
}

template <class A>
void OutputFields(A& a, OutputSettings& o) {
  a.Bool("timeseries", &o.timeseries, "write the per-tick CSV");
  a.Bool("metrics", &o.metrics, "write metrics.csv");
  a.Integer("timeseries_every", &o.timeseries_every, {1, 1000000, "write every Nth tick"});
  a.Bool("states", &o.states, "write states.bin: every tick's state, for mmsim view --replay");
}

// ---- Faults (fault_rules.cc holds their choices and rules) ----------------------------------

// Each type's name and parameters, `current`'s own for its type (so that the writer and the
// reference find the current type by ==), defaults for the others.
std::vector<std::pair<std::string, FaultParams>> FaultTypeChoices(const FaultParams& current);
RuleError SectorIncreases(const FaultSpec& f);

template <class A>
void ParamFields(A&, LidarBlackoutParams&) {}
template <class A>
void ParamFields(A& a, LidarGhostsParams& p) {
  a.Integer("count", &p.count, {1, 1081, "lidar_ghosts: spurious returns per scan"});
}
template <class A>
void ParamFields(A& a, LidarOcclusionParams& p) {
  a.template Vector<2>(
      "sector_rad", &p.sector_rad,
      {Between(-M_PI, M_PI), "rad",
       "lidar_occlusion: [from, to] beam bearings (0 ahead, ccw) giving no return"});
}
template <class A>
void ParamFields(A& a, FtSpikeParams& p) {
  a.template Vector<3>("force_N", &p.force_N,
                       {kAny, "N", "ft_spike: impulse on w_ee (world frame, w_ee's convention)"});
  a.Number("spike_every_s", &p.spike_every_s,
           {kNonNegative, "s", "ft_spike: one-sample impulse every so long; 0: only at t_s"});
}
template <class A>
void ParamFields(A&, FtFreezeParams&) {}
template <class A>
void ParamFields(A& a, FtBiasDriftParams& p) {
  a.template Vector<3>("drift_N_per_s", &p.drift_N_per_s,
                       {kAny, "N/s", "ft_bias_drift: force offset rate (world frame)"});
}
template <class A>
void ParamFields(A&, MocapDropoutParams&) {}
template <class A>
void ParamFields(A& a, MocapJumpParams& p) {
  a.template Vector<3>("offset", &p.offset,
                       {kAny, "m, m, rad", "mocap_jump: dx, dy, dyaw added to the base pose"});
}
template <class A>
void ParamFields(A& a, EncoderFreezeParams& p) {
  a.Integer("joint", &p.joint, {1, 6, "encoder_freeze: the arm joint whose reading holds"});
}
template <class A>
void ParamFields(A& a, CommandDropParams& p) {
  a.Number("probability", &p.probability,
           {Between(0.0, 1.0), "", "command_drop: chance that a period's command is lost"});
}
template <class A>
void ParamFields(A& a, LatencyJitterParams& p) {
  a.Integer("max_ticks", &p.max_ticks,
            {1, sim::kMaxLatencyTicks, "latency_jitter: command delay drawn in [1, max_ticks]"});
}

class Loader;  // the reader (scenario_loader.h)

// The FaultType whose parameters P holds.
template <typename P, std::size_t I = 1>
constexpr FaultType FaultTypeOf() {
  if constexpr (std::is_same_v<P, std::variant_alternative_t<I, FaultParams>>) {
    return static_cast<FaultType>(I - 1);
  } else {
    return FaultTypeOf<P, I + 1>();
  }
}

// Shows the reader another type's parameter keys as keys it refuses, naming whose they are:
// a fault takes its own type's parameters only, and its type comes first.
template <class A, typename P>
class OtherTypeKeys {
 public:
  OtherTypeKeys(A& a, const FaultSpec& f) : a_(a), f_(f) {}
  void Integer(const char* k, int*, const IntSpec&) { Refuse(k); }
  void Number(const char* k, double*, const NumberSpec&) { Refuse(k); }
  template <int N>
  void Vector(const char* k, Eigen::Matrix<double, N, 1>*, const VectorSpec&) {
    Refuse(k);
  }

 private:
  void Refuse(const char* k) {
    static const std::vector<std::pair<std::string, int>> kNoChoice;
    const std::string owner(ToString(FaultTypeOf<P>()));
    const std::string what =
        f_.has_type() ? "no " + std::string(k) + " in a " + std::string(ToString(f_.type())) +
                            " fault (" + k + " is a parameter of " + owner + ")"
                      : "type before " + std::string(k) + " (the type decides the parameters)";
    int unused = 0;
    a_.Enum(k, &unused, what.c_str(), kNoChoice, "");
  }
  A& a_;
  const FaultSpec& f_;
};

// The keys of P's type: bound to f's parameters when f is of that type; refused by the reader
// otherwise; every type's, with their defaults, for a FaultSpec with no type yet (the key list
// of the reader, the JSON Schema, the reference). The writer writes f's own only.
template <class A, typename P>
void TypeParamFields(A& a, FaultSpec& f) {
  if (P* own = std::get_if<P>(&f.params)) {
    ParamFields(a, *own);
  } else if constexpr (std::is_same_v<A, Loader>) {
    OtherTypeKeys<A, P> refuse(a, f);
    P unused;
    ParamFields(refuse, unused);
  } else if (!f.has_type()) {
    P defaults;
    ParamFields(a, defaults);
  }
}

template <class A, std::size_t... I>
void EveryTypeParamFields(A& a, FaultSpec& f, std::index_sequence<I...>) {
  (TypeParamFields<A, std::variant_alternative_t<I + 1, FaultParams>>(a, f), ...);
}

// One fault of the `faults:` list (faults.h): its type, window and its type's parameters.
template <class A>
void FaultFields(A& a, FaultSpec& f) {
  a.Enum("type", &f.params, "a fault type", FaultTypeChoices(f.params),
         "what goes wrong; given first, it decides which parameters below the fault takes");
  a.Number("t_s", &f.t_s, {kNonNegative, "s", "start", kScheduleTime});
  a.Number("duration_s", &f.duration_s,
           {kPositive, "s", "active for t in [t_s, t_s + duration_s)", kScheduleTime});
  EveryTypeParamFields(a, f, std::make_index_sequence<kNumFaultTypes>());
  a.Number("recovery_s", &f.recovery_s,
           {kNonNegative, "s", "allowed after the end to recover (post_fault_pos_rms_mm)"});
  a.Rule("sector_rad[0] < sector_rad[1]", [&] { return SectorIncreases(f); });
}

// The faults section: its own function, apart from the controller's keys.
template <class A>
void FaultListFields(A& a, Scenario& s) {
  a.List("faults", &s.faults,
         ListSpec{"faults", "a list of faults {type: ..., t_s: s, duration_s: s, ...}",
                  "injected sensor and actuation faults; empty: none", kMaxFaults, false, "type"},
         [](auto& f, FaultSpec& fault) { FaultFields(f, fault); });
}

// The whole file.
template <class A>
void ScenarioFields(A& a, Scenario& s) {
  a.String("name", &s.name,
           "the run folder's name: letters, digits, '_', '-', '.' (not first); default: the file "
           "stem");
  a.String("description", &s.description, "free text");
  a.Number("duration_s", &s.duration_s, {kPositive, "s", "simulated time", kRunDuration});
  a.Seed("seed", &s.seed, "noise seed of the world, the lidar and the human");
  a.Section("robot", "the robot and where it starts", [&](auto& r) { RobotFields(r, s.robot); });
  a.Section("controller", "the whole-body controller",
            [&](auto& c) { ControllerFields(c, s.controller); });
  a.Section("task", "what the end effector does", [&](auto& t) { TaskFields(t, s.task); });
  a.Section("sim", "the simulator", [&](auto& w) { SimFields(w, s.sim); });
  a.Section("noise", "sensor noise", [&](auto& n) { sim::Fields(n, s.noise); });
  a.Section("environment", "scene parts", [&](auto& e) { sim::Fields(e, s.environment); });
  a.Section("human", "a virtual human", [&](auto& h) { sim::Fields(h, s.human); });
  a.Section("outputs", "what a run writes", [&](auto& o) { OutputFields(o, s.outputs); });
  a.Section("lidar", "obstacle sensing", [&](auto& l) { LidarFields(l, s); });
  FaultListFields(a, s);
}

}  // namespace mm::scenario::detail
