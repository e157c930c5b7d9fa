#include "csv_table.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/run_binary.h"

namespace iglic::io {
namespace {

// A kind of record with two known columns, `a` required and `b` optional, that passes
// over a column `quiet` without a warning.
CsvColumns two_columns() {
  return {{"a", "b"}, {"a"}, {"b"}, [](std::string_view name) { return name == "quiet"; }};
}

// A table over `text` with its header read against two_columns().
struct Table {
  explicit Table(const std::string& text) : input(text), reader(input.fd()), table(reader, "t", "row") {
    header = table.read_header(two_columns(), [this](std::string_view message) {
      warnings.emplace_back(message);
    });
  }
  testing::TextInput input;
  LineReader reader;
  CsvTable table;
  std::optional<ReadOutcome> header;
  std::vector<std::string> warnings;
};

// Known columns are found by name in any order, blanks around names and cells trimmed,
// and cells are read by the column they are in.
TEST(CsvTable, FindsKnownColumnsAndReadsCellsByColumn) {
  Table t(" b , extra ,a\n 2 ,x, 1\n");
  ASSERT_FALSE(t.header);
  ASSERT_EQ(t.table.known_columns().size(), 2u);
  EXPECT_EQ(t.table.known_columns()[0].column, 0u);
  EXPECT_EQ(t.table.known_columns()[0].known, 1u);
  EXPECT_EQ(t.table.column_of(0), 2u);
  ASSERT_EQ(t.table.next_record(), CsvTable::Next::record);
  EXPECT_EQ(t.table.cell(t.table.column_of(0)), "1");
  EXPECT_EQ(t.table.cell(t.table.column_of(1)), "2");
  EXPECT_EQ(t.table.cell_place(2), "t:2: row 1: column a");
  EXPECT_EQ(t.table.next_record(), CsvTable::Next::end);
}

// An unknown column is named in one warning with the known ones, unless it is to be
// passed over silently.
TEST(CsvTable, WarnsAboutUnknownColumns) {
  Table t("a,quiet,colour\n");
  ASSERT_FALSE(t.header);
  EXPECT_EQ(t.warnings, (std::vector<std::string>{
                            "t:1: ignoring unknown column \"colour\" (known: a, b)"}));
}

// A header that repeats a known column, or lacks a required one, ends reading; an empty
// input says what the header must name.
TEST(CsvTable, HeaderFaultsEndReadingWithTheirPlace) {
  EXPECT_EQ(Table("\n\nb,a,b\n").header->message, "t:3: column b appears twice (columns 1 and 3)");
  EXPECT_EQ(Table("b\n").header->message,
            "t:1: header lacks the column a (required: a; optional: b)");
  const Table empty(" \n");
  EXPECT_EQ(empty.header->kind, ReadOutcome::Kind::invalid);
  EXPECT_EQ(empty.header->message,
            "t: empty input: expected a header row naming the columns a (and optionally b)");
  EXPECT_EQ(Table("\"a,b\n").header->message, "t:1: header row has an unterminated quote");
}

// A quoted cell may hold commas, doubled quotes and line breaks; a record is named by its
// first line, and blank lines between records are passed over.
TEST(CsvTable, QuotedCellsSpanLines) {
  Table t("a,b\n\"x, \"\"y\"\"\nz\",1\n\n  \n3,4\n");
  ASSERT_EQ(t.table.next_record(), CsvTable::Next::record);
  EXPECT_EQ(t.table.cell(0), "x, \"y\"\nz");
  EXPECT_EQ(t.table.record_place(), "t:2: row 1");
  ASSERT_EQ(t.table.next_record(), CsvTable::Next::record);
  EXPECT_EQ(t.table.cell(0), "3");
  EXPECT_EQ(t.table.record_place(), "t:6: row 2");
}

// A record that cannot be split into the header's cells is one bad record, and reading
// goes on with the next.
TEST(CsvTable, BadRecordsSayWhyAndReadingGoesOn) {
  Table t("a,b\n1\n1,\"2\" x\n1,2\n1,\"open\n");
  ASSERT_EQ(t.table.next_record(), CsvTable::Next::bad_record);
  EXPECT_EQ(t.table.problem(), "t:2: row 1: 1 cells, but the header has 2 columns");
  ASSERT_EQ(t.table.next_record(), CsvTable::Next::bad_record);
  EXPECT_EQ(t.table.problem(), "t:3: row 2: misplaced quote (a quoted cell must be the whole cell)");
  EXPECT_EQ(t.table.next_record(), CsvTable::Next::record);
  ASSERT_EQ(t.table.next_record(), CsvTable::Next::bad_record);
  EXPECT_EQ(t.table.problem(), "t:5: row 4: a quoted cell is not closed before the end of the input");
  EXPECT_EQ(t.table.next_record(), CsvTable::Next::end);
}

// A line over the limit, or a record whose lines together are, ends reading.
TEST(CsvTable, LinesAndRecordsOverTheLimitEndReading) {
  Table long_line("a,b\n1,2\n" + std::string(kLongestLine + 1, 'x') + "\n");
  EXPECT_EQ(long_line.table.next_record(), CsvTable::Next::record);
  ASSERT_EQ(long_line.table.next_record(), CsvTable::Next::failed);
  EXPECT_EQ(long_line.table.failure().message,
            "t:3: line longer than " + std::to_string(kLongestLine) + " bytes");
  std::string spanning = "a,b\n1,\"";
  for (int i = 0; i < 3; ++i) spanning += std::string(kLongestLine / 2, 'y') + "\n";
  Table long_record(spanning);
  ASSERT_EQ(long_record.table.next_record(), CsvTable::Next::failed);
  EXPECT_EQ(long_record.table.failure().message,
            "t:2: row 1: record longer than " + std::to_string(kLongestLine) + " bytes");
}

}  // namespace
}  // namespace iglic::io
