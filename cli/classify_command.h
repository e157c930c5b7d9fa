#pragma once
// `iglic classify`: one grasp from flags, with its explanation, or a stream of grasps from
// CSV, JSON Lines or a JSON document.

#include <CLI/CLI.hpp>

#include "subcommand.h"

namespace iglic::cli {

/// Adds the `classify` subcommand to `app`.
Subcommand add_classify_command(CLI::App& app);

}  // namespace iglic::cli
