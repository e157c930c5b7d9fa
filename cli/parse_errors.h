#pragma once
// What iglic says when CLI11 cannot take in a command line: one `iglic: ` line that names
// what was not understood (the unknown subcommand or option, the missing argument, the
// refused value) and the --help to read, in place of CLI11's own two lines. The exit
// status stays 1, a usage error.

#include <string>

#include <CLI/CLI.hpp>

namespace iglic::cli {

/// The message for `error`, thrown by `app` (the top-level app) or one of its subcommands
/// while parsing, ending with a newline; as CLI::App::failure_message wants it.
std::string describe_parse_error(const CLI::App* app, const CLI::Error& error);

}  // namespace iglic::cli
