// The paper's experiment end to end (phase 0 grasp, phase 1 stabilise, phase 2
// translate and rotate) with the inhand controller in the Simbody harness.
// Regression bounds on what this version measures (docs/results.md), and the
// experiments issue's accuracy targets where they are met.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "inhand_sim/cli.hpp"
#include "inhand_sim/experiment.hpp"

namespace {

TEST(PaperExperiment, BoxIsTranslatedAndRotatedWithoutDrop) {
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = inhand_sim::ObjectShape::kBox;
  const auto r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.phases.size(), 3u);
  EXPECT_EQ(r.phases[0].name, "stabilise");
  EXPECT_EQ(r.phases[1].name, "translate");
  EXPECT_EQ(r.phases[2].name, "rotate");
  // Settles after release, then tracks the 5 mm translation and the 0.2 rad rotation.
  EXPECT_LT(r.phases[0].final_position, 1.5e-3);
  EXPECT_LT(r.phases[1].rms_task, 0.5e-3);
  EXPECT_LT(r.phases[1].max_off_axis, 1.5e-3);
  EXPECT_LT(r.phases[2].max_task, 0.05) << "rotation lag [rad]";
  EXPECT_LT(r.phases[2].max_position, 1.5e-3);
  for (std::size_t f : {0u, 1u, 2u, 4u}) EXPECT_LT(r.phases[1].rms_force_error[f], 0.3) << f;
  EXPECT_GE(r.worst_status, 0) << "no failure status after the grasp";
}

double forceRms(const inhand_sim::PhaseMetrics& p);

TEST(PaperExperiment, CylinderDefaultRunsAllPhasesWithoutDrop) {
  const inhand_sim::ExperimentOptions config;  // the demo's default
  const auto r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.phases.size(), 3u);
  EXPECT_LE(r.phases[1].rms_task, 0.5e-3) << "the issue's y RMS target";
  EXPECT_LT(r.phases[1].max_position, 3e-3);
  EXPECT_LT(r.phases[2].max_position, 1e-3);
  // The rotation with the velocity feed-forward (below 0.001 rad RMS; 0.003
  // with the paper's law, --paper-law).
  EXPECT_LE(r.phases[2].rms_task, 0.002) << "rotation RMS [rad]";
  // Settled after the release (0.0001 rad; 0.13 with the force integral, kIf 0.2).
  // Regression bounds where the issue's 0.01 rad is not met for the cylinder:
  // the turn right after the release (0.024 rad; 0.098 with the paper's
  // uniform squeeze, GraspOptions::balance_moment) and during the translation
  // (0.016 rad, 0.025 with the paper's law; THJ5 at its limit: see
  // CylinderWithMoreThumbRange... below).
  EXPECT_LE(r.phases[0].final_angle, 0.01) << "settled orientation [rad]";
  EXPECT_LE(r.phases[0].max_position, 1e-3) << "settling [m]";
  EXPECT_LT(r.phases[0].max_angle, 0.035) << "turn after the release [rad]";
  EXPECT_LT(r.phases[1].max_angle, 0.025) << "orientation during the translation [rad]";
}

// Why the cylinder misses the translate targets: 5 mm out along y_r the
// thumb's THJ5 comes within 0.09 rad of its 1.047 rad limit, its joint-limit
// weight and then the IK's damping hold it back, and the object tilts (0.016
// rad) with the forces off (0.086 N RMS). The same grasp on a thumb with more
// THJ5 range (1.5 rad; ExperimentOptions::hand.joint_limits) meets them.
TEST(PaperExperiment, CylinderWithMoreThumbRangeMeetsTheTranslateTargets) {
  inhand_sim::ExperimentOptions config;
  config.task.kind = inhand_sim::Task::kTranslate;
  config.hand.joint_limits.push_back({"THJ5", -1.0472, 1.5});
  const auto r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.phases.size(), 2u);
  EXPECT_FALSE(r.dropped);
  EXPECT_LE(r.phases[1].rms_task, 0.5e-3);
  EXPECT_LE(r.phases[1].max_off_axis, 1e-3);
  EXPECT_LE(r.phases[1].max_angle, 0.01) << "orientation during the translation [rad]";
  EXPECT_LE(forceRms(r.phases[1]), 0.05) << "contact-force RMS [N]";
  // A joint the hand does not have is refused before anything runs.
  config.hand.joint_limits = {{"THJ9", 0, 1}};
  const auto bad = inhand_sim::runExperiment(config);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("THJ9"), std::string::npos) << bad.message;
}

// The experiments issue's translate targets, where this version meets them
// (docs/results.md): y RMS <= 0.5 mm, off-axis <= 1 mm, orientation <= 0.01 rad
// and the contact-force RMS <= 0.05 N exact; y RMS <= 1.5 mm with the paper's
// noise; no drop and RMS <= 1 mm with the tactile array.
struct TranslateCase {
  inhand_sim::ObjectShape shape;
  int sensing;  // 0 exact, 1 paper noise, 2 tactile array
};

class TranslateTargets : public ::testing::TestWithParam<TranslateCase> {};

std::string translateCaseName(const ::testing::TestParamInfo<TranslateCase>& info) {
  static const char* const sensing[] = {"exact", "paper_noise", "tactile"};
  return std::string(inhand_sim::toString(info.param.shape)) + "_" + sensing[info.param.sensing];
}

