#include "iglic/render/chart_renderer.h"

#include <algorithm>
#include <cmath>

#include "chart_painter.h"
#include "crowd_raster.h"

namespace iglic::render {

std::size_t crowd_grid_cells(const PageOptions& page, ImageFormat format) {
  constexpr double kCellsPerPixel = 2;
  constexpr double kMostCells = 4096;
  const double pixels_per_unit =
      format == ImageFormat::png ? page.scale : kCrowdRasterPixelsPerPoint;
  const double pixels = std::min(page.width, page.height) * pixels_per_unit;
  return static_cast<std::size_t>(std::min(kMostCells, std::ceil(kCellsPerPixel * pixels)));
}

RenderResult render_chart(const figure::Chart& chart, const PageOptions& page, ImageFormat format) {
  return render_page(page, format, chart.title,
                     [&](Canvas& canvas) { return paint_chart(canvas, chart, page); });
}

RenderedImage render_image(const figure::Chart& chart, const PageOptions& page) {
  return render_page_image(page, [&](Canvas& canvas) { return paint_chart(canvas, chart, page); });
}

}  // namespace iglic::render
