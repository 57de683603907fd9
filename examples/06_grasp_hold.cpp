// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// 06_grasp_hold: the Simbody harness on its own (no inhand controller yet).
//
// Teaches: how to plan a thumb-opposing-three-fingers grasp for an object,
// run the paper's phase 0 on the frozen object (close until contact, squeeze
// to 1 N per finger), release it and hold it with constant joint targets,
// logging every 1 ms control cycle to CSV.
//
//   06_grasp_hold --object box --hold 2 --csv grasp.csv
//   06_grasp_hold --help
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "inhand_sim/grasp.hpp"
#include "inhand_sim/simulation.hpp"

namespace {

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: 06_grasp_hold [options]\n"
               "  --object NAME       sphere | cylinder | box | ellipsoid (default cylinder)\n"
               "  --radius R          sphere/cylinder radius [m] (default 0.025 / 0.014)\n"
               "  --height H          cylinder height [m] (default 0.09)\n"
               "  --box X,Y,Z         box edges [m] (default 0.06,0.04,0.21)\n"
               "  --semi-axes A,B,C   ellipsoid semi-axes [m] (default 0.020,0.025,0.035)\n"
               "  --mass M            object mass [kg] (default 0.05)\n"
               "  --friction MS,MD    static and dynamic friction (default 1.0,0.8)\n"
               "  --grip F            desired normal force per finger [N] (default 1)\n"
               "  --hold T            hold time after release [s] (default 2)\n"
               "  --no-gravity        switch gravity off (default: 9.81 m/s^2 along the reference frame's -z)\n"
               "  --uniform-squeeze   every finger --grip and the thumb their balance (the paper; default: shares\n"
               "                      that also balance the contacts' moment)\n"
               "  --csv PATH          per-cycle CSV log (default: none)\n"
               "  --help              this text\n");
}

bool parseNumber(const char* text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(*value);
}

bool parseTriple(const char* text, Eigen::Vector3d* v) {
  double a, b, c;
  char tail;
  if (std::sscanf(text, "%lf,%lf,%lf%c", &a, &b, &c, &tail) != 3) return false;
  *v = Eigen::Vector3d(a, b, c);
  return v->allFinite();
}

}  // namespace

