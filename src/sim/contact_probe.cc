#include "mm/sim/contact_probe.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "mm/control/solid_distance.h"

namespace mm::sim {
namespace {

using control::Vector3d;

bool InSubtree(const mjModel* m, int body, int root) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == root) return true;
  }
  return false;
}

Vector3d GeomPos(const mjData* d, int g) { return Vector3d(d->geom_xpos + 3 * g); }

// Column 2 of the row-major xmat: the geom's z axis (a cylinder's axis) in the world.
Vector3d GeomAxis(const mjData* d, int g) {
  const mjtNum* R = d->geom_xmat + 9 * g;
  return Vector3d(R[2], R[5], R[8]);
}

control::SolidObstacle PostSolid(const World& world, int post) {
  control::SolidObstacle o;
  o.shape = control::SolidObstacle::Shape::kUprightCylinder;
  o.p_W = GeomPos(world.data(), post);
  o.half =
      Vector3d(world.model()->geom_size[3 * post], 0.0, world.model()->geom_size[3 * post + 1]);
  return o;
}

constexpr double kTol = 1e-7;        // m, the search along a cylinder's axis
constexpr double kAngleTol = 1e-9;   // rad, the search over a disc's chords
constexpr double kEndMargin = 1e-9;  // of the axis: a nearest point this near an end is at it

}  // namespace

ContactProbe::ContactProbe(const World& world) {
  const mjModel* m = world.model();
  const int robot = mj_name2id(m, mjOBJ_BODY, "base_link");
  const int arm = mj_name2id(m, mjOBJ_BODY, "ur10_base_link");
  const int table = mj_name2id(m, mjOBJ_BODY, "table");
  const int barrel = mj_name2id(m, mjOBJ_BODY, "barrel");
  kind_.assign(m->ngeom, kOther);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string n = name != nullptr ? name : "";
    if (robot >= 0 && InSubtree(m, body, robot)) {
      kind_[g] = n == "tool_rod" || n == "foam" ? kTool : kRobot;
      const int type = m->geom_type[g];
      if (arm >= 0 && InSubtree(m, body, arm) &&
          (type == mjGEOM_CYLINDER || type == mjGEOM_SPHERE)) {
        arm_geoms_.push_back(g);
      }
    } else if (n.rfind("obstacle", 0) == 0) {
      kind_[g] = kPost;
      if (m->geom_type[g] == mjGEOM_CYLINDER) posts_.push_back(g);
    } else if ((table >= 0 && body == table) || (barrel >= 0 && body == barrel)) {
      kind_[g] = kTarget;
    }
  }
  pairs_.resize(arm_geoms_.size() * posts_.size());
}

// The minimum of the post's signed distance over the disc {e + u e1 + v e2 : u^2 + v^2 <= r^2}.
// Each chord (fixed u) is exact (ClosestOnSegment), and the chord's minimum is convex in u (a
// partial minimum of a convex function over a convex set), so unimodal in theta, u = r sin
// theta: a golden-section search over theta, whose slope stays finite at the disc's edge.
double DiscPostDistance(const control::SolidObstacle& post, const Vector3d& e, const Vector3d& e1,
                        const Vector3d& e2, double r) {
  auto chord = [&](double theta) {
    const Vector3d mid = e + r * std::sin(theta) * e1, half = r * std::cos(theta) * e2;
    return control::ClosestOnSegment(mid - half, mid + half, post).distance;
  };
  constexpr double kHalfPi = 1.5707963267948966;
  return chord(control::GoldenMinimum(chord, -kHalfPi, kHalfPi, kAngleTol));
}

