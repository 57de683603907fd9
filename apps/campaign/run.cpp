// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The campaign's run: one trial in a child process each (a crash loses one
// trial, not the campaign), judged against the campaign's bounds into a CSV row.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "campaign.hpp"
#include "inhand_sim/cli.hpp"
#include "inhand_sim/stderr_filter.hpp"
#include "inhand_sim/summary.hpp"
#include "inhand_sim/verdict.hpp"

namespace inhand_campaign {

namespace {

/// The campaign judges at twice the experiments' tolerances.
inhand_sim::VerdictOptions campaignVerdict() {
  inhand_sim::VerdictOptions o;
  o.scale = 2;
  return o;
}

}  // namespace

/// Runs one trial (in a child process) and returns its CSV row.
std::string runTrial(const Trial& t) {
  const auto start = std::chrono::steady_clock::now();
  inhand_sim::ExperimentOptions config;
  const inhand_sim::ParsedArgs parsed = inhand_sim::parseExperimentArgs(t.args, config);
  std::string reason;
  inhand_sim::ExperimentResult r;
  if (!parsed.ok) {
    reason = "bad arguments: " + parsed.error;
  } else {
    config.csv_path.clear();  // no per-cycle log: replay the trial with the demo for that
    r = inhand_sim::runExperiment(config);
  }
  double metric = 0, bound = 0, max_pos = 0, max_angle = 0, settled_pos = 0, settled_angle = 0;
  const inhand_sim::VerdictOptions judge = campaignVerdict();
  const inhand_sim::Verdict verdict = inhand_sim::judgeRun(config, r, judge);
  const bool success = parsed.ok && verdict.pass;
  if (parsed.ok && !r.ok) reason = r.dropped ? "dropped" : r.message;
  if (r.bad_outputs > 0) reason = "non-finite or out-of-limit command";
  if (parsed.ok && reason.empty() && !success) reason = verdict.firstFailure()->name;
  const double position_bound = judge.scale * inhand_sim::positionTolerance(config, judge);
  if (!r.phases.empty()) {
    settled_pos = r.phases[0].final_position;
    settled_angle = r.phases[0].final_angle;
  }
  if (r.phases.size() == 2) {
    const auto& p = r.phases[1];
    max_pos = p.max_position;
    max_angle = p.max_angle;
    if (t.task == "translate") {
      metric = p.rms_task;
      bound = position_bound;
    } else if (t.task == "rotate") {
      metric = p.rms_task;
      bound = judge.scale * inhand_sim::rotationTolerance(config, judge);
    } else {  // waypoints: position and orientation, as fractions of their bounds
      metric = std::max(p.rms_position / position_bound,
                        p.rms_angle / (judge.scale * inhand_sim::rotationTolerance(config, judge)));
      bound = 1;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (char& c : reason)  // one CSV field (a simulator's message may have commas, quotes, line breaks)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') c = c == ',' ? ';' : ' ';
  std::ostringstream row;
  std::string args = quoted(t.args);
  for (char& c : args)
    if (c == '"') c = '\'';
  row << t.index << "," << t.seed << "," << t.object << "," << t.task << "," << t.noise << "," << int(t.tactile) << ","
      << int(t.dropouts) << "," << t.fault << "," << int(success) << "," << (success ? "" : reason) << ","
      << int(r.dropped) << "," << fmt(metric) << "," << fmt(bound) << "," << fmt(1e3 * max_pos) << "," << fmt(max_angle)
      << "," << r.stale_cycles_injected << "," << r.stale_cycles_reported << "," << r.hidden_contacts << ","
      << int((r.flags_seen & inhand::kFlagContactLost) != 0) << "," << r.bad_outputs << "," << r.worst_status << ","
      << fmt(r.grasp.imbalance) << "," << fmt(r.grasp.net_normal_force) << "," << fmt(1e3 * settled_pos) << ","
      << fmt(settled_angle) << "," << fmt(1e3 * r.palm_shift) << "," << fmt(r.release_speed) << "," << fmt(wall, "%.1f")
      << "," << int(t.camera) << "," << fmt(t.mass) << "," << fmt(t.mu) << "," << fmt(t.added_mass) << ","
      << fmt(r.grip_total_mean) << "," << fmt(r.max_force_target) << "," << fmt(r.grip_share_ratio) << ",\"" << args
      << "\"";
  return row.str();
}

namespace {

/// Replays trial @p t with the geometry log into @p dir (writing its
/// summary.json there too), in this process; true when both are written.
bool replayWithGeometry(const Trial& t, const std::string& dir) {
  inhand_sim::ExperimentOptions config;
  if (!inhand_sim::parseExperimentArgs(t.args, config).ok) return false;
  config.geometry_dir = dir;
  if (config.geometry_every <= 0) config.geometry_every = 10;
  const inhand_sim::ExperimentResult r = inhand_sim::runExperiment(config);
  std::ofstream json(dir + "/summary.json");
  json << inhand_sim::toJson(config, r, t.args);
  return bool(json) && r.message.find("cannot write") == std::string::npos;
}

}  // namespace

std::string renderFailures(std::vector<Row>& rows, const std::string& out, int max_count) {
  if (max_count <= 0) return {};
  const std::string script = INHAND_RENDER_SCRIPT;
  struct stat st {};
  if (stat(script.c_str(), &st) != 0) return "no pictures: " + script + " is not there";
  const std::string base = out + "/failures";
  if (const std::string made = inhand_sim::makeDirectories(base); !made.empty()) return "no pictures: " + made;
  int rendered = 0;
  std::string problems;
  for (Row& r : rows) {
    if (r.success || r.crashed) continue;
    if (rendered >= max_count) {
      problems = "keyframes of the first " + std::to_string(max_count) + " failed trials only (--render-failures)";
      break;
    }
    const std::string rel = "failures/trial_" + std::to_string(r.trial.index);
    const std::string dir = out + "/" + rel;
    if (!inhand_sim::makeDirectories(dir).empty()) continue;
    // The replay in a child process, as the trials run (a crash loses the pictures only).
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid < 0) return "no pictures: fork failed";
    if (pid == 0) {
      bool ok = false;
      {
        inhand_sim::StderrFilter filter("campaign: replay of trial " + std::to_string(r.trial.index) + ": ");
        ok = replayWithGeometry(r.trial, dir);
      }
      _exit(ok ? 0 : 1);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) continue;
    const std::string command =
        "/usr/bin/python3 '" + script + "' '" + dir + "' --no-animation > '" + dir + "/render.log' 2>&1";
    if (std::system(command.c_str()) == 0) {
      r.pictures = rel;
      ++rendered;
    } else if (problems.empty()) {
      problems = "rendering failed for trial " + std::to_string(r.trial.index) + " (" + dir + "/render.log)";
    }
  }
  return problems;
}

std::vector<int> runTrials(const std::vector<Trial>& trials, int jobs, const std::string& rows_dir) {
  std::map<pid_t, std::size_t> running;
  std::vector<int> exit_code(trials.size(), 0);
  std::size_t next = 0, done = 0;
  while (done < trials.size()) {
    while (next < trials.size() && int(running.size()) < jobs) {
      const pid_t pid = fork();
      if (pid < 0) return {};
      if (pid == 0) {
        std::string row;
        {  // the integrator's repeated messages are counted, not printed
          inhand_sim::StderrFilter filter("campaign: trial " + std::to_string(trials[next].index) + ": ");
          row = runTrial(trials[next]);
        }
        std::ofstream f(rows_dir + "/" + std::to_string(trials[next].index) + ".csv");
        f << row << "\n";
        f.close();
        _exit(f ? 0 : 3);
      }
      running[pid] = next++;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    exit_code[it->second] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    running.erase(it);
    ++done;
    if (done % 10 == 0 || done == trials.size()) {
      std::printf("  %zu/%zu trials done\n", done, trials.size());
      std::fflush(stdout);
    }
  }
  return exit_code;
}

}  // namespace inhand_campaign
