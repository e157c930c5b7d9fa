#include "iglic/render/object_diagram_renderer.h"

#include "object_diagram_painter.h"

namespace iglic::render {

RenderResult render_object_diagram(const figure::ObjectDiagram& diagram, const PageOptions& page,
                                   ImageFormat format) {
  return render_page(page, format, diagram.title, [&](Canvas& canvas) {
    return paint_object_diagram(canvas, diagram, page);
  });
}

RenderedImage render_object_diagram_image(const figure::ObjectDiagram& diagram,
                                          const PageOptions& page) {
  return render_page_image(
      page, [&](Canvas& canvas) { return paint_object_diagram(canvas, diagram, page); });
}

}  // namespace iglic::render
