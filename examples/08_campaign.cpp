// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// 08_campaign: the reliability campaign — N seeded trials of the paper's
// experiment, each with a random object (shape, size +-20 %, mass 10-300 g,
// friction 0.4-1.2), a grasp offset (up to +-5 mm, +-0.1 rad), a task
// (translate, rotate, random 6-DoF waypoints), sensing (noise 0, 1x or 2x the
// paper's, tactile array on/off, contact dropouts) and one injected fault
// (none, stale data, an impulse, a mass change, a stuck servo), run in parallel
// processes, with a CSV row per trial and a summary of the success rates.
//
// Teaches: how robust the reactive controller is, and how to replay any trial:
// a trial *is* a 07_paper_experiment command line (printed for every failure).
//
//   08_campaign --trials 200 --noise 1 --faults none --out results/campaign_paper
//   08_campaign --trials 200 --out results/campaign_all
//   08_campaign --help
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "inhand_sim/cli.hpp"

namespace {

void usage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: 08_campaign [options]\n"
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
      "                    demo: 07_paper_experiment's defaults (servos of 2 N m/rad, the paper's 1 N;\n"
      "                      the campaigns before the rated setup)\n"
      "                    the options below come later on each trial's command line and win\n"
      "  --grip-adapt      every trial with 07_paper_experiment --grip-adapt (grip adaptation)\n"
      "  --cold-start      every trial with 07_paper_experiment --cold-start (the hand-over before the fix)\n"
      "  --grip F          every trial with 07_paper_experiment --grip F (desired force per finger [N];\n"
      "                    default: the setup's)\n"
      "  --oracle-grip M   a diagnostic, not a controller: each trial's --grip from its drawn mass m and\n"
      "                    friction mu, max(1, M m g / (6 mu)) N, for a friction margin mu 6 F / (m g) of at\n"
      "                    least M: what a grip that knew the load would keep (overrides --grip and the\n"
      "                    setup's grip, down to 1 N for light objects; a --grip in --demo-args comes\n"
      "                    later and wins; the weight a mass fault adds is not counted)\n"
      "  --demo-args 'A B'  more 07_paper_experiment options for every trial, e.g. '--load-comp'\n"
      "                    (checked by the demo's parser first; the draws do not change)\n"
      "  --help\n"
      "Success: grasped, never dropped, every command finite and inside the joint limits, and\n"
      "tracking within twice the experiments' tolerances (translate: y RMS 1 mm exact, 3 mm with\n"
      "noise, 2 mm with the tactile array; rotate: angle RMS 0.02 rad; waypoints: position RMS as\n"
      "translate and orientation RMS 0.02 rad). Exit status 1 also when any trial crashes,\n"
      "commands a NaN or a target outside the limits, or its controller does not name a fault it\n"
      "can detect (stale data beyond max_sensor_age: kStaleInput; dropouts: kFlagContactLost).\n");
}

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

std::string fmt(double v, const char* f = "%.6g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Options {
  int trials = 200, first = 0, jobs = 0;
  unsigned long long seed = 1;
  std::vector<std::string> objects{"sphere", "cylinder", "box", "ellipsoid"};
  std::vector<std::string> tasks{"translate", "rotate", "waypoints"};
  std::vector<std::string> noise{"0", "1", "2"};
  std::vector<std::string> faults{"none", "stale", "impulse", "mass", "stuck"};
  std::vector<std::string> tactile{"off", "on"}, dropouts{"off", "on"};
  std::string out = "campaign";
  bool require_success = false;
  std::string setup = "rated";  // --setup: rated | demo
  bool grip_adapt = false;  // --grip-adapt for every trial
  bool cold_start = false;  // --cold-start for every trial
  std::string grip;         // --grip F for every trial (empty: the setup's)
  double oracle_margin = 0;  // --oracle-grip M (0: off)
  std::vector<std::string> demo_args;  // --demo-args: appended to every trial's command line
};

/// The 07_paper_experiment options of --setup @p name (before the others).
std::vector<std::string> setupArgs(const std::string& name) {
  if (name == "rated") return {"--servo", "8,0.06", "--grip", "2.5"};
  return {};  // demo
}

