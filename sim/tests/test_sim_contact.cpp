// The harness's contact sensing and freezing, and the fingertips' torsional
// friction, on an object pressed against the first finger's pad.
#include <gtest/gtest.h>

#include <cmath>

#include "inhand_sim/control_loop.hpp"
#include "inhand_sim/simulation.hpp"
#include "sphere_on_finger.hpp"
#include "test_support.hpp"

namespace {

using namespace inhand_test;

TEST(SimbodyContact, SensedPointNormalAndForceOfASpherePair) {
  const auto model = inhand::shadowHand<double>();
  const auto config = sphereOnFirstFinger(0.5e-3);
  inhand_sim::HandSimulation sim(model, config);
  sim.setJointAngles(model.neutralConfiguration());
  sim.freezeObject();
  EXPECT_TRUE(sim.advanceTo(0.05)) << sim.error();
  const auto contacts = sim.contacts();
  ASSERT_TRUE(contacts[0].in_contact);
  for (int f = 1; f < 5; ++f) EXPECT_FALSE(contacts[std::size_t(f)].in_contact) << f;
  const auto& c = contacts[0];
  // Normal: from the fingertip into the object, here -y.
  EXPECT_LT((c.normal - Eigen::Vector3d(0, -1, 0)).norm(), 2e-2);
  EXPECT_GT(c.normal_force, 0.0);
  // The point lies on both surfaces within the deformation (0.5 mm).
  inhand::HandData<double, 5, 5> data(model);
  ASSERT_EQ(inhand::forwardKinematics(model, data, sim.jointAngles()), inhand::Status::kOk);
  const Eigen::Vector3d tip_centre = data.finger[0].link.back().act(model.fingers[0].fingertip.center);
  EXPECT_NEAR((c.point - tip_centre).norm(), model.fingers[0].fingertip.radius, 0.6e-3);
  EXPECT_NEAR((c.point - sim.objectPose().translation).norm(), 0.025, 0.6e-3);
  EXPECT_LT((c.point_local - data.finger[0].link.back().actInverse(c.point)).norm(), 1e-9);
  // The normal force is the force along the normal; the rest is tangential.
  EXPECT_NEAR(c.normal_force, c.force.dot(c.normal), 1e-12);
  EXPECT_LT((c.force - c.normal_force * c.normal - c.tangential_force).norm(), 1e-12);
  EXPECT_LT((sim.totalContactForce() - c.force).norm(), 1e-12);
}

// The integrator is a parameter: the explicit ones reach the same static
// contact force as the default CPodes BDF (here within 2 %).
TEST(SimbodyContact, EveryIntegratorGivesTheSameStaticContactForce) {
  const auto model = inhand::shadowHand<double>();
  double reference = 0;
  for (auto kind : {inhand_sim::IntegratorKind::kCPodesBdf, inhand_sim::IntegratorKind::kRungeKuttaMerson,
                    inhand_sim::IntegratorKind::kSemiExplicitEuler2}) {
    auto config = sphereOnFirstFinger(0.5e-3);
    config.integrator = kind;
    config.accuracy = 1e-3;
    inhand_sim::HandSimulation sim(model, config);
    sim.setJointAngles(model.neutralConfiguration());
    sim.freezeObject();
    EXPECT_TRUE(sim.advanceTo(0.05)) << sim.error();
    const double f = sim.contacts()[0].normal_force;
    ASSERT_GT(f, 0.0) << int(kind);
    if (kind == inhand_sim::IntegratorKind::kCPodesBdf) reference = f;
    EXPECT_NEAR(f / reference, 1.0, 0.02) << int(kind);
  }
}

TEST(SimbodyContact, FrozenObjectDoesNotMoveAndReleasedOneDoes) {
  const auto model = inhand::shadowHand<double>();
  const auto config = sphereOnFirstFinger(1e-3);
  inhand_sim::HandSimulation sim(model, config);
  sim.setJointAngles(model.neutralConfiguration());
  sim.freezeObject();
  EXPECT_TRUE(sim.objectFrozen());
  const auto before = sim.objectPose();
  EXPECT_TRUE(sim.advanceTo(0.2)) << sim.error();
  EXPECT_GT(sim.contacts()[0].normal_force, 0.0) << "the finger pushes";
  EXPECT_EQ(sim.objectPose().translation, before.translation);
  EXPECT_EQ(sim.objectPose().rotation, before.rotation);
  sim.unfreezeObject();
  EXPECT_FALSE(sim.objectFrozen());
  EXPECT_TRUE(sim.advanceTo(0.3)) << sim.error();
  EXPECT_LT(sim.objectPose().translation.y(), before.translation.y() - 1e-4) << "pushed away along -y";
  // Re-freeze holds it where it is now.
  sim.freezeObject();
  const auto later = sim.objectPose();
  EXPECT_TRUE(sim.advanceTo(0.4)) << sim.error();
  EXPECT_EQ(sim.objectPose().translation, later.translation);
}

// The soft-finger contact (ContactOptions::soft_finger): an object pushed
// onto the FF pad with 1 N (no gravity) and turned about the contact normal
// by a moment tau. The pad's torsional friction is limited to
// M = (3 pi / 16) mu_d a f_n, a the Hertz radius of the pad against a plane.
struct SpinRig {
  inhand::ShadowHandModel<double> model = inhand::shadowHand<double>();
  double fn = 1.0;
  inhand_sim::SimOptions config;
  double a = 0, limit = 0, inertia = 0;

