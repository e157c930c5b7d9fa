#include "analyze_command.h"

#include <cstdint>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "exit_status.h"
#include "iglic/core/number_format.h"
#include "iglic/core/object_analysis.h"
#include "iglic/io/analysis_writer.h"
#include "iglic/io/line_blocks.h"
#include "iglic/io/object_reader.h"
#include "iglic/io/ordered_blocks.h"
#include "iglic/io/streams.h"
#include "iglic/io/unknown_key_warnings.h"
#include "bad_records.h"
#include "block_output.h"
#include "messages.h"
#include "object_io_options.h"
#include "option_checks.h"
#include "output_target.h"
#include "progress.h"

namespace iglic::cli {
namespace {

struct AnalyzeOptions {
  std::string input{};  ///< A path, or "-" for standard input.
  std::optional<std::string> input_format{};
  std::optional<std::string> format{};
  std::optional<std::string> output{};  ///< A path; standard output when absent or "-".
  double vertex_margin{kNearVertexFraction};
  bool keep_going{false};
  std::optional<std::size_t> threads{};  ///< Worker threads; all cores when absent.
  bool quiet{false};  ///< No progress line.
  bool no_header{false};  ///< CSV output without its header row.
};

// The object placed and analysed, or why it could not be placed, worded with its place.
std::variant<ObjectAnalysis, io::RecordError> analyse(const ObjectDescription& object,
                                                      std::string_view place,
                                                      double vertex_margin) {
  std::variant<PlacedObject, ObjectError> placed = place_object(object);
  if (const auto* error = std::get_if<ObjectError>(&placed)) {
    io::RecordError record_error;
    record_error.message = io::describe_object_error(place, object, *error);
    if (!object.name.empty()) record_error.name = object.name;
    return record_error;
  }
  return analyze_object(std::get<PlacedObject>(std::move(placed)), vertex_margin);
}

// Places and analyses each object as it arrives and writes its row before the next is
// read; a bad object follows classify's policy for bad records.
class AnalyzingVisitor : public io::ObjectVisitor {
 public:
  AnalyzingVisitor(io::AnalysisWriter& writer, io::OutputSink& sink, bool keep_going,
                   double vertex_margin, ProgressLine& progress)
      : writer_(writer), sink_(sink), bad_records_(sink, keep_going),
        vertex_margin_(vertex_margin), progress_(progress) {}

  bool on_object(const ObjectDescription& object, std::string_view place) override {
    const auto analysed = analyse(object, place, vertex_margin_);
    if (const auto* error = std::get_if<io::RecordError>(&analysed)) return on_record_error(*error);
    writer_.write(std::get<ObjectAnalysis>(analysed));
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
  io::AnalysisWriter& writer_;
  io::OutputSink& sink_;
  BadRecordPolicy bad_records_;
  double vertex_margin_;
  ProgressLine& progress_;
};

// The parallel path (--threads above 1, JSON Lines input): blocks of lines are read on
// the main thread, each placed, analysed and formatted on a worker thread, and written in
// input order on a writer thread, which alone writes the output and the messages, as the
// one-thread path would have: the same bytes, the same messages in the same order, and
// the same stop at the first bad object without --keep-going.

// A block of input lines, and how far into the input it ends, for the progress line.
struct InputBlock {
  io::LineBlock lines{};
  std::uint64_t input_bytes_through{};
};

// Analyses the objects of one block after another on a worker thread.
class BlockAnalyzingVisitor : public io::ObjectVisitor {
 public:
  BlockAnalyzingVisitor(io::OutputFormat format, bool keep_going, double vertex_margin)
      : format_(format), keep_going_(keep_going), vertex_margin_(vertex_margin) {}

  void start(FormattedBlock& block) {
    block.clear();
    block_ = &block;
    writer_ = io::make_analysis_row_writer(format_, block.rows, keep_going_);
  }