int main(int argc, char** argv) {
  inhand_sim::SimOptions config;
  inhand_sim::GraspOptions grasp_options;
  double hold = 2.0;
  std::string csv;
  const auto fail = [](const std::string& message) {
    std::fprintf(stderr, "06_grasp_hold: %s (see --help)\n", message.c_str());
    return 2;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    const char* value = has_value ? argv[i + 1] : "";
    double x = 0;
    if (arg == "--help" || arg == "-h") {
      usage(stdout);
      return 0;
    } else if (arg == "--no-gravity") {
      config.gravity = false;
      continue;
    } else if (arg == "--uniform-squeeze") {
      grasp_options.balance_moment = false;
      continue;
    } else if (!has_value) {
      return fail("unknown option or missing value: " + arg);
    } else if (arg == "--object") {
      const std::string s = value;
      if (s == "sphere")
        config.object.shape = inhand_sim::ObjectShape::kSphere;
      else if (s == "cylinder")
        config.object.shape = inhand_sim::ObjectShape::kCylinder;
      else if (s == "box")
        config.object.shape = inhand_sim::ObjectShape::kBox;
      else if (s == "ellipsoid")
        config.object.shape = inhand_sim::ObjectShape::kEllipsoid;
      else
        return fail("unknown object '" + s + "'");
    } else if (arg == "--radius" || arg == "--height" || arg == "--mass" || arg == "--grip" || arg == "--hold") {
      if (!parseNumber(value, &x) || !(x > 0)) return fail(arg + " needs a positive number, got '" + value + "'");
      if (arg == "--radius") config.object.radius = x;
      if (arg == "--height") config.object.height = x;
      if (arg == "--mass") config.object.mass = x;
      if (arg == "--grip") grasp_options.grip_force = x;
      if (arg == "--hold") hold = x;
    } else if (arg == "--box" || arg == "--semi-axes") {
      Eigen::Vector3d v;
      if (!parseTriple(value, &v) || !(v.minCoeff() > 0)) return fail(arg + " needs three positive numbers X,Y,Z");
      (arg == "--box" ? config.object.box_size : config.object.semi_axes) = v;
    } else if (arg == "--friction") {
      double ms, md;
      char tail;
      if (std::sscanf(value, "%lf,%lf%c", &ms, &md, &tail) != 2 || !(ms > 0) || !(md > 0) || md > ms)
        return fail("--friction needs MS,MD with 0 < MD <= MS");
      config.contact.static_friction = ms;
      config.contact.dynamic_friction = md;
    } else if (arg == "--csv") {
      csv = value;
    } else {
      return fail("unknown option " + arg);
    }
    ++i;
  }

  // The Shadow hand as the harness simulates it: its model and what the grasp needs to know of it.
  const inhand_sim::SimHand hand = inhand_sim::shadowSimHand();
  const auto& model = hand.model;
  const auto plan = inhand_sim::planGrasp(hand, config.object);
  if (!plan.ok) {
    std::fprintf(stderr, "06_grasp_hold: cannot grasp this object: %s\n", plan.message.c_str());
    return 1;
  }
  inhand_sim::placeForGrasp(config, plan);
  inhand_sim::HandSimulation sim(model, config);
  inhand_sim::SensorModel sensors(model, inhand_sim::NoiseOptions{});
  inhand_sim::ControlLoop loop(sim, sensors);
  std::unique_ptr<inhand_sim::CsvLog> log;
  if (!csv.empty()) {
    log = std::make_unique<inhand_sim::CsvLog>(csv, model.numFingers(), model.nq());
    if (!log->ok()) return fail("cannot write " + csv);
  }

  std::printf(
      "object %s, mass %.3f kg, at (%.1f, %.1f, %.1f) mm in the palm frame; grasp axis y_r = (%.2f, %.2f, %.2f)\n",
      inhand_sim::toString(config.object.shape), config.object.mass, 1e3 * plan.object_pose.translation.x(),
      1e3 * plan.object_pose.translation.y(), 1e3 * plan.object_pose.translation.z(), plan.reference(0, 1),
      plan.reference(1, 1), plan.reference(2, 1));
  std::printf("plan: joint margin %.3f rad, link clearance %.1f mm, dexterity %.4f m/rad\n", plan.joint_margin,
              1e3 * plan.clearance, plan.dexterity);
  const auto grasp = inhand_sim::runGrasp(sim, loop, hand, plan, grasp_options, log.get());
  std::printf("phase 0 (frozen): all fingers touching at %.3f s, squeeze %s\n", grasp.contact_time,
              grasp.ok ? "reached the grip force" : grasp.message.c_str());
  if (grasp.contact_time == 0) return 1;

  sim.unfreezeObject();
  const auto release = sim.objectPose();
  double worst = 0, worst_rotation = 0;
  loop.runUntil(
      sim.time() + hold,
      [&](inhand_sim::Cycle& c) {
        c.q_target = grasp.q_target;
        worst = std::max(worst, (c.object_pose.translation - release.translation).norm());
        worst_rotation = std::max(worst_rotation,
                                  inhand::logSO3<double>(c.object_pose.rotation * release.rotation.transpose()).norm());
      },
      1, log.get());

  const auto contacts = sim.contacts();
  std::printf("\n%-6s %-8s %-10s %-10s %-12s\n", "finger", "contact", "force [N]", "target [N]", "tangential [N]");
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto& c = contacts[std::size_t(f)];
    std::printf("%-6s %-8s %-10.3f %-10.3f %-12.3f\n", model.fingers[std::size_t(f)].name.c_str(),
                c.in_contact ? "yes" : "no", c.normal_force, grasp.force_target[std::size_t(f)],
                c.tangential_force.norm());
  }
  const auto now = sim.objectPose();
  const bool held = worst < 2e-3;
  std::printf("\nhold %.1f s after release: drift max %.2f mm (final %.2f mm), rotation max %.4f rad -> %s\n", hold,
              1e3 * worst, 1e3 * (now.translation - release.translation).norm(), worst_rotation,
              held ? "held (< 2 mm)" : "NOT held");
  std::printf("real-time factor %.2f (simulated s per wall s, control cycle %.0f ms)\n",
              loop.simulatedSeconds() / loop.wallSeconds(), 1e3 * loop.period());
  if (log) std::printf("CSV: %s (%ld rows)\n", csv.c_str(), log->rows());
  return held ? 0 : 1;
}
