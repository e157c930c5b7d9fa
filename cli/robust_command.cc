#include "robust_command.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include "block_output.h"
#include "exit_status.h"
#include "iglic/core/number_format.h"
#include "iglic/core/position_errors.h"
#include "iglic/io/object_reader.h"
#include "iglic/io/robustness_writer.h"
#include "iglic/io/streams.h"
#include "bad_records.h"
#include "messages.h"
#include "object_io_options.h"
#include "option_checks.h"
#include "output_target.h"
#include "progress.h"

namespace iglic::cli {
namespace {

/// The most samples an object may have: the lifting samples' c2* values are kept for the
/// percentiles, 8 bytes each (twice that while the blocks are joined).
constexpr std::uint64_t kMostSamples = 100'000'000;

/// Samples per block: what one thread takes at a time. Large enough that handing blocks
/// out costs nothing next to them (a block is about a millisecond), small enough that the
/// last blocks keep both cores busy and the progress line moves.
constexpr std::uint64_t kSamplesPerBlock = 4096;

struct RobustOptions {
  std::string input{};  ///< A path, or "-" for standard input.
  std::optional<std::string> input_format{};
  std::optional<std::string> format{};
  std::optional<std::string> output{};  ///< A path; standard output when absent or "-".
  double sigma_pos{};
  double sigma_angle{};
  double sigma_cg{};
  std::uint64_t samples{100'000};
  std::uint64_t seed{1};
  bool keep_going{false};
  std::optional<std::size_t> threads{};  ///< Threads; all cores when absent.
  bool quiet{false};
};

// The samples of one object on `threads` threads: blocks of kSamplesPerBlock handed out in
// turn, each tallied apart and the tallies joined in block order, so the tally is the one
// thread's whatever the threads and however they interleave. The calling thread works
// too, and alone reports progress, with the samples done so far by all.
SampleTally tally_in_blocks(const PositionErrorSampler& sampler, std::uint64_t samples,
                            std::size_t threads,
                            const std::function<void(std::uint64_t)>& samples_done) {
  const std::uint64_t block_count = (samples + kSamplesPerBlock - 1) / kSamplesPerBlock;
  std::vector<SampleTally> tallies(block_count);
  std::atomic<std::uint64_t> next_block{0};
  std::atomic<std::uint64_t> done{0};
  const auto work = [&](bool reports) {
    while (true) {
      const std::uint64_t block = next_block.fetch_add(1);
      if (block >= block_count) return;
      const std::uint64_t first = block * kSamplesPerBlock;
      const std::uint64_t count = std::min(kSamplesPerBlock, samples - first);
      // Tallied apart and moved in: neighbouring blocks' counts share cache lines, which
      // two threads counting into them at once would pass back and forth every sample.
      SampleTally tally;
      tally.lifting_c2_star.reserve(count);  // one allocation, not a dozen
      tally_samples(sampler, first, count, tally);
      tallies[block] = std::move(tally);
      const std::uint64_t all_done = done.fetch_add(count) + count;
      if (reports) samples_done(all_done);
    }
  };
  const std::size_t helpers =
      static_cast<std::size_t>(std::min<std::uint64_t>(threads, block_count)) - 1;
  std::vector<std::thread> helper_threads;
  helper_threads.reserve(helpers);
  for (std::size_t i = 0; i < helpers; ++i) helper_threads.emplace_back(work, false);
  work(true);
  for (std::thread& thread : helper_threads) thread.join();
  samples_done(done.load());

  std::size_t lifting = 0;
  for (const SampleTally& tally : tallies) lifting += tally.lifting_c2_star.size();
  SampleTally total;
  total.lifting_c2_star.reserve(lifting);  // joined without moving what is joined already
  for (SampleTally& tally : tallies) {
    total.append(tally);
    tally = {};
  }
  return total;
}

// "<place> (<name>): <sentence>", as analyze words a refused object.
std::string object_message(std::string_view place, const ObjectDescription& object,
                           std::string_view sentence) {
  std::string message(place);
  if (!object.name.empty()) message.append(" (").append(object.name).append(")");
  return message.append(": ").append(sentence);
}

// Samples each object as it arrives and writes its estimate before the next is read; a
// bad object follows analyze's policy for bad records.
class SamplingVisitor : public io::ObjectVisitor {
 public:
  SamplingVisitor(const RobustOptions& options, std::size_t threads,
                  io::RobustnessWriter& writer, io::OutputSink& sink, ProgressLine& progress,
                  const io::LineReader& reader)
      : options_(options), threads_(threads), writer_(writer), sink_(sink),
        bad_records_(sink, options.keep_going), progress_(progress), reader_(reader) {
    // The percentage: the input before this object, and this object's part of the input
    // in proportion to its samples done.
    progress_.measure_bytes_with([this] {
      const double fraction = static_cast<double>(object_samples_done_) /
                              static_cast<double>(options_.samples);
      return object_bytes_start_ +
             static_cast<std::uint64_t>(fraction *
                                        static_cast<double>(object_bytes_end_ - object_bytes_start_));
    });
  }

