// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Hand-level inverse kinematics: per-finger WDLS on the contact Jacobians,
/// joint velocities and joint targets clamped into the limits.
#pragma once

#include "inhand/ik/wdls.hpp"
#include "inhand/kinematics/actuation.hpp"
#include "inhand/kinematics/hand_data.hpp"

namespace inhand {

/// Weights and options of the hand solve, sized for one model.
template <typename Scalar, int Fingers, int MaxJoints>
struct HandIkOptions {
  using Model = HandModel<Scalar, Fingers, MaxJoints>;         ///< The matching model type.
  WdlsOptions<Scalar> options;                                 ///< Shared by every finger.
  typename Model::JointVector joint_weights;                   ///< Base W_q per joint (q order), > 0; default 1.
  FixedOrDynamicArray<Vector3<Scalar>, Fingers> task_weights;  ///< W_x per finger, > 0; default (1, 1, 1).
  FixedOrDynamicArray<bool, Fingers> enabled;                  ///< The caller's choice: false makes a finger inactive.
  /// Solve in actuated coordinates: each finger's WDLS runs on J_act = J S over
  /// its actuators (see Actuation), and the joints move by the rigid split
  /// q_dot = S a_dot. Off (the default): every joint is independent.
  bool use_couplings = false;
  /// The model's joint-to-actuator map (built by the constructor for a valid
  /// model; empty otherwise, and use_couplings then fails with kInvalidParameter).
  Actuation<Scalar, Fingers, MaxJoints> actuation;

  /// Defaults for @p model: unit weights, every finger enabled, joints independent.
  explicit HandIkOptions(const Model& model) {
    if (model.validate().empty()) actuation = Actuation<Scalar, Fingers, MaxJoints>(model);
    joint_weights.setOnes(model.nq());
    if constexpr (Fingers == Dynamic) {
      task_weights.resize(model.fingers.size());
      enabled.resize(model.fingers.size());
    }
    for (auto& w : task_weights) w.setOnes();
    for (std::size_t f = 0; f < enabled.size(); ++f) enabled[f] = true;  // (std::vector<bool> for run-time sizes)
  }
};

/// Output of solveHandIk(), sized for one model.
template <typename Scalar, int Fingers, int MaxJoints>
struct HandIkResult {
  using Model = HandModel<Scalar, Fingers, MaxJoints>;  ///< The matching model type.
  typename Model::JointVector qdot;      ///< Joint velocities [rad/s], q order; 0 for inactive fingers and mount.
  typename Model::JointVector q_target;  ///< q + qdot dt clamped into the joint limits [rad].
  FixedOrDynamicArray<WdlsResult<Scalar, 3>, Fingers> finger;  ///< Per-finger report.

