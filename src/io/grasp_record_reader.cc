#include "grasp_record_reader.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <system_error>
#include <vector>

#include "csv_table.h"
#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

// The field named `name` if the readers take it, else null.
// A record in messages, "grasp 4" (the 4th of its input, bad ones too), as the chart names
// a grasp without a name.
constexpr std::string_view kGraspNoun = "grasp";

const RecordField* input_field_named(std::string_view name) {
  const RecordField* field = record_field_named(name);
  return field != nullptr && field->input != FieldInput::none ? field : nullptr;
}

// Stores the cells of the table's current record; `fields[known]` is the field of the
// known column `known`. Cells are taken in the header's order, so the first bad one is
// the one reported.
void store_cells(const CsvTable& table, const std::vector<const RecordField*>& fields,
                 GraspRecord& record) {
  for (const CsvTable::KnownColumn& known : table.known_columns()) {
    const RecordField& field = *fields[known.known];
    const std::string_view cell = table.cell(known.column);
    const auto where = [&] { return table.cell_place(known.column); };
    // An empty cell of an optional column means "not known".
    if (cell.empty()) {
      if (field.input != FieldInput::optional) record.fail(where() + ": empty cell");
      continue;
    }
    if (field.type != FieldType::text) {
      record.parse_and_store(field, cell, where);
    } else if (is_valid_utf8(cell)) {
      record.store_text(field, cell);
    } else {
      record.fail(where() + ": " + quote_for_message(cell) + " is not valid UTF-8");
    }
  }
}

// Whitespace inside a line of JSON Lines (its end of line is cut off already).
bool is_json_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Advances `at` past a JSON number, -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?; false
// where there is none. `integer` says whether it has neither fraction nor exponent.
bool take_json_number(const char*& at, const char* end, bool& integer) {
  const char* p = at;
  if (p < end && *p == '-') ++p;
  if (p == end || !is_digit(*p)) return false;
  if (*p++ != '0') {
    while (p < end && is_digit(*p)) ++p;
  }
  integer = true;
  if (p < end && *p == '.') {
    integer = false;
    if (++p == end || !is_digit(*p)) return false;
    while (p < end && is_digit(*p)) ++p;
  }
  if (p < end && (*p == 'e' || *p == 'E')) {
    integer = false;
    if (++p < end && (*p == '+' || *p == '-')) ++p;
    if (p == end || !is_digit(*p)) return false;
    while (p < end && is_digit(*p)) ++p;
  }
  at = p;
  return true;
}

// Advances `at` past a key of the shape record fields have, "[A-Za-z0-9_]+"; its text.
std::optional<std::string_view> take_plain_key(const char*& at, const char* end) {
  if (at == end || *at != '"') return std::nullopt;
  const char* start = ++at;
  while (at < end && (is_digit(*at) || (*at >= 'a' && *at <= 'z') || (*at >= 'A' && *at <= 'Z') ||
                      *at == '_')) {
    ++at;
  }
  if (at == start || at == end || *at != '"') return std::nullopt;
  return std::string_view(start, static_cast<std::size_t>(at++ - start));
}

// Advances `at` past a string of printable ASCII without escapes, which means what it
// says; its text, without the quotes.
std::optional<std::string_view> take_plain_string(const char*& at, const char* end) {
  if (at == end || *at != '"') return std::nullopt;
  const char* start = ++at;
  while (at < end && *at != '"' && *at != '\\' && *at >= 0x20 && *at < 0x7f) ++at;
  if (at == end || *at != '"') return std::nullopt;
  return std::string_view(start, static_cast<std::size_t>(at++ - start));
}

}  // namespace

void GraspRecord::clear() {
  input_.name.reset();
  input_.grasp = GraspConfiguration{};
  present_ = {};
  error_.clear();
}

void GraspRecord::store_text(const RecordField& field, std::string_view text) {
  field.store_text(input_, text);
  present_[field_index(field)] = true;
}

