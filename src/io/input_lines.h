#pragma once
// What the readers of line-based input (CSV, JSON Lines) and the JSON document reader
// share: blank lines, how a line is named in messages, and how a failed read ends reading.

#include <cstddef>
#include <string>
#include <string_view>

#include "iglic/io/grasp_reader.h"
#include "iglic/io/streams.h"

namespace iglic::io {

/// True for a line of spaces and tabs only, which the readers pass over.
bool is_blank(std::string_view line);

/// A line as messages name it: `grasps.csv:17`.
std::string line_place(std::string_view source_name, std::size_t line);

/// How reading ends when `reader` could not read on: the input is invalid after a line
/// over the limit (LineReader::Status::too_long), unreadable after a failed read.
ReadOutcome line_failure(const LineReader& reader, LineReader::Status status,
                         std::string_view source_name);

/// How reading ends after a failed read: `grasps.json: cannot read: Input/output error`.
ReadOutcome read_failure(const LineReader& reader, std::string_view source_name);

}  // namespace iglic::io
