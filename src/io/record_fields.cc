#include "iglic/io/record_fields.h"

#include <algorithm>

namespace iglic::io {
namespace {

// The names of the fields that `selected` picks, in table order.
template <class Selected>
std::vector<std::string_view> names_of(const Selected& selected) {
  std::vector<std::string_view> names;
  for (const RecordField& field : kRecordFields) {
    if (selected(field)) names.push_back(field.name);
  }
  return names;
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

std::vector<std::string_view> input_field_names() {
  return names_of([](const RecordField& field) { return field.input != FieldInput::none; });
}

std::vector<std::string_view> required_field_names() {
  return names_of([](const RecordField& field) { return field.input == FieldInput::required; });
}

std::vector<std::string_view> optional_field_names() {
  std::vector<std::string_view> names = names_of([](const RecordField& field) {
    return field.input == FieldInput::optional && field.type != FieldType::text;
  });
  const std::vector<std::string_view> descriptive = names_of([](const RecordField& field) {
    return field.input == FieldInput::optional && field.type == FieldType::text;
  });
  names.insert(names.end(), descriptive.begin(), descriptive.end());
  return names;
}

}  // namespace iglic::io