/// RMS over the fingers in contact of their force RMS (docs/results.md's column) [N].
double forceRms(const inhand_sim::PhaseMetrics& p) {
  double sum = 0;
  int n = 0;
  for (double e : p.rms_force_error)
    if (e > 0) sum += e * e, ++n;
  return n ? std::sqrt(sum / n) : 0.0;
}

TEST_P(TranslateTargets, MeetsTheIssueTargets) {
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = GetParam().shape;
  config.task.kind = inhand_sim::Task::kTranslate;
  if (GetParam().sensing == 1) {
    const auto paper = inhand_sim::NoiseOptions::paper();
    config.sensing.noise.position_sigma = paper.position_sigma;
    config.sensing.noise.force_sigma = paper.force_sigma;
  }
  config.sensing.noise.tactile_array = GetParam().sensing == 2;
  const auto r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.phases.size(), 2u);
  const auto& t = r.phases[1];
  ASSERT_EQ(t.name, "translate");
  switch (GetParam().sensing) {
    case 0:
      EXPECT_LE(t.rms_task, 0.5e-3);
      EXPECT_LE(t.max_off_axis, 1e-3);
      EXPECT_LE(t.max_angle, 0.01);
      // Settling after release, position part of the target (the controller
      // starts from the squeeze's servo targets: setStartCommand).
      EXPECT_LE(r.phases[0].max_position, 1e-3) << "settle";
      // The orientation part: settled at the end of stabilisation (the peak,
      // in the first 50 ms after the release, is docs/results.md's).
      EXPECT_LE(r.phases[0].final_angle, 0.01) << "settled orientation [rad]";
      EXPECT_LE(forceRms(t), 0.05) << "contact-force RMS [N]";
      break;
    case 1:
      EXPECT_LE(t.rms_task, 1.5e-3);
      break;
    default:
      EXPECT_LE(t.rms_task, 1e-3);
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(Objects, TranslateTargets,
                         ::testing::Values(TranslateCase{inhand_sim::ObjectShape::kSphere, 0},
                                           TranslateCase{inhand_sim::ObjectShape::kBox, 0},
                                           TranslateCase{inhand_sim::ObjectShape::kEllipsoid, 0},
                                           TranslateCase{inhand_sim::ObjectShape::kBox, 1},
                                           TranslateCase{inhand_sim::ObjectShape::kSphere, 2},
                                           TranslateCase{inhand_sim::ObjectShape::kEllipsoid, 2}),
                         translateCaseName);

// The experiments issue's rotate targets where this version meets them
// (docs/results.md, `--task rotate`): angle RMS <= 0.01 rad, other angles
// <= 0.01 rad, position drift <= 1 mm, exact sensing.
class RotateTargets : public ::testing::TestWithParam<inhand_sim::ObjectShape> {};

std::string rotateCaseName(const ::testing::TestParamInfo<inhand_sim::ObjectShape>& info) {
  return inhand_sim::toString(info.param);
}

TEST_P(RotateTargets, MeetsTheIssueTargets) {
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = GetParam();
  config.task.kind = inhand_sim::Task::kRotate;
  const auto r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.phases.size(), 2u);
  const auto& t = r.phases[1];
  ASSERT_EQ(t.name, "rotate");
  EXPECT_LE(t.rms_task, 0.01);
  EXPECT_LE(t.max_angle, 0.01);
  EXPECT_LE(t.max_position, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Objects, RotateTargets,
                         ::testing::Values(inhand_sim::ObjectShape::kSphere, inhand_sim::ObjectShape::kBox,
                                           inhand_sim::ObjectShape::kEllipsoid),
                         rotateCaseName);

// The experiments' position law: the feed-forward with kPp 0.1 and the 3 rad/s
// clip by default; --paper-law restores the paper's, and later options win.
TEST(ExperimentArgs, TheFeedForwardLawIsTheDefaultAndPaperLawRestoresThePapers) {
  inhand_sim::ExperimentOptions config;
  EXPECT_TRUE(config.controller.velocity_feedforward);
  EXPECT_EQ(config.controller.kPp, 0.1);
  EXPECT_EQ(config.controller.motion.max_linear_speed, 0.05);
  EXPECT_EQ(config.controller.motion.max_angular_speed, 3.0);
  ASSERT_TRUE(inhand_sim::parseExperimentArgs({"--paper-law"}, config).ok);
  EXPECT_FALSE(config.controller.velocity_feedforward);
  EXPECT_EQ(config.controller.kPp, 0.3);
  // The library's preset of the paper's law, ControllerOptions::paper().
  const auto paper = inhand::ControllerOptions<double, 5, 5>::paper(inhand::shadowHand<double>());
  EXPECT_EQ(config.controller.motion.max_angular_speed, 1.0);
  EXPECT_EQ(config.controller.motion.max_angular_speed, paper.motion.max_angular_speed);
  EXPECT_EQ(config.controller.kPp, paper.gains[0].kPp);
  EXPECT_EQ(config.controller.velocity_feedforward, paper.velocity_feedforward);
  inhand_sim::ExperimentOptions later;
  ASSERT_TRUE(inhand_sim::parseExperimentArgs({"--paper-law", "--kpp", "0.2", "--feedforward"}, later).ok);
  EXPECT_TRUE(later.controller.velocity_feedforward);
  EXPECT_EQ(later.controller.kPp, 0.2);
  EXPECT_EQ(later.controller.motion.max_angular_speed, 1.0);
}

// --release-grip S[,DELAY,RATE]: off by default; S alone keeps the delay and
// rate; nonsense is refused.
TEST(ExperimentArgs, ReleaseGripTakesAScaleAndOptionallyItsRelaxation) {
  inhand_sim::ExperimentOptions config;
  EXPECT_EQ(config.controller.release_scale, 1.0);
  ASSERT_TRUE(inhand_sim::parseExperimentArgs({"--release-grip", "2"}, config).ok);
  EXPECT_EQ(config.controller.release_scale, 2.0);
  EXPECT_EQ(config.controller.relax_delay, inhand_sim::ExperimentOptions{}.controller.relax_delay);
  EXPECT_EQ(config.controller.relax_rate, inhand_sim::ExperimentOptions{}.controller.relax_rate);
  ASSERT_TRUE(inhand_sim::parseExperimentArgs({"--release-grip", "1.5,0.5,0.25"}, config).ok);
  EXPECT_EQ(config.controller.release_scale, 1.5);
  EXPECT_EQ(config.controller.relax_delay, 0.5);
  EXPECT_EQ(config.controller.relax_rate, 0.25);
  for (const char* bad : {"0.5", "2,1", "2,-1,0.25", "2,1,0", "nan", "2,1,inf"}) {
    inhand_sim::ExperimentOptions c;
    EXPECT_FALSE(inhand_sim::parseExperimentArgs({"--release-grip", bad}, c).ok) << bad;
  }
}

// --soft-finger S and --slip-velocity V set the contact model; point
// contacts and the reference's 1 mm/s by default; nonsense is refused.
TEST(ExperimentArgs, SoftFingerAndSlipVelocitySetTheContactModel) {
  inhand_sim::ExperimentOptions config;
  EXPECT_EQ(config.sim.contact.soft_finger, 0.0);
  EXPECT_EQ(config.sim.contact.transition_velocity, 1e-3);
  ASSERT_TRUE(inhand_sim::parseExperimentArgs({"--soft-finger", "1", "--slip-velocity", "1e-4"}, config).ok);
  EXPECT_EQ(config.sim.contact.soft_finger, 1.0);
  EXPECT_EQ(config.sim.contact.transition_velocity, 1e-4);
  for (const char* bad : {"-1", "11", "nan", "x"}) {
    inhand_sim::ExperimentOptions c;
    EXPECT_FALSE(inhand_sim::parseExperimentArgs({"--soft-finger", bad}, c).ok) << bad;
  }
  for (const char* bad : {"0", "1e-7", "0.2", "inf"}) {
    inhand_sim::ExperimentOptions c;
    EXPECT_FALSE(inhand_sim::parseExperimentArgs({"--slip-velocity", bad}, c).ok) << bad;
  }
}

// --camera [RATE,LATENCY], --camera-noise and --occlusion: off by default, the
// issue's defaults when on without values, --seed seeds it, the other two turn
// it on too, nonsense is refused, and summary.json says what was used.
TEST(ExperimentArgs, CameraOptionsSetTheCameraModel) {
  using inhand_sim::parseExperimentArgs;
  inhand_sim::ExperimentOptions config;
  EXPECT_FALSE(config.sensing.camera.enabled);
  ASSERT_TRUE(parseExperimentArgs({"--camera", "--seed", "7"}, config).ok);
  const auto& c = config.sensing.camera;
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.rate, 30.0);
  EXPECT_EQ(c.latency, 0.05);
  EXPECT_EQ(c.position_sigma, 0.001);
  EXPECT_EQ(c.rotation_sigma, 0.02);
  EXPECT_EQ(c.occlusion_rate, 0.0);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(config.sensing.noise.seed, 7u);
  inhand_sim::ExperimentOptions set;
  ASSERT_TRUE(
      parseExperimentArgs({"--camera", "60,0.033", "--camera-noise", "0.002,0.01", "--occlusion", "0.5"}, set).ok);
  EXPECT_EQ(set.sensing.camera.rate, 60.0);
  EXPECT_EQ(set.sensing.camera.latency, 0.033);
  EXPECT_EQ(set.sensing.camera.position_sigma, 0.002);
  EXPECT_EQ(set.sensing.camera.rotation_sigma, 0.01);
  EXPECT_EQ(set.sensing.camera.occlusion_rate, 0.5);
  const auto json = nlohmann::json::parse(inhand_sim::toJson(set, inhand_sim::ExperimentResult{}));
  const auto& cam = json.at("camera");
  EXPECT_EQ(cam.at("enabled"), true);
  EXPECT_EQ(cam.at("rate"), 60.0);
  EXPECT_EQ(cam.at("latency"), 0.033);
  EXPECT_EQ(cam.at("position_sigma"), 0.002);
  EXPECT_EQ(cam.at("rotation_sigma"), 0.01);
  EXPECT_EQ(cam.at("occlusion_rate"), 0.5);
  EXPECT_EQ(cam.at("occlusion_gap"), nlohmann::json::array({0.1, 0.5}));
  EXPECT_EQ(cam.at("seed"), 1);
  EXPECT_EQ(cam.at("frames"), 0);
  EXPECT_EQ(json.at("parameters").at("sensing").at("camera").at("rate"), 60.0);
  for (const char* option : {"--occlusion", "--camera-noise"}) {
    inhand_sim::ExperimentOptions on;
    ASSERT_TRUE(parseExperimentArgs({option, option == std::string("--occlusion") ? "1" : "0,0"}, on).ok) << option;
    EXPECT_TRUE(on.sensing.camera.enabled) << option;
    EXPECT_EQ(on.sensing.camera.rate, 30.0) << option;
  }
  inhand_sim::ExperimentOptions last;
  EXPECT_TRUE(parseExperimentArgs({"--camera"}, last).ok);
  EXPECT_TRUE(last.sensing.camera.enabled);
  const auto refused = [](const std::vector<std::string>& args) {
    inhand_sim::ExperimentOptions o;
    const auto r = parseExperimentArgs(args, o);
    return !r.ok && r.error.find(args[0]) != std::string::npos;
  };
  for (const char* bad : {"0,0.05", "30", "30,-0.01", "30,2", "2000,0.05", "nan,0.05", "x", "-5,0.05"})
    EXPECT_TRUE(refused({"--camera", bad})) << bad;
  for (const char* bad : {"-0.001,0.02", "0.001", "0.2,0.02", "0.001,inf", "x"})
    EXPECT_TRUE(refused({"--camera-noise", bad})) << bad;
  for (const char* bad : {"-1", "101", "inf", "x"}) EXPECT_TRUE(refused({"--occlusion", bad})) << bad;
  EXPECT_TRUE(refused({"--occlusion"})) << "a missing value";
}

