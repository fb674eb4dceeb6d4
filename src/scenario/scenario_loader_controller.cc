#include <string>
#include <utility>
#include <vector>

#include "scenario_loader.h"
#include "scenario_loader_limits.h"

namespace mm::scenario::detail {
namespace {

using control::Vector6d;

// (name, value) for each of the Count values of a mm::control enum, named by control::ToString.
template <typename E, int Count>
std::vector<std::pair<std::string, E>> EnumChoices() {
  std::vector<std::pair<std::string, E>> out;
  for (int i = 0; i < Count; ++i) {
    const E e = static_cast<E>(i);
    out.emplace_back(std::string(control::ToString(e)), e);
  }
  return out;
}

}  // namespace

void Loader::LoadController(const YAML::Node& n, control::ControllerConfig* c) {
  CheckMap(n, "controller",
           {"Q", "R", "Kp", "Kf", "max_force_error_N", "max_torque_error_Nm", "bounds",
            "manipulability", "obstacles", "joint_limits", "push", "qp"});
  ForEach(
      n, "controller", [&](const std::string& key, const YAML::Node& v, const std::string& path) {
        if (key == "Q") {
          c->Q_diag = Vector<6>(v, path, kNonNegative, true);
        } else if (key == "R") {
          c->R_diag = Vector<9>(v, path, kPositive, true);
        } else if (key == "Kp") {
          // One gain for all three tasks: a scenario runs one task, and the paper uses one Kp.
          const Vector6d kp = Vector<6>(v, path, kNonNegative, true);
          c->pose.Kp = kp.asDiagonal();
          c->admittance.Kp = kp.asDiagonal();
          c->push.Kp = kp.asDiagonal();
        } else if (key == "Kf") {
          c->admittance.Kf = Vector<6>(v, path, kNonNegative, true).asDiagonal();
        } else if (key == "max_force_error_N") {
          c->admittance.max_force_error = Number(v, path, kPositive);
        } else if (key == "max_torque_error_Nm") {
          c->admittance.max_torque_error = Number(v, path, kPositiveOrInf);
        } else if (key == "bounds") {
          CheckMap(v, path, {"base", "arm"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& b, const std::string& p) {
            if (k == "base") {
              c->bounds.u_max.head<3>() = Vector<3>(b, p, kNonNegative);
            } else {
              c->bounds.u_max.tail<6>() = Vector<6>(b, p, kNonNegative, true);
            }
          });
          c->bounds.u_min = -c->bounds.u_max;
        } else if (key == "manipulability") {
          CheckMap(v, path, {"mode", "weight"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& m, const std::string& p) {
            if (k == "mode") {
              c->manipulability = Enum(m, p, "a manipulability mode",
                                       EnumChoices<control::ManipulabilityMode, 3>());
            } else {
              c->manipulability_weight = Number(m, p, kNonNegative);
            }
          });
        } else if (key == "obstacles") {
          CheckMap(v, path,
                   {"enabled", "influence_m", "safety_m", "xi", "base_radius_m", "max_rows"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& o, const std::string& p) {
            if (k == "enabled") c->avoid_obstacles = Bool(o, p);
            if (k == "influence_m") c->obstacles.influence_distance = Number(o, p, kPositive);
            if (k == "safety_m") c->obstacles.safety_distance = Number(o, p, kPositive);
            if (k == "xi") c->obstacles.xi = Number(o, p, kPositive);
            if (k == "base_radius_m") c->obstacles.base_radius = Number(o, p, kNonNegative);
            if (k == "max_rows") c->max_obstacle_rows = static_cast<int>(Integer(o, p, 0, 256));
          });
          if (!(c->obstacles.safety_distance < c->obstacles.influence_distance)) {
            const std::string p = ChildPath(path, "safety_m");
            FailAt(KeyMark(p), p,
                   "expected safety_m < influence_m = " +
                       FormatNumber(c->obstacles.influence_distance) + ", found " +
                       FormatNumber(c->obstacles.safety_distance));
          }
        } else if (key == "joint_limits") {
          CheckMap(v, path,
                   {"enabled", "influence_rad", "safety_rad", "xi", "q_min_rad", "q_max_rad"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& o, const std::string& p) {
            if (k == "enabled") c->limit_joints = Bool(o, p);
            if (k == "influence_rad") c->joint_limits.influence = Number(o, p, kPositive);
            if (k == "safety_rad") c->joint_limits.safety = Number(o, p, kNonNegative);
            if (k == "xi") c->joint_limits.xi = Number(o, p, kPositive);
            if (k == "q_min_rad") c->joint_limits.q_min = Vector<6>(o, p, kAny);
            if (k == "q_max_rad") c->joint_limits.q_max = Vector<6>(o, p, kAny);
          });
          const control::JointLimitDamperConfig& jl = c->joint_limits;
          if (!(jl.safety < jl.influence)) {
            const std::string p = ChildPath(path, "safety_rad");
            FailAt(KeyMark(p), p,
                   "expected safety_rad < influence_rad = " + FormatNumber(jl.influence) +
                       ", found " + FormatNumber(jl.safety));
          }
          for (int j = 0; j < 6; ++j) {
            if (jl.q_max[j] - jl.q_min[j] > 2.0 * jl.safety) continue;
            const std::string p = IndexPath(ChildPath(path, "q_max_rad"), j);
            FailAt(KeyMark(p), p,
                   "expected q_max_rad[" + std::to_string(j) + "] > q_min_rad[" +
                       std::to_string(j) +
                       "] + 2 safety_rad = " + FormatNumber(jl.q_min[j] + 2.0 * jl.safety) +
                       ", found " + FormatNumber(jl.q_max[j]));
          }
        } else if (key == "push") {
          CheckMap(
              v, path,
              {"v_push", "alpha_push", "alpha_f", "f_threshold_N", "goal", "goal_tolerance_m"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& o, const std::string& p) {
            if (k == "v_push") c->push.v_push = Number(o, p, kNonNegative);
            if (k == "alpha_push") c->push.alpha_push = Number(o, p, Between(-1.0, 0.0));
            if (k == "alpha_f") c->push.alpha_f = Number(o, p, Between(0.0, 1.0));
            if (k == "f_threshold_N") c->push.f_threshold = Number(o, p, kNonNegative);
            if (k == "goal") c->push.goal_xy = Vector<2>(o, p, kAny);
            if (k == "goal_tolerance_m") c->push.goal_tolerance = Number(o, p, kPositive);
          });
        } else if (key == "qp") {
          CheckMap(v, path, {"max_iterations", "warm_start"});
          ForEach(v, path, [&](const std::string& k, const YAML::Node& o, const std::string& p) {
            if (k == "max_iterations") {
              c->qp.max_iterations = static_cast<int>(Integer(o, p, 1, 1000000));
            } else {
              c->qp.warm_start = Bool(o, p);
            }
          });
        }
      });
}

void Loader::LoadTask(const YAML::Node& n, TaskSettings* t) {
  CheckMap(n, "task", {"mode", "trajectory", "wrench_d", "wrench_schedule"});
  ForEach(n, "task", [&](const std::string& key, const YAML::Node& v, const std::string& path) {
    if (key == "mode") {
      t->mode = Enum(v, path, "a task mode", EnumChoices<control::TaskMode, 3>());
    } else if (key == "trajectory") {
      LoadTrajectory(v, path, &t->trajectory);
    } else if (key == "wrench_d") {
      t->wrench_d = Vector<6>(v, path, kAny);
    } else if (key == "wrench_schedule") {
      LoadWrenchSchedule(v, path, &t->wrench_schedule);
    }
  });
}

void Loader::LoadWrenchSchedule(const YAML::Node& n, const std::string& path,
                                std::vector<WrenchStep>* schedule) {
  if (!n.IsSequence()) {
    Expected(n, path, "a list of steps {t_s: seconds, wrench: [fx, fy, fz, tx, ty, tz]}");
  }
  CheckListLength(n, path, kMaxListItems, "steps", kListWhy);
  schedule->clear();
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = IndexPath(path, static_cast<int>(i));
    RecordMark(p, n[i].Mark());
    CheckMap(n[i], p, {"t_s", "wrench"});
    WrenchStep step;
    bool has_t = false, has_wrench = false;
    ForEach(n[i], p, [&](const std::string& k, const YAML::Node& v, const std::string& kp) {
      if (k == "t_s") {
        step.t_s = Number(v, kp, kNonNegative, kScheduleTime);
        has_t = true;
      } else {
        step.wrench = Vector<6>(v, kp, kAny);
        has_wrench = true;
      }
    });
    if (!has_t || !has_wrench) {
      Fail(n[i], p,
           std::string("expected both t_s and wrench, found no ") + (has_t ? "wrench" : "t_s"));
    }
    if (!schedule->empty() && !(step.t_s > schedule->back().t_s)) {
      const std::string tp = ChildPath(p, "t_s");
      FailAt(KeyMark(tp), tp,
             "expected t_s > " + FormatNumber(schedule->back().t_s) +
                 " (steps in increasing time), found " + FormatNumber(step.t_s));
    }
    schedule->push_back(step);
  }
}

