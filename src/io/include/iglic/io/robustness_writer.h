#pragma once
// Writers for robust's estimates (docs/robustness.md): CSV, JSON Lines, a JSON document
// {"robustness": [...]} and sentences. CSV and JSON carry the same flat fields, in this
// order:
//   name, samples, seed, sigma_pos, sigma_angle, sigma_cg, nominal_outcome,
//   then for each of slide, jam, break3, break4, break34, invalid:
//     <outcome>_count, <outcome>_share, <outcome>_share_low, <outcome>_share_high,
//   c2_star_p5, c2_star_p50, c2_star_p95
// (and `error` for objects that could not be sampled, with --keep-going). Unknown values
// are empty CSV cells or JSON nulls; numbers are the shortest text that reads back to the
// same double, as classify writes them.

#include <cstdint>
#include <memory>
#include <string_view>

#include "iglic/core/outcome.h"
#include "iglic/core/position_errors.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/io/result_writer.h"
#include "iglic/io/streams.h"

namespace iglic::io {

/// One object's estimate with what it was made from.
struct RobustnessRecord {
  std::string_view name{};
  /// The object's number among the input's records, from 1: how text names an object
  /// without a name ("object 3").
  std::uint64_t number{};
  std::uint64_t seed{};
  PositionErrorModel model{};
  Outcome nominal_outcome{Outcome::slide};
  RobustnessEstimate estimate{};
};

class RobustnessWriter {
 public:
  virtual ~RobustnessWriter() = default;
  /// Before the first record (a CSV header, the opening of a JSON document).
  virtual void begin() {}
  virtual void write(const RobustnessRecord& record) = 0;
  /// An object that could not be read, placed or sampled: its name and message.
  virtual void write_error(const RecordError& error) = 0;
  /// After the last record, also when the run stops early, so a JSON document is closed.
  virtual void end() {}
};

/// A writer appending to `sink`. `error_column` adds the CSV column `error` (used with
/// --keep-going, where rows may carry errors).
std::unique_ptr<RobustnessWriter> make_robustness_writer(OutputFormat format, OutputSink& sink,
                                                         bool error_column);

}  // namespace iglic::io