// Velocity feed-forward (ControllerOptions::velocity_feedforward) in the
// Simbody hand: campaign trial 129 (seed 1; a 167 g sphere, the paper's noise
// and the tactile array, 1.5 N grip). The paper's law (kPp 0.3) asks for at
// most kPp times the 1 rad/s clip, 0.3 rad/s, below the rotation's 0.375 rad/s
// peak, and lags 0.058 rad behind it (RMS 0.021 rad, past the campaign's
// bound 0.02); with the plan's motion fed forward it keeps within 0.011 rad
// (RMS 0.004 rad; docs/notes/reliability_history.md, "Velocity feed-forward").
TEST(VelocityFeedForward, TheSphereFollowsTheRotationWithoutTheLag) {
  double rms[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    inhand_sim::ExperimentOptions config;
    std::vector<std::string> args{"--object",   "sphere",
                                  "--radius",   "0.027044",
                                  "--mass",     "0.167258",
                                  "--friction", "0.438419,0.350735",
                                  "--offset",   "-0.00448262,-0.00318702,-0.00193807,0.0737406,0.0336154,0.055894",
                                  "--task",     "rotate",
                                  "--noise",    "0.005,0.3",
                                  "--tactile",  "--seed",
                                  "1000132",    "--grip",
                                  "1.5"};
    // The paper's law (kPp 0.3, the 1 rad/s clip), with the feed-forward
    // added or not: the experiments' defaults also lower kPp (docs/reliability.md).
    args.push_back("--paper-law");
    if (on) args.push_back("--feedforward");
    const auto parsed = inhand_sim::parseExperimentArgs(args, config);
    ASSERT_TRUE(parsed.ok) << parsed.error;
    EXPECT_EQ(config.controller.velocity_feedforward, bool(on));
    EXPECT_EQ(config.controller.kPp, 0.3);
    EXPECT_EQ(config.controller.motion.max_angular_speed, 1.0);
    const auto r = inhand_sim::runExperiment(config);
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_EQ(r.phases.size(), 2u);
    EXPECT_EQ(r.bad_outputs, 0);
    rms[on] = r.phases[1].rms_task;
  }
  RecordProperty("rms_without_mrad", std::to_string(1e3 * rms[0]));
  RecordProperty("rms_with_mrad", std::to_string(1e3 * rms[1]));
  EXPECT_GT(rms[0], 0.015) << "the paper's law lags the rotation";
  EXPECT_LT(rms[1], 0.01);
  EXPECT_LT(rms[1], 0.5 * rms[0]);
}

