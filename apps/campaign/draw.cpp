// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The campaign's draw: each trial's object, task, sensing and fault from its
// own seed, written as the paper_experiment command line that runs it.
#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>

#include "campaign.hpp"
#include "inhand_sim/hands.hpp"

namespace inhand_campaign {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

bool subsetOf(const std::vector<std::string>& items, const std::vector<std::string>& allowed) {
  if (items.empty()) return false;
  for (const auto& i : items)
    if (std::find(allowed.begin(), allowed.end(), i) == allowed.end()) return false;
  return true;
}

std::string fmt(double v, const char* f) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string quoted(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) {
    const bool plain = a.find_first_of(" ;'\"$") == std::string::npos;
    s += (s.empty() ? "" : " ") + (plain ? a : "'" + a + "'");
  }
  return s;
}

/// The paper_experiment options of --setup @p name (before the others).
std::vector<std::string> setupArgs(const std::string& name) {
  if (name == "rated") return {"--servo", "8,0.06", "--grip", "2.5"};
  return {};  // demo
}

Trial drawTrial(const Options& o, int index) {
  Trial t;
  t.index = index;
  t.seed = o.seed * 1000003ULL + static_cast<unsigned long long>(index);
  std::mt19937_64 rng(t.seed);
  std::uniform_real_distribution<double> u01(0, 1);
  const auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  const auto pick = [&](const std::vector<std::string>& v) {
    return v[std::size_t(u01(rng) * double(v.size())) % v.size()];
  };
  t.object = pick(o.objects);
  t.task = pick(o.tasks);
  t.noise = std::stoi(pick(o.noise));
  t.fault = pick(o.faults);
  t.tactile = pick(o.tactile) == "on";
  t.dropouts = pick(o.dropouts) == "on";
  auto& a = t.args;
  const auto add = [&](const std::string& k, const std::string& v) {
    a.push_back(k);
    a.push_back(v);
  };
  add("--object", t.object);
  const auto scale = [&] { return uni(0.8, 1.2); };
  if (t.object == "sphere") add("--radius", fmt(0.025 * scale()));
  if (t.object == "cylinder") {
    add("--radius", fmt(0.014 * scale()));
    add("--height", fmt(0.09 * scale()));
  }
  if (t.object == "box") add("--box", fmt(0.06 * scale()) + "," + fmt(0.04 * scale()) + "," + fmt(0.21 * scale()));
  if (t.object == "ellipsoid")
    add("--semi-axes", fmt(0.020 * scale()) + "," + fmt(0.025 * scale()) + "," + fmt(0.035 * scale()));
  const double mass = uni(o.mass_lo, o.mass_hi);
  add("--mass", fmt(mass));
  const double mu = uni(o.mu_lo, o.mu_hi);
  add("--friction", fmt(mu) + "," + fmt(0.8 * mu));
  t.mass = std::atof(fmt(mass).c_str());  // as the trial's --mass and --friction say (rounded)
  t.mu = std::atof(fmt(mu).c_str());
  std::string offset;
  for (int k = 0; k < 6; ++k) offset += (k ? "," : "") + fmt(k < 3 ? uni(-0.005, 0.005) : uni(-0.1, 0.1));
  add("--offset", offset);
  add("--task", t.task);
  if (t.task == "waypoints") {
    std::string w;
    for (int k = 0; k < 2; ++k) {
      if (k) w += ";";
      for (int i = 0; i < 6; ++i) w += fmt(i < 3 ? uni(-0.003, 0.003) : uni(-0.1, 0.1)) + ",";
      w += "1";
    }
    add("--waypoints", w);
  }
  if (t.noise > 0) add("--noise", fmt(0.005 * t.noise) + "," + fmt(0.3 * t.noise));
  if (t.tactile) a.push_back("--tactile");
  if (t.dropouts) add("--dropout", "0.002,5");
  add("--seed", std::to_string(t.seed));
  if (o.engine != "simbody") add("--engine", o.engine);
  if (o.hand != "shadow") add("--hand", o.hand);
  for (const auto& w : setupArgs(o.setup)) a.push_back(w);
  if (o.grip_adapt) a.push_back("--grip-adapt");
  if (o.cold_start) a.push_back("--cold-start");
  if (!o.grip.empty()) add("--grip", o.grip);
  if (o.oracle_margin > 0) add("--grip", fmt(std::max(1.0, o.oracle_margin * mass * 9.81 / (6 * mu))));
  a.insert(a.end(), o.demo_args.begin(), o.demo_args.end());
  if (t.fault == "stale") {
    const int k[] = {5, 20, 50};
    t.stale_cycles = k[std::size_t(u01(rng) * 3) % 3];
    add("--stale", fmt(uni(0.2, 1.5), "%.3f") + "," + std::to_string(t.stale_cycles));
  } else if (t.fault == "impulse") {
    std::normal_distribution<double> g(0, 1);
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d = d.normalized() * uni(0.001, 0.005);
    add("--impulse", fmt(uni(0.2, 1.5), "%.3f") + "," + fmt(d.x()) + "," + fmt(d.y()) + "," + fmt(d.z()));
  } else if (t.fault == "mass") {
    add("--add-mass", fmt(uni(0.2, 1.5), "%.3f") + "," + fmt(t.mass * uni(0.2, 1.0)));
    t.added_mass = std::atof(a.back().substr(a.back().find(',') + 1).c_str());  // as written (rounded)
  } else if (t.fault == "stuck") {
    // One of the hand's grasping fingers (the Shadow's FF, MF, RF, TH: 0, 1, 2, 4).
    inhand_sim::SimHand hand;
    std::string error;
    std::vector<int> fingers{0, 1, 2, 4};
    if (inhand_sim::findSimHand(o.hand, hand, error)) fingers = hand.grasp.fingers;
    const std::size_t n = fingers.size();
    add("--stuck", std::to_string(fingers[std::size_t(u01(rng) * double(n)) % n]) + "," + fmt(uni(0.2, 1.0), "%.3f") +
                       "," + fmt(uni(0.2, 1.0), "%.3f"));
  }
  t.camera = pick(o.camera) == "on";  // drawn last: the draws before it do not depend on --camera
  if (t.camera) a.push_back("--camera");
  return t;
}

std::vector<Trial> drawTrials(const Options& o) {
  std::vector<Trial> trials;
  for (int k = 0; k < o.trials; ++k) trials.push_back(drawTrial(o, o.first + k));
  return trials;
}

}  // namespace inhand_campaign
