// JSON Lines, a record a line, read by the stream's walk (json_stream_handler.h): from a
// LineReader, or from blocks of lines read ahead.

#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "input_lines.h"
#include "json_stream.h"
#include "json_stream_handler.h"

namespace iglic::io {
namespace {

using Json = nlohmann::json;

// One line of JSON Lines, not blank. A line that is not a JSON object is one bad record;
// the next line starts afresh. Returns false where the reader stops.
bool read_json_line(StreamHandler& handler, JsonRecordReader& records, std::string_view line,
                    std::size_t line_number) {
  if (const std::optional<bool> handled = records.read_plain_line(line)) return *handled;
  handler.start_line(line_number);
  return Json::sax_parse(line.begin(), line.end(), &handler)
             ? records.hand_over()
             : records.hand_over_unreadable(handler.invalid_place(), handler.invalid_problem());
}

}  // namespace

ReadOutcome read_json_lines(LineReader& reader, std::string_view source_name,
                            JsonRecordReader& records) {
  StreamHandler handler(StreamHandler::Mode::lines, nullptr, source_name, records);
  std::string_view line;
  LineReader::Status status;
  while ((status = reader.next_line(line)) == LineReader::Status::line) {
    if (is_blank(line)) continue;
    if (!read_json_line(handler, records, line, reader.line_number())) {
      return {ReadOutcome::Kind::stopped, {}};
    }
  }
  if (status != LineReader::Status::end) return line_failure(reader, status, source_name);
  return {};
}

class JsonLineBlockReader::Handler : public StreamHandler {
 public:
  using StreamHandler::StreamHandler;
};

JsonLineBlockReader::JsonLineBlockReader(std::string_view source_name, JsonRecordReader& records)
    : records_(records),
      handler_(std::make_unique<Handler>(StreamHandler::Mode::lines, nullptr, source_name,
                                         records)) {}

JsonLineBlockReader::~JsonLineBlockReader() = default;

bool JsonLineBlockReader::read(const LineBlock& block) {
  std::string_view rest = block.text;
  std::size_t line_number = block.first_line;
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    const std::string_view line = rest.substr(0, end);
    rest.remove_prefix(end == std::string_view::npos ? rest.size() : end + 1);
    if (!is_blank(line) && !read_json_line(*handler_, records_, line, line_number)) return false;
    ++line_number;
  }
  return true;
}

}  // namespace iglic::io
