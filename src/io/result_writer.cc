#include "iglic/io/result_writer.h"

#include "iglic/io/explain.h"
#include "iglic/core/number_format.h"
#include "iglic/io/number_text.h"
#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

void append_optional_number(std::string& out, const std::optional<double>& value,
                            std::string_view unknown) {
  if (value) {
    append_number(out, *value);
  } else {
    out.append(unknown);
  }
}

// RFC 4180: a cell with a comma, quote or line break goes in quotes, quotes doubled.
void append_csv_text(std::string& out, std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out.append(text);
    return;
  }
  out += '"';
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

// A JSON string. The readers only pass on valid UTF-8, so only quotes, backslashes and
// control characters need escapes.
void append_json_string(std::string& out, std::string_view text) {
  out += '"';
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (byte < 0x20) {
          out += "\\u00";
          append_hex_digits(out, byte);
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

constexpr std::string_view kCsvHeader =
    "name,psi1,psi2,ratio,tg_ratio,outcome,n21,n23,n24,c2_star,c1_star";

class CsvWriter : public ResultWriter {
 public:
  CsvWriter(OutputSink& sink, bool error_column) : sink_(sink), error_column_(error_column) {}

  void begin() override {
    std::string& out = sink_.buffer();
    out.append(kCsvHeader);
    if (error_column_) out.append(",error");
    out += '\n';
  }

  void write(const GraspInput& input, const LiftabilityResult& result) override {
    std::string& out = sink_.buffer();
    if (input.name) append_csv_text(out, *input.name);
    out += ',';
    append_number(out, result.psi1);
    out += ',';
    append_number(out, result.psi2);
    out += ',';
    append_number(out, input.grasp.ratio);
    out += ',';
    append_optional_number(out, input.grasp.tg_ratio, "");
    out += ',';
    out.append(outcome_name(result.outcome));
    out += ',';
    append_optional_number(out, result.n21, "");
    out += ',';
    append_number(out, result.n23);
    out += ',';
    append_optional_number(out, result.n24, "");
    out += ',';
    append_optional_number(out, result.c2_star, "");
    out += ',';
    append_optional_number(out, result.c1_star, "");
    if (error_column_) out += ',';
    out += '\n';
    sink_.maybe_flush();
  }

  void write_error(const RecordError& error) override {
    std::string& out = sink_.buffer();
    if (error.name) append_csv_text(out, *error.name);
    out.append(",,,,,error,,,,,");
    if (error_column_) {
      out += ',';
      append_csv_text(out, error.message);
    }
    out += '\n';
    sink_.maybe_flush();
  }

 private:
  OutputSink& sink_;
  bool error_column_;
};

// One JSON object per record, for JSON Lines and, with separators, the JSON document.
void append_json_record(std::string& out, const GraspInput& input,
                        const LiftabilityResult& result) {
  out.append("{\"name\":");
  if (input.name) {
    append_json_string(out, *input.name);
  } else {
    out.append("null");
  }
  out.append(",\"psi1\":");
  append_number(out, result.psi1);
  out.append(",\"psi2\":");
  append_number(out, result.psi2);
  out.append(",\"ratio\":");
  append_number(out, input.grasp.ratio);
  out.append(",\"tg_ratio\":");
  append_optional_number(out, input.grasp.tg_ratio, "null");
  out.append(",\"outcome\":\"");
  out.append(outcome_name(result.outcome));
  out.append("\",\"n21\":");
  append_optional_number(out, result.n21, "null");
  out.append(",\"n23\":");
  append_number(out, result.n23);
  out.append(",\"n24\":");
  append_optional_number(out, result.n24, "null");
  out.append(",\"c2_star\":");
  append_optional_number(out, result.c2_star, "null");
  out.append(",\"c1_star\":");
  append_optional_number(out, result.c1_star, "null");
  out += '}';
}

void append_json_error(std::string& out, const RecordError& error) {
  out.append("{\"name\":");
  if (error.name) {
    append_json_string(out, *error.name);
  } else {
    out.append("null");
  }
  out.append(
      ",\"psi1\":null,\"psi2\":null,\"ratio\":null,\"tg_ratio\":null,\"outcome\":\"error\","
      "\"n21\":null,\"n23\":null,\"n24\":null,\"c2_star\":null,\"c1_star\":null,\"error\":");
  append_json_string(out, error.message);
  out += '}';
}

class JsonLinesWriter : public ResultWriter {
 public:
  explicit JsonLinesWriter(OutputSink& sink) : sink_(sink) {}
  void write(const GraspInput& input, const LiftabilityResult& result) override {
    append_json_record(sink_.buffer(), input, result);
    sink_.buffer() += '\n';
    sink_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    append_json_error(sink_.buffer(), error);
    sink_.buffer() += '\n';
    sink_.maybe_flush();
  }

 private:
  OutputSink& sink_;
};

// {"grasps": [ ... ]}, one record a line, so it streams like the others and still reads
// back as the input of `classify` and `plot`.
class JsonDocumentWriter : public ResultWriter {
 public:
  explicit JsonDocumentWriter(OutputSink& sink) : sink_(sink) {}
  void begin() override { sink_.buffer().append("{\"grasps\": ["); }
  void write(const GraspInput& input, const LiftabilityResult& result) override {
    separate();
    append_json_record(sink_.buffer(), input, result);
    sink_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    separate();
    append_json_error(sink_.buffer(), error);
    sink_.maybe_flush();
  }
  void end() override { sink_.buffer().append(first_ ? "]}\n" : "\n]}\n"); }

 private:
  void separate() {
    sink_.buffer().append(first_ ? "\n" : ",\n");
    first_ = false;
  }
  OutputSink& sink_;
  bool first_{true};
};

class TextWriter : public ResultWriter {
 public:
  explicit TextWriter(OutputSink& sink) : sink_(sink) {}
  void write(const GraspInput& input, const LiftabilityResult& result) override {
    separate();
    sink_.buffer().append(explain_classification(input, result));
    sink_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    separate();
    sink_.buffer().append("error: " + error.message + "\noutcome: error\n");
    sink_.maybe_flush();
  }

 private:
  void separate() {
    if (!first_) sink_.buffer() += '\n';
    first_ = false;
  }
  OutputSink& sink_;
  bool first_{true};
};

}  // namespace

std::optional<OutputFormat> output_format_from_name(std::string_view name) {
  if (name == "text") return OutputFormat::text;
  if (name == "csv") return OutputFormat::csv;
  if (name == "jsonl") return OutputFormat::jsonl;
  if (name == "json") return OutputFormat::json;
  return std::nullopt;
}

OutputFormat output_format_for(InputFormat format) {
  switch (format) {
    case InputFormat::csv: return OutputFormat::csv;
    case InputFormat::jsonl: return OutputFormat::jsonl;
    case InputFormat::json: return OutputFormat::json;
  }
  return OutputFormat::csv;
}

std::unique_ptr<ResultWriter> make_result_writer(OutputFormat format, OutputSink& sink,
                                                 bool error_column) {
  switch (format) {
    case OutputFormat::text: return std::make_unique<TextWriter>(sink);
    case OutputFormat::csv: return std::make_unique<CsvWriter>(sink, error_column);
    case OutputFormat::jsonl: return std::make_unique<JsonLinesWriter>(sink);
    case OutputFormat::json: return std::make_unique<JsonDocumentWriter>(sink);
  }
  return nullptr;
}

}  // namespace iglic::io