double GeomPostDistance(const World& world, int geom, int post) {
  const control::SolidObstacle o = PostSolid(world, post);
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const Vector3d c = GeomPos(d, geom);
  const double r = m->geom_size[3 * geom];
  Vector3d n;
  if (m->geom_type[geom] == mjGEOM_SPHERE) return control::SignedDistance(o, c, &n) - r;
  // The cylinder {c + t a + u e1 + v e2 : |t| <= h, u^2 + v^2 <= r^2}.
  const Vector3d a = GeomAxis(d, geom);
  const double h = m->geom_size[3 * geom + 1];
  const Vector3d e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  const control::SegmentClosest axis = control::ClosestOnSegment(c - h * a, c + h * a, o);
  if (axis.distance > r) {
    // Clear of the post (so is the capsule around the axis), so the nearest point is on the
    // boundary. On the side, inside the axis, the post's support plane there is parallel to
    // the axis: the axis's nearest point is then inside it and exactly r farther. Otherwise it
    // is on a cap (an end's disc, the rim included).
    if (axis.s > kEndMargin && axis.s < 1.0 - kEndMargin) return axis.distance - r;
    return std::min(DiscPostDistance(o, c - h * a, e1, e2, r),
                    DiscPostDistance(o, c + h * a, e1, e2, r));
  }
  // Touching or inside: the minimum may be anywhere in the solid. The discs' minimum is convex
  // along the axis (a partial minimum again).
  auto disc = [&](double t) { return DiscPostDistance(o, c + t * a, e1, e2, r); };
  return disc(control::GoldenMinimum(disc, -h, h, kTol));
}

ContactSample ContactProbe::Measure(const World& world) const {
  const mjData* d = world.data();
  ContactSample s;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > 0.0) continue;  // within a margin, not touching
    const Kind k1 = kind_[c.geom1], k2 = kind_[c.geom2];
    const bool robot1 = k1 == kRobot || k1 == kTool, robot2 = k2 == kRobot || k2 == kTool;
    if (!robot1 && !robot2) continue;
    const Kind robot = robot1 ? k1 : k2, other = robot1 ? k2 : k1;
    s.contacts += other == kPost || (other == kTarget && robot == kRobot);
  }
  // Exact distances are costly (~1e4 evaluations): first a cheap lower bound for every pair
  // (the distance of the geom's capsule, which holds the cylinder), then the exact distance in
  // ascending order of the bound, until the bound cannot beat the best of this tick or of the
  // run so far (floor_). Without an exact one, the tick reports its smallest bound.
  const mjModel* m = world.model();
  int num_pairs = 0;
  for (const int post : posts_) {
    const control::SolidObstacle o = PostSolid(world, post);
    for (const int g : arm_geoms_) {
      const bool sphere = m->geom_type[g] != mjGEOM_CYLINDER;
      const double h = sphere ? 0.0 : m->geom_size[3 * g + 1];
      const Vector3d c = GeomPos(d, g), a = GeomAxis(d, g);
      // A free bound first: the geom lies within h + r of its centre and the post within its
      // radius of its axis. A pair it puts at or above the run's minimum cannot lower it, so
      // the segment search (a golden section for a finite post) is skipped.
      const double coarse = (c - o.p_W).head<2>().norm() - (h + m->geom_size[3 * g]) - o.half.x();
      if (coarse >= floor_) {
        pairs_[num_pairs++] = {coarse, false, g, post};
        continue;
      }
      const control::SegmentClosest k = control::ClosestOnSegment(c - h * a, c + h * a, o);
      // The capsule's distance is the cylinder's when its nearest axis point is inside the
      // axis (the gradient is then normal to the axis, and the capsule's nearest point lies on
      // the cylinder's side); only a nearest end needs the exact search (the flat cap's rim).
      const bool exact = sphere || (k.s > 1e-6 && k.s < 1.0 - 1e-6);
      pairs_[num_pairs++] = {k.distance - m->geom_size[3 * g], exact, g, post};
    }
  }
  std::sort(pairs_.begin(), pairs_.begin() + num_pairs,
            [](const Pair& x, const Pair& y) { return x.lower < y.lower; });
  int i = 0;
  for (; i < num_pairs && pairs_[i].lower < std::min(s.arm_clearance_m, floor_); ++i) {
    const Pair& p = pairs_[i];
    s.arm_clearance_m =
        std::min(s.arm_clearance_m, p.exact ? p.lower : GeomPostDistance(world, p.geom, p.post));
  }
  floor_ = std::min(floor_, s.arm_clearance_m);
  if (i == 0 && num_pairs > 0) s.arm_clearance_m = pairs_[0].lower;  // >= floor_
  return s;
}

}  // namespace mm::sim
