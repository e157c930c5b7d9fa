#include "iglic/io/analysis_writer.h"

#include <array>
#include <string>
#include <string_view>

#include "iglic/core/number_format.h"
#include "iglic/io/analysis_fields.h"
#include "iglic/io/explain.h"
#include "text_escapes.h"
#include "writer_output.h"

namespace iglic::io {
namespace {

// A finger as the lists name it: by its name, or its index from 0.
std::string finger_text(const PlacedObject& object, std::size_t index) {
  const std::string& name = object.fingers[index].name;
  return name.empty() ? std::to_string(index) : name;
}

// The values of a row, field by field.
struct AnalysisRow {
  const ObjectAnalysis& analysis;
  AnalysisValue value(const AnalysisField& field) const { return field.value(analysis); }
};

struct ErrorRow {
  const RecordError& error;
  AnalysisValue value(const AnalysisField& field) const { return field.error_row_value(error); }
};

// CSV: a point is two columns, a witness three, every other field one.
void append_csv_header(std::string& out, bool error_column) {
  bool first = true;
  const auto column = [&](std::string_view name, std::string_view suffix) {
    if (!first) out += ',';
    first = false;
    out.append(name).append(suffix);
  };
  for (const AnalysisField& field : kAnalysisFields) {
    switch (field.kind) {
      case AnalysisFieldKind::point:
        column(field.name, "_x");
        column(field.name, "_y");
        break;
      case AnalysisFieldKind::forces:
        column(field.name, "_finger_forces");
        column(field.name, "_c3");
        column(field.name, "_c4");
        break;
      default: column(field.name, ""); break;
    }
  }
  if (error_column) out.append(",").append(kErrorField);
  out += '\n';
}

// The cell text of a list value.
std::string csv_list(const AnalysisValue& value) {
  std::string text;
  if (value.kind == AnalysisValue::Kind::warnings) {
    for (const ContactWarning& warning : value.analysis->warnings) {
      if (!text.empty()) text.append("; ");
      text.append(describe(warning));
    }
  } else if (value.kind == AnalysisValue::Kind::pairs) {
    const PlacedObject& object = value.analysis->object;
    for (const FingerPair& pair : value.analysis->fingers->rule.pairs) {
      if (!text.empty()) text += ';';
      text.append(finger_text(object, pair.first)).append("+");
      text.append(finger_text(object, pair.second)).append(":");
      text.append(outcome_name(outcome_of(pair.analysis)));
    }
  }
  return text;
}

void append_csv_cells(std::string& out, const auto& row) {
  bool first = true;
  const auto separate = [&] {
    if (!first) out += ',';
    first = false;
  };
  for (const AnalysisField& field : kAnalysisFields) {
    const AnalysisValue value = row.value(field);
    const bool known = value.kind != AnalysisValue::Kind::unknown;
    switch (field.kind) {
      case AnalysisFieldKind::point:
        separate();
        if (known) append_number(out, value.point.x);
        separate();
        if (known) append_number(out, value.point.y);
        continue;
      case AnalysisFieldKind::forces:
        separate();
        if (known) {
          for (std::size_t i = 0; i < value.forces->finger_forces.size(); ++i) {
            if (i > 0) out += ';';
            append_number(out, value.forces->finger_forces[i]);
          }
        }
        separate();
        if (known) append_number(out, value.forces->contact_3);
        separate();
        if (known) append_number(out, value.forces->contact_4);
        continue;
      default: break;
    }
    separate();
    switch (value.kind) {
      case AnalysisValue::Kind::unknown: break;
      case AnalysisValue::Kind::number: append_number(out, value.number); break;
      case AnalysisValue::Kind::text: append_csv_text(out, value.text); break;
      case AnalysisValue::Kind::boolean: out.append(value.boolean ? "true" : "false"); break;
      case AnalysisValue::Kind::point:
      case AnalysisValue::Kind::forces: break;  // written above
      case AnalysisValue::Kind::pairs:
      case AnalysisValue::Kind::warnings: append_csv_text(out, csv_list(value)); break;
    }
  }
}

class CsvWriter : public AnalysisWriter {
 public:
  CsvWriter(WriterOutput output, bool error_column)
      : output_(output), error_column_(error_column) {}
  void begin() override {
    if (!output_.rows_only()) append_csv_header(output_.text(), error_column_);
  }
  void write(const ObjectAnalysis& analysis) override {
    std::string& out = output_.text();
    append_csv_cells(out, AnalysisRow{analysis});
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

void append_json_point(std::string& out, const PlanarPoint& point) {
  out += '[';
  append_number(out, point.x);
  out += ',';
  append_number(out, point.y);
  out += ']';
}

void append_json_finger(std::string& out, const PlacedObject& object, std::size_t index) {
  const std::string& name = object.fingers[index].name;
  if (name.empty()) {
    out.append(std::to_string(index));
  } else {
    append_json_string(out, name);
  }
}

void append_json_value(std::string& out, const AnalysisValue& value) {
  switch (value.kind) {
    case AnalysisValue::Kind::unknown: out.append("null"); return;
    case AnalysisValue::Kind::number: append_number(out, value.number); return;
    case AnalysisValue::Kind::text: append_json_string(out, value.text); return;
    case AnalysisValue::Kind::boolean: out.append(value.boolean ? "true" : "false"); return;
    case AnalysisValue::Kind::point: append_json_point(out, value.point); return;
    case AnalysisValue::Kind::forces: {
      out.append("{\"finger_forces\":[");
      for (std::size_t i = 0; i < value.forces->finger_forces.size(); ++i) {
        if (i > 0) out += ',';
        append_number(out, value.forces->finger_forces[i]);
      }
      out.append("],\"c3\":");
      append_number(out, value.forces->contact_3);
      out.append(",\"c4\":");
      append_number(out, value.forces->contact_4);
      out += '}';
      return;
    }
    case AnalysisValue::Kind::pairs: {
      const PlacedObject& object = value.analysis->object;
      out += '[';
      bool first = true;
      for (const FingerPair& pair : value.analysis->fingers->rule.pairs) {
        if (!first) out += ',';
        first = false;
        out.append("{\"fingers\":[");
        append_json_finger(out, object, pair.first);
        out += ',';
        append_json_finger(out, object, pair.second);
        out.append("],\"outcome\":");
        append_json_string(out, outcome_name(outcome_of(pair.analysis)));
        out += '}';
      }
      out += ']';
      return;
    }
    case AnalysisValue::Kind::warnings: {
      out += '[';
      bool first = true;
      for (const ContactWarning& warning : value.analysis->warnings) {
        if (!first) out += ',';
        first = false;
        append_json_string(out, describe(warning));
      }
      out += ']';
      return;
    }
  }
}

// What goes before each field's value: `{"name":` for the first, `,"<name>":` after it,
// made once (and immutable after, so threads share them).
const std::array<std::string, kAnalysisFields.size()>& json_field_prefixes() {
  static const std::array<std::string, kAnalysisFields.size()> prefixes = [] {
    std::array<std::string, kAnalysisFields.size()> made;
    for (std::size_t i = 0; i < made.size(); ++i) {
      made[i].append(i == 0 ? "{\"" : ",\"").append(kAnalysisFields[i].name).append("\":");
    }
    return made;
  }();
  return prefixes;
}

// The row as a JSON object, still open: a key per field.
void append_json_fields(std::string& out, const auto& row) {
  const auto& prefixes = json_field_prefixes();
  for (std::size_t i = 0; i < kAnalysisFields.size(); ++i) {
    out.append(prefixes[i]);
    append_json_value(out, row.value(kAnalysisFields[i]));
  }
}

void append_json_record(std::string& out, const ObjectAnalysis& analysis) {
  append_json_fields(out, AnalysisRow{analysis});
  out += '}';
}

void append_json_error(std::string& out, const RecordError& error) {
  append_json_fields(out, ErrorRow{error});
  out.append(",\"").append(kErrorField).append("\":");
  append_json_string(out, error.message);
  out += '}';
}

class JsonLinesWriter : public AnalysisWriter {
 public:
  explicit JsonLinesWriter(WriterOutput output) : output_(output) {}
  void write(const ObjectAnalysis& analysis) override {
    append_json_record(output_.text(), analysis);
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

// {"analyses": [ ... ]}, one record a line, so it streams like the others.
class JsonDocumentWriter : public AnalysisWriter {
 public:
  explicit JsonDocumentWriter(WriterOutput output) : output_(output) {}
  void begin() override {
    if (!output_.rows_only()) output_.text().append("{\"analyses\": [");
  }
  void write(const ObjectAnalysis& analysis) override {
    separate();
    append_json_record(output_.text(), analysis);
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

class TextWriter : public AnalysisWriter {
 public:
  explicit TextWriter(WriterOutput output) : output_(output) {}
  void write(const ObjectAnalysis& analysis) override {
    separate();
    output_.text().append(explain_object_analysis(analysis));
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

std::unique_ptr<AnalysisWriter> make_writer(OutputFormat format, WriterOutput output,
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

std::unique_ptr<AnalysisWriter> make_analysis_writer(OutputFormat format, OutputSink& sink,
                                                     bool error_column) {
  return make_writer(format, WriterOutput(sink), error_column);
}

std::unique_ptr<AnalysisWriter> make_analysis_row_writer(OutputFormat format, std::string& rows,
                                                         bool error_column) {
  return make_writer(format, WriterOutput(rows), error_column);
}

}  // namespace iglic::io
