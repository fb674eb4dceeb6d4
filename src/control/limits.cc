#include "mm/control/limits.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

#include "config_checks.h"
#include "mm/control/planar.h"

namespace mm::control {
namespace {

constexpr std::string_view kInputNames[] = {"base vx",      "base vy",       "base wz",
                                                      "shoulder_pan", "shoulder_lift", "elbow",
                                                      "wrist_1",      "wrist_2",       "wrist_3"};

}  // namespace

std::string_view InputName(int i) {
  constexpr int n = static_cast<int>(std::size(kInputNames));
  return (i >= 0 && i < n) ? kInputNames[i] : std::string_view("?");
}

std::string_view ArmInputName(int i) { return InputName(3 + i); }

// ---- Velocity bounds ---------------------------------------------------------------------

namespace {

void PaperBounds(const Dims& dims, VectorNd* u_min, VectorNd* u_max) {
  u_max->resize(dims.n_u());
  const double base[3] = {0.5, 0.5, 0.25};  // vx, vy, wz
  if (dims.base == BaseType::kOmni) u_max->head<3>() << base[0], base[1], base[2];
  if (dims.base == BaseType::kDiffDrive) u_max->head<2>() << base[0], base[2];
  u_max->tail(dims.n_arm).setConstant(0.25);
  *u_min = Negated(*u_max);
}

// Row k of the obstacle rows: the base twist's coefficients (a_b; a_wz) in the robot's inputs (a
// diff drive's (v, omega) give the twist (v, 0, omega)), zero on the arm.
template <class Rows>
inline void WriteBaseRow(Rows& A, int k, BaseType base, const Vector2d& a_b, double a_wz) {
  A.row(k).setZero();
  A(k, 0) = a_b.x();
  if (base == BaseType::kOmni) A(k, 1) = a_b.y();
  A(k, base == BaseType::kOmni ? 2 : 1) = a_wz;
}

// The z of the cross product (a, 0) x (b, 0): the yaw coupling of a contact at a with normal b.
inline double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

inline bool ValidObstacle(const CircleObstacle& o) {
  return o.p_W.allFinite() && o.v_W.allFinite() && std::isfinite(o.r) && o.r >= 0.0;
}

}  // namespace

VectorNd Negated(const VectorNd& v) {
  VectorNd out(v.size());
  for (int i = 0; i < v.size(); ++i) out[i] = -v[i];
  return out;
}

VelocityBounds::VelocityBounds() { PaperBounds(Dims{}, &u_min, &u_max); }

VelocityBounds VelocityBoundsFor(const Dims& dims) {
  VelocityBounds b;
  PaperBounds(dims, &b.u_min, &b.u_max);
  return b;
}

VelocityLimit::VelocityLimit(const VelocityBounds& bounds) : bounds_(bounds) { Validate(bounds_); }

void VelocityLimit::Apply(const LimitContext& /*context*/, LimitOutput* output) const {
  AtDefaultSize(output->lb.size(), [&](auto size) {
    using Vector = Eigen::Matrix<double, decltype(size)::value, 1>;
    const Eigen::Index n = output->lb.size();
    Eigen::Map<Vector> lb(output->lb.data(), n), ub(output->ub.data(), n);
    lb = lb.cwiseMax(Eigen::Map<const Vector>(bounds_.u_min.data(), n));
    ub = ub.cwiseMin(Eigen::Map<const Vector>(bounds_.u_max.data(), n));
  });
}

// ---- Obstacle velocity dampers (8) -------------------------------------------------------

ObstacleDamper::ObstacleDamper(const ObstacleDamperConfig& config, BaseType base)
    : config_(config), base_(base) {
  detail::Check(config_);
}

ObstacleRowsInfo ObstacleDamper::Apply(const LimitContext& context, LimitOutput* output) const {
  const ObstacleDamperConfig& c = config_;
  const CircleObstacle* obstacles = base_ != BaseType::kFixed ? context.obstacles : nullptr;
  const int num_obstacles = obstacles != nullptr ? std::max(context.num_obstacles, 0) : 0;
  // Our rows go after those already written; they are sorted among themselves only.
  const int first = std::min(output->num_rows, output->capacity());
  const int capacity = output->capacity() - first;
  auto A = output->A.middleRows(first, capacity);
  auto b = output->b.segment(first, capacity);
  ObstacleRowsInfo info;
  if (num_obstacles == 0) return info;  // skip the trigonometry on an empty scene
  const Vector3d q_b = context.q.head<3>();
  if (!q_b.allFinite()) {
    info.num_invalid = num_obstacles;
    return info;
  }
  const Vector2d p_b = q_b.head<2>();
  const PlanarRotation R_WB(q_b.z());
  const PlanarRotation R_BW = R_WB.inverse();
  const DamperGains& g = c.gains;
  const double scale = g.xi / (g.influence_m - g.safety_m);

  // One row a' u <= bound for gap d_o, whose base-twist coefficients are (a_b; a_wz), a_b = the
  // normal in the base frame; `n_dot_v` is n' v_o, the obstacle's own approach. Kept sorted by
  // bound (= by distance), nearest first, stable for ties; when full, the farthest is dropped.
  auto add_row = [&](double d_o, const Vector2d& a_b, double a_wz, double n_dot_v) {
    if (!(d_o < g.influence_m)) return;
    ++info.num_in_influence;
    info.min_distance_m = std::min(info.min_distance_m, d_o);
    // Right side of (8), for the approach speed relative to the obstacle: n' (v_p - v_o) <=
    // scale (d_o - d_s). A static obstacle has v_o = 0, the paper's form.
    const double bound = scale * (d_o - g.safety_m) + n_dot_v;
    const int k = InsertSortedRow(A, b, capacity, &info.num_rows, bound);
    if (k < 0) return;
    WriteBaseRow(A, k, base_, a_b, a_wz);
    b[k] = bound;
  };
  // A circle of radius `radius` centred at o_B in the base frame. Its closest point is
  // o_B + radius n, and w x (radius n) is normal to n: only the centre's offset couples the yaw.
  // Returns false when the obstacle's centre is on the circle's (no direction n).
  auto add_circle = [&](const CircleObstacle& obs, const Vector2d& o_B, double radius) {
    const bool centred = o_B.isZero();
    const Vector2d diff = obs.p_W - (centred ? p_b : Vector2d(p_b + R_WB * o_B));
    const double centre_dist = diff.norm();
    if (!(centre_dist > 0.0)) return false;
    const Vector2d n = diff / centre_dist;  // world frame
    // n' [I2 0] B u = n' R(theta) (vx, vy) = (R(theta)' n)' (vx, vy).
    const Vector2d a_b = R_BW * n;
    const double a_wz = centred ? 0.0 : Cross(o_B, a_b);
    add_row(centre_dist - obs.r - radius, a_b, a_wz, n.dot(obs.v_W));
    return true;
  };

  for (int o = 0; o < num_obstacles; ++o) {
    const CircleObstacle& obs = obstacles[o];
    if (!ValidObstacle(obs)) {
      ++info.num_invalid;
      continue;
    }
    switch (c.footprint.shape) {
      case FootprintShape::kCircle:
        if (!add_circle(obs, Vector2d::Zero(), c.footprint.base_radius_m)) ++info.num_invalid;
        break;
      case FootprintShape::kCircles:
        for (const FootprintCircle& circle : c.footprint.circles) {
          if (!add_circle(obs, circle.centre_m, circle.radius_m)) ++info.num_invalid;
        }
        break;
      case FootprintShape::kBox: {
        const FootprintContact k = BoxContact(
            0.5 * c.footprint.box_size_m, c.footprint.box_offset_m, R_BW * (obs.p_W - p_b), obs.r);
        add_row(k.distance_m, k.normal_B, Cross(k.point_B, k.normal_B),
                k.normal_B.dot(R_BW * obs.v_W));
        break;
      }
    }
  }
  output->num_rows = first + info.num_rows;
  return info;
}

// ---- Arm joint position dampers ----------------------------------------------------------

JointLimitDamperConfig::JointLimitDamperConfig() {
  constexpr double kPi = 3.14159265358979323846;
  q_min << -0.75 * kPi, -1.25 * kPi, -kPi, -2 * kPi, -2 * kPi, -2 * kPi;
  q_max << 0.75 * kPi, -0.25 * kPi, kPi, 2 * kPi, 2 * kPi, 2 * kPi;
}

JointLimitDamper::JointLimitDamper(const JointLimitDamperConfig& config)
    : config_(config), dims_(), q_min_(config.q_min), q_max_(config.q_max) {
  detail::Check(config_);
}

JointLimitDamper::JointLimitDamper(const JointLimitDamperConfig& config, const Dims& dims,
                                   const VectorNd& q_min, const VectorNd& q_max)
    : config_(config), dims_(dims), q_min_(q_min), q_max_(q_max) {
  detail::Check(config_);
  if (q_min_.size() != dims.n_arm || q_max_.size() != dims.n_arm) {
    throw std::invalid_argument("JointLimitDamper: expected " + std::to_string(dims.n_arm) +
                                " arm joint limits, found " + std::to_string(q_min_.size()) +
                                " and " + std::to_string(q_max_.size()));
  }
  for (int j = 0; j < dims.n_arm; ++j) {
    if (q_max_[j] - q_min_[j] > 2.0 * config_.safety) continue;  // +-inf passes
    throw std::invalid_argument("JointLimitDamper: arm joint " + std::to_string(j) +
                                ": expected q_max > q_min + 2 safety_rad = " +
                                FormatNumber(q_min_[j] + 2.0 * config_.safety) + ", found " +
                                FormatNumber(q_max_[j]));
  }
}

JointDamperInfo JointLimitDamper::Apply(const LimitContext& context, LimitOutput* output) const {
  Eigen::Map<VectorNd>& lb = output->lb;
  Eigen::Map<VectorNd>& ub = output->ub;
  const VectorNd& q = context.q;
  const JointLimitDamperConfig& c = config_;
  const double scale = c.xi / (c.influence - c.safety);
  const int u0 = dims_.n_u_base(), q0 = dims_.n_q_base();
  JointDamperInfo info;
  for (int j = 0; j < dims_.n_arm; ++j) {
    const int i = u0 + j;
    const unsigned bit = 1u << j;
    const double lo = lb[i], hi = ub[i];
    const double qj = q[q0 + j];
    if (!std::isfinite(qj)) {
      // No position, no damper: hold the joint (at the admissible rate nearest 0).
      lb[i] = ub[i] = std::clamp(0.0, lo, hi);
      info.clamped |= bit;
      continue;
    }
    double new_lo = lo, new_hi = hi;
    const double from_min = qj - q_min_[j];
    if (from_min < c.influence) {
      info.lower_active |= bit;
      double d = -scale * (from_min - c.safety);
      if (d > hi) {  // inside the margin: asks for more than ub allows; move out at ub
        d = hi;
        info.clamped |= bit;
      }
      new_lo = std::max(lo, d);
    }
    const double to_max = q_max_[j] - qj;
    if (to_max < c.influence) {
      info.upper_active |= bit;
      double d = scale * (to_max - c.safety);
      if (d < lo) {
        d = lo;
        info.clamped |= bit;
      }
      new_hi = std::min(hi, d);
    }
    lb[i] = new_lo;
    ub[i] = new_hi;
  }
  return info;
}

// ---- Fallbacks -----------------------------------------------------------------------------

namespace {

template <typename Row>
double MinOverBoxImpl(const Row& a, const Eigen::Ref<const Eigen::VectorXd>& lb,
                      const Eigen::Ref<const Eigen::VectorXd>& ub) {
  double m = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    // Skipping a_i = 0 keeps 0 * inf (an unbounded variable the row ignores) out of the sum.
    if (a[i] > 0.0) {
      m += a[i] * lb[i];
    } else if (a[i] < 0.0) {
      m += a[i] * ub[i];
    }
  }
  return m;
}

}  // namespace

