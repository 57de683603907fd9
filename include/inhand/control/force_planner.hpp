// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Online force balancers: target normal-force magnitudes f_i^t along the
/// contact normals n_i with a zero resultant sum_i f_i^t n_i = 0, or with a
/// given resultant r (a load to carry, ForcePlanInput::resultant).
#pragma once

#include "inhand/core/bounded_array.hpp"
#include "inhand/core/scalar.hpp"
#include "inhand/core/status.hpp"
#include "inhand/core/types.hpp"
#include "inhand/math/box_qp.hpp"

namespace inhand {

/// Which planner.
enum class ForcePlannerType {
  /// The paper's: for opposing, roughly collinear normals. Every contact keeps
  /// its desired force except the opposing one (the thumb), which takes the
  /// sum of the others projected on its normal.
  kOpposing,
  /// Beyond the paper: f_i >= f_min,i as close as possible to the desired
  /// forces, zero resultant (and optionally zero moment) in least squares.
  kGeneral,
};

/// Parameters of planContactForces().
template <typename Scalar>
struct ForcePlannerOptions {
  ForcePlannerType type = ForcePlannerType::kGeneral;  ///< Planner.
  /// kOpposing: finger index of the opposing contact (the thumb).
  int opposing_finger = 0;
  /// Lower bound of every target as a fraction of that contact's desired force:
  /// f_i >= min_force_ratio * f_d,i. With 1 (default) no contact grips less than
  /// asked and the general planner reproduces the paper's on collinear normals
  /// (to the residual its balance_weight leaves).
  Scalar min_force_ratio = Scalar(1);
  /// Absolute lower bound of every target [N] (on top of the ratio).
  Scalar min_force = Scalar(0.05);
  /// Upper bound of every target [N].
  Scalar max_force = Scalar(20);
  /// kGeneral: weight of the balance term ||sum f_i n_i||^2 against
  /// ||f - f_d||^2 (both in N^2). Larger is more exact (1e4 leaves a residual
  /// of ~1e-4 of the imbalance); 100, the default, leaves ~1 % of it and keeps
  /// the errors of measured (noisy, quantised) normals from turning into
  /// large force swings.
  Scalar balance_weight = Scalar(100);
  /// kGeneral: also drive the net moment about the reference point to zero.
  bool balance_moment = false;
  /// kGeneral: length [m] that turns moments [N m] into forces [N] in the objective.
  Scalar moment_length = Scalar(0.05);
};

/// What the planner reads, for up to @p MaxContacts contacts.
template <typename Scalar, int MaxContacts>
struct ForcePlanInput {
  FixedOrDynamicArray<bool, MaxContacts> active{};             ///< Contact present.
  FixedOrDynamicArray<Vector3<Scalar>, MaxContacts> normal{};  ///< Unit normal (finger into object).
  FixedOrDynamicArray<Vector3<Scalar>, MaxContacts> point{};   ///< Contact point in R (moments only).
  FixedOrDynamicArray<Scalar, MaxContacts> desired{};          ///< Desired grip force [N].
  Vector3<Scalar> reference_point = Vector3<Scalar>::Zero();   ///< Moment reference (object origin).
  /// The resultant sum f_i^t n_i the targets should have [N]: zero (default)
  /// for a pure squeeze; a force r pushes the object along r (e.g. -m g to
  /// carry its weight on the normal forces instead of on friction alone).
  /// Non-finite: rejected (kInvalidParameter, the targets are the desired forces).
  Vector3<Scalar> resultant = Vector3<Scalar>::Zero();