ReadOutcome read_grasp_table(LineReader& reader, std::string_view source_name,
                             GraspVisitor& visitor) {
  CsvTable table(reader, source_name, kGraspNoun);
  const CsvColumns columns{input_field_names(), required_field_names(), optional_field_names(),
                           is_output_field};
  if (auto failure = table.read_header(
          columns, [&visitor](std::string_view message) { visitor.on_warning(message); })) {
    return *std::move(failure);
  }
  std::vector<const RecordField*> fields;
  for (const std::string_view name : columns.known) fields.push_back(record_field_named(name));
  const auto field_place = [&](const RecordField& field) {
    const auto known = std::find(fields.begin(), fields.end(), &field) - fields.begin();
    return table.cell_place(table.column_of(static_cast<std::size_t>(known)));
  };

  GraspRecord record;
  while (true) {
    const CsvTable::Next next = table.next_record();
    if (next == CsvTable::Next::end) return {};
    if (next == CsvTable::Next::failed) return table.failure();
    record.clear();
    if (next == CsvTable::Next::bad_record) {
      record.fail(table.problem());
    } else {
      store_cells(table, fields, record);
    }
    const GraspInput* input = record.finish([&] { return table.record_place(); }, field_place);
    const bool keep_reading =
        input ? visitor.on_grasp(*input) : visitor.on_record_error(record.error());
    if (!keep_reading) return {ReadOutcome::Kind::stopped, {}};
  }
}

GraspJsonReader::GraspJsonReader(GraspVisitor& visitor, UnknownKeyWarnings& warnings)
    : visitor_(visitor), warnings_(warnings),
      input_field_list_(join_for_message(input_field_names())) {}

std::string GraspJsonReader::record_shape() const {
  std::string shape = "{";
  for (const std::string_view name : required_field_names()) {
    if (shape.size() > 1) shape.append(", ");
    shape.append("\"").append(name).append("\": ...");
  }
  return shape.append("}");
}

void GraspJsonReader::begin_record(const JsonPosition& position) {
  record_.clear();
  record_position_ = position;
  ++record_number_;
  record_begun_ = true;
}

std::string GraspJsonReader::record_place(std::string_view position) const {
  return std::string(position) + ": " + std::string(kGraspNoun) + " " +
         std::to_string(record_number_);
}

void GraspJsonReader::fault(std::string place, std::string problem) {
  record_.fail(record_place(place) + ": " + problem);
}

void GraspJsonReader::scalar(const JsonScalar& scalar, const JsonPath& path,
                             const JsonPosition& position) {
  const std::string_view key = path.last().key;
  const RecordField* field = input_field_named(key);
  if (field == nullptr) {
    warn_about_unknown_key(key, position);
    return;
  }
  if (scalar.kind == JsonScalar::Kind::null && field->input == FieldInput::optional) return;
  const auto where = [&] { return record_place(position.text()) + ": " + path.text(); };
  if (field->type == FieldType::text) {
    if (scalar.kind == JsonScalar::Kind::string) {
      record_.store_text(*field, scalar.text);
    } else {
      record_.fail(where() + " must be a string");
    }
    return;
  }
  field_positions_[field_index(*field)] = position;
  const bool angle = field->type == FieldType::angle;
  if (scalar.kind == JsonScalar::Kind::number) {
    record_.store_number(*field, scalar.number, scalar.text, where);
  } else if (scalar.kind == JsonScalar::Kind::string && angle) {
    record_.parse_and_store(*field, scalar.text, where);
  } else {
    record_.fail(where() + (angle ? " must be a number (radians) or an angle string"
                                  : " must be a number"));
  }
}

JsonNext GraspJsonReader::begin_container(JsonContainer container, const JsonPath& path,
                                          const JsonPosition& position) {
  // A grasp's fields are scalars: an object or array is an error as the value of one of
  // them, and passed over as the value of any other key.
  const std::string_view key = path.last().key;
  if (input_field_named(key) != nullptr) {
    record_.fail(record_place(position.text()) + ": " + path.text() +
                 " must be a number or a string, not " +
                 (container == JsonContainer::object ? "an object" : "an array"));
  } else {
    warn_about_unknown_key(key, position);
  }
  return JsonNext::skip;
}

