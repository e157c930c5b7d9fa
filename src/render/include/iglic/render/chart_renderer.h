#pragma once
// Draws a core Chart (core/chart.h) with Cairo, off-screen, to PNG, SVG or PDF bytes. This
// module decides only how things look: the page layout, colours, marker shapes, fonts, and
// where labels go so that they stay legible. What is on the chart is the core's business.
//
// Output is deterministic: the same chart and options give the same bytes. Text uses
// Cairo's simple font API with "DejaVu Sans" and fixed font options (no hinting), so glyph
// outlines, not font names, go into SVG and PDF, and the files look the same everywhere.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "iglic/figure/chart_figure.h"

namespace iglic::render {

enum class ImageFormat { png, svg, pdf };

/// The format named by a path's extension (.png, .svg, .pdf, any case), if any.
std::optional<ImageFormat> image_format_from_path(std::string_view path);
/// The format named by `png`, `svg` or `pdf`, if any.
std::optional<ImageFormat> image_format_from_name(std::string_view name);
std::string_view image_format_name(ImageFormat format);

/// The page. Sizes are pixels for PNG and points for SVG and PDF.
struct PageOptions {
  double width{800};
  double height{600};
  /// PNG only: device pixels per unit of width and height (2 for a high-DPI display).
  double scale{1};
  /// PDF creation and modification date, seconds since 1970-01-01 UTC.
  std::int64_t document_time{946684800};  // 2000-01-01T00:00:00Z
};

/// Page sizes accepted (each of width and height), units of PageOptions.
inline constexpr double kSmallestPage = 200;
inline constexpr double kLargestPage = 10000;

/// An axis-aligned box in page units, y down: x0 <= x1, y0 <= y1.
struct Box {
  double x0{};
  double y0{};
  double x1{};
  double y1{};
};

/// Where things went on the page: the plot frame, and the boxes of everything drawn outside
/// it (text, the legend's sample markers and lines).
struct PageLayout {
  Box frame{};
  std::vector<Box> labels{};
  /// Page position of a chart point (y down).
  double x_of(double psi2) const;
  double y_of(double psi1) const;
};

/// The chart as encoded bytes, or why Cairo could not make them.
struct RenderResult {
  std::string bytes{};
  std::string error{};  ///< Empty on success.
  PageLayout layout{};
};

/// Draws `chart` on a fresh surface and encodes it. Precondition: width and height within
/// [kSmallestPage, kLargestPage], scale in (0, 8].
RenderResult render_chart(const figure::Chart& chart, const PageOptions& page, ImageFormat format);

/// The chart drawn into memory at `page.scale` device pixels per unit, for inspection:
/// pixel (x, y) is 0xRRGGBB at rgb[y * width + x].
struct RenderedImage {
  int width{};
  int height{};
  std::vector<std::uint32_t> rgb{};
  PageLayout layout{};
};
RenderedImage render_image(const figure::Chart& chart, const PageOptions& page);

/// Releases the font caches that Cairo keeps for the whole process, so that a leak checker
/// sees a clean exit. Call once no more drawing will be done; drawing after it works but
/// loads the fonts again.
void release_process_caches();

}  // namespace iglic::render
