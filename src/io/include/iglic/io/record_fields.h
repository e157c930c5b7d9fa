#pragma once
// The fields of classify's records, one table for every reader and writer. Each entry
// says what the field is called, whether the readers take it as input (and as what), and
// where the writers find its value, so that a new column is one new entry: CSV header
// and rows, JSON Lines and JSON records, error rows, the readers' known columns and keys,
// and the messages that list fields all follow the table.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "iglic/core/chart_margins.h"
#include "iglic/core/liftability.h"
#include "iglic/core/outcome.h"
#include "iglic/io/grasp_reader.h"

namespace iglic::io {

/// Whether the readers take a field from their input.
enum class FieldInput {
  none,      ///< A result: written, and passed over without a warning when read back.
  required,  ///< Every record gives it.
  optional,  ///< A record may leave it out: an empty CSV cell, a JSON null, no key.
};

/// What a field holds, and so how a reader parses it.
enum class FieldType {
  angle,   ///< Radians, degrees or a multiple of pi (iglic/io/number_text.h).
  number,  ///< A plain decimal number.
  text,    ///< UTF-8 text.
};

/// A field's value in one written record.
struct FieldValue {
  enum class Kind {
    unknown,  ///< An empty CSV cell, a JSON null.
    number,
    text,
  };
  Kind kind{Kind::unknown};
  double number{};
  std::string_view text{};  ///< Valid as long as the record it was taken from.

