#pragma once
// `iglic plan`: for each object, sweep finger contacts along its reachable boundary,
// classify every pair (or triple), and print the best grasps for the wanted outcome,
// with the liftability map drawn on request (docs/planning.md).

#include <CLI/CLI.hpp>

#include "subcommand.h"

namespace iglic::cli {

/// Adds the `plan` subcommand to `app`.
Subcommand add_plan_command(CLI::App& app);

}  // namespace iglic::cli
