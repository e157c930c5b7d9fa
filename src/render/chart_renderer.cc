#include "iglic/render/chart_renderer.h"

#include "chart_painter.h"

namespace iglic::render {

RenderResult render_chart(const figure::Chart& chart, const PageOptions& page, ImageFormat format) {
  return render_page(page, format, chart.title,
                     [&](Canvas& canvas) { return paint_chart(canvas, chart, page); });
}

RenderedImage render_image(const figure::Chart& chart, const PageOptions& page) {
  return render_page_image(page, [&](Canvas& canvas) { return paint_chart(canvas, chart, page); });
}

}  // namespace iglic::render
