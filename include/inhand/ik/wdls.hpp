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

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "inhand/core/scalar.hpp"
#include "inhand/core/status.hpp"
#include "inhand/core/types.hpp"

namespace inhand {

/// How the damping lambda is chosen.
enum class DampingMode {
  kConstant,  ///< lambda = WdlsOptions::lambda always.
  kAdaptive,  ///< lambda^2 = lambda_max^2 (1 - (sigma_min / epsilon)^2) inside sigma_min < epsilon, else 0.
};

/// How the damped system is solved.
enum class WdlsMethod {
  /// Cholesky (LLT) of the small Rows x Rows matrix A + lambda^2 I, A = B B^T
  /// with B = W_x^1/2 J W_q^-1/2; singular values from the closed-form
  /// eigenvalues of A. Falls back to the SVD for an undamped singular block.
  kCholesky,
  /// Jacobi SVD of B (exact singular values; KDL's formula). Slower.
  kSvd,
};

/// Parameters of the WDLS solve. Defaults suit a fingertip contact Jacobian of
/// a human-sized hand (singular values up to ~0.1 m/rad).
template <typename Scalar>
struct WdlsOptions {
  WdlsMethod method = WdlsMethod::kCholesky;  ///< Solver, see WdlsMethod.
  DampingMode damping = DampingMode::kAdaptive;  ///< Damping scheme, see DampingMode.
  Scalar lambda = Scalar(0);             ///< kConstant: damping lambda [m], >= 0.
  Scalar lambda_max = Scalar(0.005);      ///< kAdaptive: lambda at sigma_min = 0 [m], >= 0.
  Scalar singular_region = Scalar(0.005); ///< kAdaptive: epsilon [m], > 0: damping only below it.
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
struct WdlsReport {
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
  Scalar residual = Scalar(0);  ///< |J q_dot - u| after the solve [m/s].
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

/// Singular values (descending, padded with zeros) of B from the eigenvalues
/// of A = B B^T (closed form for 2x2 and 3x3).
template <typename Scalar, int Rows>
Eigen::Matrix<Scalar, Rows, 1> singularValuesFromGram(const Eigen::Matrix<Scalar, Rows, Rows>& a) {
  using std::sqrt;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<Scalar, Rows, Rows>> eig;
  if constexpr (Rows == 2 || Rows == 3) {
    eig.computeDirect(a, Eigen::EigenvaluesOnly);
  } else {
    eig.compute(a, Eigen::EigenvaluesOnly);
  }
  Eigen::Matrix<Scalar, Rows, 1> s;
  for (int i = 0; i < Rows; ++i) {  // eigenvalues ascending -> singular values descending
    const Scalar e = eig.eigenvalues()[Rows - 1 - i];
    s[i] = e > Scalar(0) ? Scalar(sqrt(e)) : Scalar(0);
  }
  return s;
}

/// One weighted damped solve (no joint-limit pass, no velocity scaling).
template <typename Scalar, int Rows, int MaxCols>
void wdlsCore(const BoundedColsMatrix<Scalar, Rows, MaxCols>& jacobian, const Eigen::Matrix<Scalar, Rows, 1>& u,
              const BoundedVector<Scalar, MaxCols>& weight, const Eigen::Matrix<Scalar, Rows, 1>& task_weights,
              const WdlsOptions<Scalar>& options, BoundedVector<Scalar, MaxCols>& qdot,
              WdlsReport<Scalar, Rows>& report) {
  using std::sqrt;
  const Eigen::Index n = jacobian.cols();
  BoundedVector<Scalar, MaxCols> winv_sqrt(n);
  for (Eigen::Index j = 0; j < n; ++j) winv_sqrt[j] = Scalar(1) / Scalar(sqrt(weight[j]));
  Eigen::Matrix<Scalar, Rows, 1> sx;
  for (int i = 0; i < Rows; ++i) sx[i] = sqrt(task_weights[i]);
  // B = W_x^1/2 J W_q^-1/2, b = W_x^1/2 u
  const BoundedColsMatrix<Scalar, Rows, MaxCols> b_mat = sx.asDiagonal() * jacobian * winv_sqrt.asDiagonal();
  const Eigen::Matrix<Scalar, Rows, 1> b = sx.cwiseProduct(u);

  // Fully run-time-sized (bounded) matrix type for the SVD: with a fixed row
  // count Eigen sizes the singular-value vector by the rows, which breaks for
  // blocks with fewer joints than rows.
  using SvdMatrix = BoundedMatrix<Scalar, Rows, MaxCols>;
  Eigen::JacobiSVD<SvdMatrix> svd;
  // The SVD of B, its (exact) singular values into the report.
  const auto computeSvd = [&]() {
    svd.compute(SvdMatrix(b_mat), Eigen::ComputeThinU | Eigen::ComputeThinV);
    report.singular_values.setZero();
    report.singular_values.head(svd.singularValues().size()) = svd.singularValues();
  };
  Eigen::Matrix<Scalar, Rows, Rows> gram;
  if (options.method == WdlsMethod::kSvd) {
    computeSvd();
  } else {
    gram.noalias() = b_mat * b_mat.transpose();
    report.singular_values = singularValuesFromGram<Scalar, Rows>(gram);
    // Only min(Rows, n) singular values exist; the rest are zero by construction.
    for (Eigen::Index i = n; i < Rows; ++i) report.singular_values[i] = Scalar(0);
  }
  const Scalar s_max = report.singular_values[0];
  const Scalar s_min = report.singular_values[Rows - 1];
  Scalar manip = Scalar(1);
  for (int i = 0; i < Rows; ++i) manip *= report.singular_values[i];
  report.manipulability = manip;

  Scalar lambda2 = Scalar(0);
  report.damped = false;
  if (options.damping == DampingMode::kConstant) {
    lambda2 = options.lambda * options.lambda;
  } else if (s_min < options.singular_region) {
    const Scalar r = s_min / options.singular_region;
    lambda2 = options.lambda_max * options.lambda_max * (Scalar(1) - r * r);
    report.damped = lambda2 > Scalar(0);
  }
  report.lambda = sqrt(lambda2);

  // Cholesky only where A + lambda^2 I is well conditioned: singular values
  // from the Gram matrix carry an absolute error of ~sqrt(eps) sigma_max, and an
  // undamped near-singular block needs the SVD's exact values anyway.
  const Scalar cutoff = options.pinv_tolerance * s_max;
  const Scalar kappa = Scalar(1000) * Eigen::NumTraits<Scalar>::epsilon();
  const bool well_conditioned = lambda2 + s_min * s_min > kappa * s_max * s_max;
  if (options.method == WdlsMethod::kCholesky && well_conditioned) {
    Eigen::Matrix<Scalar, Rows, Rows> m = gram;
    m.diagonal().array() += lambda2;
    const Eigen::LLT<Eigen::Matrix<Scalar, Rows, Rows>> llt(m);
    const Eigen::Matrix<Scalar, Rows, 1> y = llt.solve(b);
    qdot.noalias() = b_mat.transpose() * y;
  } else {
    if (options.method != WdlsMethod::kSvd) computeSvd();
    const auto& sv = svd.singularValues();
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, Rows, 1> t = svd.matrixU().transpose() * b;
    for (Eigen::Index i = 0; i < sv.size(); ++i) {
      const Scalar den = sv[i] * sv[i] + lambda2;
      // Undamped directions below the pseudo-inverse cutoff are dropped (minimum norm).
      t[i] = (den > cutoff * cutoff && sv[i] > cutoff) ? Scalar(t[i] * sv[i] / den) : Scalar(0);
    }
    qdot.noalias() = svd.matrixV() * t;
  }
  qdot = winv_sqrt.cwiseProduct(qdot);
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
/// @param jacobian      J [m/rad] (e.g. a finger's contact Jacobian).
/// @param u             desired velocity [m/s].
/// @param joints        per-joint q, limits, velocity limits and base weights W_q.
/// @param task_weights  diagonal of W_x, > 0.
/// @param qdot          output q_dot [rad/s], resized to n.
/// @param report        output: status, damping, singular values, residual.
/// @return report.status: kOk, kDamped, kVelocityLimited, kInactive (n = 0),
///         kNonFiniteInput (NaN/Inf in J, u or q), kInvalidParameter (weights not
///         > 0, options out of domain, sizes), kNumericalFailure.
template <typename Scalar, int Rows, int MaxCols>
Status solveWdls(const BoundedColsMatrix<Scalar, Rows, MaxCols>& jacobian, const Eigen::Matrix<Scalar, Rows, 1>& u,
                 const WdlsJoints<Scalar, MaxCols>& joints, const Eigen::Matrix<Scalar, Rows, 1>& task_weights,
                 const WdlsOptions<Scalar>& options, BoundedVector<Scalar, MaxCols>& qdot,
                 WdlsReport<Scalar, Rows>& report) {
  using std::abs;
  const Eigen::Index n = jacobian.cols();
  report = WdlsReport<Scalar, Rows>();
  qdot.setZero(n);
  const auto fail = [&](Status s) {
    qdot.setZero(n);
    report.status = s;
    return s;
  };
  if (n == 0) return fail(Status::kInactive);
  if (joints.weight.size() != n || joints.q.size() != n || joints.lower.size() != n ||
      joints.upper.size() != n || joints.velocity_limit.size() != n)
    return fail(Status::kInvalidParameter);
  if (!allFinite(jacobian) || !allFinite(u)) return fail(Status::kNonFiniteInput);
  if (!validWdlsOptions(options)) return fail(Status::kInvalidParameter);
  for (Eigen::Index j = 0; j < n; ++j)
    if (!isFinite(joints.weight[j]) || !(joints.weight[j] > Scalar(0))) return fail(Status::kInvalidParameter);
  for (int i = 0; i < Rows; ++i)
    if (!isFinite(task_weights[i]) || !(task_weights[i] > Scalar(0))) return fail(Status::kInvalidParameter);
  if (options.joint_limit_weighting && !allFinite(joints.q)) return fail(Status::kNonFiniteInput);

  detail::wdlsCore(jacobian, u, joints.weight, task_weights, options, qdot, report);

  if (options.joint_limit_weighting) {
    // Second pass: penalise the joints that the first solution drives toward
    // their nearer limit (Chan & Dubey 1995, with the direction test on the
    // current solution instead of the history of |dH/dq|).
    BoundedVector<Scalar, MaxCols> w = joints.weight;
    bool changed = false;
    for (Eigen::Index j = 0; j < n; ++j) {
      const Scalar toward = Scalar(2) * joints.q[j] - joints.lower[j] - joints.upper[j];
      if (qdot[j] * toward > Scalar(0)) {
        w[j] *= Scalar(1) + detail::jointLimitGradient(joints.q[j], joints.lower[j], joints.upper[j],
                                                       options.max_joint_weight);
        changed = true;
      }
    }
    if (changed) detail::wdlsCore(jacobian, u, w, task_weights, options, qdot, report);
  }

  if (options.velocity_limits) {
    Scalar ratio = Scalar(0);
    for (Eigen::Index j = 0; j < n; ++j) {
      const Scalar v = joints.velocity_limit[j];
      if (!(v > Scalar(0))) return fail(Status::kInvalidParameter);
      if (isFinite(v)) {
        const Scalar r = abs(qdot[j]) / v;
        if (r > ratio) ratio = r;
      }
    }
    if (ratio > Scalar(1)) {
      report.velocity_scale = Scalar(1) / ratio;
      qdot *= report.velocity_scale;
      report.velocity_limited = true;
    }
  }

  if (!allFinite(qdot)) return fail(Status::kNumericalFailure);
  report.residual = (jacobian * qdot - u).norm();
  report.status = report.velocity_limited ? Status::kVelocityLimited
                                          : (report.damped ? Status::kDamped : Status::kOk);
  return report.status;
}

}  // namespace inhand