  bool on_object(const ObjectDescription& object, std::string_view place) override {
    const auto analysed = analyse(object, place, vertex_margin_);
    if (const auto* error = std::get_if<io::RecordError>(&analysed)) return on_record_error(*error);
    writer_->write(std::get<ObjectAnalysis>(analysed));
    block_->end_row();
    return true;
  }
  bool on_record_error(const io::RecordError& error) override {
    block_->add_message().error = error.message;
    // Without --keep-going the run stops here: nothing after it is read or written.
    if (!keep_going_) return false;
    writer_->write_error(error);
    block_->end_row();
    return true;
  }
  void on_warning(std::string_view) override {}  // a block's warnings are undecided
  void on_undecided_warning(const io::UnknownKeyWarning& warning) override {
    block_->add_message().unknown_key = warning;
  }

 private:
  io::OutputFormat format_;
  bool keep_going_;
  double vertex_margin_;
  FormattedBlock* block_{nullptr};
  std::unique_ptr<io::AnalysisWriter> writer_{};
};

struct ParallelRun {
  io::ReadOutcome outcome{};
  bool had_bad_record{false};
};

ParallelRun analyze_lines_in_parallel(const AnalyzeOptions& options, std::size_t threads,
                                      const io::InputFile& input, io::AnalysisWriter& writer,
                                      io::OutputSink& sink, io::OutputFormat format,
                                      ProgressLine& progress) {
  // The reader waits for input without flushing: the writer thread owns the output, and
  // flushes before it waits for the next block. Once the writer has stopped the run (a bad
  // object, failed output), the reader stops waiting for a pipe that has nothing more yet,
  // so the run ends as promptly as on one thread.
  ParallelOutput<io::AnalysisWriter> output(writer, sink, options.keep_going, progress);
  io::LineReader reader(input.fd());
  reader.set_wait(wait_for_input_unless_stopped(input.fd(), output.stopped()));
  io::LineBlockCutter cutter(reader);
  io::OrderedBlockStages<InputBlock, FormattedBlock> stages;
  stages.read = [&cutter, &reader](InputBlock& block) {
    if (!cutter.next(block.lines)) return false;
    block.input_bytes_through = reader.bytes_consumed();
    return true;
  };
  stages.make_worker = [&options, &input, format]() {
    auto visitor = std::make_shared<BlockAnalyzingVisitor>(format, options.keep_going,
                                                           options.vertex_margin);
    auto objects = std::make_shared<io::ObjectLineBlockReader>(input.name(), *visitor);
    return std::function<void(const InputBlock&, FormattedBlock&)>(
        [visitor, objects](const InputBlock& block, FormattedBlock& analyzed) {
          visitor->start(analyzed);
          objects->read(block.lines);
          analyzed.input_bytes_through = block.input_bytes_through;
        });
  };
  output.set_stages(stages);
  // Enough blocks in flight to keep every worker busy while the writer writes one.
  const bool finished = io::run_ordered_blocks(threads, 4 * threads, stages);
  progress.finish();  // before the output goes
  ParallelRun run;
  run.had_bad_record = output.had_bad_record();
  run.outcome = finished ? cutter.outcome(input.name())
                         : io::ReadOutcome{io::ReadOutcome::Kind::stopped, {}};
  return run;
}

int run_analyze(const AnalyzeOptions& options) {
  if (!(options.vertex_margin >= 0 && options.vertex_margin < 0.5)) {
    print_error("--vertex-margin: " + rounded_number(options.vertex_margin, 7) +
                " must lie in [0, 0.5), a fraction of the edge's length");
    return kUsageError;
  }
  if (const auto refused = refuse_directory_input(options.input)) return *refused;
  const std::optional<ObjectRunFormats> formats =
      object_run_formats(options.input, options.input_format, options.format);
  if (!formats) return kUsageError;
  const io::ObjectInputFormat input_format = formats->input;
  const io::OutputFormat format = formats->output;
  if (const auto refused = refuse_header_option(options.no_header, format)) return *refused;

  const io::InputFile input(options.input);
  if (!input.ok()) {
    print_error(input.error());
    return kFileError;
  }
  OutputTarget target(options.output);
  if (target.open_failed()) return kFileError;

  io::OutputSink sink(target.fd());
  ProgressLine progress("analyze", "objects", input, options.quiet);
  progress.make_way_for(sink, target.fd());
  const auto writer = io::make_analysis_writer(format, sink, options.keep_going);
  const std::size_t threads = thread_count(options.threads);
  io::ReadOutcome outcome;
  bool had_bad_record = false;
  if (!options.no_header) writer->begin();
  if (threads > 1 && input_format == io::ObjectInputFormat::jsonl) {
    ParallelRun run =
        analyze_lines_in_parallel(options, threads, input, *writer, sink, format, progress);
    outcome = std::move(run.outcome);
    had_bad_record = run.had_bad_record;
  } else {
    // Flush before waiting for input, so a pipeline sees each row as soon as it is done.
    io::LineReader reader(input.fd(), [&sink, &progress] {
      sink.flush();
      progress.check();
    });
    progress.measure_bytes_with([&reader] { return reader.bytes_consumed(); });
    AnalyzingVisitor visitor(*writer, sink, options.keep_going, options.vertex_margin, progress);
    outcome = io::read_objects(reader, input_format, input.name(), visitor);
    had_bad_record = visitor.had_bad_record();
  }
  progress.finish();
  writer->end();

  sink.flush();  // what was written comes out before any message about the input
  int status = had_bad_record ? kBadInputData : kSuccess;
  bool complete = !had_bad_record || options.keep_going;
  if (const auto failure = report_read_failure(outcome)) {
    status = *failure;
    complete = false;
  }
  return target.finish(sink, complete, status);
}

}  // namespace

Subcommand add_analyze_command(CLI::App& app) {
  const auto options = std::make_shared<AnalyzeOptions>();
  CLI::App& command = *app.add_subcommand(
      "analyze", "Rest each object on the support, put its fingers on the chart (two) or "
                 "answer exactly (three or more), and warn about risky contacts");
  command.add_option("OBJECTS", options->input,
                     "JSON file of one object or {\"objects\": [...]}, or JSON Lines of objects "
                     "(- for standard input with --input-format)")
      ->required()
      ->type_name("");
  add_object_io_options(command, options->input_format, options->format, options->output);
  command.add_option("--vertex-margin", options->vertex_margin,
                     "Warn about a contact within this fraction of its edge's length from a "
                     "vertex, from 0 to below 0.5 (default 0.05)")
      ->check(any_number())
      ->type_name("FRACTION");
  command.add_flag("--keep-going", options->keep_going,
                   "Give a bad object an output row with outcome 'error' and go on (the exit "
                   "status is still 2)");
  command.add_option("--threads", options->threads,
                     "Analyse JSON Lines on N threads, 1 to 256 (default: one per core; 1 reads and "
                     "writes each object in turn). Output and messages are the same for "
                     "any N; rows still come out as soon as their block of input is done")
      ->check(whole_number_from(1, 256))
      ->type_name("N");
  command.add_flag("--no-header", options->no_header,
                   "CSV output without its header row: for the shards of a parallel run after "
                   "the first, or rows to append");
  command.add_flag("-q,--quiet", options->quiet,
                   "No progress line on a terminal (warnings and errors are still given)");
  command.footer(
      "Examples:\n"
      "  iglic analyze samples/objects.json --format text\n"
      "  iglic analyze samples/objects.json --format csv -o analyses.csv\n"
      "  scripts/random-objects.sh 100 | iglic analyze - --input-format jsonl\n"
      "\n" + std::string(kExitStatusHelp));
  return {&command, [options] { return run_analyze(*options); }, {}};
}

}  // namespace iglic::cli
