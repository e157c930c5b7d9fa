#pragma once
// `iglic chart`: the Initial Grasp Liftability Chart alone, its curve family, optionally one
// ratio's region B4 shaded (Fig. 3).

#include <CLI/CLI.hpp>

#include "subcommand.h"

namespace iglic::cli {

/// Adds the `chart` subcommand to `app`.
Subcommand add_chart_command(CLI::App& app);

}  // namespace iglic::cli
