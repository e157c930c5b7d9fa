#include "analyze_command.h"

#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "exit_status.h"
#include "iglic/core/number_format.h"
#include "iglic/core/object_analysis.h"
#include "iglic/io/analysis_writer.h"
#include "iglic/io/object_reader.h"
#include "iglic/io/streams.h"
#include "messages.h"
#include "output_target.h"

namespace iglic::cli {
namespace {

struct AnalyzeOptions {
  std::string input{};  ///< A path, or "-" for standard input.
  std::optional<std::string> input_format{};
  std::optional<std::string> format{};
  std::optional<std::string> output{};  ///< A path; standard output when absent or "-".
  double vertex_margin{kNearVertexFraction};
  bool keep_going{false};
};

// Places and analyses each object as it arrives and writes its row before the next is
// read; a bad object follows classify's policy for bad records.
class AnalyzingVisitor : public io::ObjectVisitor {
 public:
  AnalyzingVisitor(io::AnalysisWriter& writer, io::OutputSink& sink, bool keep_going,
                   double vertex_margin)
      : writer_(writer), sink_(sink), keep_going_(keep_going), vertex_margin_(vertex_margin) {}

  bool on_object(const ObjectDescription& object, std::string_view place) override {
    std::variant<PlacedObject, ObjectError> placed = place_object(object);
    if (const auto* error = std::get_if<ObjectError>(&placed)) {
      io::RecordError record_error;
      record_error.message = io::describe_object_error(place, object, *error);
      if (!object.name.empty()) record_error.name = object.name;
      return on_record_error(record_error);
    }
    writer_.write(analyze_object(std::get<PlacedObject>(std::move(placed)), vertex_margin_));
    return !sink_.failed();
  }
  bool on_record_error(const io::RecordError& error) override {
    had_bad_record_ = true;
    sink_.flush();  // the rows before the bad one come out before its message
    print_error(error.message);
    if (!keep_going_) return false;
    writer_.write_error(error);
    return !sink_.failed();
  }
  void on_warning(std::string_view message) override {
    sink_.flush();
    print_warning(message);
  }
  bool had_bad_record() const { return had_bad_record_; }

 private:
  io::AnalysisWriter& writer_;
  io::OutputSink& sink_;
  bool keep_going_;
  double vertex_margin_;
  bool had_bad_record_{false};
};

io::OutputFormat default_output_format(io::ObjectInputFormat format) {
  return format == io::ObjectInputFormat::json ? io::OutputFormat::json : io::OutputFormat::jsonl;
}

int run_analyze(const AnalyzeOptions& options) {
  if (!(options.vertex_margin >= 0 && options.vertex_margin < 0.5)) {
    print_error("--vertex-margin: " + rounded_number(options.vertex_margin, 7) +
                " must lie in [0, 0.5), a fraction of the edge's length");
    return kUsageError;
  }
  std::string why;
  const std::optional<io::ObjectInputFormat> input_format =
      io::choose_object_input_format(options.input, options.input_format, why);
  if (!input_format) {
    print_error(why);
    return kUsageError;
  }
  const io::OutputFormat format = options.format ? *io::output_format_from_name(*options.format)
                                                 : default_output_format(*input_format);

  const io::InputFile input(options.input);
  if (!input.ok()) {
    print_error(input.error());
    return kFileError;
  }
  OutputTarget target(options.output);
  if (target.open_failed()) return kFileError;

  io::OutputSink sink(target.fd());
  // Flush before waiting for input, so a pipeline sees each row as soon as it is done.
  io::LineReader reader(input.fd(), [&sink] { sink.flush(); });
  const auto writer = io::make_analysis_writer(format, sink, options.keep_going);
  AnalyzingVisitor visitor(*writer, sink, options.keep_going, options.vertex_margin);
  writer->begin();
  const io::ReadOutcome outcome = io::read_objects(reader, *input_format, input.name(), visitor);
  writer->end();

  sink.flush();  // what was written comes out before any message about the input
  int status = visitor.had_bad_record() ? kBadInputData : kSuccess;
  bool complete = !visitor.had_bad_record() || options.keep_going;
  switch (outcome.kind) {
    case io::ReadOutcome::Kind::finished:
    case io::ReadOutcome::Kind::stopped:
      break;
    case io::ReadOutcome::Kind::invalid:
      print_error(outcome.message);
      status = kBadInputData;
      complete = false;
      break;
    case io::ReadOutcome::Kind::unreadable:
      print_error(outcome.message);
      status = kFileError;
      complete = false;
      break;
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
      ->required();
  command.add_option("--input-format", options->input_format,
                     "Input format when the extension does not tell")
      ->check(CLI::IsMember({"jsonl", "json"}))
      ->type_name("json|jsonl");
  command.add_option("-f,--format", options->format,
                     "Output format (default: the input's, json or jsonl)")
      ->check(CLI::IsMember({"text", "csv", "jsonl", "json"}))
      ->type_name("text|csv|jsonl|json");
  command.add_option("-o,--output", options->output,
                     "Write to FILE, replacing it only when the run completes (default: "
                     "standard output)")
      ->type_name("FILE");
  command.add_option("--vertex-margin", options->vertex_margin,
                     "Warn about a contact within this fraction of its edge's length from a "
                     "vertex (default 0.05)")
      ->type_name("FRACTION");
  command.add_flag("--keep-going", options->keep_going,
                   "Give a bad object an output row with outcome 'error' and go on (the exit "
                   "status is still 2)");
  command.footer(
      "Examples:\n"
      "  iglic analyze samples/objects.json --format text\n"
      "  iglic analyze samples/objects.json --format csv -o analyses.csv\n"
      "  generate-objects | iglic analyze - --input-format jsonl\n"
      "\n" + std::string(kExitStatusHelp));
  return {&command, [options] { return run_analyze(*options); }, {}};
}

}  // namespace iglic::cli