  static constexpr FieldValue of_number(double value) { return {Kind::number, value, {}}; }
  static constexpr FieldValue of_number(const std::optional<double>& value) {
    return value ? of_number(*value) : FieldValue{};
  }
  static constexpr FieldValue of_text(std::string_view value) { return {Kind::text, 0.0, value}; }
  static constexpr FieldValue of_text(const std::optional<std::string>& value) {
    return value ? of_text(std::string_view(*value)) : FieldValue{};
  }
};

/// The outcome written for a record that could not be read.
inline constexpr std::string_view kErrorOutcome = "error";
/// The field, after all of the table's, that carries a bad record's message: a JSON error
/// record's last key, and a CSV column with --keep-going.
inline constexpr std::string_view kErrorField = "error";

/// Where the fields of a row of a record that could not be read come from: nowhere, unless
/// the field says otherwise.
constexpr FieldValue unknown_in_error_rows(const RecordError&) { return {}; }

/// One field of classify's records.
struct RecordField {
  std::string_view name{};  ///< As CSV columns and JSON keys spell it.
  FieldInput input{FieldInput::none};
  FieldType type{FieldType::number};
  /// Where a reader puts the value of an input field of type angle or number (radians for
  /// an angle) ...
  void (*store_number)(GraspInput& input, double value){};
  /// ... and the value of one of type text.
  void (*store_text)(GraspInput& input, std::string_view text){};
  /// The value in the row of a classified grasp.
  FieldValue (*value)(const GraspInput& input, const LiftabilityResult& result){};
  /// The value in the row of a record that could not be read.
  FieldValue (*error_row_value)(const RecordError& error){unknown_in_error_rows};
};

/// The fields in the order every format writes them.
inline constexpr std::array kRecordFields = {
    RecordField{
        .name = "name",
        .input = FieldInput::optional,
        .type = FieldType::text,
        .store_text = [](GraspInput& input, std::string_view text) { input.name.emplace(text); },
        .value = [](const GraspInput& input,
                    const LiftabilityResult&) { return FieldValue::of_text(input.name); },
        .error_row_value = [](const RecordError& error) { return FieldValue::of_text(error.name); },
    },
    // The angles are written reduced, psi1 to [0, 2pi) and psi2 to (-pi, pi].
    RecordField{
        .name = "psi1",
        .input = FieldInput::required,
        .type = FieldType::angle,
        .store_number = [](GraspInput& input, double value) { input.grasp.psi1 = value; },
        .value = [](const GraspInput&,
                    const LiftabilityResult& result) { return FieldValue::of_number(result.psi1); },
    },
    RecordField{
        .name = "psi2",
        .input = FieldInput::required,
        .type = FieldType::angle,
        .store_number = [](GraspInput& input, double value) { input.grasp.psi2 = value; },
        .value = [](const GraspInput&,
                    const LiftabilityResult& result) { return FieldValue::of_number(result.psi2); },
    },
    RecordField{
        .name = "ratio",
        .input = FieldInput::required,
        .type = FieldType::number,
        .store_number = [](GraspInput& input, double value) { input.grasp.ratio = value; },
        .value = [](const GraspInput& input, const LiftabilityResult&) {
          return FieldValue::of_number(input.grasp.ratio);
        },
    },
    RecordField{
        .name = "tg_ratio",
        .input = FieldInput::optional,
        .type = FieldType::number,
        .store_number = [](GraspInput& input, double value) { input.grasp.tg_ratio = value; },
        .value = [](const GraspInput& input, const LiftabilityResult&) {
          return FieldValue::of_number(input.grasp.tg_ratio);
        },
    },
    RecordField{
        .name = "outcome",
        .type = FieldType::text,
        .value = [](const GraspInput&, const LiftabilityResult& result) {
          return FieldValue::of_text(outcome_name(result.outcome));
        },
        .error_row_value = [](const RecordError&) { return FieldValue::of_text(kErrorOutcome); },
    },
    RecordField{
        .name = "n21",
        .value = [](const GraspInput&,
                    const LiftabilityResult& result) { return FieldValue::of_number(result.n21); },
    },
    RecordField{
        .name = "n23",
        .value = [](const GraspInput&,
                    const LiftabilityResult& result) { return FieldValue::of_number(result.n23); },
    },
    RecordField{
        .name = "n24",
        .value = [](const GraspInput&,
                    const LiftabilityResult& result) { return FieldValue::of_number(result.n24); },
    },
    RecordField{
        .name = "c2_star",
        .value = [](const GraspInput&, const LiftabilityResult& result) {
          return FieldValue::of_number(result.c2_star);
        },
    },
    RecordField{
        .name = "c1_star",
        .value = [](const GraspInput&, const LiftabilityResult& result) {
          return FieldValue::of_number(result.c1_star);
        },
    },
    // The margins (core/chart_margins.h): radians in the chart plane, and a change of the
    // ratio; unknown for slide.
    RecordField{
        .name = "margin_angle",
        .value = [](const GraspInput& input, const LiftabilityResult& result) {
          const std::optional<AngleMargin> margin = angle_margin(input.grasp, result);
          return margin ? FieldValue::of_number(margin->radius) : FieldValue{};
        },
    },
    RecordField{
        .name = "margin_ratio",
        .value = [](const GraspInput& input, const LiftabilityResult& result) {
          const std::optional<RatioMargin> margin = ratio_margin(input.grasp, result);
          return margin ? FieldValue::of_number(margin->change) : FieldValue{};
        },
    },
};

/// Calls `visit(index)` for the index of each field in table order, `index` being a
/// std::integral_constant: a writer that takes the field's functions into constexpr
/// variables calls them directly, so its work per field inlines as if written out.
template <class Visit>
constexpr void for_each_record_field(const Visit& visit) {
  [&visit]<std::size_t... index>(std::index_sequence<index...>) {
    (visit(std::integral_constant<std::size_t, index>{}), ...);
  }(std::make_index_sequence<kRecordFields.size()>());
}

/// The position of `field` in kRecordFields, for arrays kept per field.
constexpr std::size_t field_index(const RecordField& field) {
  return static_cast<std::size_t>(&field - kRecordFields.data());
}

/// The field named `name`, or null.
const RecordField* record_field_named(std::string_view name);

/// True for the fields that classify writes but does not read, and kErrorField: reading
/// classify's own output back passes over them without a warning.
bool is_output_field(std::string_view name);

/// The names of the input fields, in table order: name, psi1, psi2, ratio, tg_ratio.
std::vector<std::string_view> input_field_names();
/// The names of the required fields, in table order: psi1, psi2, ratio.
std::vector<std::string_view> required_field_names();
/// The names of the optional fields: first those that change the classification (angles
/// and numbers), then those that only describe a record (text), each in table order:
/// tg_ratio, name.
std::vector<std::string_view> optional_field_names();

}  // namespace iglic::io
