// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Replaying a run from its summary.json: the command line it records; and
/// the output folders the applications write into.
#pragma once

#include <string>
#include <vector>

namespace inhand_sim {

/// The arguments recorded in the summary.json at @p path (toJson()'s
/// "command_line"). On failure (no file, not JSON, no list of strings) returns
/// nothing and sets @p error.
std::vector<std::string> commandLineFromSummary(const std::string& path, std::string& error);

/// @p args without the output options (--out and its value): what a summary
/// records, so that a replay writes where it is told.
std::vector<std::string> withoutOutputOptions(const std::vector<std::string>& args);

/// Creates the folder @p path and its missing parents (an existing folder is
/// fine). Returns what went wrong, e.g. "cannot create a/b: Permission
/// denied", or empty. Never throws.
std::string makeDirectories(const std::string& path);

}  // namespace inhand_sim
