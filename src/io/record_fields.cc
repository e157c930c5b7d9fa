#include "iglic/io/record_fields.h"

#include <algorithm>

namespace iglic::io {
namespace {

// The names of the fields that `selected` picks, in table order, joined by ", ".
template <class Selected>
std::string names_of(const Selected& selected) {
  std::string names;
  for (const RecordField& field : kRecordFields) {
    if (!selected(field)) continue;
    if (!names.empty()) names.append(", ");
    names.append(field.name);
  }
  return names;
}

std::string joined(std::string first, const std::string& second) {
  if (!first.empty() && !second.empty()) first.append(", ");
  return first.append(second);
}

}  // namespace

const RecordField* record_field_named(std::string_view name) {
  const auto found = std::find_if(kRecordFields.begin(), kRecordFields.end(),
                                  [name](const RecordField& field) { return field.name == name; });
  return found == kRecordFields.end() ? nullptr : &*found;
}

bool is_output_field(std::string_view name) {
  if (name == kErrorField) return true;
  const RecordField* field = record_field_named(name);
  return field != nullptr && field->input == FieldInput::none;
}

std::string input_field_names() {
  return names_of([](const RecordField& field) { return field.input != FieldInput::none; });
}

std::string required_field_names() {
  return names_of([](const RecordField& field) { return field.input == FieldInput::required; });
}

std::string optional_field_names() {
  return joined(names_of([](const RecordField& field) {
                  return field.input == FieldInput::optional && field.type != FieldType::text;
                }),
                names_of([](const RecordField& field) {
                  return field.input == FieldInput::optional && field.type == FieldType::text;
                }));
}

}  // namespace iglic::io
