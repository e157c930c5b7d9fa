#pragma once
// The chart's painter: the plot frame with the grid, region B4 shaded, the curves C (15)
// and the grasps' own, the grasps' markers and the labels that fit, inward ticks with their
// labels and the axis titles, the title, and beside the plot the legend, so that it never
// covers data. Grasps are always drawn over the curves, which step back in grey behind a
// few; behind many they stay dark on a white halo, and over a crowd of dots they are traced
// again, thinner than a dot.

#include <string>
#include <vector>

#include "iglic/figure/chart_figure.h"
#include "iglic/render/surface.h"

namespace iglic::render {

/// Draws `chart` on `canvas` across a page of `page.width` by `page.height`. The layout's
/// frame is the plot, its window the chart's square (kChartPsi2Min..kChartPsi2Max across,
/// kChartPsi1Min..kChartPsi1Max up), its labels the boxes of what is drawn outside the
/// frame: tick labels, axis titles, the title, the legend.
/// How much larger than at kNominalChartWidth by kNominalChartHeight the chart's text,
/// lines and markers are drawn on `page`.
double chart_drawing_scale(const PageOptions& page);

/// What the painter chose where the chart left it free, for a test to check: the title's
/// lines and font size, the legend's headings and entries (shown, and left out for want of
/// room), whether the legend went below the plot, and the curves left without a label on
/// the plot (the legend names them).
struct ChartReport {
  std::vector<std::string> title_lines{};
  double title_size{};
  std::vector<std::string> headings{};
  std::vector<std::string> shown{};
  std::vector<std::string> left_out{};
  bool legend_below{};
  std::vector<double> unlabelled_ratios{};
};

PageLayout paint_chart(Canvas& canvas, const figure::Chart& chart, const PageOptions& page,
                       ChartReport* report = nullptr);

}  // namespace iglic::render
