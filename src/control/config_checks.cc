// The library's validators: each runs a ValidatingArchive over its config's declaration
// (Fields, next to the struct), and the cross-field rules those declarations name. They live
// apart from the per-tick code (limits.cc, controller.cc, watchdog.cc): instantiating the
// archives in those translation units changed how GCC laid out and inlined the tick, and
// controller_bench ran 8 % slower.
#include "config_checks.h"

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "mm/control/controller.h"
#include "mm/control/obstacle_extraction.h"
#include "mm/control/obstacle_memory.h"
#include "mm/control/push.h"
#include "mm/control/tasks.h"
#include "mm/control/trajectory.h"
#include "mm/control/validating_archive.h"

namespace mm::control {

void Validate(const VelocityBounds& bounds) { ValidateFields("VelocityBounds", bounds); }
void Validate(const WatchdogConfig& c) { ValidateFields("WatchdogConfig", c); }
void Validate(const ControllerConfig& c) { ValidateFields("ControllerConfig", c); }
void Validate(const ObstacleExtractionConfig& c) { ValidateFields("ObstacleExtractionConfig", c); }
void Validate(const ObstacleMemoryConfig& c) { ValidateFields("ObstacleMemoryConfig", c); }
void ValidateTrajectoryConfig(const TrajectoryConfig& c) { ValidateFields("TrajectoryConfig", c); }
void Validate(const PoseTaskConfig& c) { ValidateFields("PoseTaskConfig", c); }
void Validate(const AdmittanceTaskConfig& c) { ValidateFields("AdmittanceTaskConfig", c); }
void Validate(const PushTaskConfig& c) { ValidateFields("PushTaskConfig", c); }

namespace detail {

void Check(const ObstacleDamperConfig& c) { ValidateFields("ObstacleDamperConfig", c); }
void Check(const JointLimitDamperConfig& c) { ValidateFields("JointLimitDamperConfig", c); }
void Check(const ArmCollisionConfig& c) { ValidateFields("ArmCollisionConfig", c); }

}  // namespace detail

// ---- Rules across fields ------------------------------------------------------------------------

RuleError StopIsAdmissible(const VelocityBounds& b) {
  if (b.u_min.size() != b.u_max.size()) {
    return {"u_max", "expected as many entries as u_min (" + std::to_string(b.u_min.size()) +
                         "), found " + std::to_string(b.u_max.size())};
  }
  for (int i = 0; i < b.u_min.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "] (" + std::string(InputName(i)) + ")";
    const std::string lo = FormatNumber(b.u_min[i]), hi = FormatNumber(b.u_max[i]);
    if (b.u_min[i] > b.u_max[i]) {
      return {"u_min" + at, "expected u_min[" + std::to_string(i) + "] <= u_max[" +
                                std::to_string(i) + "] = " + hi + ", found " + lo};
    }
    if (b.u_min[i] > 0.0) {
      return {"u_min" + at,
              "expected <= 0 (u = 0, the safe stop command, must be admissible), found " + lo};
    }
    if (b.u_max[i] < 0.0) {
      return {"u_max" + at,
              "expected >= 0 (u = 0, the safe stop command, must be admissible), found " + hi};
    }
  }
  return {};
}

RuleError FootprintHasCircles(const Footprint& f) {
  if (f.shape != FootprintShape::kCircles || !f.circles.empty()) return {};
  return {"circles", "expected at least one circle for footprint: circles, found none"};
}

RuleError JointLimitsLeaveRoom(const JointLimitDamperConfig& j) {
  if (!(j.safety < j.influence)) {
    return {"safety_rad", "expected safety_rad < influence_rad = " + FormatNumber(j.influence) +
                              ", found " + FormatNumber(j.safety)};
  }
  for (int i = 0; i < j.q_min.size(); ++i) {
    if (j.q_max[i] - j.q_min[i] > 2.0 * j.safety) continue;
    const std::string index = "[" + std::to_string(i) + "]";
    return {"q_max_rad" + index,
            "expected q_max_rad" + index + " > q_min_rad" + index + " + 2 safety_rad = " +
                FormatNumber(j.q_min[i] + 2.0 * j.safety) + ", found " + FormatNumber(j.q_max[i])};
  }
  return {};
}

RuleError LapsNeedAClosedShape(const TrajectoryConfig& t) {
  const bool closed = t.type == TrajectoryType::kEllipse || t.type == TrajectoryType::kFigure8 ||
                      t.type == TrajectoryType::kSquare || t.type == TrajectoryType::kPoint;
  if (t.laps <= 1 || closed) return {};
  return {"laps", "expected 1 for a shape that does not end where it starts (laps > 1 needs "
                  "ellipse, figure8, square or point), found " + std::to_string(t.laps)};
}

RuleError AxesHaveADirection(const RotateParams& r) {
  // A shorter axis has no reliable direction once normalised.
  for (const auto& [key, axis] : {std::pair{"axis1", &r.axis1}, std::pair{"axis2", &r.axis2}}) {
    if (axis->norm() >= 1e-9) continue;
    return {key, "expected an axis of norm >= 1e-9 (a shorter one has no reliable direction), "
                 "found norm " + FormatNumber(axis->norm())};
  }
  return {};
}

RuleError WindowIncreases(double min_rad, double max_rad) {
  if (min_rad < max_rad) return {};
  return {"angle_min_rad", "expected angle_min_rad < angle_max_rad = " + FormatNumber(max_rad) +
                               ", found " + FormatNumber(min_rad)};
}

RuleError BrakesEveryInput(const WatchdogConfig& c) {
  for (int i = 0; i < c.brake_accel.size(); ++i) {
    const double v = c.brake_accel[i];
    if (std::isfinite(v) && v > 0.0) continue;
    return {"brake_accel[" + std::to_string(i) + "] (" + std::string(InputName(i)) + ")",
            "expected a finite number > 0 (m/s^2, rad/s^2), found " + FormatNumber(v)};
  }
  return {};
}

}  // namespace mm::control
