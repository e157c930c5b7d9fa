#pragma once
// An ordered block pipeline: blocks of input read on the calling thread, each worked on
// (parsed, computed, formatted) by one of several worker threads, and the results handed
// to a writer thread strictly in input order. So a batch that is a sequence of independent
// records (JSON Lines, CSV rows) uses every core and still writes exactly what one thread
// would, in the same order, messages included, as long as the writer does all that shows.
//
// Memory is bounded: at most `blocks_in_flight` blocks are read and not yet written, and
// their slots (a Block and a Result each) are reused, so a worker that keeps its buffers
// allocates nothing once the first blocks have gone through. The writer can stop the run
// (a fatal error, a closed pipe): reading stops at the next block, and blocks still in
// flight are dropped unwritten.
//
// Threads share nothing but the slots, whose hand-over from reader to worker to writer
// goes through one mutex: a slot is touched by one thread at a time.

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace iglic::io {

template <class Block, class Result>
struct OrderedBlockStages {
  /// On the calling thread: fills the next block; false when there is none (not used by
  /// OrderedBlockRun, whose caller fills blocks itself).
  std::function<bool(Block&)> read;
  /// Once on each worker thread: the function that works on one block there, with
  /// whatever that thread keeps from block to block.
  std::function<std::function<void(const Block&, Result&)>()> make_worker;
  /// On the writer thread, in input order: takes a block's result; false to stop the run.
  std::function<bool(Result&)> write;
  /// On the writer thread, before it waits for the next result (to flush its output, so
  /// that a pipeline sees what is done as soon as it is done).
  std::function<void()> before_waiting{};
};

/// The same pipeline, driven from the calling thread: where the input is read by a parser
/// that pushes records as it finds them (a CSV table, a JSON document) rather than by a
/// `read` stage that fills a block when asked. The caller takes a free block with
/// acquire(), fills it, hands it over with submit(), and ends with finish().
template <class Block, class Result>
class OrderedBlockRun {
 public:
  /// Starts `workers` worker threads (at least 1) and the writer thread, with up to
  /// `blocks_in_flight` blocks (at least 1) between reading and writing. `stages.read`
  /// is not used.
  OrderedBlockRun(std::size_t workers, std::size_t blocks_in_flight,
                  const OrderedBlockStages<Block, Result>& stages)
      : stages_(stages), slots_(blocks_in_flight > 0 ? blocks_in_flight : 1),
        done_(slots_.size(), false) {
    const std::size_t count = workers > 0 ? workers : 1;
    threads_.reserve(count + 1);
    for (std::size_t i = 0; i < count; ++i) threads_.emplace_back([this] { work(); });
    threads_.emplace_back([this] { write(); });
  }
  ~OrderedBlockRun() { finish(); }
  OrderedBlockRun(const OrderedBlockRun&) = delete;
  OrderedBlockRun& operator=(const OrderedBlockRun&) = delete;

  /// The next block to fill, once one is free (it may hold an earlier block's contents);
  /// nullptr once the writer has stopped the run. Precondition: no block is acquired and
  /// not yet submitted.
  Block* acquire() {
    std::unique_lock lock(mutex_);
    slot_free_.wait(lock, [&] { return stopped_ || read_count_ - written_count_ < slots_.size(); });
    if (stopped_) return nullptr;
    // The slot is free: no worker or writer touches it until read_count_ counts it.
    return &slots_[read_count_ % slots_.size()].block;
  }
  /// Hands the block acquire() gave over to the workers.
  void submit() {
    std::lock_guard lock(mutex_);
    ++read_count_;
    work_ready_.notify_one();
  }
  /// Ends reading (a block acquired and not submitted is dropped), waits until every block
  /// submitted is written or the run has stopped, and returns false where the writer
  /// stopped it. Once called, later calls return the same.
  bool finish() {
    if (!threads_.empty()) {
      {
        std::lock_guard lock(mutex_);
        reading_ended_ = true;
        work_ready_.notify_all();
        result_ready_.notify_one();
      }
      for (std::thread& thread : threads_) thread.join();
      threads_.clear();
    }
    std::lock_guard lock(mutex_);
    return !stopped_;
  }

 private:
  // A slot on cache lines of its own: the threads write their slots' vectors and strings
  // (their sizes, with every row) side by side, and two slots sharing a line would pass it
  // back and forth between the cores with every write, which costs more than the work.
  struct alignas(64) Slot {
    Block block{};
    Result result{};
  };

  void work() {
    const std::function<void(const Block&, Result&)> worker = stages_.make_worker();
    std::unique_lock lock(mutex_);
    while (true) {
      work_ready_.wait(lock,
                       [&] { return stopped_ || taken_count_ < read_count_ || reading_ended_; });
      if (stopped_ || taken_count_ == read_count_) return;
      const std::size_t k = taken_count_++;
      Slot& slot = slots_[k % slots_.size()];
      lock.unlock();
      worker(slot.block, slot.result);
      lock.lock();
      done_[k % slots_.size()] = true;
      if (k == written_count_) result_ready_.notify_one();
    }
  }

  void write() {
    std::unique_lock lock(mutex_);
    while (true) {
      const std::size_t k = written_count_;
      const auto ready = [&] {
        return done_[k % slots_.size()] || (reading_ended_ && k == read_count_);
      };
      if (!ready() && stages_.before_waiting) {
        lock.unlock();
        stages_.before_waiting();
        lock.lock();
      }
      result_ready_.wait(lock, ready);
      if (!done_[k % slots_.size()]) return;  // everything read has been written
      lock.unlock();
      const bool go_on = stages_.write(slots_[k % slots_.size()].result);
      lock.lock();
      done_[k % slots_.size()] = false;
      ++written_count_;
      if (!go_on) {
        stopped_ = true;
        work_ready_.notify_all();
      }
      slot_free_.notify_one();
      if (stopped_) return;
    }
  }

  const OrderedBlockStages<Block, Result>& stages_;
  std::vector<Slot> slots_;
  std::mutex mutex_;
  std::condition_variable work_ready_;    // a block is read, or the run ends
  std::condition_variable result_ready_;  // a block is worked on, or reading has ended
  std::condition_variable slot_free_;     // a result is written, or the run stops
  // Blocks are numbered in input order; block k lives in slot k % slots_.size().
  std::size_t read_count_{0};     // blocks read
  std::size_t taken_count_{0};    // blocks a worker has taken
  std::size_t written_count_{0};  // results written (or dropped)
  std::vector<bool> done_;
  bool reading_ended_{false};
  bool stopped_{false};
  std::vector<std::thread> threads_{};
};

/// Runs `stages` with `workers` worker threads (at least 1) and up to `blocks_in_flight`
/// blocks (at least 1) between reading and writing. Returns false when the writer stopped
/// the run, true when every block was written.
template <class Block, class Result>
bool run_ordered_blocks(std::size_t workers, std::size_t blocks_in_flight,
                        const OrderedBlockStages<Block, Result>& stages) {
  OrderedBlockRun<Block, Result> run(workers, blocks_in_flight, stages);
  while (Block* block = run.acquire()) {
    if (!stages.read(*block)) break;
    run.submit();
  }
  return run.finish();
}

}  // namespace iglic::io