  bool on_object(const ObjectDescription& object, std::string_view place) override {
    const std::uint64_t object_index = records_++;
    start_object();
    std::variant<PlacedObject, ObjectError> placed = place_object(object);
    if (const auto* error = std::get_if<ObjectError>(&placed)) {
      io::RecordError record_error;
      record_error.message = io::describe_object_error(place, object, *error);
      if (!object.name.empty()) record_error.name = object.name;
      return report(record_error);
    }
    const PlacedObject& placed_object = std::get<PlacedObject>(placed);
    if (placed_object.fingers.size() != 2) {
      io::RecordError record_error;
      record_error.message = object_message(
          place, object,
          "robust samples two-finger grasps, and this object has " +
              std::to_string(placed_object.fingers.size()) +
              " fingers (analyze answers three or more exactly)");
      if (!object.name.empty()) record_error.name = object.name;
      return report(record_error);
    }
    const PositionErrorModel model{options_.sigma_pos, options_.sigma_angle, options_.sigma_cg};
    const PositionErrorSampler sampler(placed_object, model, options_.seed, object_index);
    std::uint64_t counted = 0;
    SampleTally tally =
        tally_in_blocks(sampler, options_.samples, threads_, [&](std::uint64_t done) {
          object_samples_done_ = done;
          progress_.count(done - counted);
          counted = done;
        });
    io::RobustnessRecord record;
    record.name = object.name;
    record.number = object_index + 1;
    record.seed = options_.seed;
    record.model = model;
    record.nominal_outcome = sampler.nominal_outcome();
    record.estimate = estimate_robustness(tally);
    writer_.write(record);
    sink_.flush();  // one object can take a while: its estimate comes out at once
    finish_object();
    return !sink_.failed();
  }
  bool on_record_error(const io::RecordError& error) override {
    ++records_;
    start_object();
    return report(error);
  }
  void on_warning(std::string_view message) override { bad_records_.warn(message); }
  bool had_bad_record() const { return bad_records_.seen(); }

 private:
  bool report(const io::RecordError& error) {
    finish_object();
    if (!bad_records_.report(error.message)) return false;
    writer_.write_error(error);
    return !sink_.failed();
  }
  void start_object() {
    object_samples_done_ = 0;
    object_bytes_end_ = reader_.bytes_consumed();
  }
  void finish_object() {
    object_samples_done_ = 0;
    object_bytes_start_ = object_bytes_end_;
  }

