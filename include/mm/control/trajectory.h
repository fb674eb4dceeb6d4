// Desired end-effector trajectories of the paper's pose-tracking experiments (section IV-B):
// line, sine, figure 8, square, ellipse, spiral and rotate, plus a point that holds the start
// pose. Each gives P_d, V_d and the feed-forward acceleration that the tracking law (5) takes,
// as a function of time, relative to the EE pose at t = 0.
//
// Geometry and timing follow the authors' code (mm_diff_ik@ab0f355, mm_trajectories; see
// docs/sources.md §5). Offsets are along the world axes, not the start orientation's,
// as there: p_d(t) = p0 + offset(s(t)).
#pragma once

#include <array>
#include <string_view>

#include "mm/control/enum_names.h"
#include "mm/control/fields.h"
#include "mm/control/se3.h"

namespace mm::control {

/// The paper's seven trajectories and kPoint, which holds the start pose (for scenarios that
/// drive the EE by force or pushing alone).
enum class TrajectoryType { kLine, kSine, kFigure8, kSquare, kEllipse, kSpiral, kRotate, kPoint };

/// The scenario file's `task.trajectory.type` names.
inline constexpr auto kTrajectoryTypeNames =
    MakeEnumNames<TrajectoryType>("trajectory type", {{TrajectoryType::kLine, "line"},
                                                      {TrajectoryType::kSine, "sine"},
                                                      {TrajectoryType::kFigure8, "figure8"},
                                                      {TrajectoryType::kSquare, "square"},
                                                      {TrajectoryType::kEllipse, "ellipse"},
                                                      {TrajectoryType::kSpiral, "spiral"},
                                                      {TrajectoryType::kRotate, "rotate"},
                                                      {TrajectoryType::kPoint, "point"}});

/// Lower-case name (kTrajectoryTypeNames).
std::string_view ToString(TrajectoryType type);

/// Inverse of ToString. Throws std::invalid_argument naming the valid choices.
TrajectoryType ParseTrajectoryType(std::string_view name);

/// Line: from p0 to p0 + offset_m.
struct LineParams {
  /// m, world frame: the far end from p0. Default is the paper's Line, 3 m along +x (see
  /// trajectory.cc for why not line3.py's 0.5 m along +y). The slalom line is {4, 0, 0} with
  /// duration_s = 15.
  Vector3d offset_m = Vector3d(3.0, 0.0, 0.0);
  /// 1 (p0 -> p0+d) or 3 (p0 -> p0+d -> p0 -> p0+d, as line3.py), each segment quintic over
  /// duration_s / segments.
  int segments = 1;
};

/// Sine (x-y plane): x = x0 + length s, y = y0 + amplitude sin(2 pi cycles s). All finite.
struct SineParams {
  double length_m = 3.0;
  double amplitude_m = 1.0;
  double cycles = 1.0;
};

/// Figure 8 (y-z plane): two circles of radius_m (> 0) centred at p0 -/+ (0, r, 0): 4r wide in
/// y, 2r tall in z.
struct Figure8Params {
  double radius_m = 0.25;
};

/// Square (x-y plane) of side_m (> 0): p0 -> (0, -S/2) -> (S, -S/2) -> (S, S/2) -> (0, S/2)
/// -> p0, segment times T/8, T/4, T/4, T/4, T/8, each quintic.
struct SquareParams {
  double side_m = 1.0;
};

/// Ellipse (x-y plane), semi-axes (m, > 0), one loop counter-clockwise seen from +z, starting at
/// its -y extreme, so the centre is p0 + (0, ry, 0).
struct EllipseParams {
  double rx_m = 0.2;
  double ry_m = 0.4;
};

/// Spiral: x = x0 + length s; in y-z a circle of radius R = radius s through p0:
/// y = y0 + R cos(2 pi turns s) - R, z = z0 + R sin(2 pi turns s). All finite.
struct SpiralParams {
  double length_m = 3.0;
  double radius_m = 0.5;
  double turns = 2.0;
};

/// Rotate: position fixed; rotate by angle 1 about world axis 1 over T/2, then by angle 2 about
/// world axis 2 over T/2. Axes are normalised and must be non-zero. Defaults as the authors'
/// rotational.py: +90 deg about world z, then +90 deg about world -x.
struct RotateParams {
  Vector3d axis1 = Vector3d::UnitZ();
  double angle1_rad = 1.5707963267948966;  // pi / 2
  Vector3d axis2 = -Vector3d::UnitX();
  double angle2_rad = 1.5707963267948966;  // pi / 2
};

/// Shape and timing of a trajectory: the type, its timing, and each type's own parameters (only
/// the chosen type's are used). Defaults are the authors' values for the paper's 30 s runs.
/// Every numeric field must be finite; ranges are given per field.
struct TrajectoryConfig {
  TrajectoryType type = TrajectoryType::kPoint;
  /// Total duration T (s) of one lap, > 0 (scenario files: [0.008, 1e6], one control period
  /// to the longest run). The pose is held after the last lap.
  double duration_s = 30.0;
  /// Laps (>= 1; scenario files: at most 1000, and laps * duration_s <= 1e6 s): the shape is
  /// traversed `laps` times back to back, each over duration_s (the surface-tracking experiment
  /// of Fig. 7 repeats its 60 s ellipse three times). More than one lap needs a closed shape
  /// (ellipse, figure8, square, point), whose end pose is its start.
  int laps = 1;

