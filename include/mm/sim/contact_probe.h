// Ground-truth contact and clearance of every robot body: which robot geoms touch obstacle
// geoms (MuJoCo's contacts), and the true distance of the arm and tool geoms, as in the MJCF,
// to the posts. Read from the world each tick (geom poses from mjData), so moving obstacles are
// measured where they are, not where the scenario put them. The scenario layer's metrics only
// accumulate what this reports.
#pragma once

#include <limits>
#include <vector>

#include "mm/sim/world.h"

namespace mm::sim {

/// What ContactProbe found at one tick.
struct ContactSample {
  int contacts = 0;  ///< robot-obstacle contacts in mjData::contact
  /// m: the smallest signed distance of an arm or tool geom to a post (< 0: penetrating;
  /// +inf without posts) where it is below every earlier tick's; otherwise a lower bound of
  /// it that is not, so that the run's minimum is exact.
  double arm_clearance_m = std::numeric_limits<double>::infinity();
};

/// Obstacles: the posts (geoms "obstacleN"), which no robot geom may touch; and the table's and
/// the barrel's geoms, which the tool (geoms "tool_rod", "foam") may touch, as the force and
/// pushing tasks' contact targets, and no other robot geom may. Robot geoms: those of base_link's
/// subtree; arm and tool geoms: those of ur10_base_link's.
class ContactProbe {
 public:
  /// Classifies the world's geoms (allocates; Measure never does).
  explicit ContactProbe(const World& world);
  ContactSample Measure(const World& world) const;
  int num_posts() const { return static_cast<int>(posts_.size()); }

 private:
  enum Kind : unsigned char { kOther, kRobot, kTool, kPost, kTarget };
  std::vector<Kind> kind_;      // per geom
  std::vector<int> arm_geoms_;  // cylinders and spheres of the arm and tool
  std::vector<int> posts_;      // cylinder geoms
  struct Pair {
    double lower;  // m, a lower bound of the pair's distance
    bool exact;    // the bound is the distance
    int geom, post;
  };
  mutable std::vector<Pair> pairs_;  // scratch for Measure, one per (arm geom, post)
  // The smallest exact distance measured so far: a pair whose lower bound is above it cannot
  // lower the run's minimum, so its costly exact distance is skipped.
  mutable double floor_ = std::numeric_limits<double>::infinity();
};

/// The signed distance (m) between an MJCF cylinder or sphere geom of the world (its pose from
/// mjData) and a post geom (an upright cylinder): the minimum of the post's signed distance over
/// the geom's solid. With the geom's capsule clear of the post, exact to ~1e-12 m: the nearest
/// point is on the side (then the axis's, r nearer) or on a cap, whose minimum is a search over
/// its chords, each exact (control::ClosestOnSegment). Touching or inside, a search over the
/// discs along the axis as well, to ~1e-10 m.
double GeomPostDistance(const World& world, int geom, int post);

}  // namespace mm::sim
