// The manipulability index (9) of the arm and its analytic gradient, for the Objective (11)
// and Constraint (12) forms of manipulability maximisation.
#pragma once

#include <array>

#include "mm/control/dims.h"
#include "mm/control/se3.h"

namespace mm::control {

/// m(q) = sqrt(det(J_a J_a')) of (9), on the 6 x n_arm arm block J_a of the Jacobian (the last
/// n_arm columns of J_WE; the paper uses only the arm joints: the base cannot make the arm
/// singular).
double ManipulabilityIndex(const Matrix6Nd& J_WE, int n_arm);

/// dm/dq_i = m tr((J_a J_a')^-1 J_a (dJ_a/dq_i)') for all n_q joints (the trace formula under
/// (10)), from the full dJ/dq of ComputeJacobianDerivatives. Returns m. For a square J_a (6
/// joints), (J_a J_a')^-1 J_a = J_a^-T, which we take from a pivoted elimination of J_a rather
/// than from J_a J_a' (whose condition number is squared). At an exact singularity (m below
/// 1e-12) the gradient of m does not exist and we return zeros.
double ManipulabilityGradient(const Matrix6Nd& J_WE, int n_arm,
                              const std::array<Matrix6Nd, kMaxDofs>& dJ_dq, VectorNd* gradient);

/// The same gradient (n_q entries) from the arm block's derivatives only
/// (ComputeArmJacobianDerivatives), as the controller's 125 Hz loop uses it. The base entries
/// are exactly 0: translating the base leaves J unchanged and turning it by R maps J_a to
/// diag(R, R) J_a, of the same m.
double ArmManipulabilityGradient(const Matrix6Nd& J_WE, int n_arm,
                                 const std::array<Matrix6Nd, kMaxDofs>& dJa_dqa,
                                 VectorNd* gradient);

}  // namespace mm::control
