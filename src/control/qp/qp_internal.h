// Constants and small helpers shared by the solver's steps (workspace.h): tolerances, the
// constraint-id decoder, dot products, the Householder reflector, the triangular solve and
// the one linear-dependence test. Not installed; nothing outside src/control includes it.
//
// The steps follow the names a reader of DAQP's sources will know (prepare, add/remove
// constraint, update/downdate the factor, compute the step), written from the mathematics of
// Goldfarb-Idnani (Math. Programming 27, 1983), not from any other code.
#pragma once

#include <cmath>
#include <limits>

#include "mm/control/qp.h"

namespace mm::control::qp {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Inlined into its one caller whatever the inliner's size heuristics say (workspace.h).
#if defined(__GNUC__)
#define MM_QP_STEP_INLINE [[gnu::always_inline]] inline
#else
#define MM_QP_STEP_INLINE inline
#endif

// The controller's size, the one worth a dedicated instantiation.
constexpr int kFixedN = 9;

// The size compiled in (N > 0) or the runtime one.
template <int N>
inline int Dim(int n) {
  return N > 0 ? N : n;
}

// A constraint counts as violated when its slack is below -kFeasTol times its scale
// (1 + |b| / ||n|| + ||x||_inf, all in the units of the normalised constraint). Rounding in the
// slack of a constraint that the step just made active is about 1e-16 times that scale, so
// 1e-10 leaves six orders of margin (no spurious re-adding of degenerate constraints) while
// staying two orders below the 1e-8 accuracy the controller needs.
constexpr double kFeasTol = 1e-10;

// A new normal is linearly dependent on the working set when the part of L^-1 n outside the
// span of the working set's (||d2||) is below kDepTol times ||L^-1 n||. Exactly dependent rows
// (duplicates, lb == ub, bounds spanned by equalities) come out near 1e-16.
constexpr double kDepTol = 1e-10;

// Entries of the dual step r below kDualTol times ||r||_inf are rounding, not a direction in
// which a multiplier decreases.
constexpr double kDualTol = 1e-12;

// Equalities that are linearly dependent on earlier ones are redundant when their residual is
// below this times their scale, and inconsistent otherwise.
constexpr double kEqTol = 1e-9;

// The Gram path (Workspace::WorkingSetByGram) gives the working set up to the QR path when an
// LDL' pivot falls below this fraction of its diagonal: that constraint's part outside the span
// of the earlier ones (in the H^-1 metric) is below 1e-2 of its length. Squaring the
// conditioning then costs digits: at 1e-10 the stress set's degenerate warm sets came out
// with KKT residuals near 3e-12, at 1e-4 as the QR path's (1e-14), at the same speed.
constexpr double kGramPivotTol = 1e-4;
// ... and refines its solution once when the working set's residual after the first solve is
// above this times its scale (rounding is about 1e-16 of it). At 1e-14 the nominal set's
// worst KKT residual was 4e-14 against the QR path's 1e-15; at 3e-16 it is 5e-16, for about
// 4 % more time on the stress set.
constexpr double kGramRefineTol = 3e-16;

// in_work_ value of a constraint found redundant with the current working set.
constexpr unsigned char kSetAside = 2;

// True if every entry is finite: v * 0 is 0 for finite v and NaN for +-inf and NaN, and the
// sum is a single vectorisable pass without branches.
inline bool AllFinite(const double* v, int count) {
  double acc = 0.0;
  for (int i = 0; i < count; ++i) acc += v[i] * 0.0;
  return acc == 0.0;
}

// a' b over len entries with four partial sums. g++ keeps a floating-point sum in source order
// (no -ffast-math), so a plain loop is one chain of dependent adds; four chains let the
// vectoriser pack them and keep the FMA units busy. With len known at compile time (N = 9)
// the loop unrolls completely.
inline double Dot(const double* __restrict a, const double* __restrict b, int len) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= len; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < len; ++i) s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

// The one linear-dependence test: d = J' n for a candidate normal n and a working set of
// size q, so ||d1|| (the first q entries) is n's part inside the span of the working set's
// normals and ||d2|| (the rest) the part outside, both in the L^-1 metric. Returns ||d2||^2
// in *d2sq, which the full step needs.
inline bool DependentOnWorkingSet(const double* d, int q, int n, double* d2sq) {
  const double d1sq = Dot(d, d, q);
  const double d2 = Dot(d + q, d + q, n - q);
  *d2sq = d2;
  return d2 <= kDepTol * kDepTol * (d1sq + d2);
}

// The Householder reflection P = I - tau v v' on positions q..n-1 of d that maps d[q..n) to
// beta e1; v overwrites d[q..n). Returns beta; tau = 0 when d[q..n) already is a multiple of e1.
inline double MakeReflector(double* __restrict d, int q, int n, double* tau) {
  const double sigma = Dot(d + q + 1, d + q + 1, n - q - 1);
  if (!(sigma > 0.0)) {
    *tau = 0.0;
    return d[q];
  }
  const double norm = std::sqrt(d[q] * d[q] + sigma);
  const double alpha = d[q] >= 0.0 ? -norm : norm;  // no cancellation in v0
  d[q] -= alpha;
  *tau = 2.0 / (d[q] * d[q] + sigma);
  return alpha;
}

// ---- constraint ids ----------------------------------------------------------------------
// Every constraint is held as n_c' x >= b_c under one internal id c:
//   [0, n)        lower bound on x[c]:          n = e_c,   b = lb_c
//   [n, 2n)       upper bound on x[c - n]:      n = -e_i,  b = -ub_i
//   2n + j        general row j of normals_:    inequality rows first (j < num_in), then the
//                 equalities (j - num_in)
// This is the one place that decodes an id; everything else asks it.
enum class ConstraintKind { kLower, kUpper, kRow };

struct ConstraintRef {
  ConstraintKind kind;
  int index;  // the variable for a bound, the row of normals_ for a general row
  bool is_bound() const { return kind != ConstraintKind::kRow; }
};

inline ConstraintRef DecodeConstraint(int c, int n) {
  if (c < n) return {ConstraintKind::kLower, c};
  if (c < 2 * n) return {ConstraintKind::kUpper, c - n};
  return {ConstraintKind::kRow, c - 2 * n};
}

inline int LowerBoundId(int i) { return i; }
inline int UpperBoundId(int i, int n) { return n + i; }
inline int RowId(int row, int n) { return 2 * n + row; }

// ---- triangular solves -------------------------------------------------------------------
// The one triangular solve with the working set's factor: R is upper triangular, column-major
// with leading dimension ld, and only its leading q x q block is used. In place on x:
//   kTranspose = false:  R x = b  (back substitution; the dual step r = R^-1 d1, u = R^-1 w)
//   kTranspose = true:   R' x = b (forward substitution; w = R^-T (b_A - N' x0))
// The order of the sums is part of the answer: another order changes the last bits of x
// (tools/qp_bits.cc compares two builds bit for bit).
template <bool kTranspose>
inline void SolveR(const double* __restrict R, int ld, int q, double* __restrict x) {
  if (kTranspose) {
    for (int j = 0; j < q; ++j) {
      const double* rc = &R[j * ld];
      double v = x[j];
      for (int i = 0; i < j; ++i) v -= rc[i] * x[i];
      x[j] = v / rc[j];
    }
  } else {
    for (int j = q - 1; j >= 0; --j) {
      double v = x[j];
      for (int l = j + 1; l < q; ++l) v -= R[l * ld + j] * x[l];
      x[j] = v / R[j * ld + j];
    }
  }
}

}  // namespace mm::control::qp