  /// Sized for @p model (zero velocities, zero targets).
  explicit HandIkResult(const Model& model) {
    qdot.setZero(model.nq());
    q_target.setZero(model.nq());
    if constexpr (Fingers == Dynamic) finger.resize(model.fingers.size());
  }
};

namespace detail {

/// Run-time-sized hands solve chains of up to this many joints with inline
/// work vectors (no heap use); a longer chain's are sized on the heap.
inline constexpr int kInlineFingerJoints = 16;

/// The WDLS inputs of an uncoupled finger's joints (from index @p off of q).
template <typename Scalar, int MaxJoints, int Cap, typename DerivedQ, typename DerivedW>
void fingerJoints(const Chain<Scalar, MaxJoints>& chain, int off, const Eigen::MatrixBase<DerivedQ>& q,
                  const Eigen::MatrixBase<DerivedW>& joint_weights, WdlsJoints<Scalar, Cap>& joints) {
  const int n = chain.numJoints();
  joints.q = q.segment(off, n);
  joints.weight = joint_weights.segment(off, n);
  joints.lower.resize(n);
  joints.upper.resize(n);
  joints.velocity_limit.resize(n);
  for (int j = 0; j < n; ++j) {
    const auto& jt = chain.joints[static_cast<std::size_t>(j)];
    joints.lower[j] = jt.lower;
    joints.upper[j] = jt.upper;
    joints.velocity_limit[j] = jt.velocity_limit;
  }
}

/// A solved finger's q_dot and its targets q + q_dot dt clamped into the
/// limits into @p result (report.joint_limited marks a clamp).
template <typename Scalar, int Fingers, int MaxJoints, typename DerivedQ, typename DerivedV>
void writeFingerTargets(const Chain<Scalar, MaxJoints>& chain, int off, const Eigen::MatrixBase<DerivedV>& qdot_f,
                        const Eigen::MatrixBase<DerivedQ>& q, const Scalar& dt, WdlsResult<Scalar, 3>& report,
                        HandIkResult<Scalar, Fingers, MaxJoints>& result) {
  const int n = chain.numJoints();
  result.qdot.segment(off, n) = qdot_f;
  for (int j = 0; j < n; ++j) {
    const auto& jt = chain.joints[static_cast<std::size_t>(j)];
    const Scalar target = q[off + j] + qdot_f[j] * dt;
    const Scalar clamped = clamp(target, jt.lower, jt.upper);
    if (clamped != target) report.joint_limited = true;
    result.q_target[off + j] = clamped;
  }
}

/// One enabled finger in contact of solveHandIk(), with work vectors of
/// capacity @p Cap (>= the finger's joints, or Dynamic): its WDLS, then its
/// q_dot and clamped targets into @p result. @return the WDLS status.
template <int Cap, typename Scalar, int Fingers, int MaxJoints, typename DerivedQ>
Status solveFingerIk(const HandModel<Scalar, Fingers, MaxJoints>& model,
                     const HandData<Scalar, Fingers, MaxJoints>& data, int f, const Vector3<Scalar>& uf,
                     const Eigen::MatrixBase<DerivedQ>& q, const Scalar& dt,
                     const HandIkOptions<Scalar, Fingers, MaxJoints>& params,
                     const Actuation<Scalar, Fingers, MaxJoints>& act, bool coupled,
                     HandIkResult<Scalar, Fingers, MaxJoints>& result) {
  const auto fs = static_cast<std::size_t>(f);
  const auto& chain = model.fingers[fs];
  const auto& fd = data.finger[fs];
  auto& report = result.finger[fs];
  const int n = chain.numJoints();
  const int off = model.fingerOffset(f);
  WdlsJoints<Scalar, Cap> joints;
  BoundedVector<Scalar, Cap> qdot_f, adot_f;
  BoundedColsMatrix<Scalar, 3, Cap> jact;
  BoundedVector<int, Cap> column, actuator;  // per joint: its actuator's column; per column: the actuator
  Status s = Status::kOk;
  if (!coupled) {
    fingerJoints(chain, off, q, params.joint_weights, joints);
    s = solveWdls(fd.jacobian, uf, joints, params.task_weights[fs], params.options, qdot_f, report);
  } else {
    // The finger's actuators (all joints of a coupling are in one finger).
    column.resize(n);
    actuator.resize(n);
    int m = 0;
    for (int j = 0; j < n; ++j) {
      const int a = act.actuatorOf(off + j);
      int c = 0;
      while (c < m && actuator[c] != a) ++c;
      if (c == m) actuator[m++] = a;
      column[j] = c;
    }
    jact.setZero(3, m);
    joints.q.setZero(m);
    joints.weight.setZero(m);
    joints.lower.resize(m);
    joints.upper.resize(m);
    joints.velocity_limit.resize(m);
    for (int c = 0; c < m; ++c) {
      joints.lower[c] = act.lowerLimits()[actuator[c]];
      joints.upper[c] = act.upperLimits()[actuator[c]];
      joints.velocity_limit[c] = act.velocityLimits()[actuator[c]];
    }
    for (int j = 0; j < n; ++j) {
      const Scalar sj = act.split(off + j);
      jact.col(column[j]) += sj * fd.jacobian.col(j);
      joints.q[column[j]] += act.coefficient(off + j) * q[off + j];
      joints.weight[column[j]] += sj * sj * params.joint_weights[off + j];
    }
    s = solveWdls(jact, uf, joints, params.task_weights[fs], params.options, adot_f, report);
    qdot_f.resize(n);
    for (int j = 0; j < n; ++j) qdot_f[j] = act.split(off + j) * adot_f[column[j]];
  }
  if (isFailure(s)) return s;
  writeFingerTargets(chain, off, qdot_f, q, dt, report, result);
  return s;
}

/// Fingers solved together by solveHandIk(): at most this many at a time.
inline constexpr int kIkBatch = 6;

/// The uncoupled fingers [first, last) (enabled, in contact, 1 to Cap
/// joints) of solveHandIk() by the fixed-size WDLS kernel in phases across
/// the fingers: each finger's first phase (wdls3Begin()), the singular values
/// of all of them together (their Newton iterations interleave), then each of
/// the later phases (wdls3Finish()'s) for every finger before the next, and
/// the targets. The same operations per finger as solveWdls(), so the same
/// results. Sets done[f - first] for each finger solved; the others (the
/// kernel's refusals) are the caller's.
template <int Cap, typename Scalar, int Fingers, int MaxJoints, typename DerivedU, typename DerivedQ>
void solveFingersTogether(const HandModel<Scalar, Fingers, MaxJoints>& model,
                          const HandData<Scalar, Fingers, MaxJoints>& data, const Eigen::MatrixBase<DerivedU>& u,
                          const Eigen::MatrixBase<DerivedQ>& q, const Scalar& dt,
                          const HandIkOptions<Scalar, Fingers, MaxJoints>& params,
                          const FixedOrDynamicArray<bool, Fingers>& enabled, int first, int last, bool* done,
                          HandIkResult<Scalar, Fingers, MaxJoints>& result) {
  WdlsJoints<Scalar, Cap> joints[kIkBatch];
  Wdls3Block<Scalar, Cap> blk[kIkBatch];
  Vector3<Scalar> uf[kIkBatch];
  int finger[kIkBatch];
  int count = 0;
  for (int f = first; f < last && f < first + kIkBatch; ++f) {
    const auto fs = static_cast<std::size_t>(f);
    const auto& chain = model.fingers[fs];
    const int n = chain.numJoints();
    if (!enabled[fs] || !data.finger[fs].in_contact || n == 0 || n > Cap || data.finger[fs].jacobian.cols() != n)
      continue;
    fingerJoints(chain, model.fingerOffset(f), q, params.joint_weights, joints[count]);
    uf[count] = u.template segment<3>(3 * f);
    if (wdls3Begin(blk[count], data.finger[fs].jacobian, uf[count], joints[count], params.task_weights[fs],
                   params.options))
      finger[count++] = f;
  }
  const Matrix3<Scalar>* gram[kIkBatch] = {};
  Vector3<Scalar> sv[kIkBatch];
  for (int i = 0; i < count; ++i) gram[i] = &blk[i].gram;
  singularValuesFromGram3Batch<Scalar>(gram, count, sv);
  // Each later phase for every finger before the next phase, so that the
  // fingers' chains of divisions (the LDL^T solves) overlap; ok[i] false
  // leaves finger i to the caller.
  bool ok[kIkBatch];
  int pass2[kIkBatch];
  for (int i = 0; i < count; ++i) {
    const auto fs = static_cast<std::size_t>(finger[i]);
    ok[i] = wdls3Damping(blk[i], sv[i], model.fingers[fs].numJoints(), params.options, result.finger[fs]);
  }
  for (int i = 0; i < count; ++i)
    if (ok[i]) ok[i] = wdls3Solve(blk[i], int(joints[i].q.size()), true);
  for (int i = 0; i < count; ++i) {
    if (!ok[i]) continue;
    const auto fs = static_cast<std::size_t>(finger[i]);
    pass2[i] = wdls3JointLimits(blk[i], joints[i], params.options, result.finger[fs]);
    ok[i] = pass2[i] != 0;
  }
  for (int i = 0; i < count; ++i)
    if (ok[i] && pass2[i] == 2) ok[i] = wdls3Solve(blk[i], int(joints[i].q.size()), false);
  for (int i = 0; i < count; ++i) {
    if (!ok[i]) continue;
    const int f = finger[i];
    const auto fs = static_cast<std::size_t>(f);
    const auto& chain = model.fingers[fs];
    auto& report = result.finger[fs];
    BoundedVector<Scalar, Cap> qdot_f;
    if (!wdls3End(blk[i], data.finger[fs].jacobian, uf[i], joints[i], params.options, qdot_f, report)) continue;
    writeFingerTargets(chain, model.fingerOffset(f), qdot_f, q, dt, report, result);
    done[f - first] = true;
  }
}

}  // namespace detail

/// Resolved-rate inverse kinematics of the whole hand.
///
/// For every finger f that is enabled and in contact (HandData::Finger::in_contact,
/// contact Jacobians computed), solves  u_f = J_f q_dot_f  by solveWdls() with
/// the finger's joints; other fingers are inactive and hold (q_dot_f = 0). With
/// params.use_couplings the unknowns are the finger's actuators instead:
/// u_f = J_f S_f a_dot_f with the actuators' limits, velocity limits and the
/// weights S^T W_q S, then q_dot_f = S_f a_dot_f (so q stays in the split
/// ratio of each coupling if it starts there). The
/// mount joints, if any, hold too (q_dot = 0). Then q_target = q + q_dot dt,
/// clamped into the joint limits (report.joint_limited marks a clamp).
///
/// @param model   the hand.
/// @param data    kinematics workspace with contacts set and contact Jacobians computed.
/// @param u   desired contact-point velocities [m/s], 3 per finger (3F), in R.
/// @param q   current joint angles [rad], q order.
/// @param dt  control period [s], > 0.
/// @param params  WDLS options, joint and task weights, use_couplings (its
///                enabled fingers and actuation are not read here).
/// @param enabled  per finger: false makes a finger inactive.
/// @param actuation  the model's joint-to-actuator map (use_couplings).
/// @param result  output: q_dot, q_target and the per-finger reports.
/// @return kOk, kInactive (no finger active) or the first failure: kSizeMismatch,
///         kInvalidParameter (dt, weights), kNonFiniteInput (q). Per-finger
///         failures (NaN in u_f or J_f ...) zero that finger only and show in
///         result.finger[f].status. Outputs are always finite and q_target is
///         always inside the limits.
template <typename Scalar, int Fingers, int MaxJoints, typename DerivedU, typename DerivedQ>
[[nodiscard]] Status solveHandIk(const HandModel<Scalar, Fingers, MaxJoints>& model,
                                 const HandData<Scalar, Fingers, MaxJoints>& data, const Eigen::MatrixBase<DerivedU>& u,
                                 const Eigen::MatrixBase<DerivedQ>& q, const Scalar& dt,
                                 const HandIkOptions<Scalar, Fingers, MaxJoints>& params,
                                 const FixedOrDynamicArray<bool, Fingers>& enabled,
                                 const Actuation<Scalar, Fingers, MaxJoints>& actuation,
                                 HandIkResult<Scalar, Fingers, MaxJoints>& result) {
  const int nq = model.nq();
  const int nf = model.numFingers();
  result.qdot.setZero(nq);
  result.q_target.resize(nq);
  for (auto& r : result.finger) r = WdlsResult<Scalar, 3>();

  // Safe targets first: q clamped into the limits (non-finite q_j -> 0 clamped).
  const bool sizes_ok =
      q.size() == nq && u.size() == 3 * nf && params.joint_weights.size() == nq && int(enabled.size()) == nf;
  {
    int i = 0;
    const auto hold = [&](const RevoluteJoint<Scalar>& j) {
      const Scalar qi = (sizes_ok && isFinite(q[i])) ? Scalar(q[i]) : Scalar(0);
      result.q_target[i++] = clamp(qi, j.lower, j.upper);
    };
    for (const auto& j : model.mount) hold(j);
    for (const auto& c : model.fingers)
      for (const auto& j : c.joints) hold(j);
  }
  if (!sizes_ok) return Status::kSizeMismatch;
  if (!isFinite(dt) || !(dt > Scalar(0))) return Status::kInvalidParameter;
  if (params.use_couplings && actuation.numJoints() != nq) return Status::kInvalidParameter;
  if (!allFinite(q)) return Status::kNonFiniteInput;

  const auto& act = actuation;
  const bool coupled = params.use_couplings && act.coupled();
  // The common case, uncoupled fingers by the Cholesky kernel, goes through
  // solveFingersTogether() a group at a time; the rest one by one.
  const bool together = !coupled && params.options.method == WdlsMethod::kCholesky && validWdlsOptions(params.options);
  constexpr int kCap = MaxJoints == Dynamic ? detail::kInlineFingerJoints : MaxJoints;
  Status overall = Status::kInactive;
  bool done[detail::kIkBatch] = {};
  for (int f = 0; f < nf; ++f) {
    const auto fs = static_cast<std::size_t>(f);
    const int group = f % detail::kIkBatch;
    if (group == 0) {
      for (bool& d : done) d = false;
      if (together) detail::solveFingersTogether<kCap>(model, data, u, q, dt, params, enabled, f, nf, done, result);
    }
    if (!enabled[fs] || !data.finger[fs].in_contact) {
      result.finger[fs].status = Status::kInactive;
      continue;
    }
    const Vector3<Scalar> uf = u.template segment<3>(3 * f);
    Status s = Status::kOk;
    if (done[group]) {
      s = result.finger[fs].status;
    } else if constexpr (MaxJoints == Dynamic) {
      s = model.fingers[fs].numJoints() <= detail::kInlineFingerJoints
              ? detail::solveFingerIk<detail::kInlineFingerJoints>(model, data, f, uf, q, dt, params, act, coupled,
                                                                   result)
              : detail::solveFingerIk<Dynamic>(model, data, f, uf, q, dt, params, act, coupled, result);
    } else {
      s = detail::solveFingerIk<MaxJoints>(model, data, f, uf, q, dt, params, act, coupled, result);
    }
    if (isFailure(s)) {
      if (!isFailure(overall)) overall = s;
      continue;
    }
    if (overall == Status::kInactive) overall = Status::kOk;
  }
  return overall;
}

/// solveHandIk() with the enabled fingers and the actuation of @p params
/// (HandIkOptions::enabled, HandIkOptions::actuation).
template <typename Scalar, int Fingers, int MaxJoints, typename DerivedU, typename DerivedQ>
[[nodiscard]] Status solveHandIk(const HandModel<Scalar, Fingers, MaxJoints>& model,
                                 const HandData<Scalar, Fingers, MaxJoints>& data, const Eigen::MatrixBase<DerivedU>& u,
                                 const Eigen::MatrixBase<DerivedQ>& q, const Scalar& dt,
                                 const HandIkOptions<Scalar, Fingers, MaxJoints>& params,
                                 HandIkResult<Scalar, Fingers, MaxJoints>& result) {
  return solveHandIk(model, data, u, q, dt, params, params.enabled, params.actuation, result);
}

}  // namespace inhand
