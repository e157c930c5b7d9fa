#pragma once
// What analyze's and classify's parallel paths share: a block's rows, formatted on a worker
// thread, and its messages between them, written on the writer thread in input order as
// the one-thread path would have written them (iglic/io/ordered_blocks.h): the same bytes,
// the same messages in the same order, the same stop at the first bad record without
// --keep-going, and failed output stopping the run with the same message and status.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "iglic/io/ordered_blocks.h"
#include "iglic/io/streams.h"
#include "iglic/io/unknown_key_warnings.h"
#include "bad_records.h"
#include "progress.h"

namespace iglic::cli {

/// The threads a batch runs on: `threads` (--threads) where given, else one per core.
inline std::size_t thread_count(const std::optional<std::size_t>& threads) {
  return threads.value_or(std::max<std::size_t>(1, std::thread::hardware_concurrency()));
}

/// What a block says between its rows, and after how many of them.
struct BlockMessage {
  std::size_t rows_before{};
  std::optional<std::string> error{};    ///< A bad record's message.
  std::optional<std::string> warning{};  ///< A warning already decided on.
  io::UnknownKeyWarning unknown_key{};   ///< Neither: a warning still to decide on.
};

/// A block's rows, formatted, end to end, and its messages between them.
struct FormattedBlock {
  std::string rows{};
  std::vector<std::size_t> row_ends{};
  std::vector<BlockMessage> messages{};
  std::uint64_t input_bytes_through{};  ///< How far into the input the block ends.

  void clear() {
    rows.clear();
    row_ends.clear();
    messages.clear();
  }
  /// Ends the row just appended to `rows`.
  void end_row() { row_ends.push_back(rows.size()); }
  /// A message after the rows so far.
  BlockMessage& add_message() {
    messages.push_back({row_ends.size(), std::nullopt, std::nullopt, {}});
    return messages.back();
  }
};

/// On the writer thread: a block's rows and messages, through `writer` (a ResultWriter or
/// an AnalysisWriter, whose write_formatted takes a row writer's rows).
template <class Writer>
class BlockWriter {
 public:
  BlockWriter(Writer& writer, io::OutputSink& sink, bool keep_going)
      : writer_(writer), sink_(sink), bad_records_(sink, keep_going),
        warnings_([this](std::string_view message) { bad_records_.warn(message); }) {}

  /// False where the run stops: a bad record without --keep-going, or failed output.
  bool write(const FormattedBlock& block) {
    written_ = 0;
    start_ = 0;
    for (const BlockMessage& message : block.messages) {
      if (!write_rows(block, message.rows_before)) return false;
      if (message.error) {
        if (!bad_records_.report(*message.error)) return false;
      } else if (message.warning) {
        bad_records_.warn(*message.warning);
      } else {
        warnings_.warn(message.unknown_key.key, message.unknown_key.place,
                       message.unknown_key.message);
      }
    }
    return write_rows(block, block.row_ends.size());
  }
  bool had_bad_record() const { return bad_records_.seen(); }

 private:
  // Where the output is its rows end to end, a run of rows at once: one copy instead of
  // one a row, on the thread that all output goes through. Else row by row.
  bool write_rows(const FormattedBlock& block, std::size_t until) {
    if (!writer_.puts_text_between_rows()) {
      if (written_ < until) {
        const std::size_t end = block.row_ends[until - 1];
        writer_.write_formatted(std::string_view(block.rows).substr(start_, end - start_));
        start_ = end;
        written_ = until;
      }
      return !sink_.failed();
    }
    for (; written_ < until; ++written_) {
      const std::size_t end = block.row_ends[written_];
      writer_.write_formatted(std::string_view(block.rows).substr(start_, end - start_));
      start_ = end;
      if (sink_.failed()) return false;
    }
    return true;
  }

  Writer& writer_;
  io::OutputSink& sink_;
  BadRecordPolicy bad_records_;
  io::UnknownKeyWarnings warnings_;
  std::size_t written_{0};
  std::size_t start_{0};
};

/// The writer thread's part of a parallel run, the same for every command: each block's
/// rows and messages through a BlockWriter, counted on the progress line, which measures
/// how far into the input the blocks written so far reach (the input read ahead is not
/// done yet); the output flushed and the progress line redrawn before the writer waits for
/// the next block; and stopped() once the writer has stopped the run.
template <class Writer>
class ParallelOutput {
 public:
  /// `progress` measures this run from now on: call its finish() before this goes.
  ParallelOutput(Writer& writer, io::OutputSink& sink, bool keep_going, ProgressLine& progress)
      : block_writer_(writer, sink, keep_going), sink_(sink), progress_(progress) {
    progress_.measure_bytes_with([this] { return bytes_written_through_; });
  }
  ParallelOutput(const ParallelOutput&) = delete;
  ParallelOutput& operator=(const ParallelOutput&) = delete;

  /// Sets the writer thread's stages of `stages`.
  template <class Block>
  void set_stages(io::OrderedBlockStages<Block, FormattedBlock>& stages) {
    stages.write = [this](FormattedBlock& block) {
      const bool go_on = block_writer_.write(block);
      bytes_written_through_ = block.input_bytes_through;
      progress_.count(block.row_ends.size());
      if (!go_on) stopped_ = true;
      return go_on;
    };
    stages.before_waiting = [this] {
      sink_.flush();
      progress_.check();
    };
  }
  bool had_bad_record() const { return block_writer_.had_bad_record(); }
  const std::atomic<bool>& stopped() const { return stopped_; }

 private:
  BlockWriter<Writer> block_writer_;
  io::OutputSink& sink_;
  ProgressLine& progress_;
  std::atomic<bool> stopped_{false};
  std::uint64_t bytes_written_through_{0};
};

/// For LineReader::set_wait on a parallel run's input `fd`: waits until it is readable,
/// and returns false, so that reading ends, once `stopped` (the writer has stopped the run:
/// a bad record, failed output), so that the run ends as promptly as on one thread even
/// where a pipe has nothing more yet.
std::function<bool()> wait_for_input_unless_stopped(int fd, const std::atomic<bool>& stopped);

}  // namespace iglic::cli