  /// Sized for @p n contacts, all inactive (only needed for a run-time count).
  explicit ForcePlanInput(int n = MaxContacts == Dynamic ? 0 : MaxContacts) {
    if constexpr (MaxContacts == Dynamic) {
      active.assign(std::size_t(n), false);
      normal.assign(std::size_t(n), Vector3<Scalar>::Zero());
      point.assign(std::size_t(n), Vector3<Scalar>::Zero());
      desired.assign(std::size_t(n), Scalar(0));
    } else {
      (void)n;
      for (auto& a : active) a = false;
      for (auto& v : normal) v.setZero();
      for (auto& v : point) v.setZero();
      for (auto& d : desired) d = Scalar(0);
    }
  }
  /// Number of contact slots.
  int size() const { return static_cast<int>(active.size()); }
};

/// What the planner writes, for up to @p MaxContacts contacts.
template <typename Scalar, int MaxContacts>
struct ForcePlanResult {
  FixedOrDynamicArray<Scalar, MaxContacts> target{};          ///< Target force per contact [N] (0 if inactive).
  Vector3<Scalar> residual_force = Vector3<Scalar>::Zero();   ///< sum f_i^t n_i - resultant [N].
  Vector3<Scalar> residual_moment = Vector3<Scalar>::Zero();  ///< sum (c_i - p) x f_i^t n_i [N m].
  /// kGeneral: per contact, where its target sits: -1 on its lower bound, +1
  /// on its upper bound, 0 between them (and for an inactive contact, and
  /// after the other planner). planContactForces() also reads it, as the
  /// warm start of its box QP: a result passed back in makes the next plan of
  /// a similar grasp one solve (the targets are the same, to rounding).
  FixedOrDynamicArray<int, MaxContacts> bound{};

