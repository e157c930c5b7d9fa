#pragma once
// Writers for classification results: CSV, JSON Lines, a JSON document and explained text.
// CSV and JSON carry the fields of iglic/io/record_fields.h, in its order (and `error` for
// records that could not be read, with --keep-going). Unknown values are empty CSV cells
// or JSON nulls; numbers are the shortest text that reads back to the same double.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "iglic/core/liftability.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/io/streams.h"

namespace iglic::io {

enum class OutputFormat { text, csv, jsonl, json };

std::optional<OutputFormat> output_format_from_name(std::string_view name);
/// The output format that mirrors an input format.
OutputFormat output_format_for(InputFormat format);

class ResultWriter {
 public:
  virtual ~ResultWriter() = default;
  /// Before the first record (a CSV header, the opening of a JSON document).
  virtual void begin() {}
  virtual void write(const GraspInput& input, const LiftabilityResult& result) = 0;
  /// A record that could not be read: outcome `error` and its message.
  virtual void write_error(const RecordError& error) = 0;
  /// A row that a row writer of the same format (make_result_row_writer) wrote, with what
  /// this writer puts between rows.
  virtual void write_formatted(std::string_view row) = 0;
  /// False where the output is its rows end to end (CSV, JSON Lines), so that a run of a
  /// row writer's rows can go to write_formatted at once; true where text goes between
  /// them (a JSON document's commas, text's blank lines).
  virtual bool puts_text_between_rows() const { return false; }
  /// After the last record, also when the run stops early, so a JSON document is closed.
  virtual void end() {}
};

/// A writer appending to `sink`. `error_column` adds the CSV column `error` (used with
/// --keep-going, where rows may carry errors).
std::unique_ptr<ResultWriter> make_result_writer(OutputFormat format, OutputSink& sink,
                                                 bool error_column);

/// A writer of bare rows, appended to `rows` as make_result_writer's writer would write
/// them but without a header, separators or a document's opening and closing: rows
/// formatted on a worker thread, for a writer of the same format to give write_formatted,
/// in order.
std::unique_ptr<ResultWriter> make_result_row_writer(OutputFormat format, std::string& rows,
                                                     bool error_column);

}  // namespace iglic::io
