// The code sketch of docs/realtime.md, compiled and run by the packaging test:
// everything allocated at start-up, then a control loop that only calls step().
//
// FakeHand stands in for the robot's driver: ideal joint servos (the hand is
// where it was last commanded) and a frozen object touched by four fingertips,
// each contact a linear spring along its normal. Replace read()/write() with
// your hand's I/O; the controller part stays as it is.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <inhand/inhand.hpp>

namespace {

constexpr int kFingers = 5;    // the Shadow hand: 5 chains ...
constexpr int kMaxJoints = 5;  // ... of at most 5 joints: compile-time sizes, no heap
using Scalar = double;
using Model = inhand::HandModel<Scalar, kFingers, kMaxJoints>;
using Controller = inhand::HierarchicalController<Scalar, kFingers, kMaxJoints>;

struct FakeHand {
  const Model& model;
  inhand::HandData<Scalar, kFingers, kMaxJoints> data;  // the driver's own workspace
  Model::JointVector q;
  std::vector<int> touching{inhand::kShadowFF, inhand::kShadowMF, inhand::kShadowRF, inhand::kShadowTH};
  std::vector<inhand::Vector3<Scalar>> rest, normal;  // spring rest point and normal per touching finger
  inhand::Pose<Scalar> object;
  Scalar stiffness = 500;  // [N/m]
  Scalar preload = 1;      // [N]

  explicit FakeHand(const Model& m) : model(m), data(m), q((m.lowerLimits() + m.upperLimits()) / 2) {
    (void)inhand::forwardKinematics(model, data, q);
    inhand::Vector3<Scalar> centre = inhand::Vector3<Scalar>::Zero();
    for (int f : touching) centre += tip(f);
    centre /= Scalar(touching.size());
    object.translation = centre;
    for (int f : touching) {
      rest.push_back(tip(f));
      normal.push_back((centre - tip(f)).normalized());
    }
  }
  inhand::Vector3<Scalar> tip(int f) const { return data.finger[std::size_t(f)].tip.translation; }

  /// Sensors -> controller input (in the palm frame R, SI units).
  void read(Controller::Input& in, Scalar time) {
    (void)inhand::forwardKinematics(model, data, q);
    in.q = q;
    in.time = time;
    in.object_pose = object;
    for (auto& c : in.contact) c.valid = false;
    for (std::size_t k = 0; k < touching.size(); ++k) {
      auto& c = in.contact[std::size_t(touching[k])];
      const Scalar depth = normal[k].dot(tip(touching[k]) - rest[k]);
      c.valid = true;
      c.point = tip(touching[k]);
      c.normal = normal[k];
      c.force = std::fmax(Scalar(0), preload + stiffness * depth);
    }
  }
  /// Controller output -> servos.
  void write(const Model::JointVector& q_target) { q = q_target; }
};

/// One record per cycle, written into memory reserved at start-up.
struct CycleRecord {
  inhand::ControllerStatus status;
  std::uint32_t flags;
};

}  // namespace

int main() {
  // ---- start-up: may allocate and throw ------------------------------------
  const Model model = inhand::shadowHand<Scalar>();  // constant; may be shared by threads
  Controller::Options options(model);                // defaults: 1 N per finger, thumb opposes
  options.period = Scalar(0.001);                    // 1 kHz
  Controller controller(model, options);             // copies options, owns every workspace; throws on a bad model
  Controller::Input in(model);                       // sized for the model
  Controller::Output out(model);
  FakeHand hand(model);
  const int cycles = 2000;
  std::vector<CycleRecord> log(static_cast<std::size_t>(cycles));  // reserved now, written in the loop, printed after
  const Model::JointVector lower = model.lowerLimits(), upper = model.upperLimits();

  // ---- the loop: step() does not allocate, throw or return NaN -------------
  int failures = 0, degraded = 0;
  bool in_limits = true;
  for (int k = 0; k < cycles; ++k) {
    hand.read(in, Scalar(0.001) * Scalar(k));
    const inhand::ControllerStatus status = controller.step(in, out);
    if (inhand::isFailure(status))
      ++failures;  // out.q_target still holds a safe command
    else if (status != inhand::ControllerStatus::kOk)
      ++degraded;
    hand.write(out.q_target);  // always finite and inside the joint limits
    log[std::size_t(k)] = {status, out.flags};
    for (int i = 0; i < model.nq(); ++i)
      in_limits =
          in_limits && std::isfinite(out.q_target[i]) && out.q_target[i] >= lower[i] && out.q_target[i] <= upper[i];
  }

  // ---- after the loop: report ------------------------------------------------
  const CycleRecord& last = log.back();
  const auto& thumb = out.finger[inhand::kShadowTH];
  std::printf(
      "inhand %s: %d cycles, %d failures, %d degraded, last status '%s' flags 0x%x, "
      "thumb force %.3f N (target %.3f N)\n",
      inhand::kVersionString, cycles, failures, degraded, inhand::toString(last.status), unsigned(last.flags),
      thumb.force_measured, thumb.force_target);
  return failures == 0 && in_limits ? 0 : 1;
}
