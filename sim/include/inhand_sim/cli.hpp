// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The experiment's command line (paper_experiment's options), shared by
/// the demo and the trial campaign: a campaign trial is a command line, so
/// any trial can be replayed with the demo.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "inhand_sim/experiment.hpp"

namespace inhand_sim {

/// Outcome of parseExperimentArgs().
struct ParsedArgs {
  bool ok = false;                  ///< Every argument was understood.
  bool help = false;                ///< --help was given (stop, print the usage).
  std::string error;                ///< What was wrong (ok = false).
  std::string out_dir = "results";  ///< --out.
};

/// Applies the options in @p args (without the program name) to @p config.
/// Stops at the first bad one (ParsedArgs::error names it).
ParsedArgs parseExperimentArgs(const std::vector<std::string>& args, ExperimentOptions& config);

/// paper_experiment's --help text.
void printExperimentUsage(std::FILE* out);

}  // namespace inhand_sim
