// The sizes of the mobile manipulator and the types that hold its vectors and matrices.
//
// q = [q_base; q_arm] has n_q = n_q_base + n_arm entries and u = [u_base; u_arm] has
// n_u = n_u_base + n_arm, the base first. The base is omnidirectional (q_base = (x, y, theta),
// u_base = (vx, vy, wz) in the base frame), differential drive (the same q_base, u_base =
// (v, omega)) or fixed (neither); the arm has the URDF chain's joints. RobotModel holds the
// sizes (robot_model.h); mm::control never fixes them at compile time.
//
// Representation: fixed-capacity Eigen types, Matrix<double, Dynamic, 1, 0, kMaxDofs, 1> and
// its kin below. Their storage is a plain array of the capacity inside the object, so creating, copying
// and resizing one never touches the heap: the 125 Hz loop stays free of allocation for every
// robot, with one compiled controller (a template on the sizes would compile the controller
// once per robot and put the sizes into every signature). For a capacity this small (12 < 16,
// EIGEN_CACHEFRIENDLY_PRODUCT_THRESHOLD) Eigen keeps its coefficient-based products, but it
// does not evaluate them in the same order as a fixed 6x9 or 9x9 product: measured on this
// machine (-march=native, AVX2 + FMA, Eigen 3.4.0) over 1e5 random matrices, J u, A' Q V and
// J' J round the same, while the 9x6x9 lazy product A'Q A, a dot product of 9 and the sum of
// a 6x6 coefficient-wise product round differently in 20 % to 100 % of the cases (their
// reductions are unrolled in another tree). The reductions on the controller's path whose order
// reaches the UR10's results therefore run through a fixed-size Eigen::Map when the sizes are
// the UR10's: QP1's Hessian A'QA (FillQp1, controller.cc) and the 6x6 contraction of the
// manipulability gradient (Contract, manipulability.cc); everything else is size-generic and
// rounds as before. tools/compare_outputs.py against the fixed-size build checks it.
#pragma once

#include <Eigen/Core>
#include <type_traits>

namespace mm::control {

/// The most coordinates (n_q) and inputs (n_u) a robot may have: a 7-joint arm with a torso on
/// an omnidirectional base (11) fits. More costs stack space and speed in every tick.
inline constexpr int kMaxDofs = 12;

/// n_q or n_u entries (the comment of each use says which).
using VectorNd = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDofs, 1>;
/// 6 x n: a Jacobian (columns: q or inputs u).
using Matrix6Nd = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDofs>;
/// 3 x n: a point Jacobian.
using Matrix3Nd = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>;
/// n x 6.
using MatrixN6d = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxDofs, 6>;
/// n x n.
using MatrixNNd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDofs, kMaxDofs>;

/// How the base moves: its coordinates and inputs, and B(q) of (1) (kinematics.h).
enum class BaseType {
  kOmni,       ///< q_base = (x, y, theta), u_base = (vx, vy, wz) in the base frame
  kDiffDrive,  ///< q_base = (x, y, theta), u_base = (v, omega): no sideways motion
  kFixed,      ///< no base coordinates, no base inputs
};

/// n_q_base, n_u_base of each base type.
constexpr int BaseCoordinates(BaseType b) { return b == BaseType::kFixed ? 0 : 3; }
constexpr int BaseInputs(BaseType b) {
  return b == BaseType::kOmni ? 3 : b == BaseType::kDiffDrive ? 2 : 0;
}

/// A robot's sizes: the base type and the arm's joint count (RobotModel::dims()). The default
/// is the UR10 on the omnidirectional Ridgeback.
struct Dims {
  BaseType base = BaseType::kOmni;
  int n_arm = 6;
  constexpr int n_q_base() const { return BaseCoordinates(base); }
  constexpr int n_u_base() const { return BaseInputs(base); }
  constexpr int n_q() const { return n_q_base() + n_arm; }  ///< entries of q
  constexpr int n_u() const { return n_u_base() + n_arm; }  ///< entries of u
};

// The default robot's sizes (the UR10 on the omnidirectional Ridgeback). mm::control does not
// use them; they remain for the layers that still hold that robot fixed: the curated MJCF's
// world (mm::sim) and the scenario file's keys of 9 and 6 entries.
inline constexpr int kNumBaseJoints = 3;  // x_b, y_b, theta_b (inputs: vx, vy, wz)
inline constexpr int kNumArmJoints = 6;   // the UR10's six revolute joints
inline constexpr int kNumJoints = kNumBaseJoints + kNumArmJoints;

/// f(std::integral_constant<int, N>{}) with N = kNumJoints when n is the default robot's n_u,
/// else N = Eigen::Dynamic. A per-tick loop over the inputs written once through it compiles
/// to straight-line fixed-size code for the default robot and stays generic for the others
/// (f must return the same type for both).
template <class F>
decltype(auto) AtDefaultSize(Eigen::Index n, F&& f) {
  if (n == kNumJoints) return f(std::integral_constant<int, kNumJoints>{});
  return f(std::integral_constant<int, Eigen::Dynamic>{});
}

}  // namespace mm::control
