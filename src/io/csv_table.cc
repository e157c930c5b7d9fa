#include "csv_table.h"

#include <algorithm>
#include <utility>

#include "input_lines.h"
#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

// Splits a CSV record into cells, with RFC 4180 quoting; blanks around a quoted cell are
// allowed. Unquoted cells are views of `record`; quoted ones are unescaped into `storage`,
// reserved up front so that the views into it stay valid.
enum class CsvSplit { ok, unterminated_quote, misplaced_quote };

CsvSplit split_csv_line(std::string_view record, std::vector<std::string_view>& cells,
                        std::string& storage) {
  cells.clear();
  storage.clear();
  storage.reserve(record.size());
  const auto skip_blanks = [&record](std::size_t i) {
    while (i < record.size() && (record[i] == ' ' || record[i] == '\t')) ++i;
    return i;
  };
  std::size_t i = 0;
  while (true) {
    if (const std::size_t first = skip_blanks(i); first < record.size() && record[first] == '"') {
      const std::size_t start = storage.size();
      i = first + 1;
      while (true) {
        if (i >= record.size()) return CsvSplit::unterminated_quote;
        if (record[i] == '"') {
          if (i + 1 < record.size() && record[i + 1] == '"') {
            storage += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        storage += record[i++];
      }
      cells.emplace_back(storage.data() + start, storage.size() - start);
      i = skip_blanks(i);
      if (i < record.size() && record[i] != ',') return CsvSplit::misplaced_quote;
    } else {
      const std::size_t comma = record.find(',', i);
      const std::size_t stop = comma == std::string_view::npos ? record.size() : comma;
      const std::string_view cell = record.substr(i, stop - i);
      if (cell.find('"') != std::string_view::npos) return CsvSplit::misplaced_quote;
      cells.push_back(cell);
      i = stop;
    }
    if (i >= record.size()) return CsvSplit::ok;
    ++i;  // past the comma
  }
}

std::string_view trim_cell(std::string_view cell) {
  const std::size_t first = cell.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const std::size_t last = cell.find_last_not_of(" \t");
  return cell.substr(first, last - first + 1);
}

constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);

}  // namespace

CsvTable::CsvTable(LineReader& reader, std::string_view source_name,
                   std::string_view record_noun)
    : reader_(reader), source_name_(source_name), record_noun_(record_noun) {}

std::optional<ReadOutcome> CsvTable::read_header(
    const CsvColumns& columns, const std::function<void(std::string_view)>& warn) {
  const auto invalid = [](std::string message) {
    return ReadOutcome{ReadOutcome::Kind::invalid, std::move(message)};
  };
  std::string_view line;
  LineReader::Status status;
  while ((status = reader_.next_line(line)) == LineReader::Status::line && is_blank(line)) {
  }
  if (status == LineReader::Status::end) {
    return invalid(std::string(source_name_) +
                   ": empty input: expected a header row naming the columns " +
                   join_for_message(columns.required) + " (and optionally " +
                   join_for_message(columns.optional) + ")");
  }
  if (status != LineReader::Status::line) return line_failure(reader_, status, source_name_);
  const std::string header_place = line_place(source_name_, reader_.line_number());
  if (const CsvSplit split = split_csv_line(line, cells_, unquoted_); split != CsvSplit::ok) {
    return invalid(header_place + (split == CsvSplit::misplaced_quote
                                       ? ": header row has a misplaced quote"
                                       : ": header row has an unterminated quote"));
  }
  column_of_known_.assign(columns.known.size(), kAbsent);
  for (std::size_t column = 0; column < cells_.size(); ++column) {
    const std::string_view name = trim_cell(cells_[column]);
    column_names_.emplace_back(name);
    const auto found = std::find(columns.known.begin(), columns.known.end(), name);
    if (found == columns.known.end()) {
      if (!columns.passed_over_silently(name)) {
        warn(header_place + ": ignoring unknown column " + quote_for_message(name) +
             " (known: " + join_for_message(columns.known) + ")");
      }
      continue;
    }
    const auto known = static_cast<std::size_t>(found - columns.known.begin());
    if (column_of_known_[known] != kAbsent) {
      return invalid(header_place + ": column " + std::string(name) +
                     " appears twice (columns " + std::to_string(column_of_known_[known] + 1) +
                     " and " + std::to_string(column + 1) + ")");
    }
    column_of_known_[known] = column;
    known_columns_.push_back({column, known});
  }
  for (const std::string_view required : columns.required) {
    const auto known = std::find(columns.known.begin(), columns.known.end(), required);
    if (column_of_known_[static_cast<std::size_t>(known - columns.known.begin())] == kAbsent) {
      return invalid(header_place + ": header lacks the column " + std::string(required) +
                     " (required: " + join_for_message(columns.required) +
                     "; optional: " + join_for_message(columns.optional) + ")");
    }
  }
  return std::nullopt;
}

CsvTable::Next CsvTable::next_record() {
  std::string_view line;
  LineReader::Status status;
  while ((status = reader_.next_line(line)) == LineReader::Status::line && is_blank(line)) {
  }
  if (status == LineReader::Status::end) return Next::end;
  if (status != LineReader::Status::line) {
    failure_ = line_failure(reader_, status, source_name_);
    return Next::failed;
  }
  record_line_ = reader_.line_number();
  ++record_number_;
  std::string_view record_text = line;
  CsvSplit split = split_csv_line(record_text, cells_, unquoted_);
  // A quoted cell may go on over the next lines (RFC 4180), up to the line limit.
  while (split == CsvSplit::unterminated_quote) {
    if (record_text.data() != spanning_record_.data()) spanning_record_.assign(record_text);
    std::string_view next;
    status = reader_.next_line(next);
    if (status != LineReader::Status::line) break;
    if (spanning_record_.size() + 1 + next.size() > kLongestLine) {
      failure_ = {ReadOutcome::Kind::invalid,
                  record_place() + ": record longer than " + std::to_string(kLongestLine) +
                      " bytes"};
      return Next::failed;
    }
    spanning_record_.append(1, '\n').append(next);
    record_text = spanning_record_;
    split = split_csv_line(record_text, cells_, unquoted_);
  }
  if (status == LineReader::Status::too_long || status == LineReader::Status::read_error) {
    failure_ = line_failure(reader_, status, source_name_);
    return Next::failed;
  }
  if (split == CsvSplit::unterminated_quote) {
    problem_ = record_place() + ": a quoted cell is not closed before the end of the input";
  } else if (split == CsvSplit::misplaced_quote) {
    problem_ = record_place() + ": misplaced quote (a quoted cell must be the whole cell)";
  } else if (cells_.size() != column_names_.size()) {
    problem_ = record_place() + ": " + std::to_string(cells_.size()) +
               " cells, but the header has " + std::to_string(column_names_.size()) +
               " columns";
  } else {
    return Next::record;
  }
  return Next::bad_record;
}

std::string_view CsvTable::cell(std::size_t column) const { return trim_cell(cells_[column]); }

std::string CsvTable::record_place() const {
  return line_place(source_name_, record_line_) + ": " + std::string(record_noun_) + " " +
         std::to_string(record_number_);
}

std::string CsvTable::cell_place(std::size_t column) const {
  return record_place() + ": column " + column_names_[column];
}

}  // namespace iglic::io