/// One trial: what was drawn, and the command line that runs it.
struct Trial {
  int index = 0;
  unsigned long long seed = 0;
  std::string object, task, fault;
  int noise = 0;
  bool tactile = false, dropouts = false;
  int stale_cycles = 0;  // for the detection check
  std::vector<std::string> args;
};

Trial draw(const Options& o, int index) {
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
  if (t.object == "box")
    add("--box", fmt(0.06 * scale()) + "," + fmt(0.04 * scale()) + "," + fmt(0.21 * scale()));
  if (t.object == "ellipsoid")
    add("--semi-axes", fmt(0.020 * scale()) + "," + fmt(0.025 * scale()) + "," + fmt(0.035 * scale()));
  const double mass = uni(0.01, 0.3);
  add("--mass", fmt(mass));
  const double mu = uni(0.4, 1.2);
  add("--friction", fmt(mu) + "," + fmt(0.8 * mu));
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
    const double written = std::atof(fmt(mass).c_str());  // the mass as its --mass says (rounded)
    add("--add-mass", fmt(uni(0.2, 1.5), "%.3f") + "," + fmt(written * uni(0.2, 1.0)));
  } else if (t.fault == "stuck") {
    const int fingers[] = {0, 1, 2, 4};
    add("--stuck", std::to_string(fingers[std::size_t(u01(rng) * 4) % 4]) + "," + fmt(uni(0.2, 1.0), "%.3f") +
                       "," + fmt(uni(0.2, 1.0), "%.3f"));
  }
  return t;
}

/// The success bound of a trial's task metric (twice the experiments' tolerance).
double positionBound(const Trial& t) {
  if (t.noise > 0) return 3e-3;
  return t.tactile ? 2e-3 : 1e-3;
}

std::string quoted(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) {
    const bool plain = a.find_first_of(" ;'\"$") == std::string::npos;
    s += (s.empty() ? "" : " ") + (plain ? a : "'" + a + "'");
  }
  return s;
}

const char* kHeader =
    "trial,seed,object,task,noise,tactile,dropouts,fault,success,reason,dropped,metric,bound,max_position_mm,"
    "max_angle_rad,stale_injected,stale_reported,hidden_contacts,contact_lost_flag,bad_outputs,worst_status,"
    "grasp_imbalance,net_normal_force,settled_position_mm,settled_angle_rad,palm_shift_mm,release_speed,wall_s,args";
constexpr int kColumns = 29;  // the header's, args last

/// A tracking failure whose object was already this far off its held pose at
/// the end of the stabilisation (it moved at the release and was not brought
/// back) is counted apart from one that lagged the task [m, rad].
constexpr double kSettledPosition = 3e-3, kSettledAngle = 0.1;

