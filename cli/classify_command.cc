#include "classify_command.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "exit_status.h"
#include "iglic/core/liftability.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/io/number_text.h"
#include "iglic/io/ordered_blocks.h"
#include "iglic/io/result_writer.h"
#include "iglic/io/streams.h"
#include "bad_records.h"
#include "block_output.h"
#include "messages.h"
#include "option_checks.h"
#include "output_target.h"
#include "progress.h"

namespace iglic::cli {
namespace {

struct ClassifyOptions {
  std::optional<std::string> psi1{};      ///< Angle text, as given.
  std::optional<std::string> psi2{};
  std::optional<std::string> ratio{};
  std::optional<std::string> tg_ratio{};
  std::optional<std::string> input{};     ///< A path, or "-" for standard input.
  std::optional<std::string> input_format{};
  std::optional<std::string> format{};
  std::optional<std::string> output{};    ///< A path; standard output when absent or "-".
  bool keep_going{false};
  bool quiet{false};  ///< No progress line.
  bool no_header{false};  ///< CSV output without its header row.
  std::optional<std::size_t> threads{};  ///< Worker threads; all cores when absent.
};

// Classifies each record as it arrives and writes its row before the next is read.
class ClassifyingVisitor : public io::GraspVisitor {
 public:
  ClassifyingVisitor(io::ResultWriter& writer, io::OutputSink& sink, bool keep_going,
                     ProgressLine& progress)
      : writer_(writer), sink_(sink), bad_records_(sink, keep_going), progress_(progress) {}

  bool on_grasp(const io::GraspInput& input) override {
    writer_.write(input, classify(input.grasp));
    progress_.count();
    return !sink_.failed();
  }
  bool on_record_error(const io::RecordError& error) override {
    if (!bad_records_.report(error.message)) return false;
    writer_.write_error(error);
    progress_.count();
    return !sink_.failed();
  }
  void on_warning(std::string_view message) override { bad_records_.warn(message); }
  bool had_bad_record() const { return bad_records_.seen(); }

 private:
  io::ResultWriter& writer_;
  io::OutputSink& sink_;
  BadRecordPolicy bad_records_;
  ProgressLine& progress_;
};

// The parallel path (--threads above 1): the input is parsed on the main thread, as on
// one thread (so records are numbered and worded alike, whatever the format), into blocks
// of grasps; each block is classified and formatted on a worker thread, and written in
// input order on a writer thread, which alone writes the output and the messages
// (block_output.h). Parsing is the smaller part of the work; classifying and above all
// formatting the numbers of each row is the larger, and that is what the workers share.

// A block of grasps as read, and what the reader said between them.
struct GraspBlock {
  struct Note {
    std::size_t grasps_before{};
    std::optional<io::RecordError> error{};  ///< A bad record; else a warning.
    std::string warning{};
  };
  std::vector<io::GraspInput> grasps{};  ///< The first `count` are the block's.
  std::size_t count{0};
  std::vector<Note> notes{};
  std::uint64_t input_bytes_through{};

  void clear() {
    count = 0;  // the grasps stay, so that their names' storage is reused
    notes.clear();
  }
  void add(const io::GraspInput& input) {
    if (count == grasps.size()) {
      grasps.push_back(input);
    } else {
      grasps[count] = input;
    }
    ++count;
  }
};

// Grasps to a block: the number that keeps the hand-over between threads rare (a block's
// rows are about 100 kB of CSV) and the blocks in flight small. A block is also handed
// over before every read of the input (64 kB, or one line where it is longer), so it
// holds no more than what a read brought, however long the names.
constexpr std::size_t kGraspsPerBlock = 1024;

// On the main thread: fills blocks with what the reader finds, and hands each over when it
// is full, when the reader would wait for input (so that a pipeline's rows keep coming),
// and at the end.
class GraspBlockFiller : public io::GraspVisitor {
 public:
  GraspBlockFiller(io::OrderedBlockRun<GraspBlock, FormattedBlock>& run, bool keep_going)
      : run_(run), keep_going_(keep_going) {}

  bool on_grasp(const io::GraspInput& input) override {
    GraspBlock* block = current();
    if (block == nullptr) return false;  // the writer has stopped the run
    block->add(input);
    hand_over_if_full(*block);
    return true;
  }
  bool on_record_error(const io::RecordError& error) override {
    GraspBlock* block = current();
    if (block == nullptr) return false;
    block->notes.push_back({block->count, error, {}});
    if (keep_going_) {
      hand_over_if_full(*block);
      return true;
    }
    hand_over();  // the run stops at this record: nothing after it is read or written
    return false;
  }
  void on_warning(std::string_view message) override {
    if (GraspBlock* block = current()) block->notes.push_back({block->count, {}, std::string(message)});
  }

