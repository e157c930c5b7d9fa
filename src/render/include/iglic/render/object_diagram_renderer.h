#pragma once
// Draws a grasp diagram (figure/object_diagram.h) with Cairo, off-screen, to PNG, SVG or
// PDF bytes: the object at equal scales in x and y, y up, its forces, q and the motion
// squeezing starts, with the caption below and, unless the diagram has no chart, the small
// chart with P and C and a key on the right, about a third of the page's width. Output is
// deterministic, as for the chart (render/chart_renderer.h).

#include "iglic/figure/object_diagram.h"
#include "iglic/render/surface.h"

namespace iglic::render {

/// Draws `diagram` on a fresh surface and encodes it; a PDF is titled with the diagram's
/// title. The layout's frame is where the object is drawn, its window the part of the
/// object's plane shown there (length units, y up, one scale for x and y), its labels the
/// boxes of every text and of the chart panel and key, none overlapping another.
/// Precondition: width and height within [kSmallestPage, kLargestPage], scale in (0, 8].
RenderResult render_object_diagram(const figure::ObjectDiagram& diagram, const PageOptions& page,
                                   ImageFormat format);

/// The diagram drawn into memory, as render_object_diagram lays it out.
RenderedImage render_object_diagram_image(const figure::ObjectDiagram& diagram,
                                          const PageOptions& page);

}  // namespace iglic::render
