#pragma once
// `iglic robust`: objects with two fingers, each placed on the support and sampled under
// normal errors in where the fingers touch, how their normals point and where the weight
// acts (core/position_errors.h): the share of each outcome with its 95% Wilson interval,
// and c2*'s percentiles over the samples that lift (docs/robustness.md).

#include <CLI/CLI.hpp>

#include "subcommand.h"

namespace iglic::cli {

/// Adds the `robust` subcommand to `app`.
Subcommand add_robust_command(CLI::App& app);

}  // namespace iglic::cli