  /// Hands over the block filled so far, if any, as reaching `input_bytes_through`.
  void hand_over(std::uint64_t input_bytes_through) {
    if (block_ == nullptr) return;
    block_->input_bytes_through = input_bytes_through;
    run_.submit();
    block_ = nullptr;
  }
  void set_bytes_consumed(std::function<std::uint64_t()> bytes_consumed) {
    bytes_consumed_ = std::move(bytes_consumed);
  }
  void hand_over() { hand_over(bytes_consumed_ ? bytes_consumed_() : 0); }

 private:
  void hand_over_if_full(const GraspBlock& block) {
    if (block.count + block.notes.size() >= kGraspsPerBlock) hand_over();
  }
  GraspBlock* current() {
    if (block_ == nullptr) {
      block_ = run_.acquire();
      if (block_ != nullptr) block_->clear();
    }
    return block_;
  }

  io::OrderedBlockRun<GraspBlock, FormattedBlock>& run_;
  bool keep_going_;
  GraspBlock* block_{nullptr};
  std::function<std::uint64_t()> bytes_consumed_{};
};

// On a worker thread: a block's rows, classified and formatted, and its messages between
// them, as ClassifyingVisitor would have written and said them.
void classify_block(const GraspBlock& block, io::OutputFormat format, bool keep_going,
                    FormattedBlock& formatted) {
  formatted.clear();
  const auto rows = io::make_result_row_writer(format, formatted.rows, keep_going);
  std::size_t written = 0;
  const auto write_grasps_until = [&](std::size_t until) {
    for (; written < until; ++written) {
      const io::GraspInput& input = block.grasps[written];
      rows->write(input, classify(input.grasp));
      formatted.end_row();
    }
  };
  for (const GraspBlock::Note& note : block.notes) {
    write_grasps_until(note.grasps_before);
    if (!note.error) {
      formatted.add_message().warning = note.warning;
      continue;
    }
    formatted.add_message().error = note.error->message;
    if (keep_going) {
      rows->write_error(*note.error);
      formatted.end_row();
    }
  }
  write_grasps_until(block.count);
  formatted.input_bytes_through = block.input_bytes_through;
}

struct ParallelRun {
  io::ReadOutcome outcome{};
  bool had_bad_record{false};
};

ParallelRun classify_in_parallel(const ClassifyOptions& options, std::size_t threads,
                                 const io::InputFile& input, io::InputFormat input_format,
                                 io::ResultWriter& writer, io::OutputSink& sink,
                                 io::OutputFormat format, ProgressLine& progress) {
  ParallelOutput<io::ResultWriter> output(writer, sink, options.keep_going, progress);
  io::OrderedBlockStages<GraspBlock, FormattedBlock> stages;
  stages.make_worker = [format, keep_going = options.keep_going]() {
    return std::function<void(const GraspBlock&, FormattedBlock&)>(
        [format, keep_going](const GraspBlock& block, FormattedBlock& formatted) {
          classify_block(block, format, keep_going, formatted);
        });
  };
  output.set_stages(stages);

  ParallelRun run;
  {
    // Enough blocks in flight to keep every worker busy while the writer writes one.
    io::OrderedBlockRun<GraspBlock, FormattedBlock> blocks(threads, 4 * threads, stages);
    GraspBlockFiller filler(blocks, options.keep_going);
    // The reader hands over what it has before it waits for input; it does not flush, as
    // the writer thread owns the output. Once the writer has stopped the run, the reader
    // stops waiting for a pipe that has nothing more yet.
    io::LineReader reader(input.fd(), [&filler] { filler.hand_over(); });
    reader.set_wait(wait_for_input_unless_stopped(input.fd(), output.stopped()));
    filler.set_bytes_consumed([&reader] { return reader.bytes_consumed(); });
    run.outcome = io::read_grasps(reader, input_format, input.name(), filler);
    filler.hand_over();
    if (!blocks.finish()) run.outcome = io::ReadOutcome{io::ReadOutcome::Kind::stopped, {}};
  }
  progress.finish();  // before the output goes
  run.had_bad_record = output.had_bad_record();
  return run;
}

std::optional<double> parse_flag(const std::optional<std::string>& text, std::string_view flag,
                                 bool angle, int& status) {
  if (!text) return std::nullopt;
  const io::ParsedNumber parsed = angle ? io::parse_angle(*text) : io::parse_number(*text);
  if (parsed.error != io::NumberTextError::none) {
    print_error(std::string(flag) + ": " + io::describe_number_error(*text, parsed.error, angle));
    status = kBadInputData;
    return std::nullopt;
  }
  return parsed.value;
}

int classify_one(const ClassifyOptions& options) {
  if (!options.psi1 || !options.psi2 || !options.ratio) {
    // Name what is missing, so that one run tells all of it.
    std::vector<std::string> missing;
    if (!options.psi1) missing.emplace_back("--psi1");
    if (!options.psi2) missing.emplace_back("--psi2");
    if (!options.ratio) missing.emplace_back("--ratio");
    const bool some_given = missing.size() < 3 || options.tg_ratio;
    print_error("classify needs " + list_text(missing, "and") + (some_given ? " too" : "") +
                " (or --input FILE); see iglic classify --help");
    return kUsageError;
  }
  if (options.keep_going || options.threads) {
    print_error(std::string(options.keep_going ? "--keep-going" : "--threads") +
                " applies to --input only");
    return kUsageError;
  }
  io::OutputFormat format = io::OutputFormat::text;
  if (options.format) format = *io::output_format_from_name(*options.format);
  if (const auto refused = refuse_header_option(options.no_header, format)) return *refused;

  int status = kSuccess;
  io::GraspInput input;
  const auto psi1 = parse_flag(options.psi1, "--psi1", true, status);
  const auto psi2 = parse_flag(options.psi2, "--psi2", true, status);
  const auto ratio = parse_flag(options.ratio, "--ratio", false, status);
  input.grasp.tg_ratio = parse_flag(options.tg_ratio, "--tg-ratio", false, status);
  if (status != kSuccess) return status;
  input.grasp.psi1 = *psi1;
  input.grasp.psi2 = *psi2;
  input.grasp.ratio = *ratio;
  if (const auto invalid = grasp_configuration_error(input.grasp)) {
    const auto [flag, text] = [&]() -> std::pair<std::string_view, const std::string&> {
      switch (invalid->field) {
        case GraspField::psi1: return {"--psi1", *options.psi1};
        case GraspField::psi2: return {"--psi2", *options.psi2};
        case GraspField::ratio: return {"--ratio", *options.ratio};
        case GraspField::tg_ratio: return {"--tg-ratio", *options.tg_ratio};
      }
      return {"--tg-ratio", *options.tg_ratio};
    }();
    print_error(std::string(flag) + ": " + text + " " + std::string(invalid->requirement));
    return kBadInputData;
  }

  OutputTarget target(options.output);
  if (target.open_failed()) return kFileError;
  io::OutputSink sink(target.fd());
  const auto writer = io::make_result_writer(format, sink, false);
  if (!options.no_header) writer->begin();
  writer->write(input, classify(input.grasp));
  writer->end();
  return target.finish(sink, true, kSuccess);
}

int classify_stream(const ClassifyOptions& options) {
  if (options.psi1 || options.psi2 || options.ratio || options.tg_ratio) {
    print_error("give either --input or --psi1/--psi2/--ratio, not both");
    return kUsageError;
  }
  const std::string& path = *options.input;
  if (const auto refused = refuse_directory_input(path)) return *refused;
  std::string why;
  const std::optional<io::InputFormat> input_format =
      io::choose_input_format(path, options.input_format, why);
  if (!input_format) {
    print_error(why);
    return kUsageError;
  }
  const io::OutputFormat format = options.format ? *io::output_format_from_name(*options.format)
                                                 : io::output_format_for(*input_format);
  if (const auto refused = refuse_header_option(options.no_header, format)) return *refused;

  const io::InputFile input(path);
  if (!input.ok()) {
    print_error(input.error());
    return kFileError;
  }
  OutputTarget target(options.output);
  if (target.open_failed()) return kFileError;

  io::OutputSink sink(target.fd());
  ProgressLine progress("classify", "rows", input, options.quiet);
  progress.make_way_for(sink, target.fd());
  const auto writer = io::make_result_writer(format, sink, options.keep_going);
  const std::size_t threads = thread_count(options.threads);
  io::ReadOutcome outcome;
  bool had_bad_record = false;
  if (!options.no_header) writer->begin();
  if (threads > 1) {
    ParallelRun run = classify_in_parallel(options, threads, input, *input_format, *writer,
                                           sink, format, progress);
    outcome = std::move(run.outcome);
    had_bad_record = run.had_bad_record;
  } else {
    // Flush before waiting for input, so a pipeline sees each row as soon as it is done.
    io::LineReader reader(input.fd(), [&sink, &progress] {
      sink.flush();
      progress.check();
    });
    progress.measure_bytes_with([&reader] { return reader.bytes_consumed(); });
    ClassifyingVisitor visitor(*writer, sink, options.keep_going, progress);
    outcome = io::read_grasps(reader, *input_format, input.name(), visitor);
    had_bad_record = visitor.had_bad_record();
  }
  writer->end();
  progress.finish();

  sink.flush();  // what was written comes out before any message about the input
  int status = had_bad_record ? kBadInputData : kSuccess;
  bool complete = !had_bad_record || options.keep_going;
  if (const auto failure = report_read_failure(outcome)) {
    status = *failure;
    complete = false;
  }
  return target.finish(sink, complete, status);
}

int run_classify(const ClassifyOptions& options) {
  return options.input ? classify_stream(options) : classify_one(options);
}

}  // namespace

Subcommand add_classify_command(CLI::App& app) {
  const auto options = std::make_shared<ClassifyOptions>();
  CLI::App& command = *app.add_subcommand(
      "classify", "Say what squeezing does to a grasp: slide, jam, break3, break4, break34 or "
                  "break3or4");
  command.add_option("--psi1", options->psi1,
                     "Finger 1's inward normal angle (region S): radians, 180deg, pi, 7pi/6")
      ->type_name("ANGLE");
  command.add_option("--psi2", options->psi2,
                     "Finger 2's inward normal angle (region S'): radians, -45deg, -pi/4")
      ->type_name("ANGLE");
  command.add_option("--ratio", options->ratio, "Moment-arm ratio t2/t3")->type_name("R");
  command.add_option("--tg-ratio", options->tg_ratio,
                     "t_g/t3, the weight's moment arm over contact 3's, in (-1, 0); needed for "
                     "c2*, c1* and to decide break3 against break4")
      ->type_name("G");
  command.add_option("-i,--input", options->input,
                     "Classify every grasp in FILE (CSV, JSON Lines or {\"grasps\": [...]} JSON; "
                     "- for standard input)")
      ->type_name("FILE");
  command.add_option("--input-format", options->input_format,
                     "csv, jsonl or json: the input's format, where its extension does not tell")
      ->check(one_of({"csv", "jsonl", "json"}))
      ->type_name("FORMAT");
  command.add_option("-f,--format", options->format,
                     "text, csv, jsonl or json: the output format (default: text for one "
                     "grasp, the input's format for --input)")
      ->check(one_of({"text", "csv", "jsonl", "json"}))
      ->type_name("FORMAT");
  command.add_option("-o,--output", options->output,
                     "Write to FILE, replacing it only when the run completes (default: "
                     "standard output)")
      ->type_name("FILE");
  command.add_flag("--keep-going", options->keep_going,
                   "With --input: give a bad record an output row with outcome 'error' and go "
                   "on (the exit status is still 2)");
  command.add_option("--threads", options->threads,
                     "With --input: classify on N threads, 1 to 256 (default: one per core; 1 "
                     "reads, classifies and writes each grasp in turn). Output and messages "
                     "are the same for any N; rows still come out as soon as their block of "
                     "input is done")
      ->check(whole_number_from(1, 256))
      ->type_name("N");
  command.add_flag("--no-header", options->no_header,
                   "CSV output without its header row: for the shards of a parallel run after "
                   "the first, or rows to append");
  command.add_flag("-q,--quiet", options->quiet,
                   "With --input: no progress line on a terminal (warnings and errors are "
                   "still given)");
  command.footer(
      "Examples:\n"
      "  iglic classify --psi1 pi --psi2 -pi/4 --ratio -0.75 --tg-ratio -0.5\n"
      "  iglic classify --psi1 210deg --psi2 45deg --ratio 0.7 --format json\n"
      "  iglic classify --input samples/paper-grasps.csv\n"
      "  scripts/random-grasps.sh 1000 | iglic classify --input - --input-format csv | head\n"
      "\n"
      + std::string(kExitStatusHelp));
  return {&command, [options] { return run_classify(*options); },
          {"--psi1", "--psi2", "--ratio", "--tg-ratio"}};
}

}  // namespace iglic::cli
