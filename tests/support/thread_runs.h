#pragma once
// For the tests of --threads: a run on several threads is the run on one, the same
// standard output byte for byte, the same messages in the same order, the same status.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/run_binary.h"

namespace iglic::testing {

inline void expect_same_run(const ProcessResult& one, const ProcessResult& many) {
  EXPECT_EQ(many.exit_status, one.exit_status);
  EXPECT_EQ(many.standard_output, one.standard_output);
  EXPECT_EQ(many.standard_error, one.standard_error);
}

/// Runs `arguments` (the input path or "-" among them) with one thread and with several,
/// feeding `input` to standard input, and expects the same run.
inline void expect_same_for_any_threads(std::vector<std::string> arguments,
                                        const std::string& input = {}) {
  arguments.insert(arguments.end(), {"--threads", "1"});
  const ProcessResult one = run_iglic(arguments, input);
  for (const char* threads : {"2", "8"}) {
    SCOPED_TRACE(std::string("threads ") + threads);
    arguments.back() = threads;
    expect_same_run(one, run_iglic(arguments, input));
  }
}

}  // namespace iglic::testing
