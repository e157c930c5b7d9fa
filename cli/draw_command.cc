#include "draw_command.h"

#include <charconv>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "exit_status.h"
#include "iglic/core/number_format.h"
#include "iglic/core/object_analysis.h"
#include "iglic/figure/object_diagram.h"
#include "iglic/io/object_reader.h"
#include "iglic/io/streams.h"
#include "iglic/render/object_diagram_renderer.h"
#include "image_output.h"
#include "messages.h"
#include "option_checks.h"
#include "output_target.h"

namespace iglic::cli {
namespace {

struct DrawOptions {
  std::string input{};  ///< A path, or "-" for standard input.
  std::optional<std::string> input_format{};
  /// Which object of a file of several: its name, or else its index from 0.
  std::optional<std::string> object{};
  std::optional<std::string> title{};
  bool no_chart{false};
  double vertex_margin{kNearVertexFraction};
  ImageOutputOptions image{};
};

// "12" -> 12; empty for anything but a plain non-negative integer.
std::optional<std::size_t> as_index(std::string_view text) {
  std::size_t index = 0;
  const char* end = text.data() + text.size();
  const auto [rest, error] = std::from_chars(text.data(), end, index);
  if (text.empty() || error != std::errc() || rest != end) return std::nullopt;
  return index;
}

// Keeps the object to draw: the one --object chooses by name (the first of that name) or
// by index, or, without --object, the only one. Any malformed object stops the reading:
// a file with a bad record is bad input even where the bad record is not the one drawn.
class ChoosingVisitor : public io::ObjectVisitor {
 public:
  explicit ChoosingVisitor(const std::optional<std::string>& wanted) : wanted_(wanted) {}

  bool on_object(const ObjectDescription& object, std::string_view place) override {
    const std::size_t index = count_++;
    if (chosen_ && (!wanted_ || chosen_by_name_)) return true;
    if (!wanted_) {
      keep(object, place);
    } else if (object.name == *wanted_) {
      keep(object, place);
      chosen_by_name_ = true;
    } else if (!chosen_ && as_index(*wanted_) == index) {
      keep(object, place);
    }
    return true;
  }
  bool on_record_error(const io::RecordError& error) override {
    print_error(error.message);
    had_bad_record_ = true;
    return false;
  }
  void on_warning(std::string_view message) override { print_warning(message); }

  std::size_t count() const { return count_; }
  bool had_bad_record() const { return had_bad_record_; }
  const std::optional<ObjectDescription>& chosen() const { return chosen_; }
  const std::string& place() const { return place_; }

 private:
  void keep(const ObjectDescription& object, std::string_view place) {
    chosen_ = object;
    place_ = std::string(place);
  }

