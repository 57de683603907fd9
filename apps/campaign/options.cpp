// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The campaign's command line: one table of its options, from which the
// parser (CLI11), --help and the Markdown reference (docs/campaign_options.md,
// --help-markdown) all come.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "campaign.hpp"
#include "inhand_sim/cli.hpp"

namespace inhand_campaign {

namespace {

using inhand_sim::cli::join;
using inhand_sim::cli::num;

enum class Kind {
  kFlag,     ///< No value.
  kInteger,  ///< A whole number in [lo, hi].
  kReal,     ///< A finite number in [lo, hi].
  kList,     ///< Comma-separated items of words, each at most once, at least one.
  kWord,     ///< One of words.
  kText,     ///< Any non-empty text (checked by apply).
};

struct CampaignOption {
  std::string name, group, metavar, help;
  Kind kind = Kind::kFlag;
  double lo = 0, hi = 0;
  std::string unit;
  std::vector<std::string> words;
  /// Sets the option in @p o from its @p value (checked against the range
  /// first); returns an error, or empty.
  std::function<std::string(Options& o, const std::string& value)> apply;
  /// Its default, from a default Options.
  std::function<std::string(const Options&)> show;
};

std::string rangeText(const CampaignOption& c) {
  const std::string unit = c.unit.empty() ? "" : " " + c.unit;
  switch (c.kind) {
    case Kind::kInteger:
      return "{" + fmt(c.lo, "%.0f") + ", ..., " + fmt(c.hi, "%.0f") + "}" + unit;
    case Kind::kReal:
      return "(" + num(c.lo) + ", " + num(c.hi) + "]" + unit;
    case Kind::kList:
      return "items of " + join(c.words, ", ");
    case Kind::kWord:
      return join(c.words, ", ");
    default:
      return "";
  }
}

/// Empty, or what is wrong with @p text as a value of @p c.
std::string check(const CampaignOption& c, const std::string& text) {
  if (text.empty()) return "needs " + c.metavar;
  if (c.kind == Kind::kInteger || c.kind == Kind::kReal) {
    const bool integer = c.kind == Kind::kInteger;
    double x = 0;
    if (!inhand_sim::cli::parseNumber(text, integer, &x))
      return "'" + text + "' is not " + (integer ? "an integer" : "a finite number") + " (" + rangeText(c) + ")";
    const bool inside = integer ? x >= c.lo && x <= c.hi : x > c.lo && x <= c.hi;
    if (!inside) return c.metavar + " = " + text + " is outside " + rangeText(c);
    return {};
  }
  if (c.kind == Kind::kWord) {
    if (std::find(c.words.begin(), c.words.end(), text) == c.words.end())
      return "'" + text + "' is not one of " + join(c.words, ", ");
    return {};
  }
  if (c.kind == Kind::kList) {
    const std::vector<std::string> items = split(text);
    if (items.empty() || text.back() == ',') return "'" + text + "' needs " + c.metavar;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (std::find(c.words.begin(), c.words.end(), items[i]) == c.words.end())
        return "'" + items[i] + "' is not one of " + join(c.words, ", ");
      if (std::find(items.begin(), items.begin() + long(i), items[i]) != items.begin() + long(i))
        return "'" + items[i] + "' is listed twice";
    }
  }
  return {};
}

const char* kDraw = "draw";
const char* kRun = "run";
const char* kTrials = "every trial";
const char* kOutput = "output";

/// The fields every option has; the builders below add their kind's.
CampaignOption spec(const char* name, const char* group, const char* metavar, const char* help, Kind kind,
                    std::function<std::string(const Options&)> show) {
  CampaignOption c;
  c.name = name;
  c.group = group;
  c.metavar = metavar;
  c.help = help;
  c.kind = kind;
  c.show = std::move(show);
  return c;
}

CampaignOption flag(const char* name, const char* group, const char* help, bool Options::*member) {
  CampaignOption c = spec(name, group, "", help, Kind::kFlag,
                          [member](const Options& o) { return std::string(o.*member ? "on" : "off"); });
  c.apply = [member](Options& o, const std::string&) {
    o.*member = true;
    return std::string();
  };
  return c;
}

CampaignOption integer(const char* name, const char* group, const char* metavar, const char* help, double lo, double hi,
                       std::function<void(Options&, long long)> set, std::function<std::string(const Options&)> show) {
  CampaignOption c = spec(name, group, metavar, help, Kind::kInteger, std::move(show));
  c.lo = lo;
  c.hi = hi;
  c.apply = [set](Options& o, const std::string& v) {
    set(o, std::strtoll(v.c_str(), nullptr, 10));
    return std::string();
  };
  return c;
}

CampaignOption list(const char* name, const char* metavar, const char* help, std::vector<std::string> words,
                    std::vector<std::string> Options::*member) {
  CampaignOption c =
      spec(name, kDraw, metavar, help, Kind::kList, [member](const Options& o) { return join(o.*member); });
  c.words = std::move(words);
  c.apply = [member](Options& o, const std::string& v) {
    o.*member = split(v);
    return std::string();
  };
  return c;
}

CampaignOption word(const char* name, const char* help, std::vector<std::string> words, std::string Options::*member) {
  CampaignOption c = spec(name, kTrials, "NAME", help, Kind::kWord, [member](const Options& o) { return o.*member; });
  c.words = std::move(words);
  c.apply = [member](Options& o, const std::string& v) {
    o.*member = v;
    return std::string();
  };
  return c;
}

CampaignOption real(const char* name, const char* metavar, const char* unit, const char* help, double hi,
                    std::function<void(Options&, const std::string&)> set,
                    std::function<std::string(const Options&)> show) {
  CampaignOption c = spec(name, kTrials, metavar, help, Kind::kReal, std::move(show));
  c.unit = unit;
  c.lo = 0;
  c.hi = hi;
  c.apply = [set](Options& o, const std::string& v) {
    set(o, v);
    return std::string();
  };
  return c;
}

CampaignOption text(const char* name, const char* group, const char* metavar, const char* help,
                    std::function<std::string(Options&, const std::string&)> apply,
                    std::function<std::string(const Options&)> show) {
  CampaignOption c = spec(name, group, metavar, help, Kind::kText, std::move(show));
  c.apply = std::move(apply);
  return c;
}

/// A draw range "LO,HI" with lo <= LO <= HI <= hi into o.*lo_member, o.*hi_member.
CampaignOption range(const char* name, const char* help, double lo, double hi, double Options::*lo_member,
                     double Options::*hi_member) {
  CampaignOption c = spec(name, kDraw, "LO,HI", help, Kind::kText, [lo_member, hi_member](const Options& o) {
    return num(o.*lo_member) + "," + num(o.*hi_member);
  });
  c.apply = [=](Options& o, const std::string& v) {
    const std::vector<std::string> items = split(v);
    double x[2] = {0, 0};
    bool ok = items.size() == 2 && v.back() != ',';
    for (std::size_t i = 0; ok && i < 2; ++i) ok = inhand_sim::cli::parseNumber(items[i], false, &x[i]);
    if (!ok) return "'" + v + "' is not two numbers LO,HI";
    if (!(x[0] >= lo && x[0] <= x[1] && x[1] <= hi))
      return "'" + v + "' is not " + num(lo) + " <= LO <= HI <= " + num(hi);
    o.*lo_member = x[0];
    o.*hi_member = x[1];
    return std::string();
  };
  return c;
}

std::vector<CampaignOption> buildTable() {
  std::vector<CampaignOption> t;
  t.push_back(integer(
      "--trials", kDraw, "N", "number of trials", 1, 100000, [](Options& o, long long n) { o.trials = int(n); },
      [](const Options& o) { return std::to_string(o.trials); }));
  t.push_back(integer(
      "--first", kDraw, "K", "index of the first trial: trial k uses the seed S * 1000003 + k", 0, 900000,
      [](Options& o, long long n) { o.first = int(n); }, [](const Options& o) { return std::to_string(o.first); }));
  // S * 1000003 + k stays an exact integer for the demo's --seed (at most 2^53).
  t.push_back(integer(
      "--seed", kDraw, "S", "campaign seed", 0, 9000000000.0,
      [](Options& o, long long n) { o.seed = static_cast<unsigned long long>(n); },
      [](const Options& o) { return std::to_string(o.seed); }));
  t.push_back(
      list("--objects", "LIST", "objects drawn from", {"sphere", "cylinder", "box", "ellipsoid"}, &Options::objects));
  t.push_back(list("--tasks", "LIST", "tasks drawn from", {"translate", "rotate", "waypoints"}, &Options::tasks));
  t.push_back(list("--noise", "LIST", "contact noise levels drawn from (times the paper's 0.5 cm / 0.3 N)",
                   {"0", "1", "2"}, &Options::noise));
  t.push_back(list("--faults", "LIST", "faults drawn from (one per trial, injected in phase 2)",
                   {"none", "stale", "impulse", "mass", "stuck"}, &Options::faults));
  t.push_back(range("--mass", "the object's mass is drawn from U(LO, HI) [kg]", 0.001, 5, &Options::mass_lo,
                    &Options::mass_hi));
  t.push_back(range("--friction",
                    "the object's static friction mu_s is drawn from U(LO, HI); its sliding friction is 0.8 mu_s", 0.05,
                    3, &Options::mu_lo, &Options::mu_hi));
  t.push_back(list("--tactile", "LIST", "the tactile array drawn from", {"off", "on"}, &Options::tactile));
  t.push_back(
      list("--dropouts", "LIST", "contact dropouts (P 0.002, 5 cycles) drawn from", {"off", "on"}, &Options::dropouts));
  t.push_back(list("--camera", "LIST",
                   "the object pose drawn from: off, exact every cycle; on, the demo's --camera (30 Hz, 50 ms late, "
                   "1 mm and 0.02 rad of noise) through the controller's object estimator",
                   {"off", "on"}, &Options::camera));
  t.push_back(word("--setup",
                   "the hand and grip of every trial (before the options below, which win): rated, --servo 8,0.06 "
                   "--grip 2.5 (servos four times stiffer and twice as damped as the harness's, and a grip rated for "
                   "the drawn loads: a friction margin mu 6 F / (m g) of 2 at their corner, 300 g and mu 0.4); demo, "
                   "paper_experiment's defaults (servos of 2 N m/rad, the paper's 1 N)",
                   {"rated", "demo"}, &Options::setup));
  t.push_back(word("--engine",
                   "the physics engine of every trial (paper_experiment --engine): simbody, the reference, or mujoco",
                   {"simbody", "mujoco"}, &Options::engine));
  t.push_back(text(
      "--hand", kTrials, "NAME|FILE",
      "the hand of every trial (paper_experiment --hand): shadow, allegro, three_finger, or a hand description "
      "file or the URDF it lies beside (docs/simulation.md, hand description files)",
      [](Options& o, const std::string& v) {
        inhand_sim::SimHand hand;
        std::string error;
        if (!inhand_sim::findSimHand(v, hand, error)) return error;
        o.hand = v;
        return std::string();
      },
      [](const Options& o) { return o.hand; }));
  t.push_back(flag("--grip-adapt", kTrials, "every trial with paper_experiment --grip-adapt (grip adaptation)",
                   &Options::grip_adapt));
  t.push_back(flag("--cold-start", kTrials,
                   "every trial with paper_experiment --cold-start (the controller starts from the measured angles)",
                   &Options::cold_start));
  t.push_back(real(
      "--grip", "F", "N", "every trial with paper_experiment --grip F (desired normal force per finger)", 20,
      [](Options& o, const std::string& v) { o.grip = v; },
      [](const Options& o) { return o.grip.empty() ? std::string("the setup's") : o.grip; }));
  t.push_back(real(
      "--oracle-grip", "M", "",
      "a diagnostic, not a controller: each trial's --grip from its drawn mass m and friction mu, max(1, M m g / "
      "(6 mu)) N, for a friction margin mu 6 F / (m g) of at least M (overrides --grip and the setup's grip; a "
      "--grip in --demo-args comes later and wins; the weight a mass fault adds is not counted)",
      10, [](Options& o, const std::string& v) { o.oracle_margin = std::strtod(v.c_str(), nullptr); },
      [](const Options& o) { return o.oracle_margin > 0 ? num(o.oracle_margin) : std::string("off"); }));
  t.push_back(text(
      "--demo-args", kTrials, "'A B'",
      "more paper_experiment options for every trial, e.g. '--load-comp' (checked by the demo's parser first; "
      "the draws do not change; --out, --from-summary and the help options are the campaign's or the demo's own)",
      [](Options& o, const std::string& v) {
        std::stringstream ss(v);
        std::string item;
        o.demo_args.clear();
        while (ss >> item) o.demo_args.push_back(item);
        inhand_sim::ExperimentOptions probe;
        const inhand_sim::ParsedArgs parsed = inhand_sim::parseExperimentArgs(o.demo_args, probe);
        const bool own = std::find(o.demo_args.begin(), o.demo_args.end(), "--out") != o.demo_args.end();
        if (parsed.help || parsed.markdown || own)
          return std::string("--help, --help-markdown and --out are the campaign's");
        return parsed.ok ? std::string() : parsed.error;
      },
      [](const Options&) { return std::string("none"); }));
  t.push_back(integer(
      "--jobs", kRun, "J", "parallel processes (0: the number of cores)", 0, 256,
      [](Options& o, long long n) { o.jobs = int(n); },
      [](const Options&) { return std::string("0 (the number of cores)"); }));
  t.push_back(integer(
      "--render-failures", kRun, "N",
      "replay at most N failed trials with the geometry log and render their keyframes into DIR/failures/trial_K/ (K "
      "the trial's index) "
      "(scripts/render_run.py), linked from summary.md; 0: none",
      0, 10000, [](Options& o, long long n) { o.render_failures = int(n); },
      [](const Options& o) { return std::to_string(o.render_failures); }));
  t.push_back(flag("--require-success", kRun, "exit 1 unless every trial succeeds (regression tests)",
                   &Options::require_success));
  t.push_back(text(
      "--out", kOutput, "DIR",
      "write DIR/trials.csv and DIR/summary.md (and each trial's row in DIR/rows; DIR and its missing parents are "
      "created)",
      [](Options& o, const std::string& v) {
        o.out = v;
        return std::string();
      },
      [](const Options& o) { return o.out; }));
  CampaignOption max_force = real(
      "--max-finger-force", "F", "N",
      "the report's per-finger maximum: a draw counts as holdable when the grasp's desired-force shares, scaled "
      "until the largest is F, carry the drawn weight with friction margin mu_s sum f / (m g) >= 1.5 (the "
      "trials do not see it)",
      50, [](Options& o, const std::string& v) { o.max_finger_force = std::strtod(v.c_str(), nullptr); },
      [](const Options& o) { return num(o.max_finger_force); });
  max_force.group = kOutput;
  t.push_back(max_force);
  // Read before the parser (parseCampaignArgs).
  CampaignOption markdown =
      spec("--help-markdown", kOutput, "", "print the options as Markdown (docs/campaign_options.md) and exit",
           Kind::kFlag, [](const Options&) { return std::string("off"); });
  markdown.apply = [](Options&, const std::string&) { return std::string(); };
  t.push_back(markdown);
  return t;
}

const std::vector<CampaignOption>& table() {
  static const std::vector<CampaignOption> t = buildTable();
  return t;
}

std::string description(const CampaignOption& c, const Options& defaults) {
  std::string d = c.help;
  const std::string range = rangeText(c);
  if (!range.empty()) d += (c.kind == Kind::kWord ? "; one of " : c.kind == Kind::kList ? "; " : "; range ") + range;
  return d + "; default " + c.show(defaults);
}

const char* const kFooter =
    "A trial succeeds when it is grasped, never dropped, every command is finite and inside the joint limits, the "
    "controller is active and the tracking is within twice the experiments' tolerances (translate: y RMS 1 mm "
    "exact, 3 mm with noise, 2 mm with the tactile array; rotate: angle RMS 0.02 rad; waypoints: position RMS as "
    "translate and orientation RMS 0.02 rad). The campaign exits 2 on a bad command line, 1 when any trial crashes, "
    "commands a NaN or a target outside the limits, or its controller does not name a fault it can detect (stale "
    "data beyond max_sensor_age: kStaleInput; dropouts: kFlagContactLost), or with --require-success when any "
    "trial fails.";

struct ParseState {
  Options* options = nullptr;
};

void registerOptions(CLI::App& app, ParseState& state) {
  static const Options defaults;
  app.name("campaign");
  app.description(
      "campaign: N seeded trials of the paper's experiment (random object, grasp offset, task, sensing and fault), "
      "each a paper_experiment command line run in a child process; trials.csv and summary.md");
  app.footer(kFooter);
  app.get_formatter()->column_width(30);
  for (const CampaignOption& spec : table()) {
    CLI::Option* o = nullptr;
    if (spec.kind == Kind::kFlag) {
      o = app.add_flag_callback(
          spec.name, [&state, &spec] { (void)spec.apply(*state.options, std::string()); }, description(spec, defaults));
    } else {
      o = app.add_option(
          spec.name,
          [&state, &spec](const CLI::results_t& results) {
            const std::string text = results.empty() ? std::string() : results.front();
            std::string error = check(spec, text);
            if (error.empty()) error = spec.apply(*state.options, text);
            if (!error.empty()) throw CLI::ValidationError(spec.name, error);
            return true;
          },
          description(spec, defaults));
      o->type_name(spec.metavar)->expected(1);
    }
    o->group(spec.group)->trigger_on_parse();
  }
  app.set_help_flag("-h,--help", "print this help and exit")->group(kOutput);
}

}  // namespace

