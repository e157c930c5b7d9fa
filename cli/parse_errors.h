#pragma once
// What iglic says when CLI11 cannot take in a command line: one `iglic: ` line that names
// what was not understood (the unknown subcommand or option, the missing argument, the
// refused value) and the --help to read, in place of CLI11's own two lines. The exit
// status stays 1, a usage error.

#include <string>

#include <CLI/CLI.hpp>

namespace iglic::cli {

/// Gives `command` a hidden last positional that takes every argument the command has no
/// place for. CLI11 hands such arguments to the top-level app, which took an operand after
/// "--" for a subcommand or an option ("iglic classify -- x" said `unknown subcommand "x"`);
/// held here, they are refused as the command's own, by refuse_unexpected_arguments.
void collect_unexpected_arguments(CLI::App& command);

/// Throws a CLI::ExtrasError, which describe_parse_error words, when a subcommand parsed
/// from `app` holds an argument it had no place for.
void refuse_unexpected_arguments(const CLI::App& app);

/// The message for `error`, thrown by `app` (the top-level app) or one of its subcommands
/// while parsing, ending with a newline; as CLI::App::failure_message wants it.
std::string describe_parse_error(const CLI::App* app, const CLI::Error& error);

}  // namespace iglic::cli
