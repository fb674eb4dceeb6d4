// The factor of the working set and its two changes: the update when a constraint is added
// (one Householder reflection) and the downdate when one is dropped (Givens rotations), plus
// the pieces they are built from: J0 = L^-T, J = J0 P_0 .. P_{r-1}, the reflector itself.
//
// Active constraints' normals N (n x q) are factored as L^-1 N = Q [R; 0] with H = L L', and
// J = L^-T Q is kept explicitly (J1 = its first q columns, J2 the rest), so the primal step is
// z = J2 J2' n_p and the dual step r = R^-1 J1' n_p.
#include <cmath>
#include <cstring>

#include "workspace.h"

namespace mm::control::qp {

template <int N>
void Workspace::EnsureJ0() {
  const int n = Dim<N>(n_);
  if (!j0_valid_) {
    // J0 = L^-T: column j solves L' c = e_j, upper triangular.
    const double* __restrict L = L_.data();
    double* __restrict J = J0_.data();
    for (int i = 0; i < n * n; ++i) J[i] = 0.0;
    for (int j = 0; j < n; ++j) {
      double* c = &J[j * n];
      c[j] = l_inv_diag_[j];
      for (int i = j - 1; i >= 0; --i) {
        double v = 0.0;
        for (int k = i + 1; k <= j; ++k) v -= L[i * n + k] * c[k];
        c[i] = v * l_inv_diag_[i];
      }
    }
    j0_valid_ = true;
  }
}

template <int N>
void Workspace::FormJ() {
  const int n = Dim<N>(n_);
  EnsureJ0<N>();
  std::memcpy(J_.data(), J0_.data(), sizeof(double) * n * n);
  // The equalities' reflectors, if any: J = L^-T P_0 ... P_{r-1}.
  for (int j = 0; j < refl_count_; ++j) ApplyReflectorToJ<N>(j, &V_[j * n], tau_[j]);
  refl_count_ = 0;
  j_ready_ = true;
}

template <int N>
void Workspace::ApplyReflectorToJ(int q, const double* v, double tau) {
  // J2 <- J2 (I - tau v v') on columns q..n-1: w = J2 v column by column (contiguous), then
  // J2 -= tau w v'.
  const int n = Dim<N>(n_);
  double* __restrict J = J_.data();
  double* __restrict w = w_.data();
  for (int i = 0; i < n; ++i) w[i] = 0.0;
  for (int k = q; k < n; ++k) {
    const double vk = v[k];
    const double* ck = &J[k * n];
    for (int i = 0; i < n; ++i) w[i] += ck[i] * vk;
  }
  for (int k = q; k < n; ++k) {
    double* ck = &J[k * n];
    const double f = tau * v[k];
    for (int i = 0; i < n; ++i) ck[i] -= f * w[i];
  }
}

template <int N>
void Workspace::AddToFactor(int c) {
  const int n = Dim<N>(n_);
  const int q = q_;
  double* __restrict R = R_.data();
  // One Householder reflection P on positions q..n-1 maps d2 to beta e1; J2 <- J2 P keeps
  // J' n = [d1; beta; 0], so R gains the column [d1; beta]. A reflection costs about 4n(n-q)
  // flops against 6n(n-q-1) for the equivalent chain of Givens rotations.
  double tau;
  const double beta = MakeReflector(d_.data(), q, n, &tau);
  const double* __restrict d = d_.data();
  if (tau != 0.0) ApplyReflectorToJ<N>(q, d, tau);
  double* rc = &R[q * n];
  for (int i = 0; i < q; ++i) rc[i] = d[i];
  rc[q] = beta;
  work_[q] = c;
  in_work_[c] = 1;
  q_ = q + 1;
}

template <int N>
void Workspace::DropFromFactor(int k) {
  const int n = Dim<N>(n_);
  double* __restrict J = J_.data();
  double* __restrict R = R_.data();
  in_work_[work_[k]] = 0;
  if (set_aside_) {
    // Constraints set aside as redundant were spanned by a working set that now shrinks.
    const int total = 2 * n + num_in_ + num_eq_;
    for (int c = 0; c < total; ++c)
      if (in_work_[c] == kSetAside) in_work_[c] = 0;
    set_aside_ = false;
  }
  const int q = q_ - 1;
  for (int j = k; j < q; ++j) {
    work_[j] = work_[j + 1];
    u_[j] = u_[j + 1];
    std::memcpy(&R[j * n], &R[(j + 1) * n], sizeof(double) * (j + 2));
  }
  q_ = q;
  // Columns k..q-1 now carry one subdiagonal entry each; Givens rotations on rows (j, j+1)
  // restore the triangle, and the same rotations on J's columns keep J = L^-T Q.
  for (int j = k; j < q; ++j) {
    const double a = R[j * n + j];
    const double b = R[j * n + j + 1];
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h, s = b / h;
    R[j * n + j] = h;
    R[j * n + j + 1] = 0.0;
    for (int l = j + 1; l < q; ++l) {
      const double ra = R[l * n + j], rb = R[l * n + j + 1];
      R[l * n + j] = c * ra + s * rb;
      R[l * n + j + 1] = -s * ra + c * rb;
    }
    double* ja = &J[j * n];
    double* jb = &J[(j + 1) * n];
    for (int i = 0; i < n; ++i) {
      const double va = ja[i], vb = jb[i];
      ja[i] = c * va + s * vb;
      jb[i] = -s * va + c * vb;
    }
  }
}

#define MM_QP_FACTOR(N)                                                       \
  template void Workspace::EnsureJ0<N>();                                     \
  template void Workspace::FormJ<N>();                                        \
  template void Workspace::ApplyReflectorToJ<N>(int, const double*, double); \
  template void Workspace::AddToFactor<N>(int);                               \
  template void Workspace::DropFromFactor<N>(int);
MM_QP_INSTANTIATE(MM_QP_FACTOR)
#undef MM_QP_FACTOR

}  // namespace mm::control::qp
