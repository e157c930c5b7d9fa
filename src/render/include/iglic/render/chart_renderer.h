#pragma once
// Draws a chart (figure/chart_figure.h) with Cairo, off-screen, to PNG, SVG or PDF bytes.
// This module decides only how things look: the page layout, colours, marker shapes, fonts,
// and where labels go so that they stay legible. What is on the chart is the figure layer's
// business.
//
// Output is deterministic: the same chart and options give the same bytes. Text uses
// Cairo's simple font API with "DejaVu Sans" and fixed font options (no hinting), so glyph
// outlines, not font names, go into SVG and PDF, and the files look the same everywhere.

#include <cstddef>

#include "iglic/figure/chart_figure.h"
#include "iglic/render/surface.h"

namespace iglic::render {

/// The smallest page on which the chart stays legible (text no smaller than 9 px, the
/// legend beside a plot of about 150 px): units of PageOptions.
inline constexpr double kSmallestChartWidth = 300;
inline constexpr double kSmallestChartHeight = 200;

/// The cells across a crowd's grid (figure::ChartBuilder) for a chart drawn on `page` in
/// `format`: two to each pixel across the page's shorter side, which the plot is never
/// wider than, so that every dot lies within a quarter of a pixel of its grasp; no more
/// than 4096 (16 MB), where on a huge page the dots are as large as such a cell.
std::size_t crowd_grid_cells(const PageOptions& page, ImageFormat format);

/// Draws `chart` on a fresh surface and encodes it. The layout's window is the chart's
/// square (kChartPsi2Min..kChartPsi2Max across, kChartPsi1Min..kChartPsi1Max up).
/// Text, lines and markers grow with the page beyond 800 by 600 and shrink, more slowly,
/// on smaller pages, where the legend goes below the plot or loses its descriptions and
/// tick labels thin out. Precondition: width within [kSmallestChartWidth, kLargestPage],
/// height within [kSmallestChartHeight, kLargestPage], scale in (0, 8].
RenderResult render_chart(const figure::Chart& chart, const PageOptions& page, ImageFormat format);

/// The chart drawn into memory, as render_chart lays it out.
RenderedImage render_image(const figure::Chart& chart, const PageOptions& page);

}  // namespace iglic::render
