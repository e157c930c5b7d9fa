#pragma once
// `iglic classify`: one grasp from flags, with its explanation, or a stream of grasps from
// CSV, JSON Lines or a JSON document.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace iglic::cli {

struct ClassifyOptions {
  std::optional<std::string> psi1{};      ///< Angle text, as given.
  std::optional<std::string> psi2{};
  std::optional<std::string> ratio{};
  std::optional<std::string> tg_ratio{};
  std::optional<std::string> input{};     ///< A path, or "-" for standard input.
  std::optional<std::string> input_format{};
  std::optional<std::string> format{};
  std::optional<std::string> output{};    ///< A path; standard output when absent or "-".
  bool keep_going{false};
};

/// Adds the `classify` subcommand to `app`, storing its options in `options`.
CLI::App& add_classify_command(CLI::App& app, ClassifyOptions& options);

/// Runs it; returns the exit status.
int run_classify(const ClassifyOptions& options);

}  // namespace iglic::cli