// --release-grip (grip adaptation's relaxation from a start scale) in the
// Simbody hand: campaign trial 4 (seed 1; a 168 g ellipsoid at μs 0.45,
// waypoints, the paper's noise). At the paper's 1 N it slides out; squeezed
// at 2 N and relaxed from 1 s after the release at 0.25 per second, it is
// held through its 2 s of waypoints (the grip still about 1.6 N at the end;
// docs/notes/reliability_history.md, "The release grip").
TEST(ReleaseGrip, HoldsTheSlipperyEllipsoidThatTheDefaultGripDrops) {
  const std::vector<std::string> trial{"--object",
                                       "ellipsoid",
                                       "--semi-axes",
                                       "0.0188365,0.0201847,0.0320986",
                                       "--mass",
                                       "0.167977",
                                       "--friction",
                                       "0.452591,0.362073",
                                       "--offset",
                                       "-0.0028252,8.69165e-06,0.0039794,0.0188855,-0.00749732,-0.0861439",
                                       "--task",
                                       "waypoints",
                                       "--waypoints",
                                       "-0.00275242,0.000621327,-0.00103395,-0.0458213,0.0171461,-0.0561945,1;"
                                       "-3.30127e-05,0.00147849,0.0009752,-0.0898124,-0.0984677,-0.0569985,1",
                                       "--noise",
                                       "0.005,0.3",
                                       "--seed",
                                       "1000007"};
  inhand_sim::ExperimentResult r[2];
  for (int on = 0; on < 2; ++on) {
    inhand_sim::ExperimentOptions config;
    std::vector<std::string> args = trial;
    if (on) args.insert(args.end(), {"--release-grip", "2,1,0.25"});
    const auto parsed = inhand_sim::parseExperimentArgs(args, config);
    ASSERT_TRUE(parsed.ok) << parsed.error;
    r[on] = inhand_sim::runExperiment(config);
    EXPECT_EQ(r[on].bad_outputs, 0);
  }
  EXPECT_TRUE(r[0].dropped) << "1 N: " << r[0].message;
  ASSERT_TRUE(r[1].ok) << r[1].message;
  EXPECT_FALSE(r[1].dropped);
  ASSERT_EQ(r[1].phases.size(), 2u);
  EXPECT_LT(r[1].phases[1].max_position, 1e-3);
  EXPECT_LT(r[1].phases[1].rms_angle, 0.02);
}

