// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Repeated messages on stderr counted instead of printed: the integrator
/// (Simbody's CPodes) prints a message of its own for each failed step, which
/// a run that the simulator cannot resolve repeats until the watchdog ends it.
#pragma once

#include <map>
#include <string>
#include <thread>

namespace inhand_sim {

/// While it lives, the process's stderr (file descriptor 2) goes through a
/// pipe to a reader thread that copies each line to the real stderr unless
/// lines of the same form (the same text with every number replaced) have
/// already been shown @p shown_per_form times; those are counted. At the end
/// (destruction) it restores stderr and prints one line per suppressed form:
/// how many were not shown and the last of them. Lines reach stderr as they
/// are written (no line is held back except a partial one until its newline).
/// If the pipe or the thread cannot be set up, stderr is left as it is
/// (active() is false). One per process at a time; not copyable.
class StderrFilter {
 public:
  /// @param prefix starts each summary line, e.g. "paper_experiment: ".
  explicit StderrFilter(std::string prefix, int shown_per_form = 2);
  ~StderrFilter();
  StderrFilter(const StderrFilter&) = delete;
  StderrFilter& operator=(const StderrFilter&) = delete;

  /// stderr goes through the filter.
  bool active() const { return active_; }
  /// Restores stderr and prints the counts (the destructor does it too); idempotent.
  void finish();
  /// Lines counted and not shown so far (read after finish()).
  long suppressed() const { return suppressed_; }

  /// @p line with every number (digits, with a sign, point and exponent) as '#'.
  static std::string form(const std::string& line);

 private:
  void run();
  void take(const std::string& line);

  struct Seen {
    long count = 0;
    std::string last;
  };
  std::string prefix_;
  int shown_per_form_;
  int saved_fd_ = -1, read_fd_ = -1, write_fd_ = -1;
  bool active_ = false;
  long suppressed_ = 0;
  std::map<std::string, Seen> forms_;
  std::thread reader_;
};

}  // namespace inhand_sim
