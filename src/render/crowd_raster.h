#pragma once
// A crowd's dots (figure::CrowdGrid) as pixels. Traced as paths, a million dots cost a
// million subpaths and, in SVG and PDF, a million shapes in the file; rasterised once into
// a coverage mask per outcome, they cost a few byte operations each, and SVG and PDF hold
// one image of the plot however many grasps it shows.

#include <cairo.h>

#include "iglic/figure/chart_figure.h"
#include "iglic/render/surface.h"

namespace iglic::render {

/// Raster pixels per point of an SVG or PDF page in which a crowd's dots are embedded as
/// an image: as many as the same page's PNG has. Finer would keep the dots' shape when
/// zoomed in, but a crowd's dots are a random texture that compresses badly: twice as fine
/// makes the image four times the bytes and its encoding four times the time.
inline constexpr double kCrowdRasterPixelsPerPoint = 1;
/// The longest side of a crowd's image in SVG or PDF: on a page larger than about 2,300
/// points its pixels get coarser (where its dots, larger with the page, still span
/// several) rather than the file huge and slow to write: at 4,096 a 10,000-point page of
/// 100,000 grasps took 10 MB and 1.8 s, more than their paths did.
inline constexpr double kLargestCrowdRaster = 2048;

/// Paints a crowd's dots within `cairo`'s current clip: where a cell of `grid` holds a grasp
/// of an outcome, that outcome's dot (outcome_shape, `dot_size` in page units, filled, no
/// outline) at the cell's centre, placed by `layout`'s frame and window; the outcomes in
/// kLegendOrder, each over the ones before, as one path per outcome would be filled. Dots
/// are rasterised by Cairo once per shape at each eighth of a pixel and stamped: where
/// dots of one outcome overlap within a pixel, it takes the union of their coverages as
/// if they lay independently across it (a + b - ab), not the exact union of the shapes. On
/// an image surface the dots go straight onto its pixels; on SVG and PDF into one image at
/// kCrowdRasterPixelsPerPoint, painted with cairo_set_source_surface and cairo_paint.
/// Precondition: the current transformation only scales and translates.
void paint_crowd(cairo_t* cairo, const figure::CrowdGrid& grid, const PageLayout& layout,
                 double dot_size);

}  // namespace iglic::render
