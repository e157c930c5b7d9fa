#include "chart_command.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>

#include "exit_status.h"
#include "iglic/io/number_text.h"
#include "iglic/io/streams.h"
#include "messages.h"

namespace iglic::cli {
namespace {

constexpr std::int64_t kFixedDocumentTime = 946684800;  // 2000-01-01T00:00:00Z

}  // namespace


void add_chart_output_options(CLI::App& command, ChartOutputOptions& options) {
  command.add_option("-o,--output", options.output,
                     "Write the chart to FILE (.png, .svg or .pdf; - for standard output), "
                     "replacing it only when complete")
      ->type_name("FILE");
  command.add_option("-f,--format", options.format,
                     "Image format when the extension does not tell (default for -: png)")
      ->check(CLI::IsMember({"png", "svg", "pdf"}))
      ->type_name("png|svg|pdf");
  command.add_option("--width", options.width, "Page width: pixels for PNG, points for SVG/PDF")
      ->check(CLI::Range(render::kSmallestPage, render::kLargestPage))
      ->capture_default_str();
  command.add_option("--height", options.height, "Page height, as --width")
      ->check(CLI::Range(render::kSmallestPage, render::kLargestPage))
      ->capture_default_str();
  command.add_option("--scale", options.scale,
                     "PNG only: device pixels per pixel, e.g. 2 for a high-DPI display")
      ->check(CLI::Range(0.25, 8.0))
      ->capture_default_str();
  command.add_option("--title", options.title, "Title above the chart (\"\" for none)")
      ->type_name("TEXT");
  command.add_option("--ratios", options.ratios,
                     "The family of curves C, moment-arm ratios t2/t3 separated by commas "
                     "(default -2,-1,-0.6,-0.3,0,0.3,0.6,1,2; \"\" for none)")
      ->type_name("LIST");
  command.add_flag("--degrees", options.degrees, "Label the axes in degrees, not fractions of pi");
}

std::optional<double> parse_ratio(const std::string& text, const std::string& flag) {
  const io::ParsedNumber parsed = io::parse_number(text);
  if (parsed.error != io::NumberTextError::none) {
    print_error(flag + ": " + io::describe_number_error(text, parsed.error, false));
    return std::nullopt;
  }
  return parsed.value;
}

std::optional<std::vector<double>> parse_ratio_list(const std::string& text,
                                                    const std::string& flag) {
  std::vector<double> ratios;
  if (text.find_first_not_of(' ') == std::string::npos) return ratios;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                     : comma - start);
    const std::size_t first = item.find_first_not_of(' ');
    const std::size_t last = item.find_last_not_of(' ');
    item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
    const std::optional<double> ratio = parse_ratio(item, flag);
    if (!ratio) return std::nullopt;
    ratios.push_back(*ratio);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return ratios;
}

std::optional<ChartDestination> chart_destination(const ChartOutputOptions& options,
                                                  const std::string& default_stem) {
  ChartDestination destination;
  if (options.format) {
    destination.format = *render::image_format_from_name(*options.format);
  }
  if (!options.output) {
    destination.path = default_stem + "." + std::string(render::image_format_name(destination.format));
    return destination;
  }
  destination.path = *options.output;
  if (options.format || destination.path == "-") return destination;
  const auto format = render::image_format_from_path(destination.path);
  if (!format) {
    print_error("cannot tell the image format of " + destination.path +
                      " from its extension (.png, .svg, .pdf): give --format");
    return std::nullopt;
  }
  destination.format = *format;
  return destination;
}

std::int64_t document_time() {
  // Reproducible builds' convention (reproducible-builds.org/specs/source-date-epoch).
  const char* text = std::getenv("SOURCE_DATE_EPOCH");
  if (text == nullptr || *text == '\0') return kFixedDocumentTime;
  std::int64_t seconds = 0;
  const char* end = text + std::strlen(text);
  const auto [rest, error] = std::from_chars(text, end, seconds);
  // Up to the year 9999, which PDF dates can write.
  if (error != std::errc() || rest != end || seconds < 0 || seconds > 253402300799) {
    print_warning("SOURCE_DATE_EPOCH is not a number of seconds: ignored");
    return kFixedDocumentTime;
  }
  return seconds;
}

