// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The campaign's report: trials.csv from the trials' rows, and summary.md
// (success rates by object, noise, fault and task, tracking percentiles, the
// failed trials with the command line that replays each).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "campaign.hpp"
#include "inhand_sim/cli.hpp"

namespace inhand_campaign {

using inhand_sim::cli::num;

const char* const kHeader =
    "trial,seed,object,task,noise,tactile,dropouts,fault,success,reason,dropped,metric,bound,max_position_mm,"
    "max_angle_rad,stale_injected,stale_reported,hidden_contacts,contact_lost_flag,bad_outputs,worst_status,"
    "grasp_imbalance,net_normal_force,settled_position_mm,settled_angle_rad,palm_shift_mm,release_speed,wall_s,camera,"
    "mass,mu_s,added_mass,grip_mean,grip_max_finger,grip_share_ratio,args";

/// A tracking failure whose object was already this far off its held pose at
/// the end of the stabilisation (it moved at the release and was not brought
/// back) is counted apart from one that lagged the task [m, rad].
constexpr double kSettledPosition = 3e-3, kSettledAngle = 0.1;

namespace {

Row parseRow(const Trial& t, const std::string& line) {
  Row r;
  r.trial = t;
  std::vector<std::string> c;
  std::string cell;
  bool quote = false;
  for (char ch : line) {
    if (ch == '"')
      quote = !quote;
    else if (ch == ',' && !quote) {
      c.push_back(cell);
      cell.clear();
    } else {
      cell += ch;
    }
  }
  c.push_back(cell);
  if (c.size() < std::size_t(kColumns)) {
    r.crashed = true;
    r.reason = "no result";
    return r;
  }
  r.success = c[8] == "1";
  r.reason = c[9];
  r.metric = std::atof(c[11].c_str());
  r.bound = std::atof(c[12].c_str());
  r.stale_injected = std::atoi(c[15].c_str());
  r.stale_reported = std::atoi(c[16].c_str());
  r.hidden_contacts = std::atoi(c[17].c_str());
  r.contact_lost = c[18] == "1";
  r.bad_outputs = std::atoi(c[19].c_str());
  r.settled_position = 1e-3 * std::atof(c[23].c_str());
  r.settled_angle = std::atof(c[24].c_str());
  r.grip_mean = std::atof(c[32].c_str());
  r.grip_max_finger = std::atof(c[33].c_str());
  r.share_ratio = std::atof(c[34].c_str());
  return r;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double x = p * double(v.size() - 1);
  const std::size_t i = std::size_t(x);
  const double f = x - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace

double holdableMargin(const Row& r, double max_finger_force, bool after_fault) {
  const double weight = (r.trial.mass + (after_fault ? r.trial.added_mass : 0.0)) * 9.81;
  return weight > 0 ? r.trial.mu * max_finger_force * r.share_ratio / weight : 0.0;
}

double gripEfficiency(const Row& r) {
  const double minimal = r.trial.mass * 9.81 / r.trial.mu;
  return minimal > 0 && r.grip_mean > 0 ? r.grip_mean / minimal : 0.0;
}

std::vector<Row> collectRows(const std::vector<Trial>& trials, const std::vector<int>& exit_code,
                             const std::string& rows_dir, const std::string& out) {
  std::ofstream csv(out + "/trials.csv");
  csv << kHeader << "\n";
  std::vector<Row> rows;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    std::ifstream f(rows_dir + "/" + std::to_string(trials[i].index) + ".csv");
    std::string line;
    Row r;
    if (exit_code[i] == 0 && std::getline(f, line)) {
      r = parseRow(trials[i], line);
      csv << line << "\n";
    } else {
      r.trial = trials[i];
      r.crashed = true;
      r.reason = "crashed (exit " + std::to_string(exit_code[i]) + ")";
      csv << trials[i].index << "," << trials[i].seed << "," << trials[i].object << "," << trials[i].task << ","
          << trials[i].noise << "," << int(trials[i].tactile) << "," << int(trials[i].dropouts) << ","
          << trials[i].fault << ",0," << r.reason << std::string(28 - 9, ',')  // empty from reason (9) to camera (28)
          << int(trials[i].camera) << "," << fmt(trials[i].mass) << "," << fmt(trials[i].mu) << ","
          << fmt(trials[i].added_mass) << ",,,,\"" << quoted(trials[i].args) << "\"\n";
    }
    rows.push_back(r);
  }
  csv.close();
  return rows;
}

Summary summarize(const Options& o, const std::vector<Row>& rows, const std::string& command, double wall) {
  std::ostringstream md;
  Summary s;
  int& ok = s.successes;
  int& crashes = s.crashes;
  int& bad = s.bad_outputs;
  int& stale_expected = s.stale_expected;
  int& stale_named = s.stale_named;
  int& lost_expected = s.lost_expected;
  int& lost_named = s.lost_named;
  for (const auto& r : rows) {
    ok += r.success;
    crashes += r.crashed;
    bad += r.bad_outputs > 0;
    if (r.stale_injected > 10) {  // older than max_sensor_age (10 ms) from the 11th cycle on (the 10th: rounding)
      ++stale_expected;
      stale_named += std::abs(r.stale_reported - (r.stale_injected - 10)) <= 1;
    }
    if (r.hidden_contacts > 0) {  // a contact went unreported after the grasp
      ++lost_expected;
      lost_named += r.contact_lost;
    }
  }
  const auto pct = [](int a, int b) { return b ? fmt(100.0 * a / b, "%.1f") + " %" : std::string("—"); };
  md << "# Campaign: " << o.trials << " trials, seed " << o.seed << ", first " << o.first << "\n\n";
  md << "Command: `" << command << "`\n\n";
  {
    std::string flags;
    for (const auto& w : setupArgs(o.setup)) flags += (flags.empty() ? "" : " ") + w;
    md << "Setup: " << o.setup << " (" << (flags.empty() ? "paper_experiment's defaults" : "`" + flags + "`")
       << " on every trial, before the options that follow it)\n\n";
  }
  md << "- success: " << ok << " / " << rows.size() << " (" << pct(ok, int(rows.size())) << ")\n";
  md << "- crashes: " << crashes << "; trials with a non-finite or out-of-limit command: " << bad << "\n";
  md << "- trials given stale data for more than max_sensor_age (10 cycles) whose every cycle beyond it "
        "returned kStaleInput (within one cycle): "
     << stale_named << " / " << stale_expected << "\n";
  md << "- trials with a contact unreported after the grasp (dropouts) that raised kFlagContactLost: " << lost_named
     << " / " << lost_expected << "\n";
  md << "- wall time " << fmt(wall, "%.0f") << " s on " << o.jobs << " processes\n";
  {
    int dropped = 0, tracking = 0, unsettled = 0, other = 0;
    for (const auto& r : rows) {
      if (r.success) continue;
      if (r.reason == "dropped") {
        ++dropped;
      } else if (r.reason == "tracking") {
        ++tracking;
        unsettled += r.settled_position > kSettledPosition || r.settled_angle > kSettledAngle;
      } else {
        ++other;
      }
    }
    md << "- failures: " << dropped << " dropped; " << tracking << " tracking, of which " << unsettled
       << " had the object more than " << fmt(1e3 * kSettledPosition, "%.0f") << " mm or " << fmt(kSettledAngle, "%.1f")
       << " rad off its held pose at the end of the stabilisation (moved at the release and not brought "
          "back); "
       << other << " other\n\n";
  }
  {
    // The grip against what the drawn object needs (docs/reliability.md, "Unknown load").
    const double F = o.max_finger_force;
    int grasped = 0, holdable = 0, holdable_ok = 0, mass_n = 0, mass_ok = 0, over = 0;
    double largest = 0;
    std::vector<double> efficiency;
    for (const auto& r : rows) {
      if (r.crashed || r.share_ratio <= 0) continue;  // no grasp: its shares are unknown
      ++grasped;
      const bool hold = holdableMargin(r, F, false) >= 1.5;
      holdable += hold;
      holdable_ok += hold && r.success;
      if (r.trial.fault == "mass" && holdableMargin(r, F, true) >= 1.5) ++mass_n, mass_ok += r.success;
      largest = std::max(largest, r.grip_max_finger);
      over += r.grip_max_finger > F * (1 + 1e-9);
      if (const double e = gripEfficiency(r); e > 0) efficiency.push_back(e);
    }
    md << "### Grip against the load\n\n";
    md << "A draw is holdable when its grasp's desired-force shares, scaled until the largest is " << num(F)
       << " N (`--max-finger-force`), carry the drawn weight with friction margin mu_s sum f / (m g) >= 1.5 "
          "(trials without a grasp have no shares and are not counted).\n\n";
    md << "- holdable draws: " << holdable << " / " << grasped << "; success over them: " << holdable_ok << " / "
       << holdable << " (" << pct(holdable_ok, holdable) << ")\n";
    md << "- weight-change fault, kept over the draws holdable after the change: " << mass_ok << " / " << mass_n << " ("
       << pct(mass_ok, mass_n) << ")\n";
    md << "- grip efficiency (mean total grip over the minimal m g / mu_s, trials with a grip): p10 "
       << fmt(percentile(efficiency, 0.1), "%.2f") << ", median " << fmt(percentile(efficiency, 0.5), "%.2f")
       << ", p90 " << fmt(percentile(efficiency, 0.9), "%.2f") << " (n " << efficiency.size() << ")\n";
    md << "- largest force target of any finger: " << fmt(largest, "%.3f") << " N; trials with one above " << num(F)
       << " N: " << over << "\n\n";
  }
  const auto table = [&](const char* title, auto key_a, const std::vector<std::string>& as, auto key_b,
                         const std::vector<std::string>& bs) {
    md << "### " << title << "\n\n| |";
    for (const auto& b : bs) md << " " << b << " |";
    md << " all |\n|---|";
    for (std::size_t i = 0; i <= bs.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& a : as) {
      md << "| " << a << " |";
      int ta = 0, sa = 0;
      for (const auto& b : bs) {
        int n = 0, s = 0;
        for (const auto& r : rows)
          if (key_a(r) == a && key_b(r) == b) ++n, s += r.success;
        ta += n;
        sa += s;
        md << " " << (n ? std::to_string(s) + "/" + std::to_string(n) : std::string("—")) << " |";
      }
      md << " " << sa << "/" << ta << " (" << pct(sa, ta) << ") |\n";
    }
    md << "\n";
  };
  const auto by_object = [](const Row& r) { return r.trial.object; };
  const auto by_noise = [](const Row& r) { return std::to_string(r.trial.noise) + "x"; };
  const auto by_fault = [](const Row& r) { return r.trial.fault; };
  const auto by_task = [](const Row& r) { return r.trial.task; };
  std::vector<std::string> noise_levels;
  for (const auto& n : o.noise) noise_levels.push_back(n + "x");
  table("Success by object and noise level", by_object, o.objects, by_noise, noise_levels);
  table("Success by fault and noise level", by_fault, o.faults, by_noise, noise_levels);
  table("Success by object and fault", by_object, o.objects, by_fault, o.faults);
  table("Success by task and object", by_task, o.tasks, by_object, o.objects);
  if (o.camera != std::vector<std::string>{"off"}) {
    const auto by_camera = [](const Row& r) { return std::string(r.trial.camera ? "on" : "off"); };
    table("Success by object pose (camera) and noise level", by_camera, o.camera, by_noise, noise_levels);
  }
  md << "### Tracking error (RMS over phase 2) percentiles, trials that kept the object\n\n";
  md << "Units: translate mm, rotate rad, waypoints the larger of position and orientation RMS as a fraction "
        "of "
        "its bound.\n\n";
  md << "| task | n | p50 | p90 | p99 | max | bound |\n|---|---|---|---|---|---|---|\n";
  for (const auto& task : o.tasks) {
    std::vector<double> v;
    for (const auto& r : rows)
      if (r.trial.task == task && !r.crashed && r.reason != "dropped" && r.bound > 0) v.push_back(r.metric);
    const bool rot = task == "rotate", wp = task == "waypoints";
    const double k = rot || wp ? 1.0 : 1e3;
    md << "| " << task << " | " << v.size() << " | " << fmt(k * percentile(v, 0.5), "%.3f") << " | "
       << fmt(k * percentile(v, 0.9), "%.3f") << " | " << fmt(k * percentile(v, 0.99), "%.3f") << " | "
       << fmt(k * (v.empty() ? 0 : *std::max_element(v.begin(), v.end())), "%.3f") << " |"
       << (rot  ? " 0.02"
           : wp ? " 1"
                : " 1–3")
       << " |\n";
  }
  md << "\n### Failed trials (replay: `build/apps/paper_experiment ARGS --out DIR`)\n\n";
  for (const auto& r : rows)
    if (!r.success)
      md << "- trial " << r.trial.index << " (" << r.trial.object << ", " << r.trial.task << ", noise " << r.trial.noise
         << "x, fault " << r.trial.fault << "): " << r.reason << " — `" << quoted(r.trial.args) << "`"
         << (r.pictures.empty() ? "" : " — [keyframes](" + r.pictures + "/)") << "\n";
  s.markdown = md.str();
  return s;
}

int reportCampaign(const Options& o, const std::vector<Trial>& trials, const std::vector<int>& exit_code,
                   const std::string& command, double wall) {
  std::vector<Row> rows = collectRows(trials, exit_code, o.out + "/rows", o.out);
  const std::string pictures = renderFailures(rows, o.out, o.render_failures);
  if (!pictures.empty()) std::printf("campaign: %s\n", pictures.c_str());
  const Summary s = summarize(o, rows, command, wall);
  std::ofstream(o.out + "/summary.md") << s.markdown;
  std::printf("%s", s.markdown.c_str());
  std::printf("wrote %s/trials.csv and %s/summary.md\n", o.out.c_str(), o.out.c_str());
  std::fflush(stdout);
  if (s.crashes > 0 || s.bad_outputs > 0 || s.stale_named != s.stale_expected || s.lost_named != s.lost_expected)
    return 1;
  if (o.require_success && s.successes != int(rows.size())) return 1;
  return 0;
}

}  // namespace inhand_campaign
