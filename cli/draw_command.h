#pragma once
// `iglic draw`: the grasp diagram of one object, as the paper's Figs. 1, 6, 8 and 10 draw
// it: the object on its support, the forces, q and the motion squeezing starts, with its
// caption, and the chart small beside it with the grasp's P and curve C.

#include <CLI/CLI.hpp>

#include "subcommand.h"

namespace iglic::cli {

/// Adds the `draw` subcommand to `app`.
Subcommand add_draw_command(CLI::App& app);

}  // namespace iglic::cli
