// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Weighted damped least squares (WDLS) for one Jacobian block: the inverse of
/// the contact-velocity equation  u = J q_dot  for one finger.
///
///   q_dot = W_q^-1 J^T (J W_q^-1 J^T + lambda^2 W_x^-1)^-1 u
///
/// with diagonal joint weights W_q (a larger weight moves a joint less), diagonal
/// task weights W_x, damping lambda (constant, or adaptive from the smallest
/// singular value), joint-limit weights and a uniform joint-velocity-limit
/// scaling. See docs/inverse_kinematics.md for the schemes and their equations.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "inhand/core/scalar.hpp"
#include "inhand/core/status.hpp"
#include "inhand/core/types.hpp"
#include "inhand/math/eigen3x3.hpp"
#include "inhand/math/ldlt.hpp"
#include "inhand/math/svd.hpp"

namespace inhand {

/// How the damping lambda is chosen.
enum class DampingMode {
  kConstant,  ///< lambda = WdlsOptions::lambda always.
  kAdaptive,  ///< lambda^2 = lambda_max^2 (1 - (sigma_min / epsilon)^2) inside sigma_min < epsilon, else 0.
};

/// How the damped system is solved.
enum class WdlsMethod {
  /// Cholesky (LDL^T) of the small Rows x Rows matrix A + lambda^2 I, A = B B^T
  /// with B = W_x^1/2 J W_q^-1/2; singular values from the closed-form
  /// eigenvalues of A (psdEigenvalues3). Falls back to the SVD for an undamped singular block.
  kCholesky,
  /// Jacobi SVD of B (exact singular values; KDL's formula). Slower.
  kSvd,
};

/// Parameters of the WDLS solve. Defaults suit a fingertip contact Jacobian of
/// a human-sized hand (singular values up to ~0.1 m/rad).
template <typename Scalar>
struct WdlsOptions {
  WdlsMethod method = WdlsMethod::kCholesky;     ///< Solver, see WdlsMethod.
  DampingMode damping = DampingMode::kAdaptive;  ///< Damping scheme, see DampingMode.
  Scalar lambda = Scalar(0);                     ///< kConstant: damping lambda [m], >= 0.
  Scalar lambda_max = Scalar(0.005);             ///< kAdaptive: lambda at sigma_min = 0 [m], >= 0.
  Scalar singular_region = Scalar(0.005);        ///< kAdaptive: epsilon [m], > 0: damping only below it.
  /// Raise the weight of a joint that moves toward its nearer limit (Chan and
  /// Dubey's gradient weights, see docs/inverse_kinematics.md).
  bool joint_limit_weighting = true;
  Scalar max_joint_weight = Scalar(1e8);  ///< Cap on a joint-limit weight factor.
  /// Scale a block's q_dot uniformly so that no joint exceeds its velocity limit.
  bool velocity_limits = true;
  /// Undamped singular values below pinv_tolerance * sigma_max are treated as zero.
  Scalar pinv_tolerance = Scalar(100) * Eigen::NumTraits<Scalar>::epsilon();
};

/// What one block's solve did.
template <typename Scalar, int Rows>
struct WdlsResult {
  Status status = Status::kInactive;  ///< ok, damped, velocity limited, inactive or a failure.
  bool damped = false;                ///< Adaptive damping was active (sigma_min < epsilon).
  bool velocity_limited = false;      ///< q_dot was scaled down to the velocity limits.
  bool joint_limited = false;         ///< (hand solve) a joint target was clamped into its limits.
  Scalar lambda = Scalar(0);          ///< Damping used [m].
  Scalar velocity_scale = Scalar(1);  ///< Factor applied to q_dot for the velocity limits (<= 1).
  /// Singular values of the weighted block B = W_x^1/2 J W_q^-1/2, descending
  /// [m/rad]; entries beyond the number of joints are 0.
  Eigen::Matrix<Scalar, Rows, 1> singular_values = Eigen::Matrix<Scalar, Rows, 1>::Zero();
  /// Manipulability of the weighted block: the product of its singular values
  /// (sqrt(det(B B^T))); 0 at a singularity.
  Scalar manipulability = Scalar(0);
  Scalar residual = Scalar(0);  ///< |J q_dot - u| after the solve [m/s] (saturates at the largest finite value).
};

/// Per-joint inputs of one block (all of the block's n joints).
template <typename Scalar, int MaxCols>
struct WdlsJoints {
  BoundedVector<Scalar, MaxCols> q;               ///< Joint angles [rad] (joint-limit weights).
  BoundedVector<Scalar, MaxCols> lower;           ///< Lower limits [rad].
  BoundedVector<Scalar, MaxCols> upper;           ///< Upper limits [rad].
  BoundedVector<Scalar, MaxCols> velocity_limit;  ///< [rad/s], > 0, +inf for none.
  BoundedVector<Scalar, MaxCols> weight;          ///< Base joint weights W_q, > 0.
};

namespace detail {

/// Chan and Dubey's joint-limit gradient |dH/dq| with
/// H = sum (hi - lo)^2 / (4 (hi - q)(q - lo)), q kept a hair inside the range.
template <typename Scalar>
Scalar jointLimitGradient(const Scalar& q, const Scalar& lo, const Scalar& hi, const Scalar& cap) {
  using std::abs;
  const Scalar range = hi - lo;
  if (!(range > Scalar(0))) return cap;
  const Scalar margin = range * Scalar(1e-6);
  const Scalar qc = clamp(q, lo + margin, hi - margin);
  const Scalar a = hi - qc, b = qc - lo;
  const Scalar g = abs(range * range * (Scalar(2) * qc - hi - lo) / (Scalar(4) * a * a * b * b));
  return g < cap ? g : cap;
}

/// The joint-limit pass's weights (Chan and Dubey 1995, with the direction
/// test on the current solution instead of the history of |dH/dq|) for @p n
/// joints: @p w[j] is the base weight, raised by 1 + |dH/dq| for each joint
/// that @p qdot drives toward its nearer limit. @return whether any weight was raised.
template <typename Scalar>
bool jointLimitWeights(int n, const Scalar* q, const Scalar* lower, const Scalar* upper, const Scalar* weight,
                       const Scalar* qdot, const Scalar& cap, Scalar* w) {
  bool changed = false;
  for (int j = 0; j < n; ++j) {
    w[j] = weight[j];
    const Scalar toward = Scalar(2) * q[j] - lower[j] - upper[j];
    if (qdot[j] * toward > Scalar(0)) {
      w[j] *= Scalar(1) + jointLimitGradient(q[j], lower[j], upper[j], cap);
      changed = true;
    }
  }
  return changed;
}

/// jointLimitWeights() for the joints of @p joints.
template <typename Scalar, int MaxCols>
bool jointLimitWeights(const WdlsJoints<Scalar, MaxCols>& joints, const Scalar* qdot, const Scalar& cap, Scalar* w) {
  return jointLimitWeights(int(joints.weight.size()), joints.q.data(), joints.lower.data(), joints.upper.data(),
                           joints.weight.data(), qdot, cap, w);
}

// The SVD path lives in its own function, so that the Cholesky path, the
// common one, does not pay for it.

/// q_dot = B^T (B B^T + lambda^2 I)^-1 b through the SVD of @p b_mat, with
/// lambda^2 = damping(singular values); undamped directions below
/// pinv_tolerance * sigma_max are dropped (minimum norm). Returns the singular
/// values (descending, padded with zeros).
template <typename Scalar, int Rows, int MaxCols, typename Damping>
Eigen::Matrix<Scalar, Rows, 1> svdSolve(const BoundedColsMatrix<Scalar, Rows, MaxCols>& b_mat,
                                        const Eigen::Matrix<Scalar, Rows, 1>& b, Damping&& damping,
                                        const Scalar& pinv_tolerance, BoundedVector<Scalar, MaxCols>& qdot) {
  BoundedColsMatrix<Scalar, Rows, MaxCols> m = b_mat;
  Eigen::Matrix<Scalar, Rows, Rows> u;
  Eigen::Matrix<Scalar, Rows, 1> sigma;
  hestenesSvd<Scalar, Rows, MaxCols>(m, u, sigma);
  // A block of n < Rows joints has rank <= n: its other Rows - n values are
  // zero up to rounding, and reported as zero.
  const Eigen::Index rank_bound = m.cols() < Rows ? m.cols() : Eigen::Index(Rows);
  Eigen::Matrix<int, Rows, 1> order;
  for (int i = 0; i < Rows; ++i) order[i] = i;
  std::sort(order.data(), order.data() + Rows, [&](int a, int c) { return sigma[a] > sigma[c]; });
  Eigen::Matrix<Scalar, Rows, 1> out = Eigen::Matrix<Scalar, Rows, 1>::Zero();
  for (Eigen::Index i = 0; i < rank_bound; ++i) out[i] = sigma[order[i]];
  const Scalar lambda2 = damping(out);
  const Scalar cutoff = Scalar(pinv_tolerance * out[0]);
  // q_dot = sum_i w_i sigma_i / (sigma_i^2 + lambda^2) (u_i . b) = m^T t.
  Eigen::Matrix<Scalar, Rows, 1> t = Eigen::Matrix<Scalar, Rows, 1>::Zero();
  for (Eigen::Index k = 0; k < rank_bound; ++k) {
    const int i = order[k];
    const Scalar den = sigma[i] * sigma[i] + lambda2;
    if (den > cutoff * cutoff && sigma[i] > cutoff) t[i] = u.col(i).dot(b) / den;
  }
  qdot.noalias() = m.transpose() * t;
  return out;
}

/// One weighted damped solve (no joint-limit pass, no velocity scaling).
/// With @p reuse_damping false it computes the singular values of B and the
/// damping into @p report; with true (the joint-limit pass) it keeps those of
/// the report, i.e. of the block with the base weights.
template <typename Scalar, int Rows, int MaxCols, typename DerivedJ>
void wdlsCore(const Eigen::MatrixBase<DerivedJ>& jacobian, const Eigen::Matrix<Scalar, Rows, 1>& u,
              const BoundedVector<Scalar, MaxCols>& weight, const Eigen::Matrix<Scalar, Rows, 1>& task_weights,
              const WdlsOptions<Scalar>& options, BoundedVector<Scalar, MaxCols>& qdot,
              WdlsResult<Scalar, Rows>& report, bool reuse_damping) {
  using std::sqrt;
  const Eigen::Index n = jacobian.cols();
  // B = W_x^1/2 J W_q^-1/2, b = W_x^1/2 u (unit weights, the common case, skip the roots).
  BoundedVector<Scalar, MaxCols> winv_sqrt = BoundedVector<Scalar, MaxCols>::Ones(n);
  for (Eigen::Index j = 0; j < n; ++j)
    if (weight[j] != Scalar(1)) winv_sqrt[j] = Scalar(1) / Scalar(sqrt(weight[j]));
  Eigen::Matrix<Scalar, Rows, 1> sx;
  for (int i = 0; i < Rows; ++i) sx[i] = task_weights[i] == Scalar(1) ? Scalar(1) : Scalar(sqrt(task_weights[i]));
  BoundedColsMatrix<Scalar, Rows, MaxCols> b_mat(Rows, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (int r = 0; r < Rows; ++r) b_mat(r, j) = sx[r] * jacobian(r, j) * winv_sqrt[j];
  const Eigen::Matrix<Scalar, Rows, 1> b = sx.cwiseProduct(u);
  // A = B B^T, symmetric: the upper triangle, column by column.
  Eigen::Matrix<Scalar, Rows, Rows> gram = Eigen::Matrix<Scalar, Rows, Rows>::Zero();
  for (Eigen::Index j = 0; j < n; ++j)
    for (int r = 0; r < Rows; ++r)
      for (int c = r; c < Rows; ++c) gram(r, c) += b_mat(r, j) * b_mat(c, j);
  for (int r = 0; r < Rows; ++r)
    for (int c = 0; c < r; ++c) gram(r, c) = gram(c, r);

  const Scalar kappa = Scalar(1000) * Eigen::NumTraits<Scalar>::epsilon();
  // Singular values sv (descending) and their product into the report.
  const auto record = [&](const Eigen::Matrix<Scalar, Rows, 1>& sv) {
    report.singular_values = sv;
    Scalar manip = Scalar(1);
    for (int i = 0; i < Rows; ++i) manip *= sv[i];
    report.manipulability = manip;
  };
  // ... and the damping they call for.
  const auto damping = [&](const Eigen::Matrix<Scalar, Rows, 1>& sv) {
    record(sv);
    report.damped = false;
    Scalar l2 = Scalar(0);
    const Scalar s_min = sv[Rows - 1];
    if (options.damping == DampingMode::kConstant) {
      l2 = options.lambda * options.lambda;
    } else if (s_min < options.singular_region) {
      const Scalar r = s_min / options.singular_region;
      l2 = options.lambda_max * options.lambda_max * (Scalar(1) - r * r);
      report.damped = l2 > Scalar(0);
    }
    report.lambda = sqrt(l2);
    return l2;
  };
  if (options.method == WdlsMethod::kSvd) {
    const Scalar kept = report.lambda * report.lambda;
    if (reuse_damping) {
      svdSolve(
          b_mat, b, [&](const Eigen::Matrix<Scalar, Rows, 1>&) { return kept; }, options.pinv_tolerance, qdot);
    } else {
      svdSolve(b_mat, b, damping, options.pinv_tolerance, qdot);
    }
    qdot = winv_sqrt.cwiseProduct(qdot);
    return;
  }

  Scalar lambda2 = Scalar(0);
  bool use_cholesky = true;
  if (!reuse_damping) {
    Eigen::Matrix<Scalar, Rows, 1> sv = singularValuesFromGram<Scalar, Rows>(gram);
    // Only min(Rows, n) singular values exist; the rest are zero by construction.
    for (Eigen::Index i = n; i < Rows; ++i) sv[i] = Scalar(0);
    lambda2 = damping(sv);
    // Cholesky only where A + lambda^2 I is well conditioned: singular values
    // from the Gram matrix carry an absolute error of ~sqrt(eps) sigma_max, and
    // an undamped near-singular block needs the SVD's exact values anyway.
    use_cholesky = lambda2 + sv[Rows - 1] * sv[Rows - 1] > kappa * sv[0] * sv[0];
  } else {
    lambda2 = report.lambda * report.lambda;
  }

  if (use_cholesky) {
    Eigen::Matrix<Scalar, Rows, Rows> m = gram;
    m.diagonal().array() += lambda2;
    Eigen::Matrix<Scalar, Rows, 1> y;
    Scalar det = Scalar(0);
    const bool factored = ldltSolve<Scalar, Rows>(m, b, y, det);
    if (reuse_damping) {
      // The same conditioning test on this block, from lower bounds of its
      // smallest eigenvalue: det(m) / c1(m) (c1 the sum of the principal 2x2
      // minors; Newton's first step from 0 on the characteristic polynomial)
      // for 3 rows, det(m) / trace(m)^(Rows-1) otherwise.
      const Scalar tr = m.trace();
      Scalar bound = det;
      if constexpr (Rows == 3) {
        const Scalar c1 = principalMinorSum3<Scalar>(m);
        bound = c1 > Scalar(0) ? Scalar(det / c1) : Scalar(0);
      } else {
        for (int i = 1; i < Rows; ++i) bound /= tr;
      }
      use_cholesky = factored && bound > kappa * tr;
    } else {
      use_cholesky = factored;
    }
    if (use_cholesky) qdot.noalias() = b_mat.transpose() * y;
  }
  if (!use_cholesky) {
    // The SVD with the damping already chosen; its exact singular values go
    // into the report on the first solve.
    const Scalar kept = lambda2;
    const Eigen::Matrix<Scalar, Rows, 1> sv = svdSolve(
        b_mat, b, [&](const Eigen::Matrix<Scalar, Rows, 1>&) { return kept; }, options.pinv_tolerance, qdot);
    if (!reuse_damping) record(sv);
  }
  qdot = winv_sqrt.cwiseProduct(qdot);
}

/// One block of the fixed-size kernel between its phases (wdls3Begin(),
/// the singular values of its gram, wdls3Finish()), for at most K joints.
template <typename Scalar, int K>
struct Wdls3Block {
  Scalar sx[3];          ///< Square roots of the task weights.
  Vector3<Scalar> b;     ///< W_x^1/2 u.
  Scalar sj[3][K];       ///< W_x^1/2 J.
  Scalar bm[3][K];       ///< B = W_x^1/2 J W_q^-1/2 of the current pass.
  Scalar winv[K];        ///< W_q^-1/2 of the current pass.
  Scalar qd[K];          ///< q_dot of the current pass.
  Scalar wjl[K];         ///< The joint-limit weights.
  Matrix3<Scalar> gram;  ///< B B^T of the first pass.
  Matrix3<Scalar> m;     ///< The current pass's A + lambda^2 I.
  Vector3<Scalar> y;     ///< Its solution A^-1 b.
};

/// B, W_q^-1/2 and B B^T of @p blk for the joint weights @p w; false for a
/// non-finite B B^T (every entry of J and W^-1/2 is in a diagonal sum: a NaN
/// or Inf in J shows there).
template <typename Scalar, int K>
INHAND_ALWAYS_INLINE bool wdls3Gram(Wdls3Block<Scalar, K>& blk, int n, const Scalar* w, Matrix3<Scalar>& m) {
  using std::sqrt;
  for (int j = 0; j < n; ++j) {
    blk.winv[j] = w[j] == Scalar(1) ? Scalar(1) : Scalar(Scalar(1) / Scalar(sqrt(w[j])));
    for (int r = 0; r < 3; ++r) blk.bm[r][j] = blk.sj[r][j] * blk.winv[j];
  }
  Scalar g00 = Scalar(0), g01 = Scalar(0), g02 = Scalar(0), g11 = Scalar(0), g12 = Scalar(0), g22 = Scalar(0);
  for (int j = 0; j < n; ++j) {
    const Scalar b0 = blk.bm[0][j], b1 = blk.bm[1][j], b2 = blk.bm[2][j];
    g00 += b0 * b0;
    g01 += b0 * b1;
    g02 += b0 * b2;
    g11 += b1 * b1;
    g12 += b1 * b2;
    g22 += b2 * b2;
  }
  if (!isFinite(g00) || !isFinite(g11) || !isFinite(g22)) return false;
  m << g00, g01, g02, g01, g11, g12, g02, g12, g22;
  return true;
}

/// The first phase of the fixed-size kernel for a block of n = J.cols() <= K
/// joints: checks the inputs as it reads them, scales J
/// and u by the task weights, and forms the first pass's B B^T in blk.gram.
/// @return false for anything the general path treats otherwise (a NaN, a
/// weight not > 0). The caller has checked the sizes and validWdlsOptions().
template <typename Scalar, int K, int MaxCols, typename DerivedJ>
INHAND_ALWAYS_INLINE bool wdls3Begin(Wdls3Block<Scalar, K>& blk, const Eigen::MatrixBase<DerivedJ>& jacobian,
                                     const Vector3<Scalar>& u, const WdlsJoints<Scalar, MaxCols>& joints,
                                     const Vector3<Scalar>& task_weights, const WdlsOptions<Scalar>& options) {
  using std::sqrt;
  const int n = int(jacobian.cols());
  for (int r = 0; r < 3; ++r) {
    const Scalar tw = task_weights[r];
    if (!isFinite(tw) || !(tw > Scalar(0))) return false;
    blk.sx[r] = tw == Scalar(1) ? Scalar(1) : Scalar(sqrt(tw));
  }
  for (int j = 0; j < n; ++j) {
    if (!isFinite(joints.weight[j]) || !(joints.weight[j] > Scalar(0))) return false;
    if (options.joint_limit_weighting && !isFinite(joints.q[j])) return false;
    if (options.velocity_limits && !(joints.velocity_limit[j] > Scalar(0))) return false;
  }
  blk.b = Vector3<Scalar>(blk.sx[0] * u[0], blk.sx[1] * u[1], blk.sx[2] * u[2]);
  if (!isFinite(blk.b[0]) || !isFinite(blk.b[1]) || !isFinite(blk.b[2])) return false;
  for (int j = 0; j < n; ++j)
    for (int r = 0; r < 3; ++r) blk.sj[r][j] = blk.sx[r] * jacobian(r, j);
  return wdls3Gram(blk, n, joints.weight.data(), blk.gram);
}

// The phases after wdls3Begin(), given the singular values of blk.gram:
// wdls3Damping(), wdls3Solve(), wdls3JointLimits() (and, when it asks for
// the joint-limit pass, wdls3Solve() again), wdls3End(). Together they
// compute what wdlsCore() and solveWdls() compute, in the same order of
// operations (the residual to rounding), into @p report (reset by the
// caller) and @p qdot. Each returns false, with @p qdot and @p report to be
// overwritten, for the general path's cases: a solve that needs the SVD (an
// ill-conditioned block) or a non-finite result.

/// The singular values @p sv_in of blk.gram into @p report, the damping they
/// call for, and blk.m = B B^T + lambda^2 I.
template <typename Scalar, int K>
INHAND_ALWAYS_INLINE bool wdls3Damping(Wdls3Block<Scalar, K>& blk, const Vector3<Scalar>& sv_in, int n,
                                       const WdlsOptions<Scalar>& options, WdlsResult<Scalar, 3>& report) {
  using std::sqrt;
  const Scalar kappa = Scalar(1000) * Eigen::NumTraits<Scalar>::epsilon();
  Vector3<Scalar> sv = sv_in;
  for (int i = n; i < 3; ++i) sv[i] = Scalar(0);
  report.singular_values = sv;
  report.manipulability = sv[0] * sv[1] * sv[2];
  report.damped = false;
  Scalar lambda2 = Scalar(0);
  if (options.damping == DampingMode::kConstant) {
    lambda2 = options.lambda * options.lambda;
  } else if (sv[2] < options.singular_region) {
    const Scalar ratio = sv[2] / options.singular_region;
    lambda2 = options.lambda_max * options.lambda_max * (Scalar(1) - ratio * ratio);
    report.damped = lambda2 > Scalar(0);
  }
  report.lambda = sqrt(lambda2);
  if (!(lambda2 + sv[2] * sv[2] > kappa * sv[0] * sv[0])) return false;
  blk.m = blk.gram;
  blk.m(0, 0) += lambda2;
  blk.m(1, 1) += lambda2;
  blk.m(2, 2) += lambda2;
  return true;
}

/// blk.y = blk.m^-1 b and then q_dot = W^-1/2 B^T y into blk.qd; the
/// joint-limit pass (@p first false) also checks the conditioning bound.
template <typename Scalar, int K>
INHAND_ALWAYS_INLINE bool wdls3Solve(Wdls3Block<Scalar, K>& blk, int n, bool first) {
  const Scalar kappa = Scalar(1000) * Eigen::NumTraits<Scalar>::epsilon();
  Scalar det = Scalar(0);
  if (!ldltSolve<Scalar, 3>(blk.m, blk.b, blk.y, det)) return false;
  if (!first) {  // the conditioning bound of wdlsCore()'s joint-limit pass
    const Scalar tr = blk.m(0, 0) + blk.m(1, 1) + blk.m(2, 2);
    const Scalar c1 = principalMinorSum3<Scalar>(blk.m);
    const Scalar bound = c1 > Scalar(0) ? Scalar(det / c1) : Scalar(0);
    if (!(bound > kappa * tr)) return false;
  }
  const Vector3<Scalar>& y = blk.y;
  for (int j = 0; j < n; ++j)
    blk.qd[j] = blk.winv[j] * (blk.bm[0][j] * y[0] + blk.bm[1][j] * y[1] + blk.bm[2][j] * y[2]);
  return true;
}

/// After the first pass: the joint-limit weights, and when one is raised
/// blk.m of the joint-limit pass (with the first pass's damping).
/// @return 0: a non-finite B B^T; 1: no joint-limit pass; 2: blk.m is ready for it.
template <typename Scalar, int K, int MaxCols>
INHAND_ALWAYS_INLINE int wdls3JointLimits(Wdls3Block<Scalar, K>& blk, const WdlsJoints<Scalar, MaxCols>& joints,
                                          const WdlsOptions<Scalar>& options, const WdlsResult<Scalar, 3>& report) {
  const int n = int(joints.weight.size());
  if (!options.joint_limit_weighting ||
      !jointLimitWeights(n, joints.q.data(), joints.lower.data(), joints.upper.data(), joints.weight.data(), blk.qd,
                         options.max_joint_weight, blk.wjl))
    return 1;
  if (!wdls3Gram(blk, n, blk.wjl, blk.m)) return 0;
  const Scalar lambda2 = report.lambda * report.lambda;
  blk.m(0, 0) += lambda2;
  blk.m(1, 1) += lambda2;
  blk.m(2, 2) += lambda2;
  return 2;
}

/// The velocity scaling, the residual and the status; q_dot into @p qdot.
template <typename Scalar, int K, int MaxCols, typename DerivedJ>
INHAND_ALWAYS_INLINE bool wdls3End(Wdls3Block<Scalar, K>& blk, const Eigen::MatrixBase<DerivedJ>& jacobian,
                                   const Vector3<Scalar>& u, const WdlsJoints<Scalar, MaxCols>& joints,
                                   const WdlsOptions<Scalar>& options, BoundedVector<Scalar, MaxCols>& qdot,
                                   WdlsResult<Scalar, 3>& report) {
  using std::abs;
  using std::sqrt;
  const int n = int(jacobian.cols());
  if (options.velocity_limits) {
    Scalar ratio = Scalar(1);  // max_j |q_dot_j| / v_j where above 1 (divides only then)
    for (int j = 0; j < n; ++j) {
      const Scalar v = joints.velocity_limit[j];
      if (isFinite(v) && abs(blk.qd[j]) > ratio * v) ratio = abs(blk.qd[j]) / v;
    }
    if (ratio > Scalar(1)) {
      report.velocity_scale = Scalar(1) / ratio;
      for (int j = 0; j < n; ++j) blk.qd[j] *= report.velocity_scale;
      report.velocity_limited = true;
    }
  }
  Scalar d[3];
  for (int r = 0; r < 3; ++r) {
    Scalar v = Scalar(0);
    for (int j = 0; j < n; ++j) v += jacobian(r, j) * blk.qd[j];
    d[r] = v - u[r];
  }
  const Scalar residual = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!isFinite(residual)) return false;  // a non-finite q_dot, or one the general path saturates
  report.residual = residual;
  qdot.resize(n);
  for (int j = 0; j < n; ++j) qdot[j] = blk.qd[j];
  report.status = report.velocity_limited ? Status::kVelocityLimited : (report.damped ? Status::kDamped : Status::kOk);
  return true;
}

/// The phases after wdls3Begin() for one block, in order.
template <typename Scalar, int K, int MaxCols, typename DerivedJ>
bool wdls3Finish(Wdls3Block<Scalar, K>& blk, const Vector3<Scalar>& sv, const Eigen::MatrixBase<DerivedJ>& jacobian,
                 const Vector3<Scalar>& u, const WdlsJoints<Scalar, MaxCols>& joints,
                 const WdlsOptions<Scalar>& options, BoundedVector<Scalar, MaxCols>& qdot,
                 WdlsResult<Scalar, 3>& report) {
  const int n = int(jacobian.cols());
  if (!wdls3Damping(blk, sv, n, options, report) || !wdls3Solve(blk, n, true)) return false;
  const int limits = wdls3JointLimits(blk, joints, options, report);
  if (limits == 0 || (limits == 2 && !wdls3Solve(blk, n, false))) return false;
  return wdls3End(blk, jacobian, u, joints, options, qdot, report);
}

/// The common case of solveWdls() on fixed-size storage: three task rows, a
/// compile-time bound on the joints, the Cholesky method; wdls3Begin(), the
/// singular values, wdls3Finish(). @return false
/// for the general path's cases (see those two).
template <typename Scalar, int MaxCols, typename DerivedJ>
bool wdlsCholesky3(const Eigen::MatrixBase<DerivedJ>& jacobian, const Vector3<Scalar>& u,
                   const WdlsJoints<Scalar, MaxCols>& joints, const Vector3<Scalar>& task_weights,
                   const WdlsOptions<Scalar>& options, BoundedVector<Scalar, MaxCols>& qdot,
                   WdlsResult<Scalar, 3>& report) {
  Wdls3Block<Scalar, MaxCols> blk;
  if (!wdls3Begin(blk, jacobian, u, joints, task_weights, options)) return false;
  const Vector3<Scalar> sv = singularValuesFromGram<Scalar, 3>(blk.gram);
  return wdls3Finish(blk, sv, jacobian, u, joints, options, qdot, report);
}

}  // namespace detail

/// True when the options are in their domain (finite, lambda >= 0, epsilon > 0 ...).
template <typename Scalar>
bool validWdlsOptions(const WdlsOptions<Scalar>& o) {
  return isFinite(o.lambda) && o.lambda >= Scalar(0) && isFinite(o.lambda_max) && o.lambda_max >= Scalar(0) &&
         isFinite(o.singular_region) && o.singular_region > Scalar(0) && isFinite(o.max_joint_weight) &&
         o.max_joint_weight >= Scalar(1) && isFinite(o.pinv_tolerance) && o.pinv_tolerance >= Scalar(0);
}

/// Solves one block  u = J q_dot  (J: Rows x n, n <= MaxCols) by weighted damped
/// least squares. Never allocates for compile-time MaxCols, never throws, never
/// returns NaN: on bad input q_dot is zero and the status names the problem.
///
/// @param jacobian      J [m/rad] (e.g. a finger's contact Jacobian): Rows x n,
///                      n <= MaxCols; any Eigen expression of the scalar type.
/// @param u             desired velocity [m/s], Rows entries.
/// @param joints        per-joint q, limits, velocity limits and base weights W_q.
/// @param task_weights  diagonal of W_x, > 0, Rows entries.
/// @param options       method, damping, joint-limit weighting, velocity limits.
/// @param qdot          output q_dot [rad/s], resized to n.
/// @param report        output: status, damping, singular values, residual.
/// @return report.status: kOk, kDamped, kVelocityLimited, kInactive (n = 0),
///         kNonFiniteInput (NaN/Inf in J, u or q), kInvalidParameter (weights not
///         > 0, options out of domain, sizes), kNumericalFailure.
template <typename DerivedJ, typename DerivedU, typename DerivedW, typename Scalar, int Rows, int MaxCols>
[[nodiscard]] Status solveWdls(const Eigen::MatrixBase<DerivedJ>& jacobian, const Eigen::MatrixBase<DerivedU>& u,
                               const WdlsJoints<Scalar, MaxCols>& joints,
                               const Eigen::MatrixBase<DerivedW>& task_weights, const WdlsOptions<Scalar>& options,
                               BoundedVector<Scalar, MaxCols>& qdot, WdlsResult<Scalar, Rows>& report) {
  static_assert(std::is_same<typename DerivedJ::Scalar, Scalar>::value &&
                    std::is_same<typename DerivedU::Scalar, Scalar>::value &&
                    std::is_same<typename DerivedW::Scalar, Scalar>::value,
                "solveWdls: J, u and the task weights must have the result's scalar type");
  static_assert(Rows > 0, "solveWdls: the task dimension Rows is fixed at compile time");
  using std::abs;
  const Eigen::Index n = jacobian.cols();
  report = WdlsResult<Scalar, Rows>();
  const bool fits = jacobian.rows() == Rows && u.size() == Rows && task_weights.size() == Rows &&
                    (MaxCols == Eigen::Dynamic || n <= MaxCols);
  qdot.setZero(fits ? n : Eigen::Index(0));
  if (!fits) {
    report.status = Status::kInvalidParameter;
    return report.status;
  }
  const auto fail = [&](Status s) {
    qdot.setZero(n);
    report.status = s;
    return s;
  };
  if (n == 0) return fail(Status::kInactive);
  if (joints.weight.size() != n || joints.q.size() != n || joints.lower.size() != n || joints.upper.size() != n ||
      joints.velocity_limit.size() != n)
    return fail(Status::kInvalidParameter);

  const Eigen::Matrix<Scalar, Rows, 1> u_fixed = u, wx = task_weights;
  if constexpr (Rows == 3 && MaxCols != Eigen::Dynamic) {
    // The common case whole, checking its inputs as it reads them; anything
    // else (and every refusal's status) is the general path's below.
    if (options.method == WdlsMethod::kCholesky && validWdlsOptions(options) &&
        detail::wdlsCholesky3<Scalar, MaxCols>(jacobian, u_fixed, joints, wx, options, qdot, report))
      return report.status;
    report = WdlsResult<Scalar, Rows>();
    qdot.setZero(n);
  }

  if (!allFinite(jacobian) || !allFinite(u)) return fail(Status::kNonFiniteInput);
  if (!validWdlsOptions(options)) return fail(Status::kInvalidParameter);
  for (Eigen::Index j = 0; j < n; ++j)
    if (!isFinite(joints.weight[j]) || !(joints.weight[j] > Scalar(0))) return fail(Status::kInvalidParameter);
  for (int i = 0; i < Rows; ++i)
    if (!isFinite(task_weights[i]) || !(task_weights[i] > Scalar(0))) return fail(Status::kInvalidParameter);
  if (options.joint_limit_weighting && !allFinite(joints.q)) return fail(Status::kNonFiniteInput);

  detail::wdlsCore(jacobian, u_fixed, joints.weight, wx, options, qdot, report, false);
  if (options.joint_limit_weighting) {
    // Second pass: penalise the joints that the first solution drives toward
    // their nearer limit.
    BoundedVector<Scalar, MaxCols> w(n);
    if (detail::jointLimitWeights(joints, qdot.data(), options.max_joint_weight, w.data()))
      detail::wdlsCore(jacobian, u_fixed, w, wx, options, qdot, report, true);
  }

  if (options.velocity_limits) {
    Scalar ratio = Scalar(1);  // max_j |q_dot_j| / v_j where above 1 (divides only then)
    for (Eigen::Index j = 0; j < n; ++j) {
      const Scalar v = joints.velocity_limit[j];
      if (!(v > Scalar(0))) return fail(Status::kInvalidParameter);
      if (isFinite(v) && abs(qdot[j]) > ratio * v) ratio = abs(qdot[j]) / v;
    }
    if (ratio > Scalar(1)) {
      report.velocity_scale = Scalar(1) / ratio;
      qdot *= report.velocity_scale;
      report.velocity_limited = true;
    }
  }

  if (!allFinite(qdot)) return fail(Status::kNumericalFailure);
  // The residual saturates instead of overflowing (huge but finite u).
  const Eigen::Matrix<Scalar, Rows, 1> diff = jacobian.lazyProduct(qdot) - u_fixed;
  report.residual = diff.norm();
  if (!isFinite(report.residual)) report.residual = diff.stableNorm();
  if (!isFinite(report.residual)) report.residual = Eigen::NumTraits<Scalar>::highest();
  report.status = report.velocity_limited ? Status::kVelocityLimited : (report.damped ? Status::kDamped : Status::kOk);
  return report.status;
}

}  // namespace inhand
