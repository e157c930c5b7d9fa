#pragma once
// What main knows of a subcommand: its CLI11 app, how to run it once parsed, and which of
// its options take values that may start with a minus sign. Each subcommand's file has one
// add_..._command function that makes this, owning the subcommand's options (as CLI11's
// subcommands-in-files example does), so adding a subcommand is one line in main.

#include <functional>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace iglic::cli {

struct Subcommand {
  CLI::App* command{};
  /// Runs the subcommand with the options parsed into it; returns the exit status.
  std::function<int()> run{};
  /// Options whose values may be negative numbers ("--psi2 -pi/4"; angle_arguments.h).
  std::vector<std::string_view> negative_value_options{};
};

}  // namespace iglic::cli