/// Runs one trial (in a child process) and returns its CSV row.
std::string runTrial(const Trial& t) {
  const auto start = std::chrono::steady_clock::now();
  inhand_sim::ExperimentConfig config;
  const inhand_sim::ParsedArgs parsed = inhand_sim::parseExperimentArgs(t.args, &config);
  std::string reason;
  inhand_sim::ExperimentResult r;
  if (!parsed.ok) {
    reason = "bad arguments: " + parsed.error;
  } else {
    config.csv_path.clear();  // no per-cycle log: replay the trial with the demo for that
    const auto model = inhand::shadowHand<double>();
    r = inhand_sim::runExperiment(model, config);
  }
  double metric = 0, bound = 0, max_pos = 0, max_angle = 0, settled_pos = 0, settled_angle = 0;
  bool success = parsed.ok && r.ok && r.bad_outputs == 0 && r.phases.size() == 2;
  if (parsed.ok && !r.ok) reason = r.dropped ? "dropped" : r.message;
  if (r.bad_outputs > 0) reason = "non-finite or out-of-limit command";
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
      bound = positionBound(t);
    } else if (t.task == "rotate") {
      metric = p.rms_task;
      bound = 0.02;
    } else {  // waypoints: position and orientation, as fractions of their bounds
      metric = std::max(p.rms_position / positionBound(t), p.rms_angle / 0.02);
      bound = 1;
    }
    if (success && !(metric <= bound)) {
      success = false;
      reason = "tracking";
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream row;
  std::string args = quoted(t.args);
  for (char& c : args)
    if (c == '"') c = '\'';
  row << t.index << "," << t.seed << "," << t.object << "," << t.task << "," << t.noise << ","
      << int(t.tactile) << "," << int(t.dropouts) << "," << t.fault << "," << int(success) << ","
      << (success ? "" : reason) << "," << int(r.dropped) << "," << fmt(metric) << "," << fmt(bound) << ","
      << fmt(1e3 * max_pos) << "," << fmt(max_angle) << "," << r.stale_cycles_injected << ","
      << r.stale_cycles_reported << "," << r.hidden_contacts << ","
      << int((r.flags_seen & inhand::kFlagContactLost) != 0) << "," << r.bad_outputs << "," << r.worst_status
      << "," << fmt(r.grasp.imbalance) << "," << fmt(r.grasp.net_normal_force) << "," << fmt(1e3 * settled_pos) << ","
      << fmt(settled_angle) << "," << fmt(1e3 * r.palm_shift) << "," << fmt(r.release_speed) << "," << fmt(wall, "%.1f") << ",\"" << args << "\"";
  return row.str();
}

/// A parsed row of trials.csv (what the summary needs).
struct Row {
  Trial trial;
  bool success = false, crashed = false;
  std::string reason;
  double metric = 0, bound = 0;
  double settled_position = 0, settled_angle = 0;  ///< [m, rad]
  int stale_injected = 0, stale_reported = 0, hidden_contacts = 0, bad_outputs = 0;
  bool contact_lost = false;
};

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

