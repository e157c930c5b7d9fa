#pragma once
// CSV tables for record readers: a header row naming the columns, then a record a row.
// Cells follow RFC 4180 (a quoted cell may hold commas, doubled quotes and line breaks,
// so a record may span lines), blanks around a cell are trimmed and blank lines passed
// over. The table knows nothing of what the cells mean: a record reader names the
// columns it reads, and reads the cells of each record by column.

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "iglic/io/grasp_reader.h"
#include "iglic/io/streams.h"

namespace iglic::io {

/// The columns a kind of record reads, against which a header row is checked.
struct CsvColumns {
  /// The columns records read; a column is known by its index here.
  std::vector<std::string_view> known{};
  /// The known columns a header must have, in the order they are checked and listed.
  std::vector<std::string_view> required{};
  /// The others, in the order messages list them.
  std::vector<std::string_view> optional{};
  /// True for an unknown column to pass over without a warning, such as one that the
  /// program writes itself and so meets when its output is read back.
  bool (*passed_over_silently)(std::string_view name){};
};

/// Reads a CSV table from a LineReader: read_header() once, then next_record() until it
/// says the end. Memory is bounded by the longest record, whatever the number of rows.
class CsvTable {
 public:
  /// `record_noun` names a record in messages, with its number: `grasp` -> `grasp 16`.
  CsvTable(LineReader& reader, std::string_view source_name, std::string_view record_noun);

  /// Reads the header row, the first line that is not blank, and finds the known columns
  /// in it. An unknown column is passed over, with a warning through `warn` unless
  /// `columns` says to be silent about it. Returns how reading ends if there is no
  /// header, or it is malformed, names a known column twice or lacks a required one.
  std::optional<ReadOutcome> read_header(const CsvColumns& columns,
                                         const std::function<void(std::string_view)>& warn);

  /// A known column of the header.
  struct KnownColumn {
    std::size_t column{};  ///< Its place in the header, from 0.
    std::size_t known{};   ///< Its index in CsvColumns::known.
  };
  /// The known columns the header has, in the header's order.
  std::span<const KnownColumn> known_columns() const { return known_columns_; }
  /// Where the known column `known` is in the header. Precondition: the header has it.
  std::size_t column_of(std::size_t known) const { return column_of_known_[known]; }

  enum class Next {
    record,      ///< A record with a cell for each column: see cell().
    bad_record,  ///< A record that cannot be split into the header's cells: see problem().
    end,         ///< The input is over.
    failed,      ///< The input cannot be read on: see failure().
  };
  /// Reads the next record, with any lines its quoted cells span.
  Next next_record();

  /// The cell of the current record in `column`, trimmed of blanks and unquoted; valid
  /// until the next call of next_record().
  std::string_view cell(std::size_t column) const;
  /// The current record as messages name it, by its first line and by its number among
  /// the records (bad ones too), from 1: `grasps.csv:17: grasp 16`.
  std::string record_place() const;
  /// A cell of the current record as messages name it: `grasps.csv:17: grasp 16: column
  /// psi2`.
  std::string cell_place(std::size_t column) const;
  /// After Next::bad_record: why, with the record's place.
  const std::string& problem() const { return problem_; }
  /// After Next::failed: how reading ends.
  const ReadOutcome& failure() const { return failure_; }

 private:
  LineReader& reader_;
  std::string_view source_name_;
  std::string_view record_noun_;
  std::vector<std::string> column_names_{};
  std::vector<KnownColumn> known_columns_{};
  std::vector<std::size_t> column_of_known_{};
  // The current record: its cells, the unquoted text of its quoted cells, the lines of a
  // record that spans several, and its first line.
  std::vector<std::string_view> cells_{};
  std::string unquoted_{};
  std::string spanning_record_{};
  std::size_t record_line_{0};
  std::size_t record_number_{0};
  std::string problem_{};
  ReadOutcome failure_{};
};

}  // namespace iglic::io
