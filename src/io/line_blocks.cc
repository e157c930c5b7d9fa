#include "iglic/io/line_blocks.h"

#include "input_lines.h"

namespace iglic::io {

bool LineBlockCutter::next(LineBlock& block) {
  block.text.clear();
  if (status_ != LineReader::Status::line) return false;
  bool empty = true;
  std::string_view line;
  // Hand over what has come before reading on could wait: before a line that is not
  // whole in the reader's buffer yet.
  while (empty || reader_.has_whole_line()) {
    status_ = reader_.next_line(line);
    if (status_ != LineReader::Status::line) break;
    if (empty) block.first_line = reader_.line_number();
    empty = false;
    block.text.append(line).push_back('\n');
  }
  return !empty;
}

ReadOutcome LineBlockCutter::outcome(std::string_view source_name) const {
  if (status_ == LineReader::Status::end || status_ == LineReader::Status::line) return {};
  return line_failure(reader_, status_, source_name);
}

}  // namespace iglic::io
