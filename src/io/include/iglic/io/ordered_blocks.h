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
  /// On the calling thread: fills the next block; false when there is none.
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

/// Runs `stages` with `workers` worker threads (at least 1) and up to `blocks_in_flight`
/// blocks (at least 1) between reading and writing. Returns false when the writer stopped
/// the run, true when every block was written.
template <class Block, class Result>
bool run_ordered_blocks(std::size_t workers, std::size_t blocks_in_flight,
                        const OrderedBlockStages<Block, Result>& stages) {
  struct Slot {
    Block block{};
    Result result{};
  };
  const std::size_t slot_count = blocks_in_flight > 0 ? blocks_in_flight : 1;
  std::vector<Slot> slots(slot_count);
  std::mutex mutex;
  std::condition_variable work_ready;    // a block is read, or the run ends
  std::condition_variable result_ready;  // a block is worked on, or reading has ended
  std::condition_variable slot_free;     // a result is written, or the run stops
  // Blocks are numbered in input order; block k lives in slot k % slot_count.
  std::size_t read_count = 0;     // blocks read
  std::size_t taken_count = 0;    // blocks a worker has taken
  std::size_t written_count = 0;  // results written (or dropped)
  std::vector<bool> done(slot_count, false);
  bool reading_ended = false;
  bool stopped = false;

  const auto work = [&] {
    const std::function<void(const Block&, Result&)> worker = stages.make_worker();
    std::unique_lock lock(mutex);
    while (true) {
      work_ready.wait(lock, [&] { return stopped || taken_count < read_count || reading_ended; });
      if (stopped || taken_count == read_count) return;
      const std::size_t k = taken_count++;
      Slot& slot = slots[k % slot_count];
      lock.unlock();
      worker(slot.block, slot.result);
      lock.lock();
      done[k % slot_count] = true;
      if (k == written_count) result_ready.notify_one();
    }
  };

  const auto write = [&] {
    std::unique_lock lock(mutex);
    while (true) {
      const std::size_t k = written_count;
      const auto ready = [&] { return done[k % slot_count] || (reading_ended && k == read_count); };
      if (!ready() && stages.before_waiting) {
        lock.unlock();
        stages.before_waiting();
        lock.lock();
      }
      result_ready.wait(lock, ready);
      if (!done[k % slot_count]) return;  // everything read has been written
      lock.unlock();
      const bool go_on = stages.write(slots[k % slot_count].result);
      lock.lock();
      done[k % slot_count] = false;
      ++written_count;
      if (!go_on) {
        stopped = true;
        work_ready.notify_all();
      }
      slot_free.notify_one();
      if (stopped) return;
    }
  };

  std::vector<std::thread> threads;
  threads.reserve(workers + 1);
  for (std::size_t i = 0; i < (workers > 0 ? workers : 1); ++i) threads.emplace_back(work);
  std::thread writer(write);
  {
    std::unique_lock lock(mutex);
    while (true) {
      slot_free.wait(lock, [&] { return stopped || read_count - written_count < slot_count; });
      if (stopped) break;
      Slot& slot = slots[read_count % slot_count];
      lock.unlock();
      // The slot is free: no worker or writer touches it until read_count counts it.
      const bool more = stages.read(slot.block);
      lock.lock();
      if (!more) break;
      ++read_count;
      work_ready.notify_one();
    }
    reading_ended = true;
    work_ready.notify_all();
    result_ready.notify_one();
  }
  writer.join();
  for (std::thread& thread : threads) thread.join();
  std::lock_guard lock(mutex);
  return !stopped;
}

}  // namespace iglic::io