int write_chart(const figure::Chart& chart, const ChartOutputOptions& options,
                const ChartDestination& destination, io::AtomicFile* file) {
  render::PageOptions page;
  page.width = options.width;
  page.height = options.height;
  page.scale = options.scale;
  page.document_time = document_time();
  const render::RenderResult rendered = render::render_chart(chart, page, destination.format);
  render::release_process_caches();  // one chart per run
  if (!rendered.error.empty()) {
    print_error("cannot draw the chart: " + rendered.error);
    return kInternalError;
  }
  const std::string name = file ? destination.path : "standard output";
  io::OutputSink sink(file ? file->fd() : STDOUT_FILENO);
  sink.buffer() = rendered.bytes;
  sink.flush();
  if (sink.failed()) {
    // As classify: a reader that closed the pipe has all it wanted (`| head -c 8`).
    if (sink.pipe_closed() && !file) return kSuccess;
    print_error("cannot write " + name + ": " + std::strerror(sink.write_errno()));
    return kFileError;
  }
  if (file && !file->commit()) {
    print_error(file->error());
    return kFileError;
  }
  return kSuccess;
}

CLI::App& add_chart_command(CLI::App& app, ChartCommandOptions& options) {
  CLI::App& command = *app.add_subcommand(
      "chart", "Draw the Initial Grasp Liftability Chart: the curves C (15) below which contact "
               "4 can break");
  command.add_option("--ratio", options.ratio, "Draw the one curve C for this ratio t2/t3")
      ->type_name("R");
  add_chart_output_options(command, options.output);
  command.add_flag("--shade", options.output.shade,
                   "With one ratio: shade region B4 below its curve and say whether B3 holds");
  command.footer(
      "Examples:\n"
      "  iglic chart -o chart.png\n"
      "  iglic chart --ratio -0.6 --shade -o fig3.svg     # the paper's Fig. 3\n"
      "  iglic chart --ratios -2,-1,-0.6,0,0.6,1,2 --degrees -o family.pdf\n"
      "\n"
      "Without -o the chart goes to chart.png (or chart.svg, chart.pdf with --format).\n"
      + std::string(kExitStatusHelp));
  return command;
}

int run_chart(const ChartCommandOptions& options) {
  const ChartOutputOptions& output = options.output;
  if (options.ratio && output.ratios) {
    print_error("give either --ratio or --ratios, not both");
    return kUsageError;
  }
  figure::ChartOptions chart_options;
  if (options.ratio) {
    const std::optional<double> ratio = parse_ratio(*options.ratio, "--ratio");
    if (!ratio) return kBadInputData;
    chart_options.ratios = {*ratio};
  } else if (output.ratios) {
    const auto ratios = parse_ratio_list(*output.ratios, "--ratios");
    if (!ratios) return kBadInputData;
    chart_options.ratios = *ratios;
  }
  if (output.shade) {
    if (chart_options.ratios.size() != 1) {
      print_error("--shade shades region B4 for one ratio: give --ratio R (or --ratios "
                        "with one value)");
      return kUsageError;
    }
    chart_options.shaded_ratio = chart_options.ratios.front();
  }
  chart_options.degrees = output.degrees;
  if (output.title) {
    chart_options.title = *output.title;
  } else {
    chart_options.title = "Initial Grasp Liftability Chart";
    if (chart_options.shaded_ratio) chart_options.title += " for " + figure::curve_label(*chart_options.shaded_ratio);
  }

  const std::optional<ChartDestination> destination = chart_destination(output, "chart");
  if (!destination) return kUsageError;
  std::unique_ptr<io::AtomicFile> file;
  if (destination->path != "-") {
    file = std::make_unique<io::AtomicFile>(destination->path);
    if (!file->ok()) {
      print_error(file->error());
      return kFileError;
    }
  }
  const figure::Chart chart = figure::ChartBuilder().finish(chart_options);
  return write_chart(chart, output, *destination, file.get());
}

}  // namespace iglic::cli