  explicit SpinRig(inhand_sim::ObjectShape shape) {
    config = sphereOnFirstFinger(0.3e-3);
    config.servo.kp = 200;  // the finger does not yield to the push
    config.servo.kd = 2;
    config.palm_collision = false;  // the palm's face would take a share of it
    const auto& tip = model.fingers[0].fingertip;
    if (shape == inhand_sim::ObjectShape::kBox) {  // a 4 x 2 x 4 cm box, its 4 x 4 face on the pad
      config.object.shape = shape;
      config.object.box_size = Eigen::Vector3d(0.04, 0.02, 0.04);
      config.object.pose.translation.y() += 0.025 - 0.01;
      inertia = config.object.mass / 12 * (0.04 * 0.04 + 0.04 * 0.04);
    } else {
      inertia = 0.4 * config.object.mass * 0.025 * 0.025;
    }
    // Simbody's Hertz modulus for two surfaces of stiffness E: E / 2^(3/2).
    a = std::cbrt(3 * fn * tip.radius / (4 * config.contact.stiffness / (2 * std::sqrt(2.0))));
    limit = 3 * std::acos(-1.0) / 16 * config.contact.dynamic_friction * a * fn;
  }
  /// The object's spin about the normal [rad/s] t after tau is applied.
  double spinRate(double soft_finger, double tau, double t) const {
    auto c = config;
    c.contact.soft_finger = soft_finger;
    inhand_sim::HandSimulation sim(model, c);
    sim.setJointAngles(model.neutralConfiguration());
    // The object is on the pad's -y side: pushed along +y until the contact
    // has settled, then turned about y for t.
    sim.setObjectExternalForce(Eigen::Vector3d(0, fn, 0), Eigen::Vector3d::Zero());
    EXPECT_TRUE(sim.advanceTo(0.2)) << sim.error();
    EXPECT_NEAR(sim.contacts()[0].normal_force, fn, 0.01 * fn);
    EXPECT_LT(std::abs(sim.objectTwist()[4]), 0.01) << "settled: at most a slow drift";
    sim.setObjectExternalForce(Eigen::Vector3d(0, fn, 0), Eigen::Vector3d(0, tau, 0));
    EXPECT_TRUE(sim.advanceTo(0.2 + t)) << sim.error();
    EXPECT_NEAR(sim.contacts()[0].normal_force, fn, 0.05 * fn);
    return sim.objectTwist()[4];
  }
};

// A sphere (a Hertz point contact): below M it creeps at the smoothed
// friction's rate; above it, it spins up with (tau - M) / I; with point
// contacts (soft_finger 0, the default) nothing resists tau at all.
TEST(SimbodyContact, SoftFingerHoldsASpinBelowItsLimitAndSlipsAboveIt) {
  const SpinRig rig(inhand_sim::ObjectShape::kSphere);
  ASSERT_GT(rig.a, 1e-3);
  ASSERT_LT(rig.a, 5e-3);
  // Half the limit: the creep of the smoothed law, w_t x / sqrt(1 - x^2) at
  // x = tau / M, with w_t = transition_velocity / a.
  const double w_t = rig.config.contact.transition_velocity / rig.a;
  const double creep = w_t * 0.5 / std::sqrt(1 - 0.25);
  EXPECT_NEAR(rig.spinRate(1, 0.5 * rig.limit, 0.2), creep, 0.05 * creep);
  // Point contacts: half the limit spins the sphere up freely.
  const double t = 0.05;
  const double free = 0.5 * rig.limit / rig.inertia * t;
  EXPECT_NEAR(rig.spinRate(0, 0.5 * rig.limit, t), free, 0.01 * free);
  // Twice the limit: it slips, the moment beyond M spins it up (a little
  // faster while the spin is below w_t, where the moment is below M).
  const double slip = rig.limit / rig.inertia * t;
  EXPECT_NEAR(rig.spinRate(1, 2 * rig.limit, t), slip, 0.1 * slip);
}

// A meshed box: its elastic foundation spreads the contact over the faces
// under the pad, whose friction already resists the spin about as the soft
// finger does, without it: at half of M it turns at less than a fifth of the
// free rate, at twice M it slips with about (tau - M) / I. So soft_finger
// leaves the meshed objects alone.
TEST(SimbodyContact, MeshedObjectsResistTheSpinWithoutTheSoftFinger) {
  const SpinRig rig(inhand_sim::ObjectShape::kBox);
  const double t = 0.05;
  const double free = 0.5 * rig.limit / rig.inertia * t;
  const double held = rig.spinRate(0, 0.5 * rig.limit, t);
  EXPECT_GT(held, 0.0);
  EXPECT_LT(held, 0.2 * free);
  const double slip = rig.limit / rig.inertia * t;
  EXPECT_NEAR(rig.spinRate(0, 2 * rig.limit, t), slip, 0.15 * slip);
  EXPECT_EQ(rig.spinRate(1, 0.5 * rig.limit, t), held) << "soft_finger is not applied to meshes";
}

}  // namespace