  LineParams line;
  SineParams sine;
  Figure8Params figure8;
  SquareParams square;
  EllipseParams ellipse;
  SpiralParams spiral;
  RotateParams rotate;
};

/// "" unless laps > 1 for a shape that does not end where it starts, else the error at laps.
RuleError LapsNeedAClosedShape(const TrajectoryConfig& t);
/// "" when both rotate axes have a direction (norm >= 1e-9), else the error at the axis.
RuleError AxesHaveADirection(const RotateParams& r);

// ---- The declaration (fields.h): the scenario's task.trajectory keys, in their order --------

template <class A>
void Fields(A& a, LineParams& l) {
  a.template Vector<3>("offset_m", &l.offset_m, {kAny, "m", "the far end from p0, world frame"});
  a.Integer(
      "segments", &l.segments,
      {1, 3, "1, or 3 (there, back, there)", {1, 3}, "1 or 3 (there and back and there again)"});
}

template <class A>
void Fields(A& a, RotateParams& r) {
  a.template Vector<3>("axis1", &r.axis1, {kAny, "", "first world axis", false, true});
  a.Number("angle1_rad", &r.angle1_rad, {kAny, "rad", "first angle, over T/2"});
  a.template Vector<3>("axis2", &r.axis2, {kAny, "", "second world axis", false, true});
  a.Number("angle2_rad", &r.angle2_rad, {kAny, "rad", "second angle, over T/2"});
  a.Rule("|axis1|, |axis2| >= 1e-9", [&] { return AxesHaveADirection(r); });
}

/// Each type's parameters in its own sub-map; only the chosen type's are used. `lap` bounds
/// duration_s besides its range (the scenario's: one control period to its longest run).
template <class A>
void Fields(A& a, TrajectoryConfig& t, const Limit& lap = {}) {
  a.Enum("type", &t.type, "a trajectory type", EnumChoices<TrajectoryType, 8>(),
         "the shape (point: hold the start pose)");
  a.Number("duration_s", &t.duration_s, {kPositive, "s", "one lap", lap});
  a.Integer("laps", &t.laps, {1, 1000, "laps of a closed shape"});
  a.Section("line", "line: p0 to p0 + offset_m", [&](auto& l) { Fields(l, t.line); });
  a.Section("sine", "sine (x-y plane)", [&](auto& s) {
    s.Number("length_m", &t.sine.length_m, {kAny, "m", "length along x"});
    s.Number("amplitude_m", &t.sine.amplitude_m, {kAny, "m", "amplitude in y"});
    s.Number("cycles", &t.sine.cycles, {kAny, "", "periods"});
  });
  a.Section("figure8", "figure 8 (y-z plane)", [&](auto& f) {
    f.Number("radius_m", &t.figure8.radius_m, {kPositive, "m", "radius of each circle"});
  });
  a.Section("square", "square (x-y plane)", [&](auto& q) {
    q.Number("side_m", &t.square.side_m, {kPositive, "m", "side"});
  });
  a.Section("ellipse", "ellipse (x-y plane)", [&](auto& e) {
    e.Number("rx_m", &t.ellipse.rx_m, {kPositive, "m", "semi-axis x"});
    e.Number("ry_m", &t.ellipse.ry_m, {kPositive, "m", "semi-axis y"});
  });
  a.Section("spiral", "spiral along x", [&](auto& s) {
    s.Number("length_m", &t.spiral.length_m, {kAny, "m", "length along x"});
    s.Number("radius_m", &t.spiral.radius_m, {kAny, "m", "final radius in y-z"});
    s.Number("turns", &t.spiral.turns, {kAny, "", "turns"});
  });
  a.Section("rotate", "rotate in place, two phases", [&](auto& r) { Fields(r, t.rotate); });
  a.Rule("laps > 1 only for a closed shape (ellipse, figure8, square, point)",
         [&] { return LapsNeedAClosedShape(t); });
}

/// Throws std::invalid_argument naming the first bad field and its expected range
/// ("TrajectoryConfig.figure8.radius_m: expected a finite number > 0 (m), found 0").
void ValidateTrajectoryConfig(const TrajectoryConfig& config);

/// One sample of the desired EE motion, all in the world frame.
struct TrajectorySample {
  Pose pose;                          // P_d: position (m), orientation
  Vector6d twist = Vector6d::Zero();  // V_d = [v; omega] (m/s, rad/s)
  Vector6d accel = Vector6d::Zero();  // dV_d/dt = [a; alpha] (m/s^2, rad/s^2)
};

/// Quintic time scaling s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 over duration (s), tau = t / T
/// clamped to [0, 1]: s, ds/dt (1/s) and d2s/dt2 (1/s^2). Zero rates at both ends.
struct TimeScaling {
  double s = 0.0;
  double ds = 0.0;
  double dds = 0.0;
};
TimeScaling QuinticTimeScaling(double t, double duration);

/// A desired EE trajectory: a value type (copyable, no heap), one switch over the closed set of
/// paper shapes. A virtual interface would buy extension by users, which the experiments do not
/// need, at the price of heap-held polymorphic objects inside configs and scenarios.
class Trajectory {
 public:
  /// start is the EE pose at t = 0 (world frame); its quaternion must have unit norm (to 1e-6;
  /// it is then normalised). Throws std::invalid_argument on a bad config or start pose.
  Trajectory(const TrajectoryConfig& config, const Pose& start);

