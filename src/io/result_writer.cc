#include "iglic/io/result_writer.h"

#include <algorithm>
#include <array>

#include "iglic/io/explain.h"
#include "iglic/core/number_format.h"
#include "iglic/io/number_text.h"
#include "iglic/io/record_fields.h"
#include "iglic/io/text_quote.h"
#include "text_escapes.h"
#include "writer_output.h"

namespace iglic::io {
namespace {

// The values of a row, field by field: value(index) for the field kRecordFields[index],
// index being a std::integral_constant (see for_each_record_field).
struct HeaderRow {
  FieldValue value(auto index) const { return FieldValue::of_text(kRecordFields[index].name); }
};

struct ResultRow {
  const GraspInput& input;
  const LiftabilityResult& result;
  FieldValue value(auto index) const {
    constexpr auto value_of = kRecordFields[index].value;
    return value_of(input, result);
  }
};

struct ErrorRow {
  const RecordError& error;
  FieldValue value(auto index) const {
    constexpr auto value_of = kRecordFields[index].error_row_value;
    return value_of(error);
  }
};

// A CSV cell: an unknown value is an empty cell.
void append_csv_value(std::string& out, const FieldValue& value) {
  switch (value.kind) {
    case FieldValue::Kind::unknown: break;
    case FieldValue::Kind::number: append_number(out, value.number); break;
    case FieldValue::Kind::text: append_csv_text(out, value.text); break;
  }
}

// The row's cells, separated by commas.
void append_csv_cells(std::string& out, const auto& row) {
  for_each_record_field([&](auto index) {
    if (index > 0) out += ',';
    append_csv_value(out, row.value(index));
  });
}

class CsvWriter : public ResultWriter {
 public:
  CsvWriter(WriterOutput output, bool error_column)
      : output_(output), error_column_(error_column) {}

  void begin() override {
    if (output_.rows_only()) return;
    std::string& out = output_.text();
    append_csv_cells(out, HeaderRow{});
    if (error_column_) out.append(",").append(kErrorField);
    out += '\n';
  }

  void write(const GraspInput& input, const LiftabilityResult& result) override {
    std::string& out = output_.text();
    append_csv_cells(out, ResultRow{input, result});
    if (error_column_) out += ',';
    out += '\n';
    output_.maybe_flush();
  }

  void write_error(const RecordError& error) override {
    std::string& out = output_.text();
    append_csv_cells(out, ErrorRow{error});
    if (error_column_) {
      out += ',';
      append_csv_text(out, error.message);
    }
    out += '\n';
    output_.maybe_flush();
  }

  void write_formatted(std::string_view row) override {
    output_.text().append(row);
    output_.maybe_flush();
  }

 private:
  WriterOutput output_;
  bool error_column_;
};

// A JSON value: an unknown one is null.
void append_json_value(std::string& out, const FieldValue& value) {
  switch (value.kind) {
    case FieldValue::Kind::unknown: out.append("null"); break;
    case FieldValue::Kind::number: append_number(out, value.number); break;
    case FieldValue::Kind::text: append_json_string(out, value.text); break;
  }
}

// `{"name":` for the first field, `,"psi1":` for the others: how each field's key opens
// its part of a JSON record, made at compile time so that it is one append per field.
template <std::size_t index>
constexpr auto kJsonKey = [] {
  constexpr std::string_view name = kRecordFields[index].name;
  std::array<char, name.size() + 4> text{};
  text[0] = index == 0 ? '{' : ',';
  text[1] = '"';
  std::copy(name.begin(), name.end(), text.begin() + 2);
  text[name.size() + 2] = '"';
  text[name.size() + 3] = ':';
  return text;
}();

// The row as a JSON object, still open: a key per field.
void append_json_fields(std::string& out, const auto& row) {
  for_each_record_field([&](auto index) {
    constexpr auto& key = kJsonKey<index>;
    out.append(key.data(), key.size());
    append_json_value(out, row.value(index));
  });
}

// One JSON object per record, for JSON Lines and, with separators, the JSON document.
void append_json_record(std::string& out, const GraspInput& input,
                        const LiftabilityResult& result) {
  append_json_fields(out, ResultRow{input, result});
  out += '}';
}

void append_json_error(std::string& out, const RecordError& error) {
  append_json_fields(out, ErrorRow{error});
  out.append(",\"").append(kErrorField).append("\":");
  append_json_string(out, error.message);
  out += '}';
}

class JsonLinesWriter : public ResultWriter {
 public:
  explicit JsonLinesWriter(WriterOutput output) : output_(output) {}
  void write(const GraspInput& input, const LiftabilityResult& result) override {
    append_json_record(output_.text(), input, result);
    output_.text() += '\n';
    output_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    append_json_error(output_.text(), error);
    output_.text() += '\n';
    output_.maybe_flush();
  }
  void write_formatted(std::string_view row) override {
    output_.text().append(row);
    output_.maybe_flush();
  }

 private:
  WriterOutput output_;
};

// {"grasps": [ ... ]}, one record a line, so it streams like the others and still reads
// back as the input of `classify` and `plot`.
class JsonDocumentWriter : public ResultWriter {
 public:
  explicit JsonDocumentWriter(WriterOutput output) : output_(output) {}
  void begin() override {
    if (!output_.rows_only()) output_.text().append("{\"grasps\": [");
  }
  void write(const GraspInput& input, const LiftabilityResult& result) override {
    separate();
    append_json_record(output_.text(), input, result);
    output_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    separate();
    append_json_error(output_.text(), error);
    output_.maybe_flush();
  }
  bool puts_text_between_rows() const override { return true; }
  void write_formatted(std::string_view row) override {
    separate();
    output_.text().append(row);
    output_.maybe_flush();
  }
  void end() override {
    if (!output_.rows_only()) output_.text().append(first_ ? "]}\n" : "\n]}\n");
  }

 private:
  void separate() {
    if (output_.rows_only()) return;
    output_.text().append(first_ ? "\n" : ",\n");
    first_ = false;
  }
  WriterOutput output_;
  bool first_{true};
};

class TextWriter : public ResultWriter {
 public:
  explicit TextWriter(WriterOutput output) : output_(output) {}
  void write(const GraspInput& input, const LiftabilityResult& result) override {
    separate();
    output_.text().append(explain_classification(input, result));
    output_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    separate();
    output_.text().append("error: " + error.message + "\noutcome: error\n");
    output_.maybe_flush();
  }
  bool puts_text_between_rows() const override { return true; }
  void write_formatted(std::string_view row) override {
    separate();
    output_.text().append(row);
    output_.maybe_flush();
  }

 private:
  void separate() {
    if (output_.rows_only()) return;
    if (!first_) output_.text() += '\n';
    first_ = false;
  }
  WriterOutput output_;
  bool first_{true};
};

std::unique_ptr<ResultWriter> make_writer(OutputFormat format, WriterOutput output,
                                          bool error_column) {
  switch (format) {
    case OutputFormat::text: return std::make_unique<TextWriter>(output);
    case OutputFormat::csv: return std::make_unique<CsvWriter>(output, error_column);
    case OutputFormat::jsonl: return std::make_unique<JsonLinesWriter>(output);
    case OutputFormat::json: return std::make_unique<JsonDocumentWriter>(output);
  }
  return nullptr;
}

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
  return make_writer(format, WriterOutput(sink), error_column);
}

std::unique_ptr<ResultWriter> make_result_row_writer(OutputFormat format, std::string& rows,
                                                     bool error_column) {
  return make_writer(format, WriterOutput(rows), error_column);
}

}  // namespace iglic::io
