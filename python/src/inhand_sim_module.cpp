// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// inhand_sim._core: the simulator's experiment and the campaign's draw, trial
// and report, the same compiled code as paper_experiment and campaign
// (python/inhand_sim/ wraps it: configs as dicts, results as dicts and NumPy
// arrays, the Dask runner). A configuration is a command line: the demo's
// parser validates it, so Python and the command line accept the same values.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign.hpp"
#include "inhand_sim/cli.hpp"
#include "inhand_sim/experiment.hpp"
#include "inhand_sim/stderr_filter.hpp"
#include "inhand_sim/summary.hpp"
#include "inhand_sim/verdict.hpp"

namespace py = pybind11;

namespace {

/// The campaign options of @p args, or ValueError with the parser's message.
inhand_campaign::Options campaignOptions(const std::vector<std::string>& args) {
  inhand_campaign::Options o;
  const inhand_campaign::CampaignArgs parsed = inhand_campaign::parseCampaignArgs(args, o);
  if (parsed.help || parsed.markdown) throw py::value_error("--help and --help-markdown are not campaign settings");
  if (!parsed.ok) throw py::value_error(parsed.error);
  return o;
}

/// The experiment of the command line @p args, or ValueError with the parser's message.
inhand_sim::ExperimentOptions experimentConfig(const std::vector<std::string>& args) {
  inhand_sim::ExperimentOptions config;
  const inhand_sim::ParsedArgs parsed = inhand_sim::parseExperimentArgs(args, config);
  if (parsed.help || parsed.markdown) throw py::value_error("--help and --help-markdown are not settings");
  if (!parsed.ok) throw py::value_error(parsed.error);
  return config;
}

py::dict trialDict(const inhand_campaign::Trial& t) {
  py::dict d;
  d["index"] = t.index;
  d["seed"] = t.seed;
  d["object"] = t.object;
  d["task"] = t.task;
  d["fault"] = t.fault;
  d["noise"] = t.noise;
  d["tactile"] = t.tactile;
  d["dropouts"] = t.dropouts;
  d["camera"] = t.camera;
  d["stale_cycles"] = t.stale_cycles;
  d["mass"] = t.mass;
  d["mu"] = t.mu;
  d["added_mass"] = t.added_mass;
  d["args"] = t.args;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "The compiled part of inhand_sim: experiments and campaign trials (use the inhand_sim package).";

  m.def(
      "check_experiment_args", [](const std::vector<std::string>& args) { (void)experimentConfig(args); },
      py::arg("args"),
      "Raises ValueError, naming the option, the value and its range, unless paper_experiment takes args.");

  m.def(
      "run_experiment",
      [](const std::vector<std::string>& args, const std::string& log_csv) {
        inhand_sim::ExperimentOptions config = experimentConfig(args);
        config.csv_path = log_csv;
        config.geometry_dir.clear();
        inhand_sim::ExperimentResult r;
        {
          py::gil_scoped_release release;
          r = inhand_sim::runExperiment(config);
        }
        const inhand_sim::Verdict verdict = inhand_sim::judgeRun(config, r);
        nlohmann::json v;
        v["pass"] = verdict.pass;
        v["summary"] = verdict.summary();
        v["checks"] = nlohmann::json::array();
        for (const auto& c : verdict.checks)
          v["checks"].push_back({{"name", c.name}, {"pass", c.pass}, {"detail", c.detail}});
        return py::make_tuple(inhand_sim::toJson(config, r, args), v.dump());
      },
      py::arg("args"), py::arg("log_csv") = "",
      "Runs paper_experiment's experiment for the command line args (ValueError for a bad one), writing the "
      "per-cycle log to log_csv unless empty. Returns (summary.json text, verdict JSON text).");

  m.def("experiment_options_markdown", &inhand_sim::experimentOptionsMarkdown,
        "paper_experiment's options as a Markdown table (docs/options.md).");
  m.def("campaign_usage", &inhand_campaign::campaignUsage, "The campaign's --help text.");

  m.def(
      "campaign_settings",
      [](const std::vector<std::string>& args) {
        const inhand_campaign::Options o = campaignOptions(args);
        py::dict d;
        d["trials"] = o.trials;
        d["first"] = o.first;
        d["seed"] = o.seed;
        d["jobs"] = o.jobs;
        d["out"] = o.out;
        d["render_failures"] = o.render_failures;
        d["require_success"] = o.require_success;
        return d;
      },
      py::arg("args"), "The run settings of campaign options args (ValueError for a bad one).");

  m.def(
      "draw_trials",
      [](const std::vector<std::string>& args) {
        const inhand_campaign::Options o = campaignOptions(args);
        py::list out;
        for (const inhand_campaign::Trial& t : inhand_campaign::drawTrials(o)) out.append(trialDict(t));
        return out;
      },
      py::arg("args"), "The trials the campaign options args draw: what each drew and its command line.");

  m.def(
      "run_trial",
      [](const std::vector<std::string>& args, int index) {
        const inhand_campaign::Options o = campaignOptions(args);
        const inhand_campaign::Trial t = inhand_campaign::drawTrial(o, index);
        py::gil_scoped_release release;
        inhand_sim::StderrFilter filter("campaign: trial " + std::to_string(index) + ": ");
        return inhand_campaign::runTrial(t);
      },
      py::arg("args"), py::arg("index"),
      "Trial index of the campaign options args, run in this process: its trials.csv row (the C++ runner's code).");

  m.def(
      "report_campaign",
      [](const std::vector<std::string>& args, const std::vector<int>& exit_codes, const std::string& command,
         double wall, int workers) {
        inhand_campaign::Options o = campaignOptions(args);
        o.jobs = workers;
        if (int(exit_codes.size()) != o.trials) throw py::value_error("report_campaign: one exit code per trial");
        const std::vector<inhand_campaign::Trial> trials = inhand_campaign::drawTrials(o);
        py::gil_scoped_release release;
        return inhand_campaign::reportCampaign(o, trials, exit_codes, command, wall);
      },
      py::arg("args"), py::arg("exit_codes"), py::arg("command"), py::arg("wall"), py::arg("workers"),
      "trials.csv, the failures' keyframes and summary.md from OUT/rows/<index>.csv (exit code 0: its row is "
      "there; workers: the processes the trials ran on); prints the summary and returns the campaign's exit "
      "status (the C++ runner's report).");
}
