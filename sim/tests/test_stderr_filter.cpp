// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The stderr filter (inhand_sim/stderr_filter.hpp): lines of one form past
// the first few are counted, not printed; other lines pass in their order.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "inhand_sim/stderr_filter.hpp"

namespace {

using inhand_sim::StderrFilter;

TEST(StderrFilter, FormReplacesEveryNumber) {
  EXPECT_EQ(StderrFilter::form("  At t = 5.45907e-05, mxstep steps taken"), "  At t = #, mxstep steps taken");
  EXPECT_EQ(StderrFilter::form("h = 3.12903E+10 and 17 more"), "h = # and # more");
  EXPECT_EQ(StderrFilter::form("[CPODES ERROR]  CPode"), "[CPODES ERROR]  CPode");
  EXPECT_EQ(StderrFilter::form("x-1.5"), "x-#");
}

// What reaches fd 2 while the filter lives: repeated lines are counted, a
// summary line per form follows at the end.
TEST(StderrFilter, RepeatedLinesAreCountedNotPrinted) {
  char path[] = "/tmp/inhand_stderr_XXXXXX";
  const int file = mkstemp(path);
  ASSERT_GE(file, 0);
  std::fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  ASSERT_GE(saved, 0);
  ASSERT_GE(dup2(file, STDERR_FILENO), 0);
  long suppressed = 0;
  {
    StderrFilter filter("test: ", 2);
    EXPECT_TRUE(filter.active());
    for (int i = 0; i < 10; ++i) std::fprintf(stderr, "At t = %d.5, mxstep steps taken\n", i);
    std::fprintf(stderr, "a message of its own\n");
    std::fprintf(stderr, "no newline at the end");
    filter.finish();
    suppressed = filter.suppressed();
  }
  std::fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  close(file);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path);
  EXPECT_EQ(suppressed, 8);
  EXPECT_EQ(text.str(),
            "At t = 0.5, mxstep steps taken\n"
            "At t = 1.5, mxstep steps taken\n"
            "a message of its own\n"
            "no newline at the end\n"
            "test: 8 more stderr lines like this one not shown, the last: At t = 9.5, mxstep steps taken\n");
}

}  // namespace
