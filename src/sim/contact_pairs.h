// Collision detection without the broadphase (internal to mm::sim). MuJoCo 2.2's dynamic
// collision detection re-sorts every body's bounding box in every physics step (mju_eig3 for the
// sweep axis, then qsort): with the robot alone that is a third of a control period, to find the
// few geom pairs that could touch at all. Which pairs those are is fixed by the model (bodies,
// welds, contype/conaffinity), so we list them once, in the order the broadphase would visit
// them, as MJCF <pair>s, and step with opt.collision = predefined. MuJoCo 2.2's compiler gives
// a pair its own defaults (friction 1, not the geoms' maximum), so SetDynamicContactParams
// then writes each pair's parameters as the engine mixes them for a dynamic contact (priority,
// maxima, solmix). Every contact, its parameters and its place in mjData::contact are then the
// broadphase's, and runs are bit-identical (tests/sim/contact_pairs_test.cc), with one
// exception: two geoms that touch within rounding (a distance of -1e-17) get a contact, where
// the broadphase's bounding boxes may have let them pass as apart.
//
// The list is fixed when the model is compiled: with collision = predefined MuJoCo no longer
// reads geom_contype / geom_conaffinity, the geoms' friction, priority, solref and solimp, the
// filterparent flag or mjcb_contactfilter. Code that changes one of them on a World's model at
// run time must set model->opt.collision back to mjCOL_ALL (nothing in mmsim does).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace mm::sim::detail {

/// A geom pair that dynamic collision detection would test (geom1 on the lower body id).
struct GeomPair {
  int geom1 = -1, geom2 = -1;
};

/// Every geom pair of `m` that MuJoCo 2.2's dynamic collision detection can ever pass to the
/// narrowphase, in its visiting order (body pair, then geom ids). The broadphase's filters:
/// not the same weld, not weld parent and child (unless filterparent is disabled), and the
/// contype/conaffinity bitmasks.
std::vector<GeomPair> DynamicGeomPairs(const mjModel* m);

/// Above this many pairs the per-pair bounding-sphere tests may cost what the broadphase saves
/// (a scene of many obstacles): the model keeps dynamic detection. Measured on a slalom with
/// lidar: 141 pairs (10 posts) 10-20 us per tick faster than dynamic, 531 pairs (40) a wash.
constexpr std::size_t kMaxExplicitPairs = 256;

/// The <contact> block that lists DynamicGeomPairs(m) as <pair geom1 geom2/>, or "" where that
/// would not reproduce dynamic detection or would not pay: a model's own collision option,
/// pairs or excludes; a candidate geom without a name (or one that would need escaping); more
/// than kMaxExplicitPairs. (A <default> pair class does not matter: MatchDynamicDetection
/// rewrites every parameter a pair has.)
std::string ExplicitPairsXml(const mjModel* m);

/// Makes the pairs of `m`, compiled from ExplicitPairsXml(...), those of dynamic detection:
/// - the order of DynamicGeomPairs(m) (the compiler sorts pairs by body pair, and not stably);
/// - each pair's condim, margin, gap, friction, solref and solimp as MuJoCo 2.2's
///   mj_collideGeoms sets them for a dynamic contact: the higher priority's, else the maxima
///   and the solmix-weighted mix, with the geoms in the engine's order (lower type first).
/// Returns false (and leaves `m` as it is) if `m`'s pairs are not those pairs.
bool MatchDynamicDetection(mjModel* m);

}  // namespace mm::sim::detail
