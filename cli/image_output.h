#pragma once
// The image side of every drawing subcommand: the page and file options, where the image
// goes and in which format (checked before any work is done), and writing the encoded
// bytes out through the one output policy (output_target.h).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "iglic/render/chart_renderer.h"
#include "output_target.h"

namespace iglic::cli {

/// The page and the file.
struct ImageOutputOptions {
  std::optional<std::string> output{};  ///< A path, or "-" for standard output.
  std::optional<std::string> format{};  ///< png, svg or pdf; else from the extension.
  double width{800};                    ///< Pixels for PNG, points for SVG and PDF.
  double height{600};
  std::optional<double> scale{};        ///< PNG device pixels per pixel; 1 unless given.
  /// The figure's smallest legible page, in pixels for PNG and points for SVG and PDF: a
  /// PNG's pixels, --scale applied, may be no fewer either (add_image_output_options).
  double smallest_width{render::kSmallestPage};
  double smallest_height{render::kSmallestPage};
};

/// Adds -o, -f, --width, --height and --scale to `command`; the page may be no smaller
/// than `smallest_width` by `smallest_height` (a figure's smallest legible page), nor a
/// PNG with --scale applied, which is also no larger than render::kLargestPngSide a side.
void add_image_output_options(CLI::App& command, ImageOutputOptions& options,
                              double smallest_width = render::kSmallestPage,
                              double smallest_height = render::kSmallestPage);

/// Where an image goes and in which format.
struct ImageDestination {
  std::string path{};  ///< "-" for standard output.
  render::ImageFormat format{render::ImageFormat::png};
};

/// The destination for `options`, `default_stem` + the format's extension when no -o is
/// given; empty (after saying why on standard error) for a usage error: an -o whose
/// extension is not an image format's without --format, one that names another format
/// than --format, or a PNG that --scale makes smaller than the figure's smallest page or
/// larger than Cairo can draw. Warns that --scale is ignored for SVG and PDF.
std::optional<ImageDestination> image_destination(const ImageOutputOptions& options,
                                                  const std::string& default_stem);

/// The stem of an input's file name, for the default output beside the working directory:
/// "samples/objects.json" -> "objects"; `fallback` where the name has none.
std::string input_stem(const std::string& input_path, std::string_view fallback);

/// The page for `options`, dated by document_time().
render::PageOptions page_options(const ImageOutputOptions& options);

/// The PDF date: SOURCE_DATE_EPOCH when it holds a number of seconds, else a fixed date.
std::int64_t document_time();

/// Writes what the renderer made of `what` ("the chart") to `target` and finishes it.
/// Returns the exit status: kInternalError if Cairo failed, kFileError if writing did.
int write_image(const render::RenderResult& rendered, std::string_view what,
                OutputTarget& target);

}  // namespace iglic::cli
