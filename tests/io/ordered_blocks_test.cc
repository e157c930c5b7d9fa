// The ordered block pipeline and the line blocks it reads: results in input order
// whatever the threads, a stop that drops what follows, bounded blocks in flight, and
// blocks that cut the input into the very lines LineReader reads.

#include "iglic/io/ordered_blocks.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "iglic/io/line_blocks.h"
#include "support/run_binary.h"

namespace iglic::io {
namespace {

// Runs blocks 0 .. count - 1 through `workers` workers that take a random time for each,
// and returns what the writer saw, stopping after block `stop_after` where given.
std::vector<int> run_numbers(int count, std::size_t workers, std::size_t in_flight,
                             int stop_after = -1, int* most_in_flight = nullptr) {
  std::vector<int> written;
  int next = 0;
  std::atomic<int> read_not_written{0};
  std::atomic<int> most{0};
  OrderedBlockStages<int, int> stages;
  stages.read = [&](int& block) {
    if (next == count) return false;
    block = next++;
    most = std::max(most.load(), ++read_not_written);
    return true;
  };
  stages.make_worker = [] {
    auto random = std::make_shared<std::mt19937>(7);
    return std::function<void(const int&, int&)>([random](const int& block, int& result) {
      std::this_thread::sleep_for(std::chrono::microseconds((*random)() % 200));
      result = 10 * block;
    });
  };
  stages.write = [&](int& result) {
    written.push_back(result);
    --read_not_written;
    return result / 10 != stop_after;
  };
  const bool finished = run_ordered_blocks(workers, in_flight, stages);
  EXPECT_EQ(finished, stop_after < 0 || stop_after >= count);
  if (most_in_flight != nullptr) *most_in_flight = most;
  return written;
}

// Whatever the number of workers and blocks in flight, every result is written once, in
// the order its block was read.
TEST(OrderedBlocks, WritesEveryResultInInputOrder) {
  for (const std::size_t workers : {1u, 2u, 5u}) {
    for (const std::size_t in_flight : {1u, 3u, 16u}) {
      const std::vector<int> written = run_numbers(300, workers, in_flight);
      ASSERT_EQ(written.size(), 300u);
      for (int i = 0; i < 300; ++i) EXPECT_EQ(written[static_cast<std::size_t>(i)], 10 * i);
    }
  }
}

// A writer that stops the run sees nothing after the block it stopped at.
TEST(OrderedBlocks, StopDropsWhatFollows) {
  const std::vector<int> written = run_numbers(300, 3, 8, 41);
  ASSERT_EQ(written.size(), 42u);
  EXPECT_EQ(written.back(), 410);
}

// No more blocks are read ahead of the writer than there are slots.
TEST(OrderedBlocks, BlocksInFlightAreBounded) {
  int most = 0;
  run_numbers(200, 4, 5, -1, &most);
  EXPECT_LE(most, 5);
}

// No input: nothing is written, and the run has finished.
TEST(OrderedBlocks, EmptyInputWritesNothing) {
  EXPECT_TRUE(run_numbers(0, 2, 4).empty());
}

// The lines of `text` as LineReader::next_line returns them, with their numbers.
std::vector<std::pair<std::size_t, std::string>> lines_one_by_one(const std::string& text) {
  const testing::TextInput input(text);
  LineReader reader(input.fd());
  std::vector<std::pair<std::size_t, std::string>> lines;
  std::string_view line;
  while (reader.next_line(line) == LineReader::Status::line) {
    lines.emplace_back(reader.line_number(), line);
  }
  return lines;
}

// The same, through blocks.
std::vector<std::pair<std::size_t, std::string>> lines_by_blocks(const std::string& text,
                                                                  std::size_t& blocks) {
  const testing::TextInput input(text);
  LineReader reader(input.fd());
  LineBlockCutter cutter(reader);
  std::vector<std::pair<std::size_t, std::string>> lines;
  LineBlock block;
  blocks = 0;
  while (cutter.next(block)) {
    ++blocks;
    EXPECT_EQ(block.text.back(), '\n');
    std::size_t number = block.first_line;
    std::size_t start = 0;
    while (start < block.text.size()) {
      const std::size_t end = block.text.find('\n', start);
      lines.emplace_back(number++, block.text.substr(start, end - start));
      start = end + 1;
    }
  }
  EXPECT_EQ(cutter.outcome("t").kind, ReadOutcome::Kind::finished);
  return lines;
}

// Blocks hold the lines LineReader returns, numbered the same, blank lines included: a
// byte-order mark skipped, CR LF and LF ends, a last line without a newline (in a block of
// its own: it is whole only once the end of the input is known); and an input longer than
// the reader's buffer comes in several blocks.
TEST(LineBlocks, HoldTheLinesLineReaderReads) {
  std::string text = "\xEF\xBB\xBF{\"a\": 1}\r\n\n  \nlast";
  std::size_t blocks = 0;
  EXPECT_EQ(lines_by_blocks(text, blocks), lines_one_by_one(text));
  EXPECT_EQ(blocks, 2u);
  std::string many;
  for (int i = 0; i < 20000; ++i) many += (i % 7 == 0 ? "" : "line ") + std::to_string(i) + "\n";
  EXPECT_EQ(lines_by_blocks(many, blocks), lines_one_by_one(many));
  EXPECT_GT(blocks, 1u);
}

// A line over the limit ends the blocks after the lines before it, and the outcome names
// it as read_json_lines does.
TEST(LineBlocks, LineOverTheLimitEndsThem) {
  const std::string text = "one\ntwo\n" + std::string(kLongestLine + 10, 'x') + "\nafter\n";
  const testing::TextInput input(text);
  LineReader reader(input.fd());
  LineBlockCutter cutter(reader);
  LineBlock block;
  std::string seen;
  while (cutter.next(block)) seen += block.text;
  EXPECT_EQ(seen, "one\ntwo\n");
  const ReadOutcome outcome = cutter.outcome("t");
  EXPECT_EQ(outcome.kind, ReadOutcome::Kind::invalid);
  EXPECT_EQ(outcome.message, "t:3: line longer than " + std::to_string(kLongestLine) + " bytes");
}

}  // namespace
}  // namespace iglic::io