void Loader::LoadTrajectory(const YAML::Node& n, const std::string& path,
                            control::TrajectoryConfig* t) {
  CheckMap(n, path,
           {"type", "duration_s", "laps", "line_offset_m", "line_segments", "sine_length_m",
            "sine_amplitude_m", "sine_cycles", "figure8_radius_m", "square_side_m", "ellipse_rx_m",
            "ellipse_ry_m", "spiral_length_m", "spiral_radius_m", "spiral_turns", "rotate_axis1",
            "rotate_angle1_rad", "rotate_axis2", "rotate_angle2_rad"});
  auto axis = [&](const YAML::Node& v, const std::string& p) {
    const control::Vector3d a = Vector<3>(v, p, kAny);
    if (!(a.norm() > 0.0)) Expected(v, p, "a non-zero axis");
    return a;
  };
  ForEach(n, path, [&](const std::string& k, const YAML::Node& v, const std::string& p) {
    if (k == "type") {
      t->type = Enum(v, p, "a trajectory type", EnumChoices<control::TrajectoryType, 8>());
    }
    if (k == "duration_s") t->duration_s = Number(v, p, kPositive, kLapDuration);
    if (k == "laps") t->laps = static_cast<int>(Integer(v, p, 1, 1000));
    if (k == "line_offset_m") t->line_offset = Vector<3>(v, p, kAny);
    if (k == "line_segments") {
      const long long segments = Integer(v, p, 1, 3);
      if (segments == 2) Expected(v, p, "1 or 3 (there and back and there again)");
      t->line_segments = static_cast<int>(segments);
    }
    if (k == "sine_length_m") t->sine_length_m = Number(v, p, kAny);
    if (k == "sine_amplitude_m") t->sine_amplitude_m = Number(v, p, kAny);
    if (k == "sine_cycles") t->sine_cycles = Number(v, p, kAny);
    if (k == "figure8_radius_m") t->figure8_radius_m = Number(v, p, kPositive);
    if (k == "square_side_m") t->square_side_m = Number(v, p, kPositive);
    if (k == "ellipse_rx_m") t->ellipse_rx_m = Number(v, p, kPositive);
    if (k == "ellipse_ry_m") t->ellipse_ry_m = Number(v, p, kPositive);
    if (k == "spiral_length_m") t->spiral_length_m = Number(v, p, kAny);
    if (k == "spiral_radius_m") t->spiral_radius_m = Number(v, p, kAny);
    if (k == "spiral_turns") t->spiral_turns = Number(v, p, kAny);
    if (k == "rotate_axis1") t->rotate_axis1 = axis(v, p);
    if (k == "rotate_angle1_rad") t->rotate_angle1_rad = Number(v, p, kAny);
    if (k == "rotate_axis2") t->rotate_axis2 = axis(v, p);
    if (k == "rotate_angle2_rad") t->rotate_angle2_rad = Number(v, p, kAny);
  });
  // The whole trajectory within the longest run: its length is sampled in counts too (the
  // video's desired path, in 20 ms steps, as an int).
  if (t->laps * t->duration_s > kMaxDurationS) {
    const std::string p = ChildPath(path, "laps");
    FailAt(KeyMark(p), p,
           "expected laps * duration_s <= " + FormatNumber(kMaxDurationS) +
               " s (scenario limit: the whole trajectory within the longest run), found " +
               std::to_string(t->laps) + " * " + FormatNumber(t->duration_s) + " s");
  }
}

}  // namespace mm::scenario::detail