  const std::optional<std::string>& wanted_;
  std::size_t count_{0};
  bool had_bad_record_{false};
  bool chosen_by_name_{false};
  std::optional<ObjectDescription> chosen_{};
  std::string place_{};
};

int run_draw(const DrawOptions& options) {
  if (!(options.vertex_margin >= 0 && options.vertex_margin < 0.5)) {
    print_error("--vertex-margin: " + rounded_number(options.vertex_margin, 7) +
                " must lie in [0, 0.5), a fraction of the edge's length");
    return kUsageError;
  }
  const std::string& path = options.input;
  if (const auto refused = refuse_directory_input(path)) return *refused;
  std::string why;
  const std::optional<io::ObjectInputFormat> input_format =
      io::choose_object_input_format(path, options.input_format, why);
  if (!input_format) {
    print_error(why);
    return kUsageError;
  }
  if (path == "-" && !options.image.output) {
    print_error("drawing standard input needs -o FILE (or -o - for standard output)");
    return kUsageError;
  }
  const std::optional<ImageDestination> destination =
      image_destination(options.image, input_stem(path, "diagram"));
  if (!destination) return kUsageError;

  const io::InputFile input(path);
  if (!input.ok()) {
    print_error(input.error());
    return kFileError;
  }
  OutputTarget target(destination->path);
  if (target.open_failed()) return kFileError;

  ChoosingVisitor visitor(options.object);
  io::LineReader reader(input.fd());
  const io::ReadOutcome outcome = io::read_objects(reader, *input_format, input.name(), visitor);
  if (const auto failure = report_read_failure(outcome)) return *failure;
  // Returning before target.finish leaves an existing output file as it was.
  if (visitor.had_bad_record()) return kBadInputData;
  if (visitor.count() == 0) {
    print_error(input.name() + " holds no object to draw");
    return kBadInputData;
  }
  if (!visitor.chosen()) {
    const std::string count = std::to_string(visitor.count());
    print_error(input.name() + " has no object named " + *options.object +
                (as_index(*options.object)
                     ? ", and " + *options.object + " is not an index of its " + count +
                           (visitor.count() == 1 ? " object (0)"
                                                 : " objects (0 to " +
                                                       std::to_string(visitor.count() - 1) + ")")
                     : ""));
    return kUsageError;
  }
  if (!options.object && visitor.count() > 1) {
    print_error(input.name() + " holds " + std::to_string(visitor.count()) +
                " objects: choose the one to draw with --object NAME or --object INDEX (0 to " +
                std::to_string(visitor.count() - 1) + ")");
    return kUsageError;
  }

  const ObjectDescription& description = *visitor.chosen();
  const auto placed = place_object(description);
  if (const auto* error = std::get_if<ObjectError>(&placed)) {
    print_error(io::describe_object_error(visitor.place(), description, *error));
    return kBadInputData;
  }
  // The analysis analyze reports, so that the two commands cannot disagree.
  const ObjectAnalysis analysis =
      analyze_object(std::get<PlacedObject>(placed), options.vertex_margin);
  const figure::GraspAnalysis grasp =
      analysis.two_fingers ? figure::GraspAnalysis{*analysis.two_fingers}
                           : figure::GraspAnalysis{*analysis.fingers};
  figure::ObjectDiagramOptions diagram_options;
  diagram_options.title = options.title;
  diagram_options.chart_panel = !options.no_chart;
  const figure::ObjectDiagram diagram =
      figure::object_diagram(analysis.object, grasp, analysis.warnings, diagram_options);
  const render::RenderResult rendered = render::render_object_diagram(
      diagram, page_options(options.image), destination->format);
  render::release_process_caches();  // one diagram per run
  return write_image(rendered, "the grasp diagram", target);
}

}  // namespace

Subcommand add_draw_command(CLI::App& app) {
  const auto options = std::make_shared<DrawOptions>();
  CLI::App& command = *app.add_subcommand(
      "draw", "Draw an object's grasp diagram: its forces, q and the motion squeezing starts, "
              "with its P and C on a small chart beside it");
  command
      .add_option("OBJECT", options->input,
                  "JSON document of one object, {\"objects\": [...]} or JSON Lines (- for "
                  "standard input with --input-format)")
      ->required()
      ->type_name("");
  command.add_option("--input-format", options->input_format,
                     "json or jsonl: the input's format, where its extension does not tell")
      ->check(one_of({"json", "jsonl"}))
      ->type_name("FORMAT");
  command.add_option("--object", options->object,
                     "Which object of a file of several to draw: its name, or else its index "
                     "from 0 (required when the file holds more than one)")
      ->type_name("NAME|INDEX");
  command.add_option("--title", options->title,
                     "The diagram's title (default: the object's name; \"\" for none)")
      ->type_name("TEXT");
  command.add_flag("--no-chart", options->no_chart, "Leave out the small chart beside the object");
  command.add_option("--vertex-margin", options->vertex_margin,
                     "Warn about a contact within this fraction of its edge's length from a "
                     "vertex, from 0 to below 0.5 (default 0.05), as analyze does")
      ->check(any_number())
      ->type_name("FRACTION");
  add_image_output_options(command, options->image);
  command.footer(
      "Examples:\n"
      "  iglic draw samples/objects-block.json -o block.png\n"
      "  iglic draw samples/objects.json --object paper-example-16 -o p1.svg\n"
      "  iglic draw samples/objects.jsonl --object 2 --no-chart -o - > third.png\n"
      "\n"
      "The caption says what squeezing does: which support contact breaks and which way the\n"
      "object turns about the one that stays, or that it jams, lifts clear or slides. With\n"
      "three or more fingers it gives the exact answer and draws its witness forces. Without -o\n"
      "the diagram goes to OBJECT's name with .png (or the --format's extension) in the\n"
      "working directory.\n"
      + std::string(kExitStatusHelp));
  return {&command, [options] { return run_draw(*options); }, {}};
}

}  // namespace iglic::cli
