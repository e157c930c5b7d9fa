#include "iglic/io/robustness_writer.h"

#include <optional>
#include <string>
#include <vector>

#include "iglic/core/number_format.h"
#include "text_escapes.h"
#include "writer_output.h"

namespace iglic::io {
namespace {

// A field's value: a whole number, a double, a word, or unknown.
struct FieldValue {
  enum class Kind { unknown, count, number, text } kind{Kind::unknown};
  std::uint64_t count{};
  double number{};
  std::string_view text{};
};

FieldValue count_value(std::uint64_t count) { return {FieldValue::Kind::count, count, 0.0, {}}; }
FieldValue number_value(double number) { return {FieldValue::Kind::number, 0, number, {}}; }
FieldValue text_value(std::string_view text) { return {FieldValue::Kind::text, 0, 0.0, text}; }
FieldValue optional_number(const std::optional<double>& number) {
  return number ? number_value(*number) : FieldValue{};
}

struct Field {
  std::string name;
  FieldValue value;
};

// The fields in their order (the header's comment), with the record's values; for an
// error row (record null) the name alone is known.
std::vector<Field> fields_of(const RobustnessRecord* record, std::string_view error_name) {
  std::vector<Field> fields;
  fields.push_back({"name", text_value(record ? record->name : error_name)});
  const auto add = [&](std::string name, FieldValue value) {
    fields.push_back({std::move(name), record ? value : FieldValue{}});
  };
  const RobustnessRecord empty{};
  const RobustnessRecord& r = record ? *record : empty;
  add("samples", count_value(r.estimate.samples));
  add("seed", count_value(r.seed));
  add("sigma_pos", number_value(r.model.finger_position));
  add("sigma_angle", number_value(r.model.normal_angle));
  add("sigma_cg", number_value(r.model.centre_of_gravity));
  add("nominal_outcome", text_value(outcome_name(r.nominal_outcome)));
  for (const SampleOutcome outcome : kAllSampleOutcomes) {
    const std::string prefix(sample_outcome_name(outcome));
    const OutcomeShare& share = r.estimate.outcomes[sample_outcome_index(outcome)];
    add(prefix + "_count", count_value(share.count));
    add(prefix + "_share", number_value(share.share));
    add(prefix + "_share_low", number_value(share.interval.low));
    add(prefix + "_share_high", number_value(share.interval.high));
  }
  add("c2_star_p5", optional_number(r.estimate.c2_star_p5));
  add("c2_star_p50", optional_number(r.estimate.c2_star_p50));
  add("c2_star_p95", optional_number(r.estimate.c2_star_p95));
  return fields;
}

// The name of an error row's object, empty where it has none.
std::string_view error_name(const RecordError& error) {
  return error.name ? std::string_view(*error.name) : std::string_view{};
}

void append_count(std::string& out, std::uint64_t count) { out.append(std::to_string(count)); }

// 1234567 -> "1,234,567", for sentences.
std::string grouped(std::uint64_t count) {
  const std::string digits = std::to_string(count);
  std::string text;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) text += ',';
    text += digits[i];
  }
  return text;
}

class CsvWriter : public RobustnessWriter {
 public:
  CsvWriter(WriterOutput output, bool error_column)
      : output_(output), error_column_(error_column) {}
  void begin() override {
    std::string& out = output_.text();
    bool first = true;
    for (const Field& field : fields_of(nullptr, {})) {
      if (!first) out += ',';
      first = false;
      out.append(field.name);
    }
    if (error_column_) out.append(",error");
    out += '\n';
  }
  void write(const RobustnessRecord& record) override {
    append_cells(fields_of(&record, {}));
    if (error_column_) output_.text() += ',';
    end_row();
  }
  void write_error(const RecordError& error) override {
    append_cells(fields_of(nullptr, error_name(error)));
    if (error_column_) {
      output_.text() += ',';
      append_csv_text(output_.text(), error.message);
    }
    end_row();
  }

 private:
  void append_cells(const std::vector<Field>& fields) {
    std::string& out = output_.text();
    bool first = true;
    for (const Field& field : fields) {
      if (!first) out += ',';
      first = false;
      switch (field.value.kind) {
        case FieldValue::Kind::unknown: break;
        case FieldValue::Kind::count: append_count(out, field.value.count); break;
        case FieldValue::Kind::number: append_number(out, field.value.number); break;
        case FieldValue::Kind::text: append_csv_text(out, field.value.text); break;
      }
    }
  }
  void end_row() {
    output_.text() += '\n';
    output_.maybe_flush();
  }
  WriterOutput output_;
  bool error_column_;
};

void append_json_object(std::string& out, const std::vector<Field>& fields,
                        const std::string* error) {
  bool first = true;
  for (const Field& field : fields) {
    out.append(first ? "{\"" : ",\"").append(field.name).append("\":");
    first = false;
    switch (field.value.kind) {
      case FieldValue::Kind::unknown: out.append("null"); break;
      case FieldValue::Kind::count: append_count(out, field.value.count); break;
      case FieldValue::Kind::number: append_number(out, field.value.number); break;
      case FieldValue::Kind::text: append_json_string(out, field.value.text); break;
    }
  }
  if (error) {
    out.append(",\"error\":");
    append_json_string(out, *error);
  }
  out += '}';
}