// Campaign trial 144 (seed 1): its drawn offset put the frozen box 6.7 mm
// into the palm's face; released there, the face kicked it away at 0.9 m/s
// and the fingers lost it within 31 ms. placeForGrasp() now freezes it 1 mm
// in front of the face: released, it moves at 2.6 cm/s at most in the first
// 20 ms (the campaign's median release is 3 cm/s) and is held.
TEST(PalmClearance, TheBoxDrawnIntoThePalmIsReleasedWithoutAKick) {
  inhand_sim::ExperimentOptions config;
  const std::vector<std::string> args{
      "--object",   "box",
      "--box",      "0.0499518,0.0329825,0.173783",
      "--mass",     "0.187615",
      "--friction", "1.08727,0.869815",
      "--offset",   "0.00214474,0.00499953,-0.000418615,0.0273342,-0.0617713,-0.0910996",
      "--task",     "hold",
      "--duration", "0.3",
      "--noise",    "0.005,0.3",
      "--seed",     "1000147"};
  const auto parsed = inhand_sim::parseExperimentArgs(args, config);
  ASSERT_TRUE(parsed.ok) << parsed.error;
  const inhand_sim::ExperimentResult r = inhand_sim::runExperiment(config);
  EXPECT_NEAR(r.palm_shift, 0.0067 + inhand_sim::kPalmGap, 0.0005) << "moved out of the palm by its overlap";
  EXPECT_GT(r.release_speed, 0.0);
  EXPECT_LT(r.release_speed, 0.05) << "no kick at the release";
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(r.dropped);
  EXPECT_EQ(r.bad_outputs, 0);
}

// The coupled hand (one actuator per J1 + J2, rigid split J1 = J2; issue 9):
// the same targets as the uncoupled hand where that one meets them — sphere
// translation, sphere and ellipsoid rotation, exact sensing. docs/results.md
// has both side by side (the coupled cylinder is worse, see there).
struct CoupledCase {
  inhand_sim::ObjectShape shape;
  inhand_sim::Task task;
};

class CoupledHandTargets : public ::testing::TestWithParam<CoupledCase> {};

std::string coupledCaseName(const ::testing::TestParamInfo<CoupledCase>& info) {
  return std::string(inhand_sim::toString(info.param.shape)) + "_" + inhand_sim::toString(info.param.task);
}

TEST_P(CoupledHandTargets, MeetsTheUncoupledTargets) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = GetParam().shape;
  config.task.kind = GetParam().task;
  config.hand.coupled = true;
  const auto r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_TRUE(r.plan.coupled);
  for (int f : r.plan.fingers)  // the planned posture is in the split ratio
    if (f != inhand::kShadowTH) {
      const int o = model.fingerOffset(f);
      EXPECT_NEAR(r.plan.q_contact[o + 2], r.plan.q_contact[o + 3], 1e-9) << f;
    }
  ASSERT_EQ(r.phases.size(), 2u);
  const auto& t = r.phases[1];
  if (GetParam().task == inhand_sim::Task::kTranslate) {
    ASSERT_EQ(t.name, "translate");
    EXPECT_LE(t.rms_task, 0.5e-3);
    EXPECT_LE(t.max_off_axis, 1e-3);
    EXPECT_LE(t.max_angle, 0.01);
  } else {
    ASSERT_EQ(t.name, "rotate");
    EXPECT_LE(t.rms_task, 0.01);
    EXPECT_LE(t.max_angle, 0.01);
    EXPECT_LE(t.max_position, 1e-3);
  }
  EXPECT_GE(r.worst_status, 0) << "no failure status after the grasp";
}

INSTANTIATE_TEST_SUITE_P(Objects, CoupledHandTargets,
                         ::testing::Values(CoupledCase{inhand_sim::ObjectShape::kSphere, inhand_sim::Task::kTranslate},
                                           CoupledCase{inhand_sim::ObjectShape::kSphere, inhand_sim::Task::kRotate},
                                           CoupledCase{inhand_sim::ObjectShape::kEllipsoid, inhand_sim::Task::kRotate}),
                         coupledCaseName);

// Injected faults (issue 8): the controller names what it can detect — stale
// data (kStaleInput in every cycle older than max_sensor_age, within one cycle
// of rounding) and contact dropouts (kFlagContactLost) — and the command stays
// finite and inside the limits; the box survives them and a 30 g added weight.
TEST(InjectedFaults, StaleDataAndDropoutsAreNamedAndTheBoxIsKept) {
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = inhand_sim::ObjectShape::kBox;
  config.task.kind = inhand_sim::Task::kTranslate;
  config.faults.stale_start = 0.5;
  config.faults.stale_cycles = 30;
  config.faults.mass_change_time = 1.0;
  config.faults.added_mass = 0.03;
  config.sensing.noise.dropout_probability = 0.002;
  config.sensing.noise.dropout_cycles = 5;
  const auto r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.stale_cycles_injected, 30);
  EXPECT_LE(std::abs(r.stale_cycles_reported - 20), 1) << r.stale_cycles_reported;
  EXPECT_NE(r.flags_seen & inhand::kFlagStaleInput, 0u);
  EXPECT_NE(r.flags_seen & inhand::kFlagContactLost, 0u);
  EXPECT_EQ(r.bad_outputs, 0);
  ASSERT_EQ(r.phases.size(), 2u);
  EXPECT_LE(r.phases[1].rms_task, 1e-3);
}

