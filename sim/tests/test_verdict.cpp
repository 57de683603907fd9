// The verdict of a run: each check on a synthetic result, the tolerances by
// sensing, and the campaign's scale.
#include <gtest/gtest.h>

#include "inhand_sim/verdict.hpp"

namespace {

using inhand_sim::ExperimentOptions;
using inhand_sim::ExperimentResult;
using inhand_sim::PhaseMetrics;

/// A run of @p config that was grasped, held and controlled every cycle, with
/// one task phase per task (errors zero).
ExperimentResult goodRun(const ExperimentOptions& config) {
  ExperimentResult r;
  r.ok = true;
  r.plan.ok = true;
  r.grasp.contact_time = 0.2;
  r.judged_cycles = r.controlled_cycles = 3000;
  PhaseMetrics stabilise;
  stabilise.name = "stabilise";
  r.phases.push_back(stabilise);
  for (const char* name : {"translate", "rotate", "hold", "waypoints"}) {
    const std::string task = inhand_sim::toString(config.task.kind);
    if (task == name ||
        (task == "translate+rotate" && std::string(name) != "hold" && std::string(name) != "waypoints")) {
      PhaseMetrics p;
      p.name = name;
      r.phases.push_back(p);
    }
  }
  return r;
}

std::string failed(const inhand_sim::Verdict& v) { return v.firstFailure() ? v.firstFailure()->name : ""; }

TEST(Verdict, AGoodRunPassesEveryCheck) {
  const ExperimentOptions config;  // translate+rotate
  const auto v = inhand_sim::judgeRun(config, goodRun(config));
  EXPECT_TRUE(v.pass) << v.summary();
  EXPECT_EQ(v.summary(), "pass");
  ASSERT_EQ(v.checks.size(), 6u);  // grasped, not dropped, safe commands, controller active, tracking x2
  EXPECT_EQ(v.checks[4].name, "tracking");
}

TEST(Verdict, EachFailureIsNamed) {
  const ExperimentOptions config;
  auto r = goodRun(config);
  r.grasp.contact_time = 0;
  r.message = "grasp failed: finger FF did not reach the object";
  EXPECT_EQ(failed(inhand_sim::judgeRun(config, r)), "grasped");
  r = goodRun(config);
  r.dropped = true;
  r.ok = false;
  EXPECT_EQ(failed(inhand_sim::judgeRun(config, r)), "not dropped");
  r = goodRun(config);
  r.bad_outputs = 1;
  EXPECT_EQ(failed(inhand_sim::judgeRun(config, r)), "safe commands");
  r = goodRun(config);
  r.controlled_cycles = 2600;  // 86.7 % < 90 %
  EXPECT_EQ(failed(inhand_sim::judgeRun(config, r)), "controller active");
  r.controlled_cycles = 2700;  // 90 %
  EXPECT_TRUE(inhand_sim::judgeRun(config, r).pass);
  r = goodRun(config);
  r.phases[2].rms_task = 0.011;  // rotate
  const auto v = inhand_sim::judgeRun(config, r);
  EXPECT_EQ(failed(v), "tracking");
  EXPECT_NE(v.summary().find("rotate: angle RMS 0.011 rad (limit 0.01 rad)"), std::string::npos) << v.summary();
  r = goodRun(config);
  r.phases.pop_back();  // the rotation did not run
  EXPECT_EQ(failed(inhand_sim::judgeRun(config, r)), "tracking");
  r = goodRun(config);
  r.simulator_error = "watchdog: ...";
  r.ok = false;
  const auto s = inhand_sim::judgeRun(config, r);
  EXPECT_EQ(failed(s), "grasped");
  EXPECT_FALSE(s.pass);
}

TEST(Verdict, TheTranslationToleranceFollowsTheSensingAndTheScale) {
  ExperimentOptions config;
  config.task.kind = inhand_sim::Task::kTranslate;
  auto r = goodRun(config);
  ASSERT_EQ(r.phases.size(), 2u);
  r.phases[1].rms_task = 0.7e-3;
  EXPECT_FALSE(inhand_sim::judgeRun(config, r).pass) << "exact sensing: 0.5 mm";
  inhand_sim::VerdictOptions campaign;
  campaign.scale = 2;
  EXPECT_TRUE(inhand_sim::judgeRun(config, r, campaign).pass) << "the campaign: 1 mm";
  config.sensing.noise.tactile_array = true;
  EXPECT_TRUE(inhand_sim::judgeRun(config, r).pass) << "tactile: 1 mm";
  EXPECT_DOUBLE_EQ(inhand_sim::positionTolerance(config), 1e-3);
  config.sensing.noise = inhand_sim::NoiseOptions::paper();
  r.phases[1].rms_task = 1.4e-3;
  EXPECT_TRUE(inhand_sim::judgeRun(config, r).pass) << "contact noise: 1.5 mm";
  EXPECT_DOUBLE_EQ(inhand_sim::positionTolerance(config), 1.5e-3);
  r.phases[1].rms_task = 1.6e-3;
  EXPECT_FALSE(inhand_sim::judgeRun(config, r).pass);
  // The camera: 1 mm (and 0.02 rad on rotations); contact noise still widens it.
  config.sensing.noise = inhand_sim::NoiseOptions();
  config.sensing.camera = inhand_sim::CameraOptions::defaults();
  EXPECT_DOUBLE_EQ(inhand_sim::positionTolerance(config), 1e-3);
  EXPECT_DOUBLE_EQ(inhand_sim::rotationTolerance(config), 0.02);
  config.sensing.noise = inhand_sim::NoiseOptions::paper();
  EXPECT_DOUBLE_EQ(inhand_sim::positionTolerance(config), 1.5e-3);
}

TEST(Verdict, HoldAndWaypointsJudgePositionAndAngle) {
  ExperimentOptions config;
  config.task.kind = inhand_sim::Task::kHold;
  auto r = goodRun(config);
  ASSERT_EQ(r.phases.back().name, "hold");
  r.phases.back().rms_angle = 0.02;
  EXPECT_FALSE(inhand_sim::judgeRun(config, r).pass);
  r.phases.back().rms_angle = 0.005;
  r.phases.back().rms_position = 2e-3;
  EXPECT_FALSE(inhand_sim::judgeRun(config, r).pass);
  config.task.kind = inhand_sim::Task::kWaypoints;
  r = goodRun(config);
  ASSERT_EQ(r.phases.back().name, "waypoints");
  r.phases.back().rms_position = 0.4e-3;
  r.phases.back().rms_angle = 0.009;
  EXPECT_TRUE(inhand_sim::judgeRun(config, r).pass);
  r.phases.back().rms_angle = 0.011;
  EXPECT_FALSE(inhand_sim::judgeRun(config, r).pass);
}

}  // namespace
