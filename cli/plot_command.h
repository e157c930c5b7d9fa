#pragma once
// `iglic plot`: classify every grasp of a file (CSV, JSON Lines or a {"grasps": [...]} JSON
// document) and draw it on the Initial Grasp Liftability Chart, with each grasp's own
// curve C.

#include <CLI/CLI.hpp>

#include "subcommand.h"

namespace iglic::cli {

/// Adds the `plot` subcommand to `app`.
Subcommand add_plot_command(CLI::App& app);

}  // namespace iglic::cli
