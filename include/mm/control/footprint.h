// The base's footprint in the plane, as the obstacle dampers (8) see it, and the closest point
// between it and a circular obstacle.
//
// - circle: the paper's model, one circle of radius r_b about the base centre. It ignores yaw,
//   and the Ridgeback's corners reach 0.62 m, past r_b = 0.5 m.
// - box: the chassis rectangle (docs/sources.md §2: 0.96 x 0.793 m), optionally offset from
//   the base frame's origin. Its closest point to an obstacle moves with the base's yaw, which
//   lets the QP turn the base to fit a gate.
// - circles: a union of circles fixed in the base frame, e.g. a cover of the chassis.
//
// Everything is in the BASE frame (x forward, y left), in m; no allocation.
#pragma once

#include <string_view>
#include <vector>

#include "mm/control/enum_names.h"
#include "mm/control/fields.h"
#include "mm/control/se3.h"

namespace mm::control {

enum class FootprintShape { kCircle, kBox, kCircles };
/// The scenario file's `controller.obstacles.footprint` names.
inline constexpr auto kFootprintShapeNames =
    MakeEnumNames<FootprintShape>("footprint", {{FootprintShape::kCircle, "circle"},
                                                {FootprintShape::kBox, "box"},
                                                {FootprintShape::kCircles, "circles"}});
std::string_view ToString(FootprintShape shape);

/// One circle of a `circles` footprint, in the base frame.
struct FootprintCircle {
  Vector2d centre_m = Vector2d::Zero();
  double radius_m = 0.5;  ///< > 0
};

/// The declaration (fields.h) of one circle.
template <class A>
void Fields(A& a, FootprintCircle& f) {
  a.template Vector<2>("centre_m", &f.centre_m, {kAny, "m", "base-frame x, y"});
  a.Number("radius_m", &f.radius_m, {kPositive, "m", "radius"});
}

/// The most circles a `circles` footprint may have: each costs a QP row per obstacle.
constexpr int kMaxFootprintCircles = 8;

/// The Ridgeback chassis covered by three circles along x: each covers a 0.32 x 0.793 m slice,
/// so its radius is hypot(0.16, 0.3965) = 0.4276 m, 31 mm wider than the chassis' sides.
std::vector<FootprintCircle> RidgebackCoverCircles();

/// Where a footprint is closest to an obstacle circle (centre c_B, radius r, base frame).
struct FootprintContact {
  double distance_m = 0.0;                ///< gap between the shapes; < 0 when they overlap
  Vector2d point_B = Vector2d::Zero();    ///< the footprint's closest point
  Vector2d normal_B = Vector2d::UnitX();  ///< unit, from the footprint toward the obstacle
};

/// The closest point between the rectangle of half extents `half` (> 0) centred at `centre`
/// (axes along the base frame's) and the circle (c_B, r). With c_B outside the rectangle the
/// normal is (c_B - p) / |c_B - p| for the rectangle's nearest point p; inside it, the normal
/// points out through the nearest side and the distance is minus the depth, minus r.
FootprintContact BoxContact(const Vector2d& half, const Vector2d& centre, const Vector2d& c_B,
                            double r);

/// The base's footprint: the shape the obstacle dampers use, with every shape's parameters.
/// A tagged value rather than a std::variant of the three shapes, for two reasons: the paper's
/// r_b circle is also the circle the clearance metric measures for every shape (beside the
/// chassis' own clearance), so base_radius_m means something whichever shape the dampers use;
/// and the scenario file's keys stay flat, so `--set controller.obstacles.footprint=box`
/// switches the shape of a scenario or a study's trials without rewriting its other keys.
struct Footprint {
  FootprintShape shape = FootprintShape::kCircle;
  double base_radius_m = 0.5;  ///< r_b, m, >= 0: the `circle` footprint (the paper's)
  /// `box`: the chassis rectangle (docs/sources.md §2), each side > 0, and its centre in the
  /// base frame.
  Vector2d box_size_m = Vector2d(0.96, 0.793);
  Vector2d box_offset_m = Vector2d::Zero();
  /// `circles`: 1 to kMaxFootprintCircles circles in the base frame, stated by the user (e.g.
  /// RidgebackCoverCircles()); none by default, as no cover is the right one for every use.
  std::vector<FootprintCircle> circles;

  /// The farthest any point of the shape lies from the base frame's origin (m): the radius of
  /// the disc that holds it, for "is this obstacle near the robot" tests.
  double Reach() const;
};

/// "" unless the `circles` footprint has no circle.
RuleError FootprintHasCircles(const Footprint& f);

/// The declaration (fields.h): the scenario's controller.obstacles footprint keys, in order.
template <class A>
void Fields(A& a, Footprint& f) {
  a.Enum("footprint", &f.shape, "a footprint", EnumChoices<FootprintShape, 3>(),
         "the base's shape: circle (r_b), box, circles");
  a.Number("base_radius_m", &f.base_radius_m, {kNonNegative, "m", "r_b, the base circle"});
  a.template Vector<2>("box_size_m", &f.box_size_m,
                       {kPositive, "m", "box: the chassis' length (x) and width (y)"});
  a.template Vector<2>("box_offset_m", &f.box_offset_m,
                       {kAny, "m", "box: its centre in the base frame"});
  a.List("circles", &f.circles,
         ListSpec{"circles", "a list of {centre_m: [x, y], radius_m: r} circles",
                  "circles: the cover, in the base frame", kMaxFootprintCircles, false},
         [](auto& p, FootprintCircle& c) { Fields(p, c); });
  a.Rule("circles footprint needs circles", [&] { return FootprintHasCircles(f); });
}

}  // namespace mm::control