  const RobustOptions& options_;
  std::size_t threads_;
  io::RobustnessWriter& writer_;
  io::OutputSink& sink_;
  BadRecordPolicy bad_records_;
  ProgressLine& progress_;
  const io::LineReader& reader_;
  std::uint64_t records_{0};
  std::uint64_t object_samples_done_{0};
  std::uint64_t object_bytes_start_{0};
  std::uint64_t object_bytes_end_{0};
};

// A standard deviation must be a finite number >= 0 (the option's check has refused what
// is not a finite number).
bool check_sigma(std::string_view option, double value, std::string_view unit) {
  if (value >= 0) return true;
  print_error(std::string(option) + ": " + rounded_number(value, 7) +
              " must be at least 0 (a standard deviation, " + std::string(unit) + ")");
  return false;
}

int run_robust(const RobustOptions& options) {
  if (!check_sigma("--sigma-pos", options.sigma_pos, "length units along the boundary") ||
      !check_sigma("--sigma-angle", options.sigma_angle, "radians") ||
      !check_sigma("--sigma-cg", options.sigma_cg, "length units per axis")) {
    return kUsageError;
  }
  if (const auto refused = refuse_directory_input(options.input)) return *refused;
  const std::optional<ObjectRunFormats> formats =
      object_run_formats(options.input, options.input_format, options.format);
  if (!formats) return kUsageError;
  const io::ObjectInputFormat input_format = formats->input;
  const io::OutputFormat format = formats->output;

  const io::InputFile input(options.input);
  if (!input.ok()) {
    print_error(input.error());
    return kFileError;
  }
  OutputTarget target(options.output);
  if (target.open_failed()) return kFileError;

  io::OutputSink sink(target.fd());
  ProgressLine progress("robust", "samples", input, options.quiet);
  progress.make_way_for(sink, target.fd());
  const auto writer = io::make_robustness_writer(format, sink, options.keep_going);
  writer->begin();
  io::LineReader reader(input.fd(), [&sink, &progress] {
    sink.flush();
    progress.check();
  });
  SamplingVisitor visitor(options, thread_count(options.threads), *writer, sink, progress, reader);
  const io::ReadOutcome outcome = io::read_objects(reader, input_format, input.name(), visitor);
  progress.finish();
  writer->end();

  sink.flush();  // what was written comes out before any message about the input
  int status = visitor.had_bad_record() ? kBadInputData : kSuccess;
  bool complete = !visitor.had_bad_record() || options.keep_going;
  if (const auto failure = report_read_failure(outcome)) {
    status = *failure;
    complete = false;
  }
  return target.finish(sink, complete, status);
}

}  // namespace

Subcommand add_robust_command(CLI::App& app) {
  const auto options = std::make_shared<RobustOptions>();
  CLI::App& command = *app.add_subcommand(
      "robust", "Sample each two-finger object under normal errors in its fingers' positions "
                "and normals and in its centre of gravity: the share of each outcome with a "
                "95% Wilson interval, and c2*'s percentiles over the samples that lift");
  command.add_option("OBJECTS", options->input,
                     "JSON file of one object or {\"objects\": [...]}, or JSON Lines of objects "
                     "(- for standard input with --input-format)")
      ->required()
      ->type_name("");
  command.add_option("--sigma-pos", options->sigma_pos,
                     "Standard deviation of each finger's displacement along the boundary, "
                     "length units of arc (0 or more)")
      ->required()
      ->check(any_number())
      ->type_name("S");
  command.add_option("--sigma-angle", options->sigma_angle,
                     "Standard deviation of the turn of each finger's normal, radians (0 or "
                     "more)")
      ->required()
      ->check(any_number())
      ->type_name("A");
  command.add_option("--sigma-cg", options->sigma_cg,
                     "Standard deviation of each coordinate of the centre of gravity, length "
                     "units (0 or more)")
      ->required()
      ->check(any_number())
      ->type_name("C");
  command.add_option("--samples", options->samples,
                     "Samples per object, 1 to " + std::to_string(kMostSamples) +
                         " (default 100000)")
      ->check(whole_number_from(1, kMostSamples))
      ->type_name("N");
  command.add_option("--seed", options->seed,
                     "Seed of the samples' random streams, a whole number from 0 to "
                     "18446744073709551615 (default 1): the same seed gives the same output")
      ->check(whole_number_from(0, UINT64_MAX))
      ->type_name("K");
  add_object_io_options(command, options->input_format, options->format, options->output);
  command.add_flag("--keep-going", options->keep_going,
                   "Give a bad object an output row with its error and go on (the exit status "
                   "is still 2)");
  command.add_option("--threads", options->threads,
                     "Sample on N threads, 1 to 256 (default: one per core). The output is the "
                     "same for any N")
      ->check(whole_number_from(1, 256))
      ->type_name("N");
  command.add_flag("-q,--quiet", options->quiet,
                   "No progress line on a terminal (warnings and errors are still given)");
  command.footer(
      "Examples:\n"
      "  iglic robust samples/objects-block.json --sigma-pos 0.05 --sigma-angle 0.02 "
      "--sigma-cg 0.05 --format text\n"
      "  iglic robust samples/objects-block.json --sigma-pos 0.1 --sigma-angle 0 --sigma-cg 0 "
      "--samples 1000000 --seed 7 --format csv -o robustness.csv\n"
      "\n" + std::string(kExitStatusHelp));
  return {&command, [options] { return run_robust(*options); },
          {"--sigma-pos", "--sigma-angle", "--sigma-cg"}};
}

}  // namespace iglic::cli
