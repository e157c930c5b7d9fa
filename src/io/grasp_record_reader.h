#pragma once
// What makes a grasp out of a record: the cells of a CSV row or the values of a JSON
// object, taken by the fields of iglic/io/record_fields.h, each checked as it comes and
// the grasp as a whole at the end.

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "json_stream.h"
#include "iglic/core/liftability.h"
#include "iglic/core/number_format.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/io/number_text.h"
#include "iglic/io/record_fields.h"
#include "iglic/io/streams.h"

namespace iglic::io {

/// One grasp as its fields come in, from whichever format, and the first error among
/// them. Places for messages are passed as callables and only built on an error, so that
/// a good record costs no string work.
class GraspRecord {
 public:
  /// Forgets the last record, keeping the memory for the next.
  void clear();
  bool failed() const { return !error_.empty(); }
  /// Makes the record bad for `message` (with its place), unless it is bad already.
  void fail(std::string message) {
    if (error_.empty()) error_ = std::move(message);
  }

  /// Stores the value of a text field.
  void store_text(const RecordField& field, std::string_view text);

  /// Stores the value of an angle or number field written as text (a CSV cell, a JSON
  /// string), parsed as the field's type says; where() names the value for messages.
  template <class Where>
  void parse_and_store(const RecordField& field, std::string_view text, const Where& where) {
    const bool angle = field.type == FieldType::angle;
    const ParsedNumber parsed = angle ? parse_angle(text) : parse_number(text);
    if (parsed.error != NumberTextError::none) {
      fail(where() + ": " + describe_number_error(text, parsed.error, angle));
      return;
    }
    store_number(field, parsed.value, text, where);
  }

  /// Stores the value of an angle or number field; `text` is how it was written.
  template <class Where>
  void store_number(const RecordField& field, double value, std::string_view text,
                    const Where& where) {
    if (!std::isfinite(value)) {
      fail(where() + ": " + describe_number_error(text, NumberTextError::out_of_range, false));
      return;
    }
    field.store_number(input_, value);
    present_[field_index(field)] = true;
  }

  /// The finished grasp, or null, after which error() tells why. record_place() names the
  /// record (for a missing field), field_place(field) a field (for a value the model
  /// refuses).
  template <class RecordPlace, class FieldPlace>
  const GraspInput* finish(const RecordPlace& record_place, const FieldPlace& field_place) {
    for (const RecordField& field : kRecordFields) {
      if (!failed() && field.input == FieldInput::required && !present_[field_index(field)]) {
        fail(record_place() + ": missing " + std::string(field.name));
      }
    }
    if (!failed()) {
      if (const auto invalid = grasp_configuration_error(input_.grasp)) {
        std::string value;
        append_number(value, grasp_field_value(input_.grasp, invalid->field));
        fail(field_place(*record_field_named(grasp_field_name(invalid->field))) + ": " + value +
             " " + std::string(invalid->requirement));
      }
    }
    return failed() ? nullptr : &input_;
  }

  RecordError error() const { return {error_, input_.name}; }

 private:
  GraspInput input_{};
  std::array<bool, kRecordFields.size()> present_{};
  std::string error_{};
};

/// Reads a CSV table of grasps, a grasp a row, handing each to `visitor` in input order.
ReadOutcome read_grasp_table(LineReader& reader, std::string_view source_name,
                             GraspVisitor& visitor);

/// Reads grasp objects from JSON events: `{"psi1": ..., "psi2": ..., "ratio": ...}`, with
/// numbers or, for the angles, angle strings, and the optional fields. Other keys are
/// passed over, with a warning unless they are classify's own output fields.
class GraspJsonReader final : public JsonRecordReader {
 public:
  GraspJsonReader(GraspVisitor& visitor, UnknownKeyWarnings& warnings);

  std::string_view record_name() const override { return "grasp object"; }
  std::string record_shape() const override;
  void begin_record(const JsonPosition& position) override;
  void scalar(const JsonScalar& scalar, const JsonPath& path,
              const JsonPosition& position) override;
  JsonNext begin_container(JsonContainer container, const JsonPath& path,
                           const JsonPosition& position) override;
  void fault(std::string place, std::string problem) override;
  void end_record(const JsonPath& path, const JsonPosition& position) override;
  bool hand_over() override;
  bool hand_over_unreadable(std::string place, std::string problem) override;
  /// A line that is one flat grasp object with known keys, each once, and values that are
  /// numbers, plain strings (printable ASCII, no escapes) or null, and that make a valid
  /// grasp: read straight with from_chars, as fast as a CSV row. Anything else, a bad
  /// record or a warning above all, is left to the stream, which words it.
  std::optional<bool> read_plain_line(std::string_view line) override;

  /// For a block of JSON Lines read apart from the lines before it: how many records came
  /// before (a record a line that is not blank), so that records are numbered in the
  /// input as a whole.
  void set_records_before(std::size_t records) { record_number_ = records; }

 private:
  // `position` and the record's number: `grasps.json:3:12: grasp 2`.
  std::string record_place(std::string_view position) const;

  void warn_about_unknown_key(std::string_view key, const JsonPosition& position);

  GraspVisitor& visitor_;
  UnknownKeyWarnings& warnings_;
  std::string input_field_list_;  // for warnings: `name, psi1, psi2, ratio, tg_ratio`
  GraspRecord record_{};
  const GraspInput* finished_{nullptr};
  JsonPosition record_position_{};
  // The records so far, bad ones too: the current one's number, from 1.
  std::size_t record_number_{0};
  bool record_begun_{false};  // begun and not yet handed over
  // Where each numeric field's value is, for a value the model refuses.
  std::array<JsonPosition, kRecordFields.size()> field_positions_{};
};

}  // namespace iglic::io
