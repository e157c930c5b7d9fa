#pragma once
// What the commands that read objects and write records (analyze, robust, plan) share:
// their --input-format, -f/--format and -o/--output options, and the choice of both
// formats from them, with the same words and the same defaults everywhere.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "iglic/io/object_reader.h"
#include "iglic/io/result_writer.h"

namespace iglic::cli {

/// Adds --input-format (json, jsonl), -f/--format (text, csv, jsonl, json) and -o/--output.
void add_object_io_options(CLI::App& command, std::optional<std::string>& input_format,
                           std::optional<std::string>& format, std::optional<std::string>& output);

/// The formats of a run over objects.
struct ObjectRunFormats {
  io::ObjectInputFormat input{io::ObjectInputFormat::json};
  io::OutputFormat output{io::OutputFormat::json};
};

/// The input's format (the one named, else the extension's) and the output's (the one
/// named, else the input's: a JSON document gives one, JSON Lines give JSON Lines); empty,
/// after saying why, where the input's format cannot be told: a usage error.
std::optional<ObjectRunFormats> object_run_formats(const std::string& input,
                                                   const std::optional<std::string>& input_format,
                                                   const std::optional<std::string>& format);

}  // namespace iglic::cli
