// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// campaign: the reliability campaign — N seeded trials of the paper's
// experiment, each with a random object (shape, size +-20 %, mass 10-300 g,
// friction 0.4-1.2), a grasp offset (up to +-5 mm, +-0.1 rad), a task
// (translate, rotate, random 6-DoF waypoints), sensing (noise 0, 1x or 2x the
// paper's, tactile array on/off, contact dropouts) and one injected fault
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
// The parts: draw.cpp (a trial from its seed), run.cpp (trials in child
// processes, each judged into a CSV row), report.cpp (trials.csv, summary.md).
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "campaign.hpp"
#include "inhand_sim/cli.hpp"

namespace {

using namespace inhand_campaign;

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: campaign [options]\n"
               "  --trials N        number of trials (default 200)\n"
               "  --first K         index of the first trial (default 0): trial k uses seed S * 1000003 + k\n"
               "  --seed S          campaign seed (default 1)\n"
               "  --jobs J          parallel processes (default: the number of cores)\n"
               "  --objects LIST    drawn from sphere,cylinder,box,ellipsoid (default all four)\n"
               "  --tasks LIST      drawn from translate,rotate,waypoints (default all three)\n"
               "  --noise LIST      noise levels drawn from 0,1,2 (x the paper's 0.5 cm / 0.3 N; default all)\n"
               "  --faults LIST     drawn from none,stale,impulse,mass,stuck (default all five)\n"
               "  --tactile LIST    drawn from off,on (default both)\n"
               "  --dropouts LIST   drawn from off,on (on: P 0.002, 5 cycles; default both)\n"
               "  --out DIR         writes DIR/trials.csv and DIR/summary.md (default campaign)\n"
               "  --require-success exit 1 unless every trial succeeds (regression tests)\n"
               "  --setup NAME      the hand and grip of every trial (default rated):\n"
               "                    rated: --servo 8,0.06 --grip 2.5 (servo stiffness four times the harness's,\n"
               "                      damping twice, and a grip rated for the drawn loads: a friction margin\n"
               "                      mu 6 F / (m g) of 2 at their corner, 300 g and mu 0.4)\n"
               "                    demo: paper_experiment's defaults (servos of 2 N m/rad, the paper's 1 N;\n"
               "                      the campaigns before the rated setup)\n"
               "                    the options below come later on each trial's command line and win\n"
               "  --grip-adapt      every trial with paper_experiment --grip-adapt (grip adaptation)\n"
               "  --cold-start      every trial with paper_experiment --cold-start (the controller starts from the "
               "measured angles)\n"
               "  --grip F          every trial with paper_experiment --grip F (desired force per finger [N];\n"
               "                    default: the setup's)\n"
               "  --oracle-grip M   a diagnostic, not a controller: each trial's --grip from its drawn mass m and\n"
               "                    friction mu, max(1, M m g / (6 mu)) N, for a friction margin mu 6 F / (m g) of at\n"
               "                    least M: what a grip that knew the load would keep (overrides --grip and the\n"
               "                    setup's grip, down to 1 N for light objects; a --grip in --demo-args comes\n"
               "                    later and wins; the weight a mass fault adds is not counted)\n"
               "  --demo-args 'A B'  more paper_experiment options for every trial, e.g. '--load-comp'\n"
               "                    (checked by the demo's parser first; the draws do not change)\n"
               "  --help\n"
               "Success: grasped, never dropped, every command finite and inside the joint limits, and\n"
               "tracking within twice the experiments' tolerances (translate: y RMS 1 mm exact, 3 mm with\n"
               "noise, 2 mm with the tactile array; rotate: angle RMS 0.02 rad; waypoints: position RMS as\n"
               "translate and orientation RMS 0.02 rad). Exit status 1 also when any trial crashes,\n"
               "commands a NaN or a target outside the limits, or its controller does not name a fault it\n"
               "can detect (stale data beyond max_sensor_age: kStaleInput; dropouts: kFlagContactLost).\n");
}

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
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      usage(stdout);
      return 0;
    }
    if (arg == "--require-success") {
      o.require_success = true;
      continue;
    }
    if (arg == "--grip-adapt") {
      o.grip_adapt = true;
      continue;
    }
    if (arg == "--cold-start") {
      o.cold_start = true;
      continue;
    }
    if (i + 1 >= argc) return fail("unknown option or missing value: " + arg);
    const std::string v = argv[++i];
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    const bool is_int = end != v.c_str() && *end == '\0';
    if (arg == "--demo-args") {
      std::stringstream ss(v);
      std::string word;
      o.demo_args.clear();
      while (ss >> word) o.demo_args.push_back(word);
      inhand_sim::ExperimentOptions probe;
      const inhand_sim::ParsedArgs parsed = inhand_sim::parseExperimentArgs(o.demo_args, probe);
      const bool own = std::find(o.demo_args.begin(), o.demo_args.end(), "--out") != o.demo_args.end();
      const bool campaigns = parsed.help || parsed.markdown || own;
      if (!parsed.ok || campaigns)
        return fail("--demo-args: " +
                    (campaigns ? std::string("--help, --help-markdown and --out are the campaign's") : parsed.error));
      continue;
    }
    if (arg == "--grip") {
      const double g = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(g > 0 && g <= 20)) return fail("--grip needs a force in (0, 20] N");
      o.grip = v;
      continue;
    }
    if (arg == "--oracle-grip") {
      const double m = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(m > 0 && m <= 10))
        return fail("--oracle-grip needs a margin in (0, 10]");
      o.oracle_margin = m;
      continue;
    }
    if (arg == "--trials") {
      if (!is_int || n < 1 || n > 100000) return fail("--trials needs 1..100000");
      o.trials = int(n);
    } else if (arg == "--first") {
      if (!is_int || n < 0) return fail("--first needs a non-negative integer");
      o.first = int(n);
    } else if (arg == "--seed") {
      if (!is_int || n < 0) return fail("--seed needs a non-negative integer");
      o.seed = static_cast<unsigned long long>(n);
    } else if (arg == "--jobs") {
      if (!is_int || n < 1 || n > 256) return fail("--jobs needs 1..256");
      o.jobs = int(n);
    } else if (arg == "--objects") {
      o.objects = split(v);
      if (!subsetOf(o.objects, {"sphere", "cylinder", "box", "ellipsoid"})) return fail("--objects: unknown object");
    } else if (arg == "--tasks") {
      o.tasks = split(v);
      if (!subsetOf(o.tasks, {"translate", "rotate", "waypoints"})) return fail("--tasks: unknown task");
    } else if (arg == "--noise") {
      o.noise = split(v);
      if (!subsetOf(o.noise, {"0", "1", "2"})) return fail("--noise needs levels from 0,1,2");
    } else if (arg == "--faults") {
      o.faults = split(v);
      if (!subsetOf(o.faults, {"none", "stale", "impulse", "mass", "stuck"})) return fail("--faults: unknown fault");
    } else if (arg == "--tactile" || arg == "--dropouts") {
      (arg == "--tactile" ? o.tactile : o.dropouts) = split(v);
      if (!subsetOf(arg == "--tactile" ? o.tactile : o.dropouts, {"off", "on"})) return fail(arg + " needs off,on");
    } else if (arg == "--setup") {
      if (v != "rated" && v != "demo") return fail("--setup needs rated or demo");
      o.setup = v;
    } else if (arg == "--out") {
      o.out = v;
    } else {
      return fail("unknown option " + arg);
    }
  }
  if (o.jobs == 0) o.jobs = std::max(1, int(std::thread::hardware_concurrency()));
  struct stat st {};
  if (stat(o.out.c_str(), &st) != 0 && mkdir(o.out.c_str(), 0755) != 0) return fail("cannot create " + o.out);
  const std::string rows_dir = o.out + "/rows";
  if (stat(rows_dir.c_str(), &st) != 0 && mkdir(rows_dir.c_str(), 0755) != 0) return fail("cannot create " + rows_dir);

  // Draw.
  std::vector<Trial> trials;
  for (int k = 0; k < o.trials; ++k) trials.push_back(drawTrial(o, o.first + k));
  std::printf("campaign: %d trials (first %d, seed %llu) on %d processes -> %s\n", o.trials, o.first, o.seed, o.jobs,
              o.out.c_str());
  std::fflush(stdout);

  // Run: a pool of child processes, one trial each.
  const auto wall0 = std::chrono::steady_clock::now();
  const std::vector<int> exit_code = runTrials(trials, o.jobs, rows_dir);
  if (exit_code.empty() && !trials.empty()) return fail("fork failed");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // Report.
  const std::vector<Row> rows = collectRows(trials, exit_code, rows_dir, o.out);
  const Summary s = summarize(o, rows, commandLine(argc, argv), wall);
  std::ofstream(o.out + "/summary.md") << s.markdown;
  std::printf("%s", s.markdown.c_str());
  std::printf("wrote %s/trials.csv and %s/summary.md\n", o.out.c_str(), o.out.c_str());
  if (s.crashes > 0 || s.bad_outputs > 0 || s.stale_named != s.stale_expected || s.lost_named != s.lost_expected)
    return 1;
  if (o.require_success && s.successes != int(rows.size())) return 1;
  return 0;
}
