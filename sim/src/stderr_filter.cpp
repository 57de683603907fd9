// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/stderr_filter.hpp"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <vector>

namespace inhand_sim {

namespace {

/// The line finish() writes to tell the reader to stop.
const char* const kEndMark = "\x01inhand-stderr-filter-end\x01";

/// Writes all of @p text to @p fd (retrying on EINTR and short writes).
void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += std::size_t(n);
  }
}

}  // namespace

std::string StderrFilter::form(const std::string& line) {
  std::string out;
  for (std::size_t i = 0; i < line.size();) {
    if (!std::isdigit(static_cast<unsigned char>(line[i]))) {
      out += line[i++];
      continue;
    }
    // A number: digits, a fraction, an exponent (its sign kept in the text before it).
    while (i < line.size() && (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.')) ++i;
    if (i + 1 < line.size() && (line[i] == 'e' || line[i] == 'E') &&
        (std::isdigit(static_cast<unsigned char>(line[i + 1])) || line[i + 1] == '-' || line[i + 1] == '+')) {
      i += 2;
      while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
    }
    out += '#';
  }
  return out;
}

StderrFilter::StderrFilter(std::string prefix, int shown_per_form)
    : prefix_(std::move(prefix)), shown_per_form_(shown_per_form) {
  std::fflush(stderr);
  int fds[2];
  if (::pipe(fds) != 0) return;
  saved_fd_ = ::dup(STDERR_FILENO);
  if (saved_fd_ < 0 || ::dup2(fds[1], STDERR_FILENO) < 0) {
    if (saved_fd_ >= 0) ::close(saved_fd_);
    ::close(fds[0]);
    ::close(fds[1]);
    saved_fd_ = -1;
    return;
  }
  write_fd_ = fds[1];  // kept to send the end mark: children may hold fd 2 open
  read_fd_ = fds[0];
  try {
    reader_ = std::thread([this] { run(); });
  } catch (...) {
    ::dup2(saved_fd_, STDERR_FILENO);
    ::close(saved_fd_);
    ::close(read_fd_);
    ::close(write_fd_);
    saved_fd_ = read_fd_ = write_fd_ = -1;
    return;
  }
  active_ = true;
}

StderrFilter::~StderrFilter() { finish(); }

void StderrFilter::run() {
  std::vector<char> buffer(4096);
  std::string partial;
  while (true) {
    const ssize_t n = ::read(read_fd_, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the write end (fd 2) was restored: the end
    partial.append(buffer.data(), std::size_t(n));
    std::size_t start = 0;
    for (std::size_t at; (at = partial.find('\n', start)) != std::string::npos; start = at + 1) {
      const std::string line = partial.substr(start, at - start);
      const std::size_t mark = line.find(kEndMark);
      if (mark != std::string::npos) {
        if (mark > 0) take(line.substr(0, mark));
        return;
      }
      take(line);
    }
    partial.erase(0, start);
  }
  if (!partial.empty()) take(partial);
}

void StderrFilter::take(const std::string& line) {
  Seen& seen = forms_[form(line)];
  if (++seen.count <= shown_per_form_) {
    writeAll(saved_fd_, line + "\n");
    return;
  }
  seen.last = line;
  ++suppressed_;
}

void StderrFilter::finish() {
  if (!active_) return;
  active_ = false;
  std::fflush(stderr);
  ::dup2(saved_fd_, STDERR_FILENO);
  writeAll(write_fd_, std::string(kEndMark) + "\n");  // after everything written before it
  ::close(write_fd_);
  reader_.join();
  ::close(read_fd_);  // a child that still writes to the pipe gets EPIPE
  write_fd_ = read_fd_ = -1;
  for (const auto& [shape, seen] : forms_) {
    const long hidden = seen.count - shown_per_form_;
    if (hidden <= 0 || seen.last.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string last = seen.last;
    while (!last.empty() && (last.front() == ' ' || last.front() == '\t')) last.erase(0, 1);
    std::fprintf(stderr, "%s%ld more stderr line%s like this one not shown, the last: %s\n", prefix_.c_str(), hidden,
                 hidden == 1 ? "" : "s", last.c_str());
  }
  ::close(saved_fd_);
  saved_fd_ = -1;
}

}  // namespace inhand_sim
