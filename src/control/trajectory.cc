#include "mm/control/trajectory.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mm::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A parametric path f(s) with derivatives f'(s), f''(s), put on the time scaling by the chain
// rule: v = f' ds, a = f' dds + f'' ds^2.
void SetLinear(const Vector3d& p0, const Vector3d& f, const Vector3d& f1, const Vector3d& f2,
               const TimeScaling& ts, TrajectorySample* out) {
  out->pose.p = p0 + f;
  out->twist.head<3>() = f1 * ts.ds;
  out->accel.head<3>() = f1 * ts.dds + f2 * (ts.ds * ts.ds);
}

}  // namespace

std::string_view ToString(TrajectoryType type) { return kTrajectoryTypeNames.ToString(type); }

TrajectoryType ParseTrajectoryType(std::string_view name) {
  return kTrajectoryTypeNames.Parse(name);
}

TimeScaling QuinticTimeScaling(double t, double duration) {
  double tau = t / duration;
  if (!(tau > 0.0)) tau = 0.0;  // also catches NaN
  if (tau > 1.0) tau = 1.0;
  TimeScaling ts;
  // Written in tau and 1 - tau so that both rates are exactly 0 at the ends and beyond.
  const double u = 1.0 - tau;
  ts.s = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
  ts.ds = 30.0 * tau * tau * u * u / duration;
  ts.dds = 60.0 * tau * u * (1.0 - 2.0 * tau) / (duration * duration);
  return ts;
}

Trajectory::Trajectory(const TrajectoryConfig& config, const Pose& start)
    : config_(config), start_(start) {
  ValidateTrajectoryConfig(config_);
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(start.p[i])) {
      throw std::invalid_argument("Trajectory start pose: expected a finite position, got p[" +
                                  std::to_string(i) + "] = " + std::to_string(start.p[i]));
    }
  }
  const double qn = start.q.norm();
  if (!std::isfinite(qn) || std::abs(qn - 1.0) > 1e-6) {
    throw std::invalid_argument(
        "Trajectory start pose: expected a unit quaternion (|norm - 1| <= 1e-6), got norm " +
        std::to_string(qn));
  }
  start_.q.normalize();

  const double T = config_.duration_s;
  if (config_.type == TrajectoryType::kLine) {
    // The paper's Line (Table I, Fig. 5) is not line3.py's 0.5 m along +y, three segments of
    // T each: at the paper's 30 s that peaks at 0.094 m/s (0.031 m/s over line3's own 90 s),
    // below the 0.13-0.44 m/s the paper reports, and it lies within the arm's reach, whereas
    // Table II marks Line arm-only as not possible. The authors' speed script at the tag
    // (mm_trajectories/scripts/analysis/speeds.py) uses a 3 m line along +x, quintic over
    // 30 s: 0.1875 m/s, inside the range. That is the default; line3 is line.offset_m
    // {0, 0.5, 0}, line.segments 3. With 3 segments the whole line still lasts duration_s
    // (T/3 each), so that every trajectory lasts T as the paper says.
    const Vector3d& d = config_.line.offset_m;
    num_segments_ = config_.line.segments;
    if (num_segments_ == 1) {
      waypoints_[0] = Vector3d::Zero();
      waypoints_[1] = d;
      segment_end_s_[0] = T;
    } else {
      waypoints_[0] = Vector3d::Zero();
      waypoints_[1] = d;
      waypoints_[2] = Vector3d::Zero();
      waypoints_[3] = d;
      segment_end_s_[0] = T / 3.0;
      segment_end_s_[1] = 2.0 * T / 3.0;
      segment_end_s_[2] = T;
    }
  } else if (config_.type == TrajectoryType::kSquare) {
    // square.py: corners at (0, -S/2), (S, -S/2), (S, S/2), (0, S/2) from p0, segment times
    // T/8, T/4, T/4, T/4, T/8: the same peak speed on the half and the full sides.
    const double S = config_.square.side_m, h = 0.5 * S;
    num_segments_ = 5;
    waypoints_[0] = Vector3d::Zero();
    waypoints_[1] = Vector3d(0.0, -h, 0.0);
    waypoints_[2] = Vector3d(S, -h, 0.0);
    waypoints_[3] = Vector3d(S, h, 0.0);
    waypoints_[4] = Vector3d(0.0, h, 0.0);
    waypoints_[5] = Vector3d::Zero();
    segment_end_s_ = {T / 8.0, 3.0 * T / 8.0, 5.0 * T / 8.0, 7.0 * T / 8.0, T};
  } else if (config_.type == TrajectoryType::kRotate) {
    axis1_ = config_.rotate.axis1.normalized();
    axis2_ = config_.rotate.axis2.normalized();
    q_half_ = Quaterniond(Eigen::AngleAxisd(config_.rotate.angle1_rad, axis1_)) * start_.q;
  }
}

void Trajectory::EvaluateWaypoints(double t, TrajectorySample* out) const {
  int i = 0;
  while (i < num_segments_ - 1 && t > segment_end_s_[i]) ++i;
  const double t_begin = i == 0 ? 0.0 : segment_end_s_[i - 1];
  const TimeScaling ts = QuinticTimeScaling(t - t_begin, segment_end_s_[i] - t_begin);
  const Vector3d delta = waypoints_[i + 1] - waypoints_[i];
  SetLinear(start_.p, waypoints_[i] + ts.s * delta, delta, Vector3d::Zero(), ts, out);
}

