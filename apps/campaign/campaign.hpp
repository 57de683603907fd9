// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The reliability campaign in three parts: draw (draw.cpp: a seeded trial is
// a paper_experiment command line), run (run.cpp: each trial in a child
// process, judged against the campaign's bounds, one CSV row each) and report
// (report.cpp: trials.csv and summary.md). main.cpp reads the options and
// sequences them; the library inhand_campaign (all but main.cpp) is also what
// the Python module inhand_sim runs on Dask workers.
#pragma once

#include <string>
#include <vector>

namespace inhand_campaign {

/// The campaign's options (main.cpp's command line).
struct Options {
  int trials = 200, first = 0, jobs = 0;
  unsigned long long seed = 1;
  std::vector<std::string> objects{"sphere", "cylinder", "box", "ellipsoid"};
  std::vector<std::string> tasks{"translate", "rotate", "waypoints"};
  std::vector<std::string> noise{"0", "1", "2"};
  std::vector<std::string> faults{"none", "stale", "impulse", "mass", "stuck"};
  std::vector<std::string> tactile{"off", "on"}, dropouts{"off", "on"};
  std::vector<std::string> camera{"off"};  ///< --camera: the object pose exact (off) or from the camera model (on)
  double mass_lo = 0.01, mass_hi = 0.5;    ///< --mass: the object's mass is drawn from U(lo, hi) [kg]
  double mu_lo = 0.25, mu_hi = 1.2;        ///< --friction: its static friction from U(lo, hi) (sliding 0.8 of it)
  double max_finger_force = 5;             ///< --max-finger-force: the per-finger maximum of the holdability check [N]
  std::string out = "campaign";
  bool require_success = false;
  std::string setup = "rated";         ///< --setup: rated | demo
  std::string engine = "simbody";      ///< --engine: simbody | mujoco (every trial's --engine)
  std::string hand = "shadow";         ///< --hand: every trial's --hand
  bool grip_adapt = false;             ///< --grip-adapt for every trial
  bool cold_start = false;             ///< --cold-start for every trial
  std::string grip;                    ///< --grip F for every trial (empty: the setup's)
  double oracle_margin = 0;            ///< --oracle-grip M (0: off)
  std::vector<std::string> demo_args;  ///< --demo-args: appended to every trial's command line
  int render_failures = 20;            ///< --render-failures: keyframes of at most this many failed trials
};

/// One trial: what was drawn, and the command line that runs it.
struct Trial {
  int index = 0;
  unsigned long long seed = 0;
  std::string object, task, fault;
  int noise = 0;
  bool tactile = false, dropouts = false;
  bool camera = false;    ///< The object pose from the camera model (paper_experiment --camera).
  int stale_cycles = 0;   ///< for the detection check
  double mass = 0;        ///< Drawn mass [kg], as its --mass says.
  double mu = 0;          ///< Drawn static friction, as its --friction says.
  double added_mass = 0;  ///< The mass fault's added mass [kg] (0: none).
  std::vector<std::string> args;
};

/// A parsed row of trials.csv (what the summary needs).
struct Row {
  Trial trial;
  bool success = false, crashed = false;
  std::string reason;
  double metric = 0, bound = 0;
  double settled_position = 0, settled_angle = 0;  ///< [m, rad]
  int stale_injected = 0, stale_reported = 0, hidden_contacts = 0, bad_outputs = 0;
  bool contact_lost = false;
  /// Grip after the grasp: mean over the cycles of the sum of the force
  /// targets [N], the largest target of any finger [N], and the grasp's
  /// sum of desired forces over their largest (the total a grip can reach
  /// with every finger at most max_finger_force, per newton of that maximum).
  double grip_mean = 0, grip_max_finger = 0, share_ratio = 0;
  std::string pictures;  ///< Folder of its keyframes, relative to the campaign's (renderFailures()), or empty.
};

// --- options.cpp ------------------------------------------------------------
/// Outcome of parseCampaignArgs().
struct CampaignArgs {
  bool ok = false;        ///< Every argument was understood and is in range.
  bool help = false;      ///< --help was given.
  bool markdown = false;  ///< --help-markdown was given.
  std::string error;      ///< What was wrong: the option, the value and the range.
};
/// Applies the options in @p args (without the program name) to @p o, in
/// their order; stops at the first bad one. Never throws.
CampaignArgs parseCampaignArgs(const std::vector<std::string>& args, Options& o);
/// The campaign's --help text.
std::string campaignUsage();
/// The options as a Markdown reference (docs/campaign_options.md; --help-markdown).
std::string campaignOptionsMarkdown();

// --- draw.cpp ---------------------------------------------------------------
/// @p v printed with the printf format @p f.
std::string fmt(double v, const char* f = "%.6g");
/// The comma-separated items of @p text.
std::vector<std::string> split(const std::string& text);
/// True when @p items is not empty and each is one of @p allowed.
bool subsetOf(const std::vector<std::string>& items, const std::vector<std::string>& allowed);
/// @p args joined by spaces, an argument with a space, quote, ';' or '$' in single quotes.
std::string quoted(const std::vector<std::string>& args);
/// The paper_experiment options of --setup @p name (before the others).
std::vector<std::string> setupArgs(const std::string& name);
/// Trial @p index of the campaign @p o: its seed is o.seed * 1000003 + index.
Trial drawTrial(const Options& o, int index);
/// The campaign's trials: o.trials of them from index o.first.
std::vector<Trial> drawTrials(const Options& o);

// --- run.cpp ----------------------------------------------------------------
/// Runs one trial in this process and returns its CSV row (kColumns cells).
std::string runTrial(const Trial& t);
/// Runs @p trials on @p jobs child processes, trial k's row written to
/// rows_dir/<index>.csv; returns each trial's exit code (0: its row is
/// written; 128 + signal for a crash), or an empty vector when fork() fails.
std::vector<int> runTrials(const std::vector<Trial>& trials, int jobs, const std::string& rows_dir);

/// Replays up to @p max_count failed (not crashed) trials of @p rows with the
/// geometry log into out/failures/trial_<index>/ and renders their keyframes
/// there (scripts/render_run.py, Debian's /usr/bin/python3); sets each
/// one's Row::pictures. @return what could not be done (empty: all done).
std::string renderFailures(std::vector<Row>& rows, const std::string& out, int max_count);

// --- report.cpp -------------------------------------------------------------
/// The header of trials.csv.
extern const char* const kHeader;
/// The number of its columns (the command line, args, last).
constexpr int kColumns = 36;
/// Reads the rows of rows_dir, writes out/trials.csv (a crashed trial gets a
/// row with every column) and returns the rows.
std::vector<Row> collectRows(const std::vector<Trial>& trials, const std::vector<int>& exit_code,
                             const std::string& rows_dir, const std::string& out);
/// What the summary found: the campaign's own exit status follows it.
struct Summary {
  std::string markdown;  ///< summary.md
  int successes = 0, crashes = 0, bad_outputs = 0;
  int stale_expected = 0, stale_named = 0, lost_expected = 0, lost_named = 0;
};
/// Friction margin of the grasp's best grip within the per-finger maximum
/// @p max_finger_force: mu * max_finger_force * share_ratio / (m g), for the
/// drawn mass (with @p after_fault, plus the mass fault's) and friction.
double holdableMargin(const Row& r, double max_finger_force, bool after_fault);
/// The grip efficiency: mean total grip over the minimal total m g / mu that
/// holds the drawn object at friction margin 1 (0 without a grip).
double gripEfficiency(const Row& r);
/// The summary of @p rows (@p command: the campaign's command line as typed, @p wall: its wall time [s]).
Summary summarize(const Options& o, const std::vector<Row>& rows, const std::string& command, double wall);
/// The report of a campaign whose trials ran (each trial k's row in
/// o.out/rows/<index>.csv, @p exit_code as runTrials() returns it):
/// trials.csv, the failures' keyframes, summary.md (also printed). @return
/// the campaign's exit status: 1 when a trial crashed, commanded a NaN or a
/// target outside the limits, or a detectable fault went unnamed, or with
/// --require-success when any failed; else 0. The C++ runner (main.cpp) and
/// the Dask runner (python/inhand_sim/campaign.py) both end with it.
int reportCampaign(const Options& o, const std::vector<Trial>& trials, const std::vector<int>& exit_code,
                   const std::string& command, double wall);

}  // namespace inhand_campaign
