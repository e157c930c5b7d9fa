#include "plot_command.h"

#include <memory>
#include <optional>
#include <string>

#include "chart_options.h"
#include "exit_status.h"
#include "iglic/figure/chart_figure.h"
#include "iglic/core/object_analysis.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/io/object_reader.h"
#include "iglic/io/streams.h"
#include "iglic/render/chart_renderer.h"
#include "image_output.h"
#include "messages.h"
#include "option_checks.h"
#include "output_target.h"
#include "progress.h"

namespace iglic::cli {
namespace {

struct PlotOptions {
  std::string input{};  ///< A path, or "-" for standard input.
  std::optional<std::string> input_format{};
  ImageOutputOptions image{};
  ChartContentOptions content{};
  bool keep_going{false};
  bool objects{false};  ///< Read objects, whatever the content looks like.
  bool quiet{false};    ///< No progress line.
};

// Adds each grasp to the chart as it is read; bad records follow classify's policy. A
// grasp without a name is "grasp N", N its number among the input's records, bad ones
// too, as the readers' messages name it ("grasps.csv:5: grasp 4: ..."), so that the
// chart and a message about the same record agree even where --keep-going left some out.
class ChartingVisitor : public io::GraspVisitor {
 public:
  ChartingVisitor(figure::ChartBuilder& builder, bool keep_going, ProgressLine& progress)
      : builder_(builder), keep_going_(keep_going), progress_(progress) {}

  bool on_grasp(const io::GraspInput& input) override {
    static const std::string kNoName;
    builder_.add_grasp(input.name ? *input.name : kNoName, input.grasp, count_record());
    return true;
  }
  /// Counts one more good record, whether or not it goes on the chart, and gives the name
  /// the chart shows for it: `name`, or "grasp N" where it is empty.
  std::string name_of_next_record(const std::string& name) {
    const std::size_t number = count_record();
    return name.empty() ? "grasp " + std::to_string(number) : name;
  }
  /// Counts one more good record; its number among the records, from 1.
  std::size_t count_record() {
    progress_.count();
    return ++records_;
  }
  bool on_record_error(const io::RecordError& error) override {
    ++records_;
    progress_.count();
    had_bad_record_ = true;
    print_error(error.message);
    return keep_going_;
  }
  void on_warning(std::string_view message) override {
    print_warning(message);
  }
  bool had_bad_record() const { return had_bad_record_; }

 private:
  figure::ChartBuilder& builder_;
  bool keep_going_;
  bool had_bad_record_{false};
  std::size_t records_{0};
  ProgressLine& progress_;
};

// Puts each two-finger object's grasp on the chart, named after its object, or "grasp N"
// for an unnamed one, N its number among all the input's records as for grasps. What the
// chart cannot show is passed over with a warning, and still counted: three fingers or
// more (analyze answers those exactly) and two fingers that do not oppose. Bad objects are
// bad records.
class ObjectChartingVisitor : public io::ObjectVisitor {
 public:
  ObjectChartingVisitor(figure::ChartBuilder& builder, ChartingVisitor& records)
      : builder_(builder), records_(records) {}

  bool on_object(const ObjectDescription& object, std::string_view place) override {
    std::variant<PlacedObject, ObjectError> placed = place_object(object);
    if (const auto* error = std::get_if<ObjectError>(&placed)) {
      io::RecordError record_error;
      record_error.message = io::describe_object_error(place, object, *error);
      return records_.on_record_error(record_error);
    }
    const PlacedObject& placed_object = std::get<PlacedObject>(placed);
    const std::string shown_name = records_.name_of_next_record(object.name);
    const std::string label =
        std::string(place) + (object.name.empty() ? "" : " (" + object.name + ")");
    if (placed_object.fingers.size() != 2) {
      print_warning(label + ": " + std::to_string(placed_object.fingers.size()) +
                    " fingers: the chart shows two-finger grasps, so it is left off (iglic "
                    "analyze answers it exactly)");
      return true;
    }
    const TwoFingerAnalysis analysis = analyze_two_fingers(placed_object, 0, 1);
    if (const auto* reason = std::get_if<FingersDoNotOppose>(&analysis)) {
      print_warning(label + ": " + describe(*reason) + "; it has no point on the chart");
      return true;
    }
    builder_.add_grasp(shown_name, std::get<TwoFingerGrasp>(analysis).configuration);
    return true;
  }
  bool on_record_error(const io::RecordError& error) override {
    return records_.on_record_error(error);
  }
  void on_warning(std::string_view message) override { records_.on_warning(message); }

