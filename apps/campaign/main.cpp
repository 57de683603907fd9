// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// campaign: the reliability campaign — N seeded trials of the paper's
// experiment, each with a random object (shape, size +-20 %, mass 10-300 g,
// friction 0.4-1.2), a grasp offset (up to +-5 mm, +-0.1 rad), a task
// (translate, rotate, random 6-DoF waypoints), sensing (noise 0, 1x or 2x the
// paper's, tactile array on/off, contact dropouts, optionally the camera
// model for the object pose) and one injected fault
// (none, stale data, an impulse, a mass change, a stuck servo), run in parallel
// processes, with a CSV row per trial and a summary of the success rates.
//
// Teaches: how robust the reactive controller is, and how to replay any trial:
// a trial *is* a paper_experiment command line (printed for every failure).
//
//   campaign --trials 200 --noise 1 --faults none --out results/campaign_paper
//   campaign --trials 200 --out results/campaign_all
//   campaign --help
//
// The parts: options.cpp (the command line), draw.cpp (a trial from its seed), run.cpp (trials in child
// processes, each judged into a CSV row), report.cpp (trials.csv, summary.md).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "campaign.hpp"
#include "inhand_sim/summary.hpp"

namespace {

using namespace inhand_campaign;

/// The command line as typed, each argument quoted where a shell would split or glob it.
std::string commandLine(int argc, char** argv) {
  std::string s = "campaign";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool plain = !a.empty() && a.find_first_of(" \t'\";*?$&|<>()") == std::string::npos;
    s += " " + (plain ? a : "'" + a + "'");
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const auto fail = [](const std::string& m) {
    std::fprintf(stderr, "campaign: %s (see --help)\n", m.c_str());
    return 2;
  };
  const CampaignArgs args = parseCampaignArgs(std::vector<std::string>(argv + 1, argv + argc), o);
  if (args.help) {
    std::fputs(campaignUsage().c_str(), stdout);
    return 0;
  }
  if (args.markdown) {
    std::fputs(campaignOptionsMarkdown().c_str(), stdout);
    return 0;
  }
  if (!args.ok) return fail(args.error);
  if (o.jobs == 0) o.jobs = std::max(1, int(std::thread::hardware_concurrency()));
  const std::string rows_dir = o.out + "/rows";
  const std::string made = inhand_sim::makeDirectories(rows_dir);  // and DIR itself, with its parents
  if (!made.empty()) return fail(made);

  // Draw.
  const std::vector<Trial> trials = drawTrials(o);
  std::printf("campaign: %d trials (first %d, seed %llu) on %d processes -> %s\n", o.trials, o.first, o.seed, o.jobs,
              o.out.c_str());
  std::fflush(stdout);

  // Run: a pool of child processes, one trial each.
  const auto wall0 = std::chrono::steady_clock::now();
  const std::vector<int> exit_code = runTrials(trials, o.jobs, rows_dir);
  if (exit_code.empty() && !trials.empty()) return fail("fork failed");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // Report.
  return reportCampaign(o, trials, exit_code, commandLine(argc, argv), wall);
}
