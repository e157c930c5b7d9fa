#include "input_lines.h"

#include <cstring>

namespace iglic::io {

bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t") == std::string_view::npos;
}

std::string line_place(std::string_view source_name, std::size_t line) {
  return std::string(source_name) + ":" + std::to_string(line);
}

ReadOutcome line_failure(const LineReader& reader, LineReader::Status status,
                         std::string_view source_name) {
  if (status == LineReader::Status::too_long) {
    return {ReadOutcome::Kind::invalid, line_place(source_name, reader.line_number()) +
                                            ": line longer than " +
                                            std::to_string(kLongestLine) + " bytes"};
  }
  return read_failure(reader, source_name);
}

ReadOutcome read_failure(const LineReader& reader, std::string_view source_name) {
  return {ReadOutcome::Kind::unreadable,
          std::string(source_name) + ": cannot read: " + std::strerror(reader.read_errno())};
}

}  // namespace iglic::io
