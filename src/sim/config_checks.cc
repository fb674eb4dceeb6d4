// The sim configs' validators: each runs a ValidatingArchive over its config's declaration
// (Fields, next to the struct), and the cross-field rules those declarations name. They live
// apart from the per-tick code (world.cc, scene.cc, human.cc, lidar.cc), as mm::control's do
// (src/control/config_checks.cc says why).
#include <cmath>
#include <cstdio>
#include <string>

#include "mm/control/validating_archive.h"
#include "mm/sim/config.h"
#include "mm/sim/human.h"
#include "mm/sim/lidar.h"
#include "mm/sim/obstacle_motion.h"
#include "mm/sim/scene.h"
#include "mm/sim/world.h"

namespace mm::sim {

using control::FormatNumber;
using control::RuleError;

void ValidateWorldConfig(const WorldConfig& c) { control::ValidateFields("WorldConfig", c); }
void ValidateSceneConfig(const SceneConfig& c) { control::ValidateFields("SceneConfig", c); }
void ValidateHumanConfig(const HumanConfig& c) { control::ValidateFields("HumanConfig", c); }
void ValidateLidarConfig(const LidarConfig& c) { control::ValidateFields("LidarConfig", c); }

// ---- Rules across fields ------------------------------------------------------------------------

std::string DividesPeriod(double timestep_s, double period_s) {
  const double ratio = period_s / timestep_s;
  const double substeps = std::round(ratio);
  if (substeps >= 1.0 && std::abs(ratio - substeps) <= 1e-9 * ratio) return "";
  return "a physics step that divides the control period " + FormatNumber(period_s) +
         " s (e.g. " + FormatNumber(period_s / 8) + ", " + FormatNumber(period_s / 4) + ", " +
         FormatNumber(period_s / 2) + ")";
}

RuleError TimestepDividesPeriod(double timestep_s, double period_s) {
  const std::string expected = DividesPeriod(timestep_s, period_s);
  if (expected.empty()) return {};
  return {"timestep_s", "expected " + expected + ", found " + FormatNumber(timestep_s)};
}

// The explicit servo's bound; World::ValidateStability gives the reason with the model's rest.
RuleError ServoIsStable(const WorldConfig& c) {
  const double f = c.actuation.servo_frequency_hz;
  const double wh = 2.0 * M_PI * f * c.timestep_s;
  if (wh <= kMaxServoOmegaH) return {};
  char omega_h[32];
  std::snprintf(omega_h, sizeof omega_h, "%g", wh);
  return {"timestep_s", "expected omega h = 2 pi servo_frequency_hz timestep_s <= " +
                            FormatNumber(kMaxServoOmegaH) +
                            " (the explicit servo may go unstable; lower the timestep or the "
                            "servo frequency), found servo_frequency_hz = " +
                            FormatNumber(f) + " Hz with timestep_s = " +
                            FormatNumber(c.timestep_s) + " s: omega h = " + omega_h};
}

RuleError TableTopAboveSlab(const TableConfig& t) {
  if (t.height_m > t.thickness_m) return {};
  return {"height_m", "expected height_m > thickness_m = " + FormatNumber(t.thickness_m) +
                          ", found " + FormatNumber(t.height_m)};
}

RuleError PerturbationNeedsBarrel(const SceneConfig& c) {
  if (!c.perturbation.enabled || c.barrel.enabled) return {};
  return {"perturbation.enabled",
          "expected a barrel to perturb (barrel.enabled: true), found no barrel"};
}

RuleError RangeBeyondMinimum(double range_max_m, double range_min_m) {
  if (range_max_m > range_min_m) return {};
  return {"range_max_m", "expected a range > range_min_m = " + FormatNumber(range_min_m) +
                             ", found " + FormatNumber(range_max_m)};
}

RuleError BeamsFit(const LidarConfig& c) {
  if (c.resolution_rad > c.fov_rad) {
    return {"resolution_rad", "expected at most fov_rad = " + FormatNumber(c.fov_rad) +
                                  ", found " + FormatNumber(c.resolution_rad)};
  }
  const double beams = c.fov_rad / c.resolution_rad;
  if (beams <= 1e6) return {};
  return {"resolution_rad", "expected fov_rad / resolution_rad <= 1e6 beams (the scan's arrays "
                            "are allocated once), found " + FormatNumber(beams)};
}

namespace {

std::string Xy(const Eigen::Vector2d& v) {
  return "[" + FormatNumber(v.x()) + ", " + FormatNumber(v.y()) + "]";
}

}  // namespace

RuleError PathIsConsistent(const ObstacleConfig& o) {
  for (std::size_t k = 1; k < o.path.size(); ++k) {
    const double before = o.path[k - 1].t_s, t = o.path[k].t_s;
    if (t > before) continue;
    return {"path[" + std::to_string(k) + "].t_s",
            "expected a time > the previous waypoint's " + FormatNumber(before) +
                " (strictly increasing), found " + FormatNumber(t)};
  }
  if (o.path.empty()) return {};
  if (!o.velocity_mps.isZero(0.0)) {
    return {"velocity_mps",
            "a post with a path takes its velocity from the path; expected [0, 0] (or no "
            "velocity_mps), found " +
                Xy(o.velocity_mps)};
  }
  const Eigen::Vector2d start = ObstacleAt(o, 0.0).p_W;
  if (!o.position_m.isZero(0.0) && o.position_m != start) {
    return {"position_m",
            "with a path, expected it left out or equal to the path's position at t = 0, " +
                Xy(start) + ", found " + Xy(o.position_m)};
  }
  return {};
}

}  // namespace mm::sim