// An object that is not where the grasp was planned (campaign 1's trial 55:
// a 72 g ellipsoid 5.8 mm / 0.11 rad off): the fingers land elsewhere on it and
// the thumb no longer opposes them (imbalance 1.41 against 0.44 planned), and
// friction cannot carry that on top of the weight: with the paper's squeeze
// (every finger 1 N, the thumb their balance) and its PI force loop (kIf 0.2)
// it drops while being held. Squeezed to shares that balance the contacts'
// moment as well (GraspOptions::balance_moment, the default) it is held, with
// kIf 0.2 too. The grasp carried to the object's pose (grasp_on_pose kCarry)
// touches it where the plan did, and it is held; so is the grasp re-planned there.
TEST(OffsetGrasp, AGraspForTheObjectsPoseRestoresTheThumbsOpposition) {
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = inhand_sim::ObjectShape::kEllipsoid;
  config.sim.object.semi_axes = Eigen::Vector3d(0.0168231, 0.0282952, 0.0301493);
  config.sim.object.mass = 0.0717467;
  config.sim.contact.static_friction = 0.972251;
  config.sim.contact.dynamic_friction = 0.7778;
  config.grasp.object_offset.translation = Eigen::Vector3d(-0.00370271, 0.00124103, -0.00437923);
  config.grasp.object_offset.rotation = inhand::expSO3<double>(Eigen::Vector3d(-0.0387399, -0.0895466, 0.0519132));
  config.task.kind = inhand_sim::Task::kHold;
  config.task.hold_time = 0.5;
  config.controller.kIf = 0.2;
  config.grasp.options.balance_moment = false;
  const auto offset = inhand_sim::runExperiment(config);
  EXPECT_FALSE(offset.pose_plan.ok);
  EXPECT_GT(offset.grasp.imbalance, offset.plan.imbalance + 0.5);
  EXPECT_TRUE(offset.dropped);
  config.grasp.options.balance_moment = true;
  const auto balanced = inhand_sim::runExperiment(config);
  EXPECT_FALSE(balanced.dropped);
  EXPECT_LT(balanced.phases.back().max_position, 2e-3);
  config.controller.kIf = inhand_sim::ExperimentOptions().controller.kIf;

  config.grasp.on_pose = inhand_sim::GraspOnPose::kCarry;
  const auto moved = inhand_sim::runExperiment(config);
  ASSERT_TRUE(moved.pose_plan.ok) << moved.pose_plan.message;
  EXPECT_EQ(moved.pose_plan.carried, 1.0);
  EXPECT_NEAR(moved.grasp.imbalance, moved.plan.imbalance, 0.05);
  ASSERT_TRUE(moved.ok) << moved.message;
  EXPECT_FALSE(moved.dropped);
  ASSERT_EQ(moved.phases.size(), 2u);
  EXPECT_LT(moved.phases[0].max_position, 1e-3);
  EXPECT_LT(moved.phases[1].max_angle, 0.01);

  // Re-planned for the object where it is: a grasp with more joint margin,
  // the imbalance still halved, and held.
  config.grasp.on_pose = inhand_sim::GraspOnPose::kReplan;
  const auto replanned = inhand_sim::runExperiment(config);
  ASSERT_TRUE(replanned.pose_plan.ok) << replanned.pose_plan.message;
  EXPECT_LT(replanned.grasp.imbalance, 0.5 * offset.grasp.imbalance);
  ASSERT_TRUE(replanned.ok) << replanned.message;
  EXPECT_FALSE(replanned.dropped);
}

// With the camera (30 Hz, 50 ms late, 1 mm / 0.02 rad of noise) and the
// paper's contact noise, the controller fuses each delayed frame into its
// object estimate (issue 32's targets, docs/results.md "With a camera"):
// translate y RMS <= 1 mm, rotate RMS <= 0.02 rad, the estimate within 1 mm
// and 0.01 rad RMS of the truth (the frames are ~1.7 mm / 0.035 rad off).
// 30 frames a second after the grasp.
class CameraTargets : public ::testing::TestWithParam<inhand_sim::ObjectShape> {};

TEST_P(CameraTargets, TrackAndEstimateWithTheDelayedNoisyFrames) {
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = GetParam();
  config.sensing.camera = inhand_sim::CameraOptions::defaults();
  const auto paper = inhand_sim::NoiseOptions::paper();
  config.sensing.noise.position_sigma = paper.position_sigma;
  config.sensing.noise.force_sigma = paper.force_sigma;
  const auto r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.phases.size(), 3u);
  EXPECT_EQ(r.phases[1].name, "translate");
  EXPECT_LE(r.phases[1].rms_task, 1e-3);
  EXPECT_EQ(r.phases[2].name, "rotate");
  EXPECT_LE(r.phases[2].rms_task, 0.02);
  EXPECT_GT(r.camera_position_rms, 0.0);
  EXPECT_LE(r.camera_position_rms, 1e-3);
  EXPECT_LE(r.camera_angle_rms, 0.01);
  const double after_grasp = r.phases.back().end - r.phases.front().start;
  EXPECT_NEAR(double(r.camera_frames), 30 * after_grasp, 3);
  EXPECT_EQ(r.camera_occluded_cycles, 0);
}

