// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/summary.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

namespace inhand_sim {

std::vector<std::string> commandLineFromSummary(const std::string& path, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read " + path;
    return {};
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    error = path + " is not JSON";
    return {};
  }
  const auto it = j.find("command_line");
  if (it == j.end() || !it->is_array()) {
    error = path + " has no \"command_line\" list";
    return {};
  }
  std::vector<std::string> args;
  for (const auto& a : *it) {
    if (!a.is_string()) {
      error = path + ": \"command_line\" holds a non-string";
      return {};
    }
    args.push_back(a.get<std::string>());
  }
  error.clear();
  return args;
}

std::vector<std::string> withoutOutputOptions(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      ++i;  // and its value
      continue;
    }
    out.push_back(args[i]);
  }
  return out;
}

std::string makeDirectories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (!ec && std::filesystem::is_directory(path, ec)) return {};
  return "cannot create " + path + (ec ? ": " + ec.message() : std::string(": not a folder"));
}

}  // namespace inhand_sim
