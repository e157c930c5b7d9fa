#include "plan_command.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "exit_status.h"
#include "iglic/core/grasp_plan.h"
#include "iglic/figure/liftability_map_figure.h"
#include "iglic/render/liftability_map_renderer.h"
#include "iglic/core/number_format.h"
#include "iglic/io/object_reader.h"
#include "iglic/io/plan_writer.h"
#include "iglic/io/streams.h"
#include "bad_records.h"
#include "block_output.h"
#include "image_output.h"
#include "messages.h"
#include "object_io_options.h"
#include "option_checks.h"
#include "output_target.h"
#include "progress.h"

namespace iglic::cli {
namespace {

struct PlanOptions {
  std::string input{};  ///< A path, or "-" for standard input.
  std::optional<std::string> input_format{};
  std::string want{};
  std::size_t fingers{2};
  std::optional<std::size_t> resolution{};
  std::size_t top{5};
  std::string rank{"margin"};
  std::optional<std::string> format{};
  std::optional<std::string> output{};
  std::optional<std::string> map{};  ///< Where to draw the liftability map.
  double vertex_margin{kNearVertexFraction};
  bool keep_going{false};
  std::optional<std::size_t> threads{};
  bool quiet{false};
};

// The most positions per finger for three fingers: 400 make 10.6 million triples.
constexpr std::size_t kMaxTripleResolution = 400;

// Plans each object as it arrives and writes its plan before the next is read; a bad
// object follows classify's policy for bad records.
class PlanningVisitor : public io::ObjectVisitor {
 public:
  /// `map`, where given, is the format to draw the first object's liftability map in.
  PlanningVisitor(io::PlanWriter& writer, io::OutputSink& sink, const PlanRequest& request,
                  bool keep_going, std::size_t threads, ProgressLine& progress,
                  std::optional<render::ImageFormat> map, std::string_view input_name)
      : writer_(writer), sink_(sink), request_(request), bad_records_(sink, keep_going),
        threads_(threads), progress_(progress), map_format_(map), input_name_(input_name) {}

  bool on_object(const ObjectDescription& object, std::string_view place) override {
    const auto placed = place_object(object, FingerPlacement::ignore);
    if (const auto* error = std::get_if<ObjectError>(&placed)) {
      io::RecordError record_error;
      record_error.message = io::describe_object_error(place, object, *error);
      if (!object.name.empty()) record_error.name = object.name;
      return on_record_error(record_error);
    }
    // The progress line counts pairs (triples) and measures this object's share of them.
    const std::uint64_t n = request_.resolution;
    const std::uint64_t total = request_.fingers == 2 ? n * (n - 1) / 2 : n * (n - 1) * (n - 2) / 6;
    object_done_ = 0;
    progress_.measure_work_with([this] { return object_done_; }, total);
    struct Context {
      PlanningVisitor* visitor;
      std::uint64_t total;
    } context{this, total};
    const auto report = [](double fraction, void* opaque) {
      auto* c = static_cast<Context*>(opaque);
      const auto done = static_cast<std::uint64_t>(fraction * static_cast<double>(c->total));
      if (done > c->visitor->object_done_) {
        c->visitor->progress_.count(done - c->visitor->object_done_);
        c->visitor->object_done_ = done;
      }
    };
    const bool shown = progress_.enabled();
    const GraspPlan plan = plan_grasps(object, request_, threads_, shown ? +report : nullptr,
                                       shown ? &context : nullptr);
    writer_.write(object.name, plan);
    if (map_format_) {
      if (objects_ > 0) {
        // Drawn after the run only if it completes: nothing is drawn of this run.
        map_.reset();
        too_many_for_map_ = true;
        print_error("--map draws the plan of one object, and " + std::string(input_name_) +
                    " holds more: give one object, or leave --map out");
        return false;
      }
      figure::LiftabilityMapOptions options;
      options.want = request_.want;
      render::PageOptions page;
      page.width = render::kMapPageWidth;
      page.height = render::kMapPageHeight;
      page.document_time = document_time();
      map_ = render::render_liftability_map(
          figure::liftability_map_figure(std::get<PlacedObject>(placed), plan, options), page,
          *map_format_);
    }
    ++objects_;
    return !sink_.failed();
  }
  bool on_record_error(const io::RecordError& error) override {
    if (!bad_records_.report(error.message)) return false;
    writer_.write_error(error);
    return !sink_.failed();
  }
  void on_warning(std::string_view message) override { bad_records_.warn(message); }
  bool had_bad_record() const { return bad_records_.seen(); }
  /// The map drawn of the first object, where --map asked for it and it could be drawn.
  const std::optional<render::RenderResult>& map() const { return map_; }
  bool too_many_for_map() const { return too_many_for_map_; }

