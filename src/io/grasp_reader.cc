#include "iglic/io/grasp_reader.h"

#include <utility>

#include "chart_settings_reader.h"
#include "grasp_record_reader.h"
#include "json_stream.h"
#include "iglic/io/text_quote.h"

namespace iglic::io {

std::optional<InputFormat> input_format_from_path(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) {
    return std::nullopt;
  }
  const std::string_view extension = path.substr(dot + 1);
  if (extension == "csv") return InputFormat::csv;
  if (extension == "jsonl" || extension == "ndjson") return InputFormat::jsonl;
  if (extension == "json") return InputFormat::json;
  return std::nullopt;
}

std::optional<InputFormat> input_format_from_name(std::string_view name) {
  if (name == "csv") return InputFormat::csv;
  if (name == "jsonl") return InputFormat::jsonl;
  if (name == "json") return InputFormat::json;
  return std::nullopt;
}

std::optional<InputFormat> choose_input_format(std::string_view path,
                                               const std::optional<std::string>& named,
                                               std::string& why) {
  const std::optional<InputFormat> format =
      named ? input_format_from_name(*named) : input_format_from_path(path);
  if (format) return format;
  if (named) {
    why = "unknown input format " + quote_for_message(*named) + " (csv, jsonl or json)";
  } else if (path == "-") {
    why = "cannot tell the format of standard input: give --input-format csv, jsonl or json";
  } else {
    why = "cannot tell the format of " + std::string(path) +
          " from its extension (.csv, .jsonl, .json): give --input-format";
  }
  return std::nullopt;
}

std::string_view input_format_name(InputFormat format) {
  switch (format) {
    case InputFormat::csv: return "csv";
    case InputFormat::jsonl: return "jsonl";
    case InputFormat::json: return "json";
  }
  return "";
}

ReadOutcome read_grasps(LineReader& reader, InputFormat format, std::string_view source_name,
                        GraspVisitor& visitor) {
  if (format == InputFormat::csv) return read_grasp_table(reader, source_name, visitor);
  // One warning per unknown key, whether in the document or in a grasp.
  UnknownKeyWarnings warnings(
      [&visitor](std::string_view message) { visitor.on_warning(message); });
  GraspJsonReader grasps(visitor, warnings);
  if (format == InputFormat::jsonl) return read_json_lines(reader, source_name, grasps);
  ChartSettingsReader settings;
  ReadOutcome outcome =
      read_json_document(reader, source_name, "grasps", grasps, settings, warnings);
  if (outcome.kind == ReadOutcome::Kind::finished) {
    outcome.settings = std::move(settings.settings());
  }
  return outcome;
}

}  // namespace iglic::io
