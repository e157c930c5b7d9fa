#pragma once
// The liftability map's painter (render/liftability_map_renderer.h): the grid as one image,
// its axes, vertex marks and grasp markers, the key, and the object panel beside it.

#include "canvas.h"
#include "iglic/figure/liftability_map_figure.h"
#include "iglic/render/surface.h"

namespace iglic::render {

/// Draws `figure` on `canvas` across a page of `page.width` by `page.height`; the layout
/// is render_liftability_map's.
PageLayout paint_liftability_map(Canvas& canvas, const figure::LiftabilityMapFigure& figure,
                                 const PageOptions& page);

}  // namespace iglic::render
