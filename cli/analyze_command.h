#pragma once
// `iglic analyze`: objects with their fingers, read as a stream, each placed on the
// support and analysed: two fingers on the chart, three or more exactly (docs/objects.md).

#include <CLI/CLI.hpp>

#include "subcommand.h"

namespace iglic::cli {

/// Adds the `analyze` subcommand to `app`.
Subcommand add_analyze_command(CLI::App& app);

}  // namespace iglic::cli