class JsonLinesWriter : public RobustnessWriter {
 public:
  explicit JsonLinesWriter(WriterOutput output) : output_(output) {}
  void write(const RobustnessRecord& record) override {
    append_json_object(output_.text(), fields_of(&record, {}), nullptr);
    end_row();
  }
  void write_error(const RecordError& error) override {
    // A JSON null for an object without a name, as analyze writes it.
    std::vector<Field> fields = fields_of(nullptr, error_name(error));
    if (!error.name) fields.front().value = {};
    append_json_object(output_.text(), fields, &error.message);
    end_row();
  }

 private:
  void end_row() {
    output_.text() += '\n';
    output_.maybe_flush();
  }
  WriterOutput output_;
};

// {"robustness": [ ... ]}, one record a line, so it streams like the others.
class JsonDocumentWriter : public RobustnessWriter {
 public:
  explicit JsonDocumentWriter(WriterOutput output) : output_(output) {}
  void begin() override { output_.text().append("{\"robustness\": ["); }
  void write(const RobustnessRecord& record) override {
    separate();
    append_json_object(output_.text(), fields_of(&record, {}), nullptr);
    output_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    separate();
    std::vector<Field> fields = fields_of(nullptr, error_name(error));
    if (!error.name) fields.front().value = {};
    append_json_object(output_.text(), fields, &error.message);
    output_.maybe_flush();
  }
  void end() override { output_.text().append(first_ ? "]}\n" : "\n]}\n"); }

 private:
  void separate() {
    output_.text().append(first_ ? "\n" : ",\n");
    first_ = false;
  }
  WriterOutput output_;
  bool first_{true};
};

// A share as a percentage for people: four significant digits, more where four would
// round a share short of 1 up to 100% (99.996% of 100,000 samples).
std::string percent(double share) {
  std::string text = rounded_number(100.0 * share, 4);
  for (int digits = 5; share < 1.0 && text == "100" && digits <= 17; ++digits) {
    text = rounded_number(100.0 * share, digits);
  }
  return text + "%";
}

std::string sentences(const RobustnessRecord& record) {
  const RobustnessEstimate& estimate = record.estimate;
  const PositionErrorModel& model = record.model;
  std::string text;
  text.append(record.name.empty() ? "object " + std::to_string(record.number)
                                   : std::string(record.name))
      .append(": ")
      .append(grouped(estimate.samples))
      .append(estimate.samples == 1 ? " sample" : " samples")
      .append(" (seed ")
      .append(std::to_string(record.seed))
      .append(") with normal errors of standard deviation ")
      .append(rounded_number(model.finger_position, 7))
      .append(" along the boundary for each finger, ")
      .append(rounded_number(model.normal_angle, 7))
      .append(" rad in each finger's normal and ")
      .append(rounded_number(model.centre_of_gravity, 7))
      .append(" in each coordinate of the centre of gravity.\n");
  text.append("Without errors the grasp gives ")
      .append(outcome_name(record.nominal_outcome))
      .append(".\n");
  for (const SampleOutcome outcome : kAllSampleOutcomes) {
    const OutcomeShare& share = estimate.outcomes[sample_outcome_index(outcome)];
    text.append("  ")
        .append(sample_outcome_name(outcome))
        .append(": ")
        .append(grouped(share.count))
        .append(" of ")
        .append(grouped(estimate.samples))
        .append(" samples, ")
        .append(percent(share.share))
        .append(" (95% Wilson interval ")
        .append(percent(share.interval.low))
        .append(" to ")
        .append(percent(share.interval.high))
        .append(")");
    if (outcome == SampleOutcome::invalid) {
      text.append(": a finger slid onto the support or the weight left the span between the "
                  "support contacts");
    }
    text.append(".\n");
  }
  const std::uint64_t lifting =
      estimate.outcomes[sample_outcome_index(SampleOutcome::break3)].count +
      estimate.outcomes[sample_outcome_index(SampleOutcome::break4)].count +
      estimate.outcomes[sample_outcome_index(SampleOutcome::break34)].count;
  if (estimate.c2_star_p5 && estimate.c2_star_p50 && estimate.c2_star_p95) {
    text.append("Over the ")
        .append(grouped(lifting))
        .append(lifting == 1 ? " lifting sample" : " lifting samples")
        .append(", liftoff begins at c2* = ")
        .append(rounded_number(*estimate.c2_star_p5, 4))
        .append(" mg at the 5th percentile, ")
        .append(rounded_number(*estimate.c2_star_p50, 4))
        .append(" mg at the median and ")
        .append(rounded_number(*estimate.c2_star_p95, 4))
        .append(" mg at the 95th percentile.\n");
  } else {
    text.append("No sample lifts, so c2* has no percentiles.\n");
  }
  return text;
}

class TextWriter : public RobustnessWriter {
 public:
  explicit TextWriter(WriterOutput output) : output_(output) {}
  void write(const RobustnessRecord& record) override {
    separate();
    output_.text().append(sentences(record));
    output_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    separate();
    output_.text().append("error: " + error.message + "\n");
    output_.maybe_flush();
  }

 private:
  void separate() {
    if (!first_) output_.text() += '\n';
    first_ = false;
  }
  WriterOutput output_;
  bool first_{true};
};

}  // namespace

std::unique_ptr<RobustnessWriter> make_robustness_writer(OutputFormat format, OutputSink& sink,
                                                         bool error_column) {
  const WriterOutput output(sink);
  switch (format) {
    case OutputFormat::text: return std::make_unique<TextWriter>(output);
    case OutputFormat::csv: return std::make_unique<CsvWriter>(output, error_column);
    case OutputFormat::jsonl: return std::make_unique<JsonLinesWriter>(output);
    case OutputFormat::json: return std::make_unique<JsonDocumentWriter>(output);
  }
  return nullptr;
}

}  // namespace iglic::io