 private:
  io::PlanWriter& writer_;
  io::OutputSink& sink_;
  const PlanRequest& request_;
  BadRecordPolicy bad_records_;
  std::size_t threads_;
  ProgressLine& progress_;
  std::uint64_t object_done_{0};
  std::optional<render::ImageFormat> map_format_;
  std::string_view input_name_;
  std::size_t objects_{0};
  std::optional<render::RenderResult> map_{};
  bool too_many_for_map_{false};
};

int run_plan(const PlanOptions& options) {
  PlanRequest request;
  request.want = *io::wanted_outcome_from_name(options.want);
  request.fingers = options.fingers;
  request.top = options.top;
  request.rank = options.rank == "force" ? PlanRanking::force : PlanRanking::margin;
  request.resolution = options.resolution.value_or(options.fingers == 3 ? kDefaultTripleResolution
                                                                        : kDefaultPlanResolution);
  if (options.fingers == 3 && request.want != WantedOutcome::lift_clear) {
    print_error("--fingers 3 plans grasps that lift clear: give --want lift-clear");
    return kUsageError;
  }
  if (options.fingers == 2 && request.want == WantedOutcome::lift_clear) {
    print_error("--want lift-clear needs three fingers (--fingers 3): two frictionless fingers "
                "lift an object clear only on the knife edge where both contacts break at once");
    return kUsageError;
  }
  const std::size_t largest = options.fingers == 3 ? kMaxTripleResolution : kMaxPlanResolution;
  const std::size_t smallest = options.fingers == 3 ? 3 : kMinPlanResolution;
  if (request.resolution < smallest || request.resolution > largest) {
    print_error("--resolution: " + std::to_string(request.resolution) + " must lie in [" +
                std::to_string(smallest) + ", " + std::to_string(largest) + "] for " +
                std::to_string(options.fingers) + " fingers");
    return kUsageError;
  }
  if (!(options.vertex_margin >= 0 && options.vertex_margin < 0.5)) {
    print_error("--vertex-margin: " + rounded_number(options.vertex_margin, 7) +
                " must lie in [0, 0.5), a fraction of the edge's length");
    return kUsageError;
  }
  request.near_vertex_fraction = options.vertex_margin;
  std::optional<render::ImageFormat> map_format;
  if (options.map) {
    if (options.fingers == 3) {
      print_error("--map draws the map of finger pairs: it takes two fingers");
      return kUsageError;
    }
    map_format = render::image_format_from_path(*options.map);
    if (!map_format || *options.map == "-") {
      print_error("--map: cannot tell the image format of " + *options.map +
                  " from its extension: give a .png, .svg or .pdf file");
      return kUsageError;
    }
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
  std::optional<OutputTarget> map_target;
  if (options.map) {
    map_target.emplace(options.map);
    if (map_target->open_failed()) return kFileError;
  }

  io::OutputSink sink(target.fd());
  ProgressLine progress("plan", request.fingers == 2 ? "pairs" : "triples", input, options.quiet);
  progress.make_way_for(sink, target.fd());
  const auto writer = io::make_plan_writer(format, sink, request, options.keep_going);
  writer->begin();
  io::LineReader reader(input.fd(), [&sink, &progress] {
    sink.flush();
    progress.check();
  });
  PlanningVisitor visitor(*writer, sink, request, options.keep_going,
                          thread_count(options.threads), progress, map_format, input.name());
  const io::ReadOutcome outcome = io::read_objects(reader, input_format, input.name(), visitor,
                                                   io::FingersInInput::optional);
  progress.finish();
  writer->end();

  sink.flush();  // what was written comes out before any message about the input
  int status = visitor.had_bad_record() ? kBadInputData : kSuccess;
  bool complete = !visitor.had_bad_record() || options.keep_going;
  if (visitor.too_many_for_map()) {
    status = kUsageError;
    complete = false;
  } else if (const auto failure = report_read_failure(outcome)) {
    status = *failure;
    complete = false;
  }
  if (complete && map_target && !visitor.map()) {
    print_error("--map: " + std::string(input.name()) + " holds no object to draw the map of");
    status = kBadInputData;
    complete = false;
  }
  status = target.finish(sink, complete, status);
  if (map_target && complete && status == kSuccess) {
    return write_image(*visitor.map(), "the liftability map", *map_target);
  }
  return status;
}

}  // namespace

Subcommand add_plan_command(CLI::App& app) {
  const auto options = std::make_shared<PlanOptions>();
  CLI::App& command = *app.add_subcommand(
      "plan", "Sweep finger contacts along each object's boundary and rank the grasps that "
              "give the wanted outcome, most robust to position errors first");
  command.add_option("OBJECT", options->input,
                     "JSON file of one object or {\"objects\": [...]}, or JSON Lines of objects "
                     "(- for standard input with --input-format); their fingers are ignored")
      ->required()
      ->type_name("");
  command.add_option("--want", options->want,
                     "break3, break4, lift (either contact breaks) or lift-clear (three "
                     "fingers hold it off the support)")
      ->required()
      ->check(one_of({"break3", "break4", "lift", "lift-clear"}))
      ->type_name("OUTCOME");
  command.add_option("--fingers", options->fingers,
                     "2 (pairs, the chart) or 3 (triples that lift clear, exactly) (default 2)")
      ->check(whole_number_from(2, 3))
      ->type_name("N");
  command.add_option("--resolution", options->resolution,
                     "Positions per finger along the reachable boundary (default 200 for two "
                     "fingers, 2 to 4096; 40 for three, 3 to 400)")
      ->check(whole_number_from(1, 1'000'000))
      ->type_name("N");
  command.add_option("--top", options->top, "How many grasps to print, best first (default 5)")
      ->check(whole_number_from(1, 1'000'000))
      ->type_name("K");
  command.add_option("--rank", options->rank,
                     "margin: by margin_arc, largest first, grasps with a contact warning last; "
                     "three fingers by their least force, largest first (default). force: by "
                     "c2*, smallest first; three fingers by their total force")
      ->check(one_of({"margin", "force"}))
      ->type_name("BY");
  add_object_io_options(command, options->input_format, options->format, options->output);
  command.add_option("--map", options->map,
                     "Draw the liftability map of one object's plan (two fingers) to FILE, "
                     ".png, .svg or .pdf, replacing it only when the run completes: finger 1's "
                     "arc length across, finger 2's up, each pair in its outcome's colour, the "
                     "best grasps numbered, and the object with the best grasp beside it")
      ->type_name("FILE");
  command.add_option("--vertex-margin", options->vertex_margin,
                     "Warn about (and rank last) a contact within this fraction of its edge's "
                     "length from a vertex, from 0 to below 0.5 (default 0.05)")
      ->check(any_number())
      ->type_name("FRACTION");
  command.add_flag("--keep-going", options->keep_going,
                   "Give a bad object an error record and go on (the exit status is still 2)");
  command.add_option("--threads", options->threads,
                     "Sweep on N threads, 1 to 256 (default: one per core); the plan is the "
                     "same for any N")
      ->check(whole_number_from(1, 256))
      ->type_name("N");
  command.add_flag("-q,--quiet", options->quiet,
                   "No progress line on a terminal (warnings and errors are still given)");
  command.footer(
      "Examples:\n"
      "  iglic plan samples/objects.json --want lift --format text\n"
      "  iglic plan samples/objects.json --want break4 --rank force --top 3 --format csv\n"
      "  iglic plan samples/objects-block.json --want lift --map block-map.png\n"
      "  iglic plan samples/objects.json --want lift-clear --fingers 3 --format text\n"
      "\n" + std::string(kExitStatusHelp));
  return {&command, [options] { return run_plan(*options); }, {}};
}

}  // namespace iglic::cli
