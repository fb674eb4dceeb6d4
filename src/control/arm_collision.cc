#include "mm/control/arm_collision.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "config_checks.h"
#include "mm/control/link_kinematics.h"
#include "mm/control/solid_distance.h"

namespace mm::control {
namespace {

// Capsules for the links the URDF gives no collision shape: the segment along the link's z
// from z_lo to z_hi (m), radius r (m). Each is the link's URDF visual cylinder (= the MJCF geom
// of the same name, the simulator's body): wrist 1 and 2 are r 0.045 m (the UR macro's
// inertia cylinders take 0.075 m, docs/sources.md §1: a real-robot deployment may prefer that),
// wrist 3 is the macro's 0.045 x 0.0305 m; the FT 300 body is its datasheet's 0.0375 x 0.0375 m
// (docs/sources.md §1, §3); the tool rod, r 0.015 m from 0.037 to 0.27 m past the flange, is
// our estimate (no source gives it). The foam ball (r 0.02 m) is a URDF collision sphere.
struct StatedCapsule {
  const char* link;
  double z_lo, z_hi, r;
  bool tool;
};
constexpr StatedCapsule kStated[] = {
    {"wrist_1_link", -0.06, 0.06, 0.045, false},  {"wrist_2_link", -0.045, 0.045, 0.045, false},
    {"wrist_3_link", -0.0305, 0.0, 0.045, false}, {"ft300_link", 0.0, 0.0375, 0.0375, false},
    {"tool_rod", -0.1165, 0.1165, 0.015, true},
};
constexpr const char* kToolLinks[] = {"tool_rod", "foam"};

bool IsToolLink(const std::string& link) {
  return std::any_of(std::begin(kToolLinks), std::end(kToolLinks),
                     [&](const char* t) { return link == t; });
}

bool ValidSolid(const SolidObstacle& o) {
  return o.p_W.allFinite() && o.v_W.allFinite() && std::isfinite(o.yaw) &&
         std::isfinite(o.half.x()) && o.half.x() >= 0.0 && !std::isnan(o.half.z()) &&
         o.half.z() >= 0.0 &&
         (o.shape == SolidObstacle::Shape::kUprightCylinder ||
          (std::isfinite(o.half.y()) && o.half.y() >= 0.0 && std::isfinite(o.half.z())));
}

}  // namespace

std::vector<ArmCapsule> ArmCapsules(const RobotModel& model) {
  std::vector<ArmCapsule> out;
  for (const LinkCollision& c : model.collisions()) {
    if (c.joint < model.n_q_base()) continue;  // the chassis: the base's own dampers
    const Vector3d half_axis = (c.sphere ? 0.0 : 0.5 * c.length) * c.X_JG.R.col(2);
    out.push_back({c.link, c.joint, c.X_JG.p - half_axis, c.X_JG.p + half_axis, c.radius,
                   IsToolLink(c.link)});
  }
  for (const StatedCapsule& s : kStated) {
    // The stated capsules are the UR10's: another arm has only its URDF's.
    const auto& links = model.links();
    if (std::none_of(links.begin(), links.end(),
                     [&](const LinkFrame& l) { return l.link == s.link; })) {
      continue;
    }
    const LinkFrame& l = model.link(s.link);
    out.push_back({s.link, l.joint, l.X_JL.p + s.z_lo * l.X_JL.R.col(2),
                   l.X_JL.p + s.z_hi * l.X_JL.R.col(2), s.r, s.tool});
  }
  return out;
}

ArmCollisionDamper::ArmCollisionDamper(const RobotModel& model, const ArmCollisionConfig& config)
    : model_(model), config_(config) {
  detail::Check(config_);
  const ArmCollisionConfig& c = config_;
  std::ostringstream os;
  if (!c.enabled) return;
  const std::vector<ArmCapsule> all = ArmCapsules(model_);
  for (const std::string& name : c.links) {
    if (std::none_of(all.begin(), all.end(), [&](const ArmCapsule& a) { return a.name == name; })) {
      os << "ArmCollisionConfig.links: '" << name << "' is not a capsule; valid: [";
      for (size_t i = 0; i < all.size(); ++i) os << (i ? ", " : "") << all[i].name;
      os << "]";
      throw std::invalid_argument(os.str());
    }
  }
  for (const ArmCapsule& a : all) {
    const bool listed =
        c.links.empty() || std::find(c.links.begin(), c.links.end(), a.name) != c.links.end();
    if (listed && (c.tool || !a.tool)) capsules_.push_back(a);
  }
}

ArmRowsInfo ArmCollisionDamper::Apply(const LimitContext& context, LimitOutput* output) const {
  assert(output->A.cols() == model_.n_u());
  ArmRowsInfo info;
  if (!config_.enabled) return info;
  const int num_circles =
      config_.posts && context.obstacles != nullptr ? std::max(context.num_obstacles, 0) : 0;
  const int num_solids = context.solids != nullptr ? std::max(context.num_solids, 0) : 0;
  if (num_circles + num_solids == 0 || capsules_.empty()) return info;
  if (!context.q.allFinite()) {
    info.num_invalid = num_circles + num_solids;
    return info;
  }
  const int first = std::min(output->num_rows, output->capacity());
  const int capacity = output->capacity() - first;
  auto A = output->A.middleRows(first, capacity);
  auto b = output->b.segment(first, capacity);
  const ArmCollisionConfig& c = config_;
  const DamperGains& g = c.gains;
  const double scale = g.xi / (g.influence_m - g.safety_m);
  const double yaw = model_.n_q_base() > 0 ? context.q[2] : 0.0;
  LinkFrames frames;
  ComputeLinkFrames(model_, context.q, &frames);

  // One capsule against one obstacle: a row when within d_i, kept sorted by bound.
  auto consider = [&](const ArmCapsule& cap, const Vector3d& a, const Vector3d& b_end,
                      const SolidObstacle& o) {
    // f is 1-Lipschitz: no point of the segment is nearer than f(mid) - half its length.
    Vector3d n;
    const double reach = 0.5 * (b_end - a).norm() + cap.radius;
    if (!(SignedDistance(o, 0.5 * (a + b_end), &n) - reach < g.influence_m)) return;
    const SegmentClosest near = ClosestOnSegment(a, b_end, o);
    const double d = near.distance - cap.radius;
    if (!(d < g.influence_m)) return;
    const Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxDofs> row =
        -near.n_W.transpose() *
        PointInputJacobian(model_, PointJacobian(model_, frames, cap.joint, near.p_W), yaw);
    const double bound = scale * (d - g.safety_m) - near.n_W.dot(o.v_W);
    if (!row.allFinite() || !std::isfinite(bound)) {
      ++info.num_invalid;
      return;
    }
    ++info.num_in_influence;
    info.min_distance_m = std::min(info.min_distance_m, d);
    const int k = InsertSortedRow(A, b, capacity, &info.num_rows, bound);
    if (k < 0) return;
    A.row(k) = row;
    b[k] = bound;
  };

  for (const ArmCapsule& cap : capsules_) {
    const Vector3d a = LinkPoint(frames, cap.joint, cap.a_J);
    const Vector3d b_end = LinkPoint(frames, cap.joint, cap.b_J);
    for (int i = 0; i < num_circles; ++i) {
      const CircleObstacle& circle = context.obstacles[i];
      if (!circle.p_W.allFinite() || !circle.v_W.allFinite() || !std::isfinite(circle.r) ||
          circle.r < 0.0) {
        info.num_invalid += &cap == &capsules_.front();  // count each obstacle once
        continue;
      }
      SolidObstacle post;  // an infinitely tall post
      post.shape = SolidObstacle::Shape::kUprightCylinder;
      post.p_W << circle.p_W, 0.0;
      post.half << circle.r, 0.0, std::numeric_limits<double>::infinity();
      post.v_W << circle.v_W, 0.0;
      consider(cap, a, b_end, post);
    }
    for (int i = 0; i < num_solids; ++i) {
      const SolidObstacle& o = context.solids[i];
      if (!ValidSolid(o)) {
        info.num_invalid += &cap == &capsules_.front();
        continue;
      }
      if (cap.tool && o.tool_target) continue;
      consider(cap, a, b_end, o);
    }
  }
  output->num_rows = first + info.num_rows;
  return info;
}

}  // namespace mm::control