INSTANTIATE_TEST_SUITE_P(Objects, CameraTargets,
                         ::testing::Values(inhand_sim::ObjectShape::kSphere, inhand_sim::ObjectShape::kCylinder,
                                           inhand_sim::ObjectShape::kBox, inhand_sim::ObjectShape::kEllipsoid),
                         rotateCaseName);

// Tactile-only: no pose after the hand-over; the estimator carries the exact
// first pose by the fingertips' motion. It cannot see the object slide over
// the fingertips, and the rig's friction lets it creep below its transition
// velocity (1 mm/s; docs/simulation.md): the object sags under its weight at
// ~0.2 mm/s, which is the position drift.
struct TactileOnlyCase {
  inhand_sim::ObjectShape shape;
  inhand_sim::ThumbMidline thumb;  // the grasp's thumb (kAuto: on the fingers' midline, tactile-only)
  double max_position, max_angle;
  double min_angle;  // > 0: the drift is at least this [rad]
};

class TactileOnly : public ::testing::TestWithParam<TactileOnlyCase> {};

std::string tactileOnlyCaseName(const ::testing::TestParamInfo<TactileOnlyCase>& info) {
  return std::string(inhand_sim::toString(info.param.shape)) +
         (info.param.thumb == inhand_sim::ThumbMidline::kOff ? "_thumb_shifted" : "");
}

// Issue 32's tactile-only targets (2 mm, 0.03 rad) on the four objects. The
// cylinder with the thumb where the planner's search puts it otherwise (10 mm
// along the fingers from their midline) tilts 0.075 rad: the weight's moment
// about the balanced forces' friction centre, carried by the contacts'
// friction in torsion, creeps at the rig's regularised friction unseen.
TEST_P(TactileOnly, TheEstimateDriftsByTheCreepAlone) {
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = GetParam().shape;
  config.grasp.thumb_midline = GetParam().thumb;
  config.sensing.tactile_only = true;
  const auto r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.phases.size(), 3u);
  EXPECT_EQ(r.camera_frames, 0);
  EXPECT_EQ(r.plan.thumb_shift == 0, GetParam().thumb != inhand_sim::ThumbMidline::kOff);
  EXPECT_GT(r.estimate_max_position, 0.0);
  EXPECT_LE(r.estimate_max_position, GetParam().max_position);
  EXPECT_LE(r.estimate_max_angle, GetParam().max_angle);
  if (GetParam().min_angle > 0) {
    EXPECT_GE(r.estimate_max_angle, GetParam().min_angle);
  }
  // The controller tracks its estimate: the object's true error is the drift.
  EXPECT_LE(r.phases[1].max_position, GetParam().max_position + 0.5e-3);
}

using inhand_sim::ThumbMidline;

// --thumb-midline auto is on with --tactile-only only: the camera and the
// exact pose keep the planner's search.
TEST(ThumbMidline, AutoIsOnWithTactileOnlyAlone) {
  inhand_sim::ExperimentOptions config;
  EXPECT_EQ(config.grasp.thumb_midline, ThumbMidline::kAuto);
  EXPECT_FALSE(inhand_sim::thumbOnMidline(config));
  config.sensing.camera.enabled = true;
  EXPECT_FALSE(inhand_sim::thumbOnMidline(config));
  config.sensing.camera.enabled = false;
  config.sensing.tactile_only = true;
  EXPECT_TRUE(inhand_sim::thumbOnMidline(config));
  config.grasp.thumb_midline = ThumbMidline::kOff;
  EXPECT_FALSE(inhand_sim::thumbOnMidline(config));
  config.sensing.tactile_only = false;
  config.grasp.thumb_midline = ThumbMidline::kOn;
  EXPECT_TRUE(inhand_sim::thumbOnMidline(config));
}

INSTANTIATE_TEST_SUITE_P(
    Objects, TactileOnly,
    ::testing::Values(TactileOnlyCase{inhand_sim::ObjectShape::kSphere, ThumbMidline::kAuto, 2e-3, 0.03, 0},
                      TactileOnlyCase{inhand_sim::ObjectShape::kBox, ThumbMidline::kAuto, 2e-3, 0.03, 0},
                      TactileOnlyCase{inhand_sim::ObjectShape::kCylinder, ThumbMidline::kAuto, 2e-3, 0.03, 0},
                      TactileOnlyCase{inhand_sim::ObjectShape::kEllipsoid, ThumbMidline::kAuto, 2e-3, 0.03, 0},
                      TactileOnlyCase{inhand_sim::ObjectShape::kCylinder, ThumbMidline::kOff, 2e-3, 0.085, 0.05}),
    tactileOnlyCaseName);