CampaignArgs parseCampaignArgs(const std::vector<std::string>& args, Options& o) {
  CampaignArgs r;
  if (inhand_sim::cli::has(args, "--help") || inhand_sim::cli::has(args, "-h")) {
    r.help = true;
    return r;
  }
  if (inhand_sim::cli::has(args, "--help-markdown")) {
    r.markdown = true;
    return r;
  }
  ParseState state;
  state.options = &o;
  {
    CLI::App app;
    registerOptions(app, state);
    r.error = inhand_sim::cli::parseInOrder(app, args);
    if (!r.error.empty()) return r;
  }
  if (double(o.first) + double(o.trials) > 1000003.0)
    r.error = "--first K + --trials N is at most 1000003 (trial k's seed is S * 1000003 + k)";
  r.ok = r.error.empty();
  return r;
}

std::string campaignUsage() {
  Options o;
  ParseState state;
  state.options = &o;
  CLI::App app;
  registerOptions(app, state);
  return app.help();
}

std::string campaignOptionsMarkdown() {
  static const Options defaults;
  const auto cell = inhand_sim::cli::markdownCell;
  std::ostringstream md;
  md << "# campaign's options\n\n"
     << "<!-- Generated by `build/apps/campaign --help-markdown` from the option table in apps/campaign/options.cpp; "
        "ctest app.campaign_options_doc_is_current fails when this file differs. Do not edit by hand. -->\n\n"
     << "The reliability campaign (`build/apps/campaign`, [reliability.md](reliability.md)) takes these options; each "
        "trial is a `paper_experiment` command line ([options.md](options.md)). One table in "
        "`apps/campaign/options.cpp` gives each option's value, range and default; the parser, `--help` and this "
        "page come from it. A value outside its range or of the wrong form, an unknown option or a missing value is "
        "refused with a message naming the option, the value and the range; the campaign exits 2.\n\n"
     << kFooter << "\n";
  std::string group;
  for (const CampaignOption& c : table()) {
    if (c.group != group) {
      group = c.group;
      md << "\n## " << group
         << "\n\n| Option | Value | Unit | Default | Range | Meaning |\n|---|---|---|---|---|---|\n";
    }
    md << "| `" << c.name << "` | " << (c.metavar.empty() ? "" : "`" + cell(c.metavar) + "`") << " | " << c.unit
       << " | " << cell(c.show(defaults)) << " | " << cell(rangeText(c)) << " | " << cell(c.help) << " |\n";
  }
  md << "| `-h`, `--help` |  |  |  |  | print the options and exit |\n";
  return md.str();
}

}  // namespace inhand_campaign
