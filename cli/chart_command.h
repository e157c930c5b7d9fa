#pragma once
// `iglic chart`: the Initial Grasp Liftability Chart alone, its curve family, optionally one
// ratio's region B4 shaded (Fig. 3). Also the output options and the writing step that
// `iglic plot` shares with it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "iglic/figure/chart_figure.h"
#include "iglic/io/atomic_file.h"
#include "iglic/render/chart_renderer.h"

namespace iglic::cli {

/// What both chart-drawing subcommands take: the page, the file, and what to draw.
struct ChartOutputOptions {
  std::optional<std::string> output{};  ///< A path, or "-" for standard output.
  std::optional<std::string> format{};  ///< png, svg or pdf; else from the extension.
  double width{800};                    ///< Pixels for PNG, points for SVG and PDF.
  double height{600};
  double scale{1};                      ///< PNG device pixels per pixel.
  std::optional<std::string> title{};
  std::optional<std::string> ratios{};  ///< "-2,-1,0,1,2": the curve family.
  bool degrees{false};
  bool shade{false};
};

struct ChartCommandOptions {
  ChartOutputOptions output{};
  std::optional<std::string> ratio{};  ///< One curve only.
};

/// Adds the options of ChartOutputOptions to `command`.
void add_chart_output_options(CLI::App& command, ChartOutputOptions& options);

/// Adds the `chart` subcommand to `app`, storing its options in `options`.
CLI::App& add_chart_command(CLI::App& app, ChartCommandOptions& options);

/// Runs it; returns the exit status.
int run_chart(const ChartCommandOptions& options);

/// Where a chart goes and in which format, checked before any work is done.
struct ChartDestination {
  std::string path{};  ///< "-" for standard output.
  render::ImageFormat format{render::ImageFormat::png};
};

/// The destination for `options`, `default_stem` + the format's extension when no -o is
/// given; empty (after saying why on standard error) for a usage error.
std::optional<ChartDestination> chart_destination(const ChartOutputOptions& options,
                                                  const std::string& default_stem);

/// Parses a comma-separated list of ratios; empty (after saying why) if one is not a
/// number. `flag` names the option in the message.
std::optional<std::vector<double>> parse_ratio_list(const std::string& text,
                                                    const std::string& flag);

/// Parses one ratio, as parse_ratio_list does.
std::optional<double> parse_ratio(const std::string& text, const std::string& flag);

/// Renders `chart` to `destination`, replacing a file only once it is complete. `file` is
/// the destination's temporary file, opened before any input was read so that an
/// unwritable directory is reported first; null for standard output. Returns the exit
/// status.
int write_chart(const figure::Chart& chart, const ChartOutputOptions& options,
                const ChartDestination& destination, io::AtomicFile* file);

/// The PDF date: SOURCE_DATE_EPOCH when it holds a number of seconds, else a fixed date.
std::int64_t document_time();

}  // namespace iglic::cli