  /// The desired pose, twist and acceleration at time t (s). t is clamped to [0, laps T] (NaN
  /// reads as 0), so the start pose is held before 0 and the final pose after the last lap;
  /// lap k (0-based) evaluates the shape at t - k T. Never
  /// allocates; safe to call at 125 Hz.
  TrajectorySample Evaluate(double t) const;

  const TrajectoryConfig& config() const { return config_; }
  const Pose& start() const { return start_; }
  double duration_s() const { return config_.duration_s; }  ///< one lap
  double total_duration_s() const { return config_.laps * config_.duration_s; }

 private:
  static constexpr int kMaxWaypoints = 6;  // the square's 5 segments

  // Piecewise point-to-point motion through waypoints_, each segment quintic (line, square).
  void EvaluateWaypoints(double t, TrajectorySample* out) const;
  void EvaluateRotate(double t, TrajectorySample* out) const;

  TrajectoryConfig config_;
  Pose start_;
  // Waypoint offsets from p0 and each segment's end time (s), for the line and the square.
  std::array<Vector3d, kMaxWaypoints> waypoints_{};
  std::array<double, kMaxWaypoints - 1> segment_end_s_{};
  int num_segments_ = 0;
  // Rotate: unit axes and the orientation at the end of the first phase.
  Vector3d axis1_ = Vector3d::UnitZ();
  Vector3d axis2_ = Vector3d::UnitX();
  Quaterniond q_half_ = Quaterniond::Identity();
};

}  // namespace mm::control
