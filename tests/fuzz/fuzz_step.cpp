// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// Fuzz target for HierarchicalController::step(): arbitrary bytes become a
// sequence of control cycles (joint angles, contacts, normals, forces, object
// poses, time steps) on the Shadow hand. After every cycle the output must be
// finite, q_target must lie inside the joint limits, and the status must name
// the problems the input had. Any violation aborts (libFuzzer reports a
// crash); undefined behaviour aborts through UBSan in the sanitizer builds.
//
// Built two ways (tests/fuzz/CMakeLists.txt): with clang's libFuzzer
// (-fsanitize=fuzzer,address,undefined) for fuzzing, and with any compiler
// plus replay_main.cpp to replay the corpus in CI.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <inhand/inhand.hpp>

namespace {

/// Reads the fuzzer's bytes; past the end everything reads as zero.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }

  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : std::uint8_t(0); }

  std::uint16_t u16() {
    const std::uint16_t lo = byte();
    return static_cast<std::uint16_t>(lo | (std::uint16_t(byte()) << 8));
  }

  /// Uniform in [0, 1].
  double unit() { return double(u16()) / 65535.0; }

  /// Any double, NaN and Inf included, from 8 raw bytes.
  double raw() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= std::uint64_t(byte()) << (8 * i);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

  /// A value in [lo, hi] most of the time; with a selector byte, sometimes one
  /// of the special values or raw bits.
  double value(double lo, double hi) {
    const std::uint8_t sel = byte();
    switch (sel) {
      case 0xF0:
        return std::numeric_limits<double>::quiet_NaN();
      case 0xF1:
        return std::numeric_limits<double>::infinity();
      case 0xF2:
        return -std::numeric_limits<double>::infinity();
      case 0xF3:
        return 0.0;
      case 0xF4:
        return std::numeric_limits<double>::denorm_min();
      case 0xF5:
        return 1e30;
      case 0xF6:
        return -1e30;
      case 0xF7:
        return std::numeric_limits<double>::epsilon();
      case 0xF8:
      case 0xF9:
        return raw();
      default:
        break;
    }
    // Mostly inside [lo, hi], sometimes a bit beyond (selector's top bits).
    const double span = hi - lo;
    const double u = unit();
    return sel >= 0xE0 ? lo - 0.5 * span + 2.0 * span * u : lo + span * u;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

[[noreturn]] void fail(const char* what, int index) {
  std::fprintf(stderr, "fuzz_step: property violated: %s (index %d)\n", what, index);
  std::abort();
}

/// One fuzz run on a controller of the given scalar and sizes.
template <typename Scalar, int Fingers, int MaxJoints>
void run(ByteReader& in, bool general_planner) {
  using Model = inhand::HandModel<Scalar, Fingers, MaxJoints>;
  using Controller = inhand::HierarchicalController<Scalar, Fingers, MaxJoints>;
  static const Model model = inhand::shadowHand<double>().template convert<Scalar, Fingers, MaxJoints>();
  const int nq = model.nq(), nf = model.numFingers();
  const auto lower = model.lowerLimits();
  const auto upper = model.upperLimits();

  typename Controller::Options config(model);
  config.planner.type = general_planner ? inhand::ForcePlannerType::kGeneral : inhand::ForcePlannerType::kOpposing;
  config.load.enabled = general_planner;  // load compensation: the planner's resultant from fuzzed poses
  config.force_rigid_rejection = general_planner ? Scalar(1) : Scalar(0);  // the twist fit on fuzzed contacts
  config.velocity_feedforward = general_planner;                           // the plan's step carried to fuzzed contacts
  Controller controller(model, config);
  typename Controller::Input input(model);
  typename Controller::Output output(model);
  inhand::HandData<Scalar, Fingers, MaxJoints> fk(model);

  // Trajectory: none (hold the first pose), or one of the paper's around a
  // plausible pose, with fuzzed amplitude and timing.
  const std::uint8_t traj = in.byte() % 3;
  if (traj != 0) {
    inhand::Pose<Scalar> start;
    start.translation = inhand::Vector3<Scalar>(Scalar(0.03), Scalar(-0.01), Scalar(0.35));
    const Scalar amp = Scalar(in.value(-0.02, 0.02));
    const Scalar move = Scalar(in.value(0.01, 2.0));
    const Scalar hold = Scalar(in.value(0.0, 1.0));
    const bool accepted =
        traj == 1
            ? controller.setTrajectory(inhand::reciprocatingTranslation<Scalar>(
                  start, Scalar(0), inhand::Vector3<Scalar>::UnitY(), amp, move, hold))
            : controller.setTrajectory(inhand::rotateAndReturn<Scalar>(
                  start, Scalar(0), inhand::Vector3<Scalar>::UnitX(), start.translation, Scalar(10) * amp, move, hold));
    // A trajectory with a NaN/Inf or a negative duration is refused, any other taken.
    const bool usable = inhand::isFinite(amp) && inhand::isFinite(Scalar(10) * amp) && inhand::isFinite(move) &&
                        inhand::isFinite(hold) && move >= Scalar(0) && hold >= Scalar(0) &&
                        inhand::isFinite(Scalar(start.translation.y() + amp));
    if (accepted != usable) fail("setTrajectory accepted a bad trajectory or refused a good one", int(traj));
  }

  double time = in.value(-1.0, 1.0);
  for (int cycle = 0; cycle < 48 && !in.empty(); ++cycle) {
    // Joint angles: mostly near the limits' range, sometimes past it or not finite.
    bool q_finite = true;
    for (int i = 0; i < nq; ++i) {
      const double lo = double(lower[i]), hi = double(upper[i]);
      input.q[i] = Scalar(in.value(lo, hi));
      q_finite = q_finite && inhand::isFinite(input.q[i]);
    }
    // Contacts near the fingertips of a plausible configuration.
    typename Model::JointVector q_fk = input.q;
    for (int i = 0; i < nq; ++i)
      q_fk[i] = inhand::isFinite(q_fk[i]) ? inhand::clamp(q_fk[i], lower[i], upper[i]) : Scalar(0);
    (void)inhand::forwardKinematics(model, fk, q_fk);
    bool contact_bad = false;
    for (int f = 0; f < nf; ++f) {
      auto& c = input.contact[std::size_t(f)];
      const std::uint8_t mode = in.byte();
      c.valid = (mode & 3) != 0;
      const auto tip = fk.finger[std::size_t(f)].tip.translation;
      for (int k = 0; k < 3; ++k) c.point[k] = Scalar(double(tip[k]) + in.value(-0.01, 0.01));
      for (int k = 0; k < 3; ++k) c.normal[k] = Scalar(in.value(-1.0, 1.0));
      if ((mode & 4) && (mode & 8))
        c.normal.setZero();
      else if (mode & 4)
        c.normal *= Scalar(1e-9);
      c.force = Scalar(in.value(-1.0, 8.0));
      if (c.valid) {
        const Scalar nn = c.normal.norm();
        contact_bad = contact_bad || !inhand::allFinite(c.point) || !inhand::allFinite(c.normal) ||
                      !inhand::isFinite(nn) || !(nn > inhand::minNormalNorm<Scalar>()) || !inhand::isFinite(c.force) ||
                      c.force > config.max_contact_force || c.force < -config.max_contact_force ||
                      !((c.point - tip).norm() <= config.max_contact_offset);
      }
    }
    // Object pose: a rotation from a quaternion, or (rarely) any matrix.
    const std::uint8_t pose_mode = in.byte();
    for (int k = 0; k < 3; ++k) input.object_pose.translation[k] = Scalar(in.value(-0.1, 0.4));
    if (pose_mode < 0xE0) {
      Eigen::Quaternion<double> qt(in.value(-1, 1), in.value(-1, 1), in.value(-1, 1), in.value(-1, 1));
      if (!(qt.norm() > 1e-3) || !std::isfinite(qt.norm())) qt = Eigen::Quaternion<double>::Identity();
      input.object_pose.rotation = qt.normalized().toRotationMatrix().cast<Scalar>();
    } else {
      for (int k = 0; k < 9; ++k) input.object_pose.rotation(k / 3, k % 3) = Scalar(in.value(-1.5, 1.5));
    }
    // Time: mostly one nominal period, sometimes anything.
    const std::uint8_t dt_mode = in.byte();
    const double dt = dt_mode < 0xC0 ? 0.001 : in.value(-0.01, 0.1);
    time = time + dt;
    input.time = Scalar(time);
    // Measurement stamp: mostly none (NaN), else up to twice the allowed age.
    const std::uint8_t stamp_mode = in.byte();
    input.sensor_time = stamp_mode < 0x80 ? std::numeric_limits<Scalar>::quiet_NaN()
                                          : Scalar(time - in.value(0.0, 2.0 * double(config.max_sensor_age)));
    const bool stale =
        inhand::isFinite(input.sensor_time) && !(input.time - input.sensor_time <= config.max_sensor_age);

    const inhand::ControllerStatus status = controller.step(input, output);

    // --- properties ---------------------------------------------------------
    if (status != output.status) fail("returned status differs from out.status", 0);
    if (output.q_target.size() != nq || output.qdot.size() != nq) fail("output resized", 0);
    for (int i = 0; i < nq; ++i) {
      if (!inhand::isFinite(output.q_target[i])) fail("q_target not finite", i);
      if (output.q_target[i] < lower[i] || output.q_target[i] > upper[i]) fail("q_target outside the joint limits", i);
      if (!inhand::isFinite(output.qdot[i])) fail("qdot not finite", i);
    }
    for (int f = 0; f < nf; ++f) {
      const auto& fo = output.finger[std::size_t(f)];
      if (!inhand::isFinite(fo.force_measured) || !inhand::isFinite(fo.force_target) ||
          !inhand::isFinite(fo.force_integral))
        fail("finger force not finite", f);
      if (!inhand::allFinite(fo.contact_target)) fail("finger contact target not finite", f);
      if (!inhand::allFinite(fo.velocity.total) || !inhand::allFinite(fo.velocity.force_part) ||
          !inhand::allFinite(fo.velocity.position_part) || !inhand::isFinite(fo.velocity.force_error))
        fail("finger velocity not finite", f);
      if (!inhand::allFinite(fo.ik.singular_values) || !inhand::isFinite(fo.ik.lambda) ||
          !inhand::isFinite(fo.ik.residual))
        fail("finger IK report not finite", f);
    }
    if (!inhand::allFinite(output.residual_force)) fail("residual force not finite", 0);
    if (!inhand::allFinite(output.load_force) || output.load_force.norm() > config.load.max_force * Scalar(1.0001))
      fail("load compensation force not finite or above its bound", 0);
    // The status names what was wrong with the input (most severe first).
    if (status == inhand::ControllerStatus::kOk) {
      if (!q_finite) fail("kOk with non-finite joint angles", 0);
      if (stale) fail("kOk with stale measurements", 0);
      if (contact_bad) fail("kOk with an invalid contact", 0);
    }
    if ((status == inhand::ControllerStatus::kStaleInput) !=
        (stale && status != inhand::ControllerStatus::kInvalidTimeStep))
      fail("stale measurements not reported, or reported when fresh", 0);
    if (status == inhand::ControllerStatus::kStaleInput && output.qdot.cwiseAbs().maxCoeff() != Scalar(0))
      fail("stale measurements moved the hand", 0);
    if (!q_finite && !stale && status != inhand::ControllerStatus::kNonFiniteInput &&
        status != inhand::ControllerStatus::kInvalidTimeStep)
      fail("non-finite joint angles not reported", 0);
    if (q_finite && !stale && contact_bad && status != inhand::ControllerStatus::kInvalidTimeStep &&
        !(output.flags & inhand::kFlagInvalidContact))
      fail("invalid contact not flagged", 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const std::uint8_t variant = in.byte();
  const bool general = (variant & 1) != 0;
  switch ((variant >> 1) % 3) {
    case 0:
      run<double, 5, 5>(in, general);
      break;
    case 1:
      run<double, inhand::Dynamic, inhand::Dynamic>(in, general);
      break;
    default:
      run<float, 5, 5>(in, general);
      break;
  }
  return 0;
}