int main(int argc, char** argv) {
  Options o;
  const auto fail = [](const std::string& m) {
    std::fprintf(stderr, "08_campaign: %s (see --help)\n", m.c_str());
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
      inhand_sim::ExperimentConfig probe;
      const inhand_sim::ParsedArgs parsed = inhand_sim::parseExperimentArgs(o.demo_args, &probe);
      const bool own = std::find(o.demo_args.begin(), o.demo_args.end(), "--out") != o.demo_args.end();
      if (!parsed.ok || parsed.help || own)
        return fail("--demo-args: " + (parsed.ok ? std::string("--help and --out are the campaign's") : parsed.error));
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
      if (end == v.c_str() || *end != '\0' || !(m > 0 && m <= 10)) return fail("--oracle-grip needs a margin in (0, 10]");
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
      if (!subsetOf(o.objects, {"sphere", "cylinder", "box", "ellipsoid"}))
        return fail("--objects: unknown object");
    } else if (arg == "--tasks") {
      o.tasks = split(v);
      if (!subsetOf(o.tasks, {"translate", "rotate", "waypoints"})) return fail("--tasks: unknown task");
    } else if (arg == "--noise") {
      o.noise = split(v);
      if (!subsetOf(o.noise, {"0", "1", "2"})) return fail("--noise needs levels from 0,1,2");
    } else if (arg == "--faults") {
      o.faults = split(v);
      if (!subsetOf(o.faults, {"none", "stale", "impulse", "mass", "stuck"}))
        return fail("--faults: unknown fault");
    } else if (arg == "--tactile" || arg == "--dropouts") {
      (arg == "--tactile" ? o.tactile : o.dropouts) = split(v);
      if (!subsetOf(arg == "--tactile" ? o.tactile : o.dropouts, {"off", "on"}))
        return fail(arg + " needs off,on");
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
  if (stat(rows_dir.c_str(), &st) != 0 && mkdir(rows_dir.c_str(), 0755) != 0)
    return fail("cannot create " + rows_dir);

  std::vector<Trial> trials;
  for (int k = 0; k < o.trials; ++k) trials.push_back(draw(o, o.first + k));
  std::printf("08_campaign: %d trials (first %d, seed %llu) on %d processes -> %s\n", o.trials, o.first,
              o.seed, o.jobs, o.out.c_str());
  std::fflush(stdout);

  // A pool of child processes, one trial each: a crash loses one trial, not the campaign.
  const auto wall0 = std::chrono::steady_clock::now();
  std::map<pid_t, std::size_t> running;
  std::vector<int> exit_code(trials.size(), 0);
  std::size_t next = 0, done = 0;
  while (done < trials.size()) {
    while (next < trials.size() && int(running.size()) < o.jobs) {
      const pid_t pid = fork();
      if (pid < 0) return fail("fork failed");
      if (pid == 0) {
        const std::string row = runTrial(trials[next]);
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
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // Collect the rows.
  std::ofstream csv(o.out + "/trials.csv");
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
      csv << trials[i].index << "," << trials[i].seed << "," << trials[i].object << "," << trials[i].task
          << "," << trials[i].noise << "," << int(trials[i].tactile) << "," << int(trials[i].dropouts) << ","
          << trials[i].fault << ",0," << r.reason << std::string(kColumns - 10, ',') << "\""
          << quoted(trials[i].args) << "\"\n";
    }
    rows.push_back(r);
  }
  csv.close();

  // Summary.
  std::ostringstream md;
  int ok = 0, crashes = 0, bad = 0, stale_expected = 0, stale_named = 0, lost_expected = 0, lost_named = 0;
  for (const auto& r : rows) {
    ok += r.success;
    crashes += r.crashed;
    bad += r.bad_outputs > 0;
    if (r.stale_injected >
        10) {  // older than max_sensor_age (10 ms) from the 11th cycle on (the 10th: rounding)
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
  md << "Command: `08_campaign";
  for (int i = 1; i < argc; ++i) {  // quoted where a shell would split or glob it
    const std::string a = argv[i];
    const bool plain = !a.empty() && a.find_first_of(" \t'\";*?$&|<>()") == std::string::npos;
    md << " " << (plain ? a : "'" + a + "'");
  }
  md << "`\n\n";
  {
    std::string flags;
    for (const auto& w : setupArgs(o.setup)) flags += (flags.empty() ? "" : " ") + w;
    md << "Setup: " << o.setup << " (" << (flags.empty() ? "07_paper_experiment's defaults" : "`" + flags + "`")
       << " on every trial, before the options that follow it)\n\n";
  }
  md << "- success: " << ok << " / " << rows.size() << " (" << pct(ok, int(rows.size())) << ")\n";
  md << "- crashes: " << crashes << "; trials with a non-finite or out-of-limit command: " << bad << "\n";
  md << "- trials given stale data for more than max_sensor_age (10 cycles) whose every cycle beyond it "
        "returned kStaleInput (within one cycle): "
     << stale_named << " / " << stale_expected << "\n";
  md << "- trials with a contact unreported after the grasp (dropouts) that raised kFlagContactLost: "
     << lost_named << " / " << lost_expected << "\n";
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
       << " had the object more than " << fmt(1e3 * kSettledPosition, "%.0f") << " mm or "
       << fmt(kSettledAngle, "%.1f")
       << " rad off its held pose at the end of the stabilisation (moved at the release and not brought "
          "back); "
       << other << " other\n\n";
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
  md << "\n### Failed trials (replay: `build/examples/07_paper_experiment ARGS --out DIR`)\n\n";
  for (const auto& r : rows)
    if (!r.success)
      md << "- trial " << r.trial.index << " (" << r.trial.object << ", " << r.trial.task << ", noise "
         << r.trial.noise << "x, fault " << r.trial.fault << "): " << r.reason << " — `"
         << quoted(r.trial.args) << "`\n";
  std::ofstream(o.out + "/summary.md") << md.str();
  std::printf("%s", md.str().c_str());
  std::printf("wrote %s/trials.csv and %s/summary.md\n", o.out.c_str(), o.out.c_str());
  if (crashes > 0 || bad > 0 || stale_named != stale_expected || lost_named != lost_expected) return 1;
  if (o.require_success && ok != int(rows.size())) return 1;
  return 0;
}
