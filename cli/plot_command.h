#pragma once
// `iglic plot`: classify every grasp of a file (CSV, JSON Lines or a {"grasps": [...]} JSON
// document) and draw it on the Initial Grasp Liftability Chart, with each grasp's own
// curve C.

#include <string>

#include <CLI/CLI.hpp>

#include "chart_command.h"

namespace iglic::cli {

struct PlotOptions {
  std::string input{};  ///< A path, or "-" for standard input.
  std::optional<std::string> input_format{};
  ChartOutputOptions output{};
  bool keep_going{false};
};

/// Adds the `plot` subcommand to `app`, storing its options in `options`.
CLI::App& add_plot_command(CLI::App& app, PlotOptions& options);

/// Runs it; returns the exit status.
int run_plot(const PlotOptions& options);

}  // namespace iglic::cli
