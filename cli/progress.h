#pragma once
// The progress line of a long batch (classify, plot, analyze): when standard error is a
// terminal and the run has gone on for a second, one line there says how many records are
// done, how fast, and, for an input whose size is known (a regular file), how much of it
// and how long the rest will take (cli/progress_text.h); it is redrawn five times a second
// and cleared at the end. Nothing is shown when standard error is not a terminal, or with
// --quiet, so what a script captures is the same with and without it.
//
// Once the records are in, a run that goes on working (plot drawing its chart) can say so
// with begin_phase(): a thread of the line's own then keeps the line up, with the phase's
// seconds, while the caller's thread is busy elsewhere, until finish().
//
// It costs next to nothing per record: count() adds to a counter and compares, and looks
// at the clock only every so many records, as many as take about 5 ms. Messages clear the
// line before they are printed (cli/messages.h), and output to the same terminal can clear
// it before each write (io::OutputSink::set_before_write), so that nothing is written into
// the middle of it; it comes back at the next update.
//
// It is drawn only while iglic is in the terminal's foreground process group, so that a
// job sent to the background (`&`) draws nothing over the shell's prompt, and only in
// whole fields that fit the terminal's width (cli/progress_text.h). A SIGINT, SIGTERM or
// SIGHUP takes it off before the process ends (clear_progress_line_on_signals()).
//
// One thread counts: the one that writes the output and the messages. Drawing and
// clearing are serialised, for the phase's thread.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "iglic/io/streams.h"

namespace iglic::cli {

class ProgressLine {
 public:
  /// A line for `command` counting `records_noun` ("rows"), read from `input`: shown only
  /// where standard error is a terminal and not `quiet`.
  ProgressLine(std::string_view command, std::string_view records_noun,
               const io::InputFile& input, bool quiet);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// True where the line is to be shown at all.
  bool enabled() const { return enabled_; }

  /// Where the bytes of the input taken so far are read from, at each update (such as
  /// io::LineReader::bytes_consumed). Without it the line shows no percentage.
  void measure_bytes_with(std::function<std::uint64_t()> bytes_done) {
    bytes_done_ = std::move(bytes_done);
  }

  /// For work whose amount is known apart from the input's bytes (plan's pairs of one
  /// object): the percentage and the time left come from `done()` out of `total`.
  void measure_work_with(std::function<std::uint64_t()> done, std::uint64_t total) {
    bytes_done_ = std::move(done);
    bytes_total_ = total;
  }

  /// Where `sink` writes to a terminal (`fd`, standard output on the same screen), clears
  /// the line before each of its writes, so that the output's lines come out whole above it.
  void make_way_for(io::OutputSink& sink, int fd);

  /// `records` more are done.
  void count(std::uint64_t records = 1) {
    records_ += records;
    if (records_ >= next_clock_check_) check_clock();
  }
  /// Looks at the clock whatever the count: where the run may wait for input, so that a
  /// slow pipe's records still update the line.
  void check() {
    if (enabled_) check_clock();
  }
  /// Takes the line off the terminal until the next update, for a message or output.
  void clear();
  /// The records are all in and the run goes on with `phase` ("drawing the chart"): from
  /// now on the line says how many were read and for how long the phase has gone, kept up
  /// by a thread of its own (where the line is enabled) until finish(). Nothing more may
  /// be counted. Still shown only once the run has gone for the delay. Once per line.
  void begin_phase(std::string_view phase);
  /// Takes the line off for good, after stopping the phase's thread: the run's work is
  /// done, or what comes next (a message, the output) must not be drawn over.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  void check_clock();
  void draw(Clock::time_point now);
  void keep_phase_drawn();
  void write_to_terminal(const std::string& bytes);

  std::string command_;
  std::string records_noun_;
  bool enabled_{false};
  bool shown_{false};
  bool erase_with_spaces_{false};  ///< A terminal without ANSI erase (TERM=dumb).
  std::size_t shown_width_{0};
  std::function<std::uint64_t()> bytes_done_{};
  std::optional<std::uint64_t> bytes_total_{};
  std::uint64_t records_{0};
  std::uint64_t next_clock_check_{UINT64_MAX};
  std::uint64_t records_between_checks_{1};
  std::uint64_t records_at_last_check_{0};
  Clock::time_point start_{};
  Clock::time_point last_check_{};
  Clock::time_point next_draw_{};
  Clock::duration interval_{};

  std::mutex terminal_mutex_;  ///< Held to draw or clear: shown_ and shown_width_.
  std::string phase_{};
  Clock::time_point phase_start_{};
  std::thread phase_thread_{};
  std::mutex phase_mutex_;  ///< Guards phase_over_.
  std::condition_variable phase_wakeup_;
  bool phase_over_{false};
};

/// Clears the progress line on standard error, if one is shown, so that a message starts
/// a line of its own. print_error and print_warning call it.
void clear_progress_line();

/// Makes SIGINT, SIGTERM and SIGHUP clear the progress line, if one is drawn, and then do
/// what they did before (io::remove_temporary_files_on_signals: remove the temporary
/// output file and end the process). Call once in main, after that.
void clear_progress_line_on_signals();

/// Whether a line may be drawn on the terminal `fd`: not while the process is in the
/// background, where it would land on the shell's prompt. A terminal that is not the
/// process's controlling terminal has no foreground to be out of, and may be drawn on.
bool in_terminal_foreground(int fd);

}  // namespace iglic::cli