namespace {

// The control-loop driver: fixed period, the controller's targets applied, one
// CSV row per cycle with the documented columns.
TEST(ControlLoop, RunsWholePeriodsAppliesTargetsAndLogs) {
  const auto model = inhand::shadowHand<double>();
  auto config = sphereOnFirstFinger(0.5e-3);
  inhand_sim::HandSimulation sim(model, config);
  sim.setJointAngles(model.neutralConfiguration());
  sim.freezeObject();
  inhand_sim::SensorModel sensors(model, inhand_sim::NoiseOptions{});
  inhand_sim::ControlLoop loop(sim, sensors, 1e-3);
  const std::string path = ::testing::TempDir() + "/inhand_loop.csv";
  int calls = 0;
  {
    inhand_sim::CsvLog log(path, 5, model.nq());
    ASSERT_TRUE(log.ok());
    const int cycles = loop.runUntil(
        0.1,
        [&](inhand_sim::Cycle& c) {
          ++calls;
          EXPECT_EQ(c.q.size(), model.nq());
          c.q_target = model.neutralConfiguration();
          c.q_target[model.jointIndex("MFJ3")] = 0.5;  // bend the middle finger
        },
        1, &log);
    EXPECT_EQ(cycles, 100);
    EXPECT_EQ(log.rows(), 100);
  }
  EXPECT_EQ(calls, 100);
  EXPECT_NEAR(sim.time(), 0.1, 1e-9);
  EXPECT_GT(sim.jointAngles()[model.jointIndex("MFJ3")], 0.3) << "the servo follows the target";
  EXPECT_TRUE(loop.last().measured[0].valid);
  EXPECT_GT(loop.simulatedSeconds() / loop.wallSeconds(), 0.0);
  std::FILE* f = std::fopen(path.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char header[8192];
  ASSERT_NE(std::fgets(header, sizeof header, f), nullptr);
  std::string h(header);
  EXPECT_EQ(h.rfind("time,phase,obj_x", 0), 0u);
  int commas = 0;
  for (char ch : h) commas += ch == ',';
  EXPECT_EQ(commas + 1, 8 + 5 * 17 + 2 * model.nq());
  EXPECT_NE(h.find(",f4_true_force,f4_true_tangential,"), std::string::npos);
  int lines = 0;
  char row[8192];
  while (std::fgets(row, sizeof row, f)) {
    int row_commas = 0;
    for (const char* c = row; *c; ++c) row_commas += *c == ',';
    EXPECT_EQ(row_commas, commas) << "row " << lines;
    ++lines;
  }
  std::fclose(f);
  EXPECT_EQ(lines, 100);
}

}  // namespace

namespace {

// Servos far too stiff for the integrator (1e7 N m/rad, no damping) pulling
// the fingers off their angles: advanceTo() does not hang; the integrator-work
// watchdog ends it with a message, and every later call fails at once.
TEST(SimbodyWatchdog, AnUnresolvableSystemStopsWithAMessage) {
  const auto model = inhand::shadowHand<double>();
  auto config = sphereOnFirstFinger(0.5e-3);
  config.servo.kp = 1e7;
  config.servo.kd = 0;
  inhand_sim::HandSimulation sim(model, config);
  sim.setJointAngles(model.neutralConfiguration());
  Eigen::VectorXd target = model.neutralConfiguration();
  target.array() += 0.3;
  sim.setJointTargets(target);
  EXPECT_FALSE(sim.advanceTo(0.01));
  EXPECT_NE(sim.error().find("watchdog"), std::string::npos) << sim.error();
  EXPECT_LT(sim.time(), 0.01);
  EXPECT_GT(sim.integratorSteps(), 2000);
  const std::string first = sim.error();
  EXPECT_FALSE(sim.advanceTo(0.02));
  EXPECT_EQ(sim.error(), first);
  // Without the watchdog's step limit, the wall-time limit ends it instead.
  config.max_steps_per_second = 0;
  config.max_wall_per_call = 0.5;
  inhand_sim::HandSimulation slow(model, config);
  slow.setJointAngles(model.neutralConfiguration());
  slow.setJointTargets(target);
  EXPECT_FALSE(slow.advanceTo(0.01));
  EXPECT_NE(slow.error().find("of wall time"), std::string::npos) << slow.error();
}

}  // namespace