 private:
  figure::ChartBuilder& builder_;
  ChartingVisitor& records_;
};

// "samples/fig7.json" -> "fig7.json".
std::string base_name(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

int run_plot(const PlotOptions& options) {
  const ImageOutputOptions& image = options.image;
  const ChartContentOptions& content = options.content;
  const std::string& path = options.input;
  const bool from_stdin = path == "-";
  if (const auto refused = refuse_directory_input(path)) return *refused;
  std::string why;
  const std::optional<io::InputFormat> input_format =
      io::choose_input_format(path, options.input_format, why);
  if (!input_format) {
    print_error(why);
    return kUsageError;
  }
  if (from_stdin && !image.output) {
    print_error("plotting standard input needs -o FILE (or -o - for standard output)");
    return kUsageError;
  }
  std::optional<std::vector<double>> ratios;
  if (content.ratios) {
    ratios = parse_ratio_list(*content.ratios, "--ratios");
    if (!ratios) return kBadInputData;
  }
  const std::optional<ImageDestination> destination = image_destination(image, input_stem(path, "chart"));
  if (!destination) return kUsageError;

  const io::InputFile input(path);
  if (!input.ok()) {
    print_error(input.error());
    return kFileError;
  }
  OutputTarget target(destination->path);
  if (target.open_failed()) return kFileError;

  // Objects are recognised by their keys (docs/objects.md, "Plotting objects").
  const bool objects = *input_format != io::InputFormat::csv &&
                       (options.objects || io::input_holds_objects(input.fd()));
  figure::ChartBuilder builder(
      render::crowd_grid_cells(page_options(image), destination->format));
  // The line counts the records read, then says the chart is being drawn (which for
  // millions of grasps takes longer than reading them) until the image is ready.
  ProgressLine progress("plot", objects ? "objects" : "rows", input, options.quiet);
  ChartingVisitor visitor(builder, options.keep_going, progress);
  io::LineReader reader(input.fd(), [&progress] { progress.check(); });
  progress.measure_bytes_with([&reader] { return reader.bytes_consumed(); });
  io::ReadOutcome outcome;
  if (objects) {
    ObjectChartingVisitor object_visitor(builder, visitor);
    outcome = io::read_objects(reader,
                               *input_format == io::InputFormat::json ? io::ObjectInputFormat::json
                                                                      : io::ObjectInputFormat::jsonl,
                               input.name(), object_visitor);
  } else {
    outcome = io::read_grasps(reader, *input_format, input.name(), visitor);
  }
  if (const auto failure = report_read_failure(outcome)) return *failure;
  // As classify: a bad record stops the run and leaves the output alone, unless
  // --keep-going, which draws the good records and still ends with status 2.
  if (visitor.had_bad_record() && !options.keep_going) return kBadInputData;
  const int status = visitor.had_bad_record() ? kBadInputData : kSuccess;

  // The command line first, then the JSON document, then the defaults.
  const io::ChartSettings& settings = outcome.settings;
  figure::ChartOptions chart_options;
  if (ratios) {
    chart_options.ratios = *ratios;
  } else if (settings.ratios) {
    chart_options.ratios = *settings.ratios;
  }
  chart_options.degrees = content.degrees || settings.degrees.value_or(false);
  if (content.shade) {
    if (builder.grasp_ratios().size() != 1) {
      print_error("--shade shades region B4 for one ratio, but the grasps on the chart have " +
                        (builder.grasp_ratios().size() > figure::kMaxGraspCurves
                             ? "more than " + std::to_string(figure::kMaxGraspCurves)
                             : std::to_string(builder.grasp_ratios().size())) +
                        " distinct ratios");
      return kUsageError;
    }
    chart_options.shaded_ratio = builder.grasp_ratios().front();
  }
  if (content.title) {
    chart_options.title = *content.title;
  } else if (settings.title) {
    chart_options.title = *settings.title;
  }
  progress.begin_phase("drawing the chart");
  figure::Chart chart = std::move(builder).finish(chart_options);
  if (!content.title && !settings.title) {
    chart.title = "Initial Grasp Liftability Chart: " + std::to_string(chart.grasp_count) +
                  (chart.grasp_count == 1 ? " grasp" : " grasps") + " from " +
                  (from_stdin ? std::string("standard input") : base_name(path));
  }
  if (chart.grasp_count == 0) {
    progress.finish();  // the bare chart is drawn at once
    print_error((from_stdin ? std::string("standard input") : path) +
                " holds no grasps: drawing the bare chart");
  }
  const render::RenderResult rendered = render_chart_image(chart, image, *destination);
  progress.finish();  // before the image goes out, to standard output perhaps
  const int written = write_image(rendered, "the chart", target);
  return written != kSuccess ? written : status;
}

}  // namespace

Subcommand add_plot_command(CLI::App& app) {
  const auto options = std::make_shared<PlotOptions>();
  CLI::App& command = *app.add_subcommand(
      "plot", "Classify every grasp of a file and draw it on the chart, each with its curve C");
  command.add_option("GRASPS", options->input,
                     "CSV, JSON Lines or {\"grasps\": [...]} JSON file of grasps (- for "
                     "standard input with --input-format); a JSON document may also carry "
                     "\"title\", \"ratios\" and \"units\". Or a file of two-finger objects "
                     "(docs/objects.md)")
      ->required()
      ->type_name("");
  command.add_option("--input-format", options->input_format,
                     "csv, jsonl or json: the input's format, where its extension does not tell")
      ->check(one_of({"csv", "jsonl", "json"}))
      ->type_name("FORMAT");
  add_image_output_options(command, options->image, render::kSmallestChartWidth,
                           render::kSmallestChartHeight);
  add_chart_content_options(command, options->content);
  command.add_flag("--shade", options->content.shade,
                   "When every grasp on the chart has the same ratio: shade region B4 below its "
                   "curve C and say whether B3 holds");
  command.add_flag("--objects", options->objects,
                   "Read GRASPS as objects with two fingers, each grasp named after its object "
                   "(a file of objects is recognised by its keys; standard input through a "
                   "pipe needs this)");
  command.add_flag("--keep-going", options->keep_going,
                   "Draw the chart of the good records even if some are bad (the exit status "
                   "is still 2)");
  command.add_flag("-q,--quiet", options->quiet,
                   "No progress line on a terminal while the records are read and the chart "
                   "drawn (warnings and errors are still given)");
  command.footer(
      "Examples:\n"
      "  iglic plot samples/fig7.json -o fig7.png\n"
      "  iglic plot samples/paper-grasps.csv -o grasps.svg --degrees\n"
      "  iglic plot samples/objects.json -o objects.png\n"
      "  scripts/random-grasps.sh 1000 | iglic plot - --input-format csv -o chart.pdf\n"
      "\n"
      "Markers: jam square, break3 left-pointing triangle (contact 3, the left one, breaks),\n"
      "break4 right-pointing triangle, break34 diamond, break3or4 circle; grasps outside the\n"
      "chart (slide) are listed beside it. Over 30 grasps the names are left off, over 6\n"
      "distinct ratios the grasps' own curves. Without -o the chart goes to GRASPS's name\n"
      "with .png (or the --format's extension) in the working directory.\n"
      + std::string(kExitStatusHelp));
  return {&command, [options] { return run_plot(*options); }, {"--ratios"}};
}

}  // namespace iglic::cli