// One of the campaign's trials as paper_experiment's ARGS, with @p extra
// after them, on MuJoCo (the Simbody rig's numbers are in the comments): the
// task's angle RMS over its one phase after the stabilisation, and the
// placement's palm shift.
struct TrialRun {
  double angle_rms = -1, palm_shift = -1;
};
TrialRun runTrial(std::vector<std::string> args, const std::vector<std::string>& extra) {
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"--engine", "mujoco"});
  inhand_sim::ExperimentOptions config;
  const inhand_sim::ParsedArgs parsed = inhand_sim::parseExperimentArgs(args, config);
  EXPECT_TRUE(parsed.ok) << parsed.error;
  const auto r = inhand_sim::runExperiment(config);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.phases.size(), 2u);  // stabilise, waypoints
  TrialRun out;
  if (r.ok && r.phases.size() == 2) out.angle_rms = r.phases[1].rms_angle;
  out.palm_shift = r.palm_shift;
  return out;
}

// --palm-room task: a 76 g box, 207 mm long, on the wider campaign's draws
// (seed 101, trial 31, here without noise and with the demo's 1 N grip; the
// Simbody rig gives 0.051 and 0.0043 rad). Placed 1 mm from the palm's face
// where the fingers close (start), the waypoints' turns press an end of it
// against the palm, whose friction holds it: the turn about z_r is not
// followed (0.054 rad RMS). Moved back so that every pose of the task keeps
// that gap, it follows them (0.0067 rad).
TEST(PalmRoom, TheTasksTurnsFollowedOnlyClearOfThePalm) {
  // clang-format off
  const std::vector<std::string> trial = {
      "--object", "box", "--box", "0.0702855,0.0345746,0.207111", "--mass", "0.0758959",
      "--friction", "0.918399,0.73472",
      "--offset", "-0.000239884,0.000639989,-0.00228865,0.0392347,-0.00362393,0.078108",
      "--task", "waypoints", "--waypoints",
      "-0.00103901,0.00130675,0.00279036,-0.017666,0.0838861,-0.0823844,1;"
      "-0.000625982,0.00139239,-0.0024069,-0.015793,0.0958848,-0.0113987,1"};
  // clang-format on
  const TrialRun start = runTrial(trial, {"--palm-room", "start"});
  const TrialRun task = runTrial(trial, {"--palm-room", "task"});
  EXPECT_LT(start.palm_shift, 1e-3) << "the offset alone keeps it clear";
  EXPECT_GT(task.palm_shift, 5e-3) << "the task's turns reach past the palm's face";
  EXPECT_GT(start.angle_rms, 0.03) << "held by the palm";
  EXPECT_GE(task.angle_rms, 0.0);
  EXPECT_LT(task.angle_rms, 0.01) << "within the demo's tolerance";
}

// --derivative-time: a 481 g box on the wider campaign's draws (seed 101,
// trial 248, with its noise and 5 N grip; the Simbody rig gives 0.016 and
// 0.0004 rad) swings on the harness's 2 N m/rad servos through the
// waypoints (0.026 rad RMS against the demo's 0.01). With the correction
// taken on the error plus 80 ms of its rate the servo targets carry 8 times
// the error beside its integral, a stiffness against it that holds the
// turns to 0.0006 rad.
TEST(DerivativeTime, AHeavyBoxFollowsTheWaypointsWithoutSwinging) {
  // clang-format off
  const std::vector<std::string> trial = {
      "--object", "box", "--box", "0.0568257,0.0422164,0.216173", "--mass", "0.481289",
      "--friction", "1.08009,0.864068",
      "--offset", "-0.00326537,-0.00458272,-0.0039292,-0.0497546,0.0902913,0.0351259",
      "--task", "waypoints", "--waypoints",
      "-0.00212885,0.0013177,0.00127293,-0.0445992,0.0435851,0.0683551,1;"
      "0.00212532,0.00234622,0.000361554,0.0805217,-0.0258115,0.0561964,1",
      "--noise", "0.005,0.3", "--seed", "101000551", "--max-finger-force", "5", "--release-grip", "5,60,0.01",
      "--thumb-midline", "on", "--palm-room", "task"};
  // clang-format on
  const TrialRun without = runTrial(trial, {"--derivative-time", "0"});
  const TrialRun with = runTrial(trial, {"--derivative-time", "0.08"});
  EXPECT_GT(without.angle_rms, 0.015) << "swinging on the servos";
  EXPECT_GE(with.angle_rms, 0.0);
  EXPECT_LT(with.angle_rms, 0.003) << "held by the derivative term";
}

// The release after the grasp's squeeze on the frozen object: the fingertips
// slide over it at ~0.1 mm/s, and below the transition velocity that slide
// builds a friction the lock carries and the release lets go at once. At
// 0.2 mm/s it kicks the cylinder 1.57 mm off its pose during the
// stabilisation; with 10 mm/s while frozen (less friction stored) 0.15 mm.
TEST(Release, AFasterFrozenTransitionVelocityKeepsItGentle) {
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = inhand_sim::ObjectShape::kCylinder;
  config.task.kind = inhand_sim::Task::kHold;
  config.task.hold_time = 0.1;  // the stabilisation (1 s) is what is measured
  config.sim.contact.transition_velocity = 2e-4;
  const auto kicked = inhand_sim::runExperiment(config);
  config.sim.contact.frozen_transition_velocity = 1e-2;
  const auto gentle = inhand_sim::runExperiment(config);
  ASSERT_TRUE(kicked.ok) << kicked.message;
  ASSERT_TRUE(gentle.ok) << gentle.message;
  ASSERT_EQ(kicked.phases.front().name, "stabilise");
  ASSERT_EQ(gentle.phases.front().name, "stabilise");
  EXPECT_GT(kicked.phases.front().max_position, 1e-3);
  EXPECT_LT(gentle.phases.front().max_position, 0.3e-3);
}

}  // namespace
