#include "iglic/render/liftability_map_renderer.h"

#include "liftability_map_painter.h"

namespace iglic::render {

RenderResult render_liftability_map(const figure::LiftabilityMapFigure& figure,
                                    const PageOptions& page, ImageFormat format) {
  return render_page(page, format, figure.title, [&](Canvas& canvas) {
    return paint_liftability_map(canvas, figure, page);
  });
}

RenderedImage render_liftability_map_image(const figure::LiftabilityMapFigure& figure,
                                           const PageOptions& page) {
  return render_page_image(
      page, [&](Canvas& canvas) { return paint_liftability_map(canvas, figure, page); });
}

}  // namespace iglic::render
