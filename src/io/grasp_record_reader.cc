#include "grasp_record_reader.h"

#include <algorithm>
#include <vector>

#include "csv_table.h"
#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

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
  CsvTable table(reader, source_name);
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

}  // namespace iglic::io