void Trajectory::EvaluateRotate(double t, TrajectorySample* out) const {
  // rotational.py: orientation R_step(t) R0 with R_step a rotation about a fixed world axis k
  // by angle a(t), so dR/dt = [k da/dt]x R: omega = k da/dt in the world frame. The second
  // phase starts from the first phase's end orientation q_half_.
  //
  // The paper says "90 deg about the x-axis (in the world frame)", without a sign; the code
  // names the axis [-1, 0, 0], which we follow (docs/sources.md §5 agrees).
  const double t_half = 0.5 * config_.duration_s;
  const bool first = t <= t_half;
  const TimeScaling ts =
      first ? QuinticTimeScaling(t, t_half) : QuinticTimeScaling(t - t_half, t_half);
  const Vector3d& axis = first ? axis1_ : axis2_;
  const double angle = first ? config_.rotate.angle1_rad : config_.rotate.angle2_rad;
  const Quaterniond& q_from = first ? start_.q : q_half_;
  out->pose.q = Quaterniond(Eigen::AngleAxisd(angle * ts.s, axis)) * q_from;
  out->pose.q.normalize();
  out->twist.tail<3>() = axis * (angle * ts.ds);
  out->accel.tail<3>() = axis * (angle * ts.dds);
}

TrajectorySample Trajectory::Evaluate(double t) const {
  const double T = config_.duration_s;
  if (!(t > 0.0)) t = 0.0;  // also catches NaN
  if (config_.laps > 1) {
    // Closed shapes only (validated): lap k replays the first lap, and the held end pose after
    // the last lap is the start pose, which the first lap's s = 1 also gives.
    const double total = config_.laps * T;
    t = t >= total ? T : std::fmod(t, T);
  }
  if (t > T) t = T;

  TrajectorySample out;
  out.pose = start_;
  const TimeScaling ts = QuinticTimeScaling(t, T);
  const double s = ts.s;
  switch (config_.type) {
    case TrajectoryType::kLine:
    case TrajectoryType::kSquare:
      EvaluateWaypoints(t, &out);
      break;

    case TrajectoryType::kSine: {
      // path.py SineXY. Its feed-forward y'' uses the absolute y (a quirk, docs/sources.md §5);
      // here every derivative is exact.
      const double L = config_.sine.length_m, A = config_.sine.amplitude_m;
      const double w = 2.0 * kPi * config_.sine.cycles;
      const double c = std::cos(w * s), sn = std::sin(w * s);
      SetLinear(start_.p, Vector3d(L * s, A * sn, 0.0), Vector3d(L, A * w * c, 0.0),
                Vector3d(0.0, -A * w * w * sn, 0.0), ts, &out);
      break;
    }

    case TrajectoryType::kFigure8: {
      // path.py Figure8: phi = 4 pi s runs once round the circle centred at p0 - (0, r, 0)
      // (counter-clockwise seen from +x) while s <= 1/2, then once round the one at
      // p0 + (0, r, 0) (clockwise). Both leave p0 heading +z, so the velocity is continuous
      // at T/2; the centripetal acceleration flips there, as it must on a figure 8 made of two
      // circles (a jump of 2 v^2 / r = 0.31 m/s^2 with the defaults at T = 30 s).
      const double r = config_.figure8.radius_m, k = 4.0 * kPi;
      const double phi = k * s, c = std::cos(phi), sn = std::sin(phi);
      const double sign = s <= 0.5 ? 1.0 : -1.0;  // which circle
      SetLinear(start_.p, r * Vector3d(0.0, sign * (c - 1.0), sn),
                k * r * Vector3d(0.0, -sign * sn, c), k * k * r * Vector3d(0.0, -sign * c, -sn), ts,
                &out);
      break;
    }

    case TrajectoryType::kEllipse: {
      // path.py Ellipse: angle theta = 2 pi s - pi/2, so s = 0 is the -y extreme.
      const double rx = config_.ellipse.rx_m, ry = config_.ellipse.ry_m, k = 2.0 * kPi;
      const double th = k * s - 0.5 * kPi, c = std::cos(th), sn = std::sin(th);
      SetLinear(start_.p, Vector3d(rx * c, ry * (sn + 1.0), 0.0),
                k * Vector3d(-rx * sn, ry * c, 0.0), k * k * Vector3d(-rx * c, -ry * sn, 0.0), ts,
                &out);
      break;
    }

    case TrajectoryType::kSpiral: {
      // path.py Spiral, with R(s) = r s differentiated too (one version of the authors'
      // feed-forward drops dR/ds).
      const double L = config_.spiral.length_m, r = config_.spiral.radius_m;
      const double w = 2.0 * kPi * config_.spiral.turns, R = r * s;
      const double c = std::cos(w * s), sn = std::sin(w * s);
      SetLinear(start_.p, Vector3d(L * s, R * c - R, R * sn),
                Vector3d(L, r * c - R * w * sn - r, r * sn + R * w * c),
                Vector3d(0.0, -2.0 * r * w * sn - R * w * w * c, 2.0 * r * w * c - R * w * w * sn),
                ts, &out);
      break;
    }

    case TrajectoryType::kRotate:
      EvaluateRotate(t, &out);
      break;

    case TrajectoryType::kPoint:
      break;
  }
  return out;
}

}  // namespace mm::control
