#include "image_output.h"

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "exit_status.h"
#include "messages.h"

namespace iglic::cli {
namespace {

constexpr std::int64_t kFixedDocumentTime = 946684800;  // 2000-01-01T00:00:00Z

}  // namespace

void add_image_output_options(CLI::App& command, ImageOutputOptions& options) {
  command.add_option("-o,--output", options.output,
                     "Write the image to FILE (.png, .svg or .pdf; - for standard output), "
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
}

std::optional<ImageDestination> image_destination(const ImageOutputOptions& options,
                                                  const std::string& default_stem) {
  ImageDestination destination;
  if (options.format) {
    destination.format = *render::image_format_from_name(*options.format);
  }
  if (!options.output) {
    destination.path =
        default_stem + "." + std::string(render::image_format_name(destination.format));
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

std::string input_stem(const std::string& input_path, std::string_view fallback) {
  std::string stem = std::filesystem::path(input_path).stem().string();
  return stem.empty() ? std::string(fallback) : stem;
}

render::PageOptions page_options(const ImageOutputOptions& options) {
  render::PageOptions page;
  page.width = options.width;
  page.height = options.height;
  page.scale = options.scale;
  page.document_time = document_time();
  return page;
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

int write_image(const render::RenderResult& rendered, std::string_view what,
                OutputTarget& target) {
  if (!rendered.error.empty()) {
    print_error("cannot draw " + std::string(what) + ": " + rendered.error);
    return kInternalError;
  }
  io::OutputSink sink(target.fd());
  sink.buffer() = rendered.bytes;
  return target.finish(sink, true, kSuccess);
}

}  // namespace iglic::cli
