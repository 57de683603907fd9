// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The experiment's command line (paper_experiment's options), shared by
/// the demo and the trial campaign: a campaign trial is a command line, so
/// any trial can be replayed with the demo.
///
/// One table in cli.cpp describes every option: its name, value, unit,
/// default (read from ExperimentOptions' defaults), the range a real rig has
/// and the objects and tasks it applies to. The parser (CLI11), its --help,
/// the Markdown reference (docs/options.md, --help-markdown) and validate()
/// all come from that table.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "inhand_sim/experiment.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace inhand_sim {

/// Outcome of parseExperimentArgs().
struct ParsedArgs {
  bool ok = false;                  ///< Every argument was understood.
  bool help = false;                ///< --help was given (stop, print the usage).
  bool markdown = false;            ///< --help-markdown was given (stop, print experimentOptionsMarkdown()).
  bool extreme = false;             ///< --allow-extreme: values outside the rig ranges were accepted.
  std::string error;                ///< What was wrong (ok = false): the option, the value and the allowed range.
  std::string out_dir = "results";  ///< --out.
};

/// Applies the options in @p args (without the program name) to @p config,
/// in their order (a later option overrides an earlier one, e.g. --kpp after
/// --paper-law). Stops at the first bad one (ParsedArgs::error names it):
/// a value of the wrong form or outside its range, an unknown option, a
/// missing value, or an option that does not apply to the chosen object or
/// task. Never throws.
ParsedArgs parseExperimentArgs(const std::vector<std::string>& args, ExperimentOptions& config);

/// paper_experiment's --help text.
void printExperimentUsage(std::FILE* out);

/// The options as a Markdown reference (docs/options.md; --help-markdown).
std::string experimentOptionsMarkdown();

/// Which ranges validate() checks.
enum class OptionBounds {
  kRig,     ///< The ranges of a real rig (the command line's, without --allow-extreme).
  kDomain,  ///< What the simulator takes at all: right sign, finite, integers where needed.
};

/// The problems of @p config (empty: none) against the option table's ranges,
/// one message per value out of range, naming the option that sets it, e.g.
/// "--mass: M = 1e-09 is outside [0.001, 2] kg". For configurations built in
/// code: the command line's checks for library users of inhand::sim.
std::vector<std::string> validate(const ExperimentOptions& config, OptionBounds bounds = OptionBounds::kRig);

/// Building blocks of the command lines (the demo's here, the campaign's in
/// apps/campaign/options.cpp).
namespace cli {
/// Whether @p args holds @p word.
bool has(const std::vector<std::string>& args, const char* word);
/// @p items joined by @p sep.
std::string join(const std::vector<std::string>& items, const std::string& sep = ",");
/// @p x as an iostream prints it (6 significant digits: "0.5", "1e+06").
std::string num(double x);
/// Parses @p text into @p x: decimal numbers only (no hex, inf, nan,
/// spaces), with @p integer no point or exponent. @return false (x
/// unspecified) for anything else or a value that is not finite.
bool parseNumber(const std::string& text, bool integer, double* x);
/// @p text with '|' escaped, for a cell of a Markdown table.
std::string markdownCell(const std::string& text);
/// Parses @p args (in their order: CLI11 takes them last first) with @p app,
/// whose callbacks throw CLI::ValidationError on a bad value. Returns the
/// error, naming the option (empty: parsed). Never throws.
std::string parseInOrder(CLI::App& app, const std::vector<std::string>& args);
}  // namespace cli

}  // namespace inhand_sim