double MinOverBox(const Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>& a,
                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                  const Eigen::Ref<const Eigen::VectorXd>& ub) {
  assert(a.size() == lb.size() && a.size() == ub.size());
  return MinOverBoxImpl(a, lb, ub);
}

int RelaxRowsToBox(const Eigen::Ref<const Eigen::VectorXd>& lb,
                   const Eigen::Ref<const Eigen::VectorXd>& ub,
                   const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::Ref<Eigen::VectorXd> b,
                   int num_rows) {
  assert(A.cols() == lb.size() && A.cols() == ub.size());
  assert(num_rows <= A.rows() && num_rows <= b.size());
  int raised = 0;
  for (int k = 0; k < num_rows; ++k) {
    const double m = MinOverBoxImpl(A.row(k), lb, ub);
    if (b[k] < m) {  // false for NaN: such a row is not ours to repair
      b[k] = m + 1e-9 * (1.0 + std::abs(m));
      ++raised;
    }
  }
  return raised;
}

int RelaxRowsToStop(Eigen::Ref<Eigen::VectorXd> b, int num_rows) {
  assert(num_rows <= b.size());
  int raised = 0;
  for (int k = 0; k < num_rows; ++k) {
    if (b[k] < 0.0) {
      b[k] = 0.0;
      ++raised;
    }
  }
  return raised;
}

}  // namespace mm::control
