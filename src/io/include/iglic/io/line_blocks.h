#pragma once
// Line-based input (JSON Lines, CSV rows) cut into blocks of whole lines, so that blocks
// can be read apart from each other, on several threads (iglic/io/ordered_blocks.h). A
// block ends where reading on would wait for the input, so a block is what the input has
// brought so far: a whole buffer of a file, or whatever a slow pipe has delivered, which
// keeps a pipeline's results coming as promptly as when lines are read one by one.

#include <cstddef>
#include <string>
#include <string_view>

#include "iglic/io/grasp_reader.h"
#include "iglic/io/streams.h"

namespace iglic::io {

/// Consecutive lines of the input.
struct LineBlock {
  /// The lines without their terminators, each followed by '\n' (the last one too); blank
  /// lines are kept, so that lines are numbered from first_line in order.
  std::string text{};
  std::size_t first_line{};  ///< The number of the first line, from 1.
};

/// Cuts the lines of a LineReader into blocks: the same lines, numbered the same, that
/// LineReader::next_line returns one by one.
class LineBlockCutter {
 public:
  /// `reader` stays owned by the caller, and must not have been read from.
  explicit LineBlockCutter(LineReader& reader) : reader_(reader) {}

  /// Fills `block` (emptied first) with the next lines: at least one, and no more once
  /// reading on would wait for input. False when no line is left, at the end of the input
  /// or where it cannot be read on; outcome() says which.
  bool next(LineBlock& block);

  /// Once next() has returned false: finished at the end of the input, or how reading
  /// failed, as read_json_lines words it, naming the input `source_name`.
  ReadOutcome outcome(std::string_view source_name) const;

 private:
  LineReader& reader_;
  LineReader::Status status_{LineReader::Status::line};
};

}  // namespace iglic::io
