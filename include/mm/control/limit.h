// The one interface every limit implements, as in mink: a limit reads what the controller
// knows this tick (LimitContext) and narrows the QP's feasible set (LimitOutput), by
// tightening the box lb <= u <= ub, by appending rows a' u <= b, or both:
//
//   Info Apply(const LimitContext& context, LimitOutput* output) const;
//   static constexpr std::string_view name();
//
// The signature is checked at compile time (IsLimit), not dispatched through a virtual call:
// the controller holds each limit by value and calls it directly, so a tick costs no
// indirection and no allocation. Each limit returns its own diagnostics type (Info).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cassert>
#include <limits>
#include <string_view>
#include <type_traits>
#include <utility>

#include "mm/control/dims.h"
#include "mm/control/se3.h"

namespace mm::control {

/// A world-frame circle: centre (m), radius (m, >= 0) and the centre's velocity (m/s; zero for
/// a static obstacle). The obstacle damper bounds the approach speed relative to it.
struct CircleObstacle {
  Vector2d p_W = Vector2d::Zero();
  double r = 0.0;
  Vector2d v_W = Vector2d::Zero();
};

/// A known 3D obstacle for the arm (arm_collision.h): a box or an upright cylinder, given by
/// the scenario (the table, the barrel), unlike the lidar's circles.
struct SolidObstacle {
  enum class Shape { kBox, kUprightCylinder };
  Shape shape = Shape::kBox;
  Vector3d p_W = Vector3d::Zero();  ///< m, world: the centre of the box or of the cylinder
  /// m, box: half extents along its own axes; cylinder: (radius, unused, half height; +inf:
  /// infinitely tall).
  Vector3d half = Vector3d::Zero();
  double yaw = 0.0;                 ///< rad, the box's axes about world z
  Vector3d v_W = Vector3d::Zero();  ///< m/s, its velocity (zero: static)
  /// The task's contact target (the table pressed on, the barrel pushed): only the arm's links
  /// keep away from it, the tool may touch it.
  bool tool_target = false;
};

/// What a limit may read this tick. The obstacle array must outlive the Apply calls.
struct LimitContext {
  /// n_q: [x_b, y_b, theta_b (a moving base), q_arm] (m, rad), world; the default robot's size.
  VectorNd q = VectorNd::Zero(kNumJoints);
  double dt = 0.008;                          ///< s, the control period
  const CircleObstacle* obstacles = nullptr;  ///< world-frame circles (e.g. from the lidar)
  int num_obstacles = 0;                      ///< entries of obstacles; 0 when it is null
  const SolidObstacle* solids = nullptr;      ///< known 3D obstacles (for the arm)
  int num_solids = 0;                         ///< entries of solids; 0 when it is null
};

/// Where limits write: views on the QP's storage (qp.h layout), so writing allocates nothing.
/// The box lb, ub (n_u entries, asserted equal) is narrowed in place; rows are appended after
/// num_rows, up to capacity() = min(A.rows(), b.size()); A has n_u columns.
struct LimitOutput {
  LimitOutput(Eigen::Ref<Eigen::VectorXd> lb_, Eigen::Ref<Eigen::VectorXd> ub_,
              Eigen::Ref<Eigen::MatrixXd> A_, Eigen::Ref<Eigen::VectorXd> b_)
      : lb(lb_.data(), lb_.size()), ub(ub_.data(), ub_.size()), A(A_), b(b_) {
    assert(lb_.size() == ub_.size() && lb_.size() <= kMaxDofs && A_.cols() == lb_.size());
  }
  /// A box only, with no room for rows.
  LimitOutput(Eigen::Ref<Eigen::VectorXd> lb_, Eigen::Ref<Eigen::VectorXd> ub_)
      : LimitOutput(lb_, ub_, Eigen::Map<Eigen::MatrixXd>(nullptr, 0, lb_.size()),
                    Eigen::Map<Eigen::VectorXd>(nullptr, 0)) {}

  /// No limit yet: lb = -inf, ub = +inf, no rows. The limits then only ever narrow, so the
  /// order they run in changes nothing but which one a clamped damper bound defers to.
  void Clear() {
    AtDefaultSize(lb.size(), [&](auto size) {
      using Vector = Eigen::Matrix<double, decltype(size)::value, 1>;
      Eigen::Map<Vector>(lb.data(), lb.size())
          .setConstant(-std::numeric_limits<double>::infinity());
      Eigen::Map<Vector>(ub.data(), ub.size()).setConstant(std::numeric_limits<double>::infinity());
    });
    num_rows = 0;
  }
  int capacity() const { return static_cast<int>(std::min<Eigen::Index>(A.rows(), b.size())); }

  // Views of the robot's n_u inputs.
  Eigen::Map<VectorNd> lb, ub;
  Eigen::Ref<Eigen::MatrixXd> A;
  Eigen::Ref<Eigen::VectorXd> b;
  int num_rows = 0;  ///< rows of A / b in use
};

/// Where a row with right side `bound` goes among the `*num_rows` rows of A, b that are kept
/// sorted by b, tightest first (stable for ties), in at most `capacity` rows: shifts the looser
/// rows down one and returns the free index (counting the row in *num_rows), or -1 when all
/// `capacity` rows are tighter. When full, the loosest row is dropped: the tightest bounds are
/// the likeliest to bind. The caller writes row k.
template <typename MatA, typename VecB>
int InsertSortedRow(MatA& A, VecB& b, int capacity, int* num_rows, double bound) {
  int k;
  if (*num_rows < capacity) {
    k = (*num_rows)++;
  } else if (capacity > 0 && bound < b[capacity - 1]) {
    k = capacity - 1;
  } else {
    return -1;
  }
  for (; k > 0 && b[k - 1] > bound; --k) {
    A.row(k) = A.row(k - 1);
    b[k] = b[k - 1];
  }
  return k;
}

/// IsLimit<L>::value: L has the limit interface above.
template <typename L, typename = void>
struct IsLimit : std::false_type {};
template <typename L>
struct IsLimit<L,
               std::void_t<decltype(std::declval<const L&>().Apply(
                               std::declval<const LimitContext&>(), std::declval<LimitOutput*>())),
                           decltype(std::string_view(L::name()))>> : std::true_type {};

}  // namespace mm::control
