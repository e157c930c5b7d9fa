#pragma once
// Runs the built iglic binary for end-to-end tests: arguments, standard input, and what it
// printed and returned. The binary's path comes from the build (IGLIC_BINARY).

#include <string>
#include <vector>

namespace iglic::testing {

struct ProcessResult {
  int exit_status{-1};  ///< The exit status, or 128 + signal number if killed by a signal.
  std::string standard_output{};
  std::string standard_error{};
};

/// Runs iglic with `arguments` (not including the program name), feeding `standard_input`,
/// from the working directory `directory` (the source tree's root when empty).
ProcessResult run_iglic(const std::vector<std::string>& arguments,
                        const std::string& standard_input = {},
                        const std::string& directory = {});

/// The source tree's root, for samples/ and tests/ files.
std::string source_root();

/// A fresh empty directory under the build tree for a test's files.
std::string make_scratch_directory(const std::string& test_name);

/// The whole content of a file ("" if it cannot be read).
std::string read_file(const std::string& path);

/// Writes `content` to `path`, replacing it.
void write_file(const std::string& path, const std::string& content);

}  // namespace iglic::testing