  /// Sized for @p n contacts (only needed for a run-time count).
  explicit ForcePlanResult(int n = MaxContacts == Dynamic ? 0 : MaxContacts) {
    if constexpr (MaxContacts == Dynamic) {
      target.assign(std::size_t(n), Scalar(0));
      bound.assign(std::size_t(n), 0);
    } else {
      (void)n;
      for (auto& d : target) d = Scalar(0);
      for (auto& b : bound) b = 0;
    }
  }
};

namespace detail {

/// Run-time-sized plans of up to this many active contacts use inline work
/// space (no heap use); larger ones size it on the heap.
inline constexpr int kInlineContacts = 16;

/// The general planner's box QP over the @p active contacts of @p plan, with
/// work space of capacity @p Cap (>= active, or Dynamic), into @p result's
/// targets and bounds: min ||f - f_d||^2 + rho ||A f - r||^2, lower <= f <= max;
/// A = [n_1 ... n_k] (3 x k), or with moments [n_i ; (c_i - p) x n_i / L] (6 x k).
template <int Cap, typename Scalar, int MaxContacts, typename Lower>
void planGeneralForces(const ForcePlannerOptions<Scalar>& options, const ForcePlanInput<Scalar, MaxContacts>& plan,
                       const Vector3<Scalar>& r, int active, const Lower& lower,
                       ForcePlanResult<Scalar, MaxContacts>& result) {
  const int n = plan.size();
  int k = 0;
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, Cap, 1> index(active);
  for (int i = 0; i < n; ++i)
    if (plan.active[std::size_t(i)]) index[k++] = i;
  BoundedColsMatrix<Scalar, 6, Cap> a = BoundedColsMatrix<Scalar, 6, Cap>::Zero(6, k);
  BoundedVector<Scalar, Cap> fd(k), lo(k), hi(k), c(k), f(k);
  BoxQpActiveSet<Cap> set(k);  // the previous plan's, where its entries are valid
  for (int j = 0; j < k; ++j) {
    const auto iu = std::size_t(index[j]);
    set[j] = result.bound[iu];
    a.col(j).template head<3>() = plan.normal[iu];
    if (options.balance_moment)
      a.col(j).template tail<3>() =
          (plan.point[iu] - plan.reference_point).cross(plan.normal[iu]) / options.moment_length;
    fd[j] = plan.desired[iu];
    lo[j] = lower(index[j]);
    hi[j] = options.max_force;
  }
  BoundedMatrix<Scalar, Cap, Cap> h = options.balance_weight * (a.transpose() * a);
  h.diagonal().array() += Scalar(1);
  c = -fd - options.balance_weight * (a.template topRows<3>().transpose() * r);
  boxQp<Scalar, Cap>(h, c, lo, hi, f, set);
  for (auto& b : result.bound) b = 0;
  for (int j = 0; j < k; ++j) {
    const Scalar fj = isFinite(f[j]) ? f[j] : lo[j];
    result.target[std::size_t(index[j])] = clamp(fj, lo[j], hi[j]);
    result.bound[std::size_t(index[j])] = set[j];
  }
}

}  // namespace detail

/// Plans target normal forces for the active contacts of @p plan into
/// @p result (its targets and residuals). Never allocates for a compile-time
/// MaxContacts (a run-time-sized result is resized to the plan's size when it
/// differs), never throws.
/// @return kOk; kInactive when fewer than two contacts are active (targets =
///         the desired forces, clamped); kInvalidParameter for options out of
///         domain, a non-finite resultant, or an opposing finger without contact (kOpposing), with the
///         targets then equal to the clamped desired forces.
template <typename Scalar, int MaxContacts>
[[nodiscard]] Status planContactForces(const ForcePlannerOptions<Scalar>& options,
                                       const ForcePlanInput<Scalar, MaxContacts>& plan,
                                       ForcePlanResult<Scalar, MaxContacts>& result) {
  const int n = plan.size();
  if constexpr (MaxContacts == Dynamic) {
    if (result.target.size() != std::size_t(n)) result.target.assign(std::size_t(n), Scalar(0));
    if (result.bound.size() != std::size_t(n)) result.bound.assign(std::size_t(n), 0);
  }
  int active = 0;
  const auto lower = [&](int i) {
    const Scalar a = options.min_force_ratio * plan.desired[std::size_t(i)];
    return a > options.min_force ? a : options.min_force;
  };
  for (int i = 0; i < n; ++i) {
    const auto iu = std::size_t(i);
    result.target[iu] = plan.active[iu] ? clamp(plan.desired[iu], lower(i), options.max_force) : Scalar(0);
    active += plan.active[iu] ? 1 : 0;
  }
  const bool resultant_ok = allFinite(plan.resultant);
  const Vector3<Scalar> r = resultant_ok ? Vector3<Scalar>(plan.resultant) : Vector3<Scalar>::Zero();
  const auto finish = [&](Status s) {
    if (s != Status::kOk || options.type != ForcePlannerType::kGeneral)
      for (auto& b : result.bound) b = 0;
    result.residual_force = -r;  // (zero for a rejected resultant)
    result.residual_moment.setZero();
    for (int i = 0; i < n; ++i) {
      const auto iu = std::size_t(i);
      if (!plan.active[iu]) continue;
      const Vector3<Scalar> f = result.target[iu] * plan.normal[iu];
      result.residual_force += f;
      result.residual_moment += (plan.point[iu] - plan.reference_point).cross(f);
    }
    return s;
  };
  const bool options_ok = isFinite(options.min_force_ratio) && options.min_force_ratio >= Scalar(0) &&
                          isFinite(options.min_force) && options.min_force >= Scalar(0) &&
                          isFinite(options.max_force) && options.max_force >= options.min_force &&
                          isFinite(options.balance_weight) && options.balance_weight > Scalar(0) &&
                          isFinite(options.moment_length) && options.moment_length > Scalar(0);
  if (!options_ok || !resultant_ok) return finish(Status::kInvalidParameter);
  if (active < 2) return finish(Status::kInactive);

  if (options.type == ForcePlannerType::kOpposing) {
    const int o = options.opposing_finger;
    if (o < 0 || o >= n || !plan.active[std::size_t(o)]) return finish(Status::kInvalidParameter);
    const Vector3<Scalar>& no = plan.normal[std::size_t(o)];
    Scalar sum = r.dot(no);
    for (int i = 0; i < n; ++i)
      if (i != o && plan.active[std::size_t(i)])
        sum -= result.target[std::size_t(i)] * plan.normal[std::size_t(i)].dot(no);
    result.target[std::size_t(o)] = clamp(sum, lower(o), options.max_force);
    return finish(Status::kOk);
  }

  if constexpr (MaxContacts == Dynamic) {
    if (active <= detail::kInlineContacts)
      detail::planGeneralForces<detail::kInlineContacts>(options, plan, r, active, lower, result);
    else
      detail::planGeneralForces<Dynamic>(options, plan, r, active, lower, result);
  } else {
    detail::planGeneralForces<MaxContacts>(options, plan, r, active, lower, result);
  }
  return finish(Status::kOk);
}

}  // namespace inhand
