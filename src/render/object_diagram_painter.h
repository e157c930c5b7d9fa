#pragma once
// The grasp diagram's painter: the object on its hatched support at equal scales in x and y
// (y up), the lines of action dashed, the motion in its outcome's colour, the forces, the
// markers (a support contact filled where it stays and hollow where it breaks, G's
// quartered disc, q's cross), the names placed where they hide nothing, the caption and
// notes under the object, the title, and on the right, unless the diagram has no chart,
// the small chart with P and C and a key. Colour is never the only difference: lines differ
// by dashes, contacts by fill, outcomes by shape.

#include "iglic/figure/object_diagram.h"
#include "iglic/render/surface.h"

namespace iglic::render {

/// Draws `diagram` on `canvas` across a page of `page.width` by `page.height`. The layout's
/// frame is where the object is drawn, its window the part of the object's plane the frame
/// shows (diagram.window widened to the frame's shape, so that x and y have one scale),
/// its labels the boxes of the text placed on and around the object, the caption and
/// notes, the title, the chart panel and the key, none overlapping another.
PageLayout paint_object_diagram(Canvas& canvas, const figure::ObjectDiagram& diagram,
                                const PageOptions& page);

}  // namespace iglic::render
