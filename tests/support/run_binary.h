#pragma once
// Runs the built iglic binary for end-to-end tests: arguments, standard input, and what it
// printed and returned. The binary's path comes from the build (IGLIC_BINARY).

#include <sys/types.h>

#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace iglic::testing {

struct ProcessResult {
  int exit_status{-1};  ///< The exit status, or 128 + signal number if killed by a signal.
  std::string standard_output{};
  std::string standard_error{};
  std::size_t standard_output_lines{};  ///< Newlines written to standard output.
  long peak_resident_kib{};  ///< The process's peak resident memory (getrusage), KiB.
};

/// Runs iglic with `arguments` (not including the program name), feeding `standard_input`,
/// from the working directory `directory` (the source tree's root when empty).
ProcessResult run_iglic(const std::vector<std::string>& arguments,
                        const std::string& standard_input = {},
                        const std::string& directory = {});

/// A running iglic that a test drives step by step: standard input written piece by piece,
/// standard output read line by line or closed early, signals sent. While it writes
/// input it also drains both outputs, so no pipe fills and blocks.
class IglicProcess {
 public:
  struct Options {
    std::string directory{};  ///< Working directory; the source tree's root when empty.
    /// Standard output goes to this file (such as /dev/full) instead of a pipe.
    std::string standard_output_path{};
    /// Keep only the byte and line counts of standard output, for outputs too large to hold.
    bool count_output_only{false};
    /// RLIMIT_FSIZE for the process in bytes, set before any input is written, so that
    /// writing a file past it fails (EFBIG) as on a full disk. SIGXFSZ is ignored.
    std::optional<std::size_t> file_size_limit{};
  };

  IglicProcess(const std::vector<std::string>& arguments, const Options& options);
  IglicProcess(const IglicProcess&) = delete;
  IglicProcess& operator=(const IglicProcess&) = delete;
  ~IglicProcess();  // kills and reaps a process still running

  /// Writes `data` to standard input. False once iglic has closed it.
  bool write_input(std::string_view data);
  void close_input();
  /// The next line of standard output, without its newline; empty at the end of output.
  std::optional<std::string> read_output_line();
  /// Closes the reading end of standard output, as `| head -1` does once it has its line.
  void close_output();
  void send_signal(int signal_number);
  /// Closes standard input, reads both outputs to their end and waits for the process.
  ProcessResult wait();

 private:
  void read_ready(bool block);
  void read_from(int& fd, bool is_output);

  pid_t pid_{-1};
  int input_fd_{-1};
  int output_fd_{-1};
  int error_fd_{-1};
  bool count_output_only_{false};
  std::size_t line_start_{0};
  ProcessResult result_{};
};

/// The source tree's root, for samples/ and tests/ files.
std::string source_root();

/// A fresh empty directory under the build tree for a test's files.
std::string make_scratch_directory(const std::string& test_name);

/// The lines of `text`, without their newlines (a last line without one counts too).
std::vector<std::string> lines_of(const std::string& text);

/// Runs `command` with /bin/sh; returns its wait status (0: exited with 0) and puts its
/// standard output in `output`. For the tools that check output files (xmllint, pdfinfo).
int run_shell(const std::string& command, std::string& output);

/// The whole content of a file ("" if it cannot be read).
std::string read_file(const std::string& path);

/// Writes `content` to `path`, replacing it.
void write_file(const std::string& path, const std::string& content);

/// An unnamed temporary file holding `text`, open for reading from its start: the input
/// of a reader under test. Removed when it goes.
class TextInput {
 public:
  explicit TextInput(std::string_view text);
  ~TextInput();
  TextInput(const TextInput&) = delete;
  TextInput& operator=(const TextInput&) = delete;

  int fd() const;

 private:
  std::FILE* file_;
};

}  // namespace iglic::testing