void GraspJsonReader::end_record(const JsonPath& path, const JsonPosition&) {
  finished_ = record_.finish(
      [&] { return record_place(record_position_.text()) + ": " + path.text(); },
      [&](const RecordField& field) {
        return record_place(field_positions_[field_index(field)].text()) + ": " + path.text() +
               "." + std::string(field.name);
      });
}

bool GraspJsonReader::hand_over() {
  record_begun_ = false;
  return finished_ ? visitor_.on_grasp(*finished_) : visitor_.on_record_error(record_.error());
}

bool GraspJsonReader::hand_over_unreadable(std::string place, std::string problem) {
  // A line of broken JSON may have begun as a record; an array element that is no object
  // never did.
  if (!std::exchange(record_begun_, false)) ++record_number_;
  RecordError error;
  error.message = record_place(place) + ": " + problem;
  return visitor_.on_record_error(error);
}

std::optional<bool> GraspJsonReader::read_plain_line(std::string_view line) {
  const char* at = line.data();
  const char* const end = line.data() + line.size();
  const auto skip_space = [&] {
    while (at < end && is_json_space(*at)) ++at;
  };
  // Places are worded only for messages, and a line with anything to say goes the
  // stream's way: here they are never used.
  const auto no_place = [] { return std::string(); };
  skip_space();
  if (at == end || *at++ != '{') return std::nullopt;
  record_.clear();
  std::uint32_t seen = 0;
  static_assert(kRecordFields.size() <= 32);
  while (true) {
    skip_space();
    const std::optional<std::string_view> key = take_plain_key(at, end);
    if (!key) return std::nullopt;  // not a plain key, or {} (missing fields)
    skip_space();
    if (at == end || *at++ != ':') return std::nullopt;
    skip_space();
    // Unknown keys and keys given twice have something to say.
    const RecordField* field = record_field_named(*key);
    if (field == nullptr) return std::nullopt;
    const std::uint32_t bit = std::uint32_t{1} << field_index(*field);
    if ((seen & bit) != 0) return std::nullopt;
    seen |= bit;
    const bool read = field->input != FieldInput::none;  // classify's output fields: passed over
    if (at == end) return std::nullopt;
    if (*at == '"') {
      const std::optional<std::string_view> text = take_plain_string(at, end);
      if (!text) return std::nullopt;
      if (read && field->type == FieldType::text) {
        record_.store_text(*field, *text);
      } else if (read && field->type == FieldType::angle) {
        record_.parse_and_store(*field, *text, no_place);
      } else if (read) {
        return std::nullopt;  // a number written as a string: an error
      }
    } else if (line.substr(static_cast<std::size_t>(at - line.data())).starts_with("null")) {
      at += 4;
      if (read && field->input != FieldInput::optional) return std::nullopt;
    } else {
      const char* const start = at;
      bool integer = false;
      if (!take_json_number(at, end, integer)) return std::nullopt;
      if (read) {
        if (field->type == FieldType::text) return std::nullopt;
        double value = 0.0;
        const auto [stop, error] = std::from_chars(start, at, value);
        // Out of range (1e400, 1e-400) is the stream's to word or to round.
        if (error != std::errc() || stop != at) return std::nullopt;
        // The stream reads -0 as the integer 0, which is the double +0.
        if (integer && value == 0.0) value = 0.0;
        record_.store_number(*field, value, std::string_view(start, static_cast<std::size_t>(at - start)),
                             no_place);
      }
    }
    if (record_.failed()) return std::nullopt;
    skip_space();
    if (at == end) return std::nullopt;
    if (*at == '}') break;
    if (*at++ != ',') return std::nullopt;
  }
  ++at;
  skip_space();
  if (at != end) return std::nullopt;
  const GraspInput* input = record_.finish(no_place, [](const RecordField&) { return std::string(); });
  if (input == nullptr) return std::nullopt;
  ++record_number_;
  return visitor_.on_grasp(*input);
}

void GraspJsonReader::warn_about_unknown_key(std::string_view key, const JsonPosition& position) {
  if (is_output_field(key)) return;
  warnings_.warn(key, position.text(),
                 "ignoring unknown key " + quote_for_message(key) + " in grasp records (known: " +
                     input_field_list_ + ")");
}

}  // namespace iglic::io
