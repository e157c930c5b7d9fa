#pragma once
// Draws a grasp plan's liftability map (figure/liftability_map_figure.h) with Cairo,
// off-screen, to PNG, SVG or PDF bytes: on the left the square grid of outcomes, finger 1's
// arc length across and finger 2's up, one cell per pair of sweep positions in its outcome's
// colour, painted as one image with crisp cells under the vector axes, the vertex marks and
// the numbered markers of the best grasps; above it a key of the outcomes on the map; on
// the right the object with the best grasp as the grasp diagram draws it, its reachable
// boundary banded in the best outcome from each point. Output is deterministic, as for the
// chart (render/chart_renderer.h).

#include "iglic/figure/liftability_map_figure.h"
#include "iglic/render/surface.h"

namespace iglic::render {

/// The page the map is laid out for, and a sensible default: units of PageOptions. A
/// larger page draws all of it larger; a smaller one keeps the text's size and gives the
/// map and the object less room, leaving the object out where it would have no room.
inline constexpr double kMapPageWidth = 1000;
inline constexpr double kMapPageHeight = 540;

/// Draws `figure` on a fresh surface and encodes it; a PDF is titled with its title. The
/// layout's frame is the grid's square, its window the grid in cells (0 to figure.cells
/// each way, y up: finger 1's position across, finger 2's up), its markers the boxes of the
/// best grasps' markers, its plot_labels their rank numbers, its labels the boxes of every
/// text and of the object panel. Precondition: width and height within [kSmallestPage,
/// kLargestPage], scale in (0, 8].
RenderResult render_liftability_map(const figure::LiftabilityMapFigure& figure,
                                    const PageOptions& page, ImageFormat format);

/// The map drawn into memory, as render_liftability_map lays it out.
RenderedImage render_liftability_map_image(const figure::LiftabilityMapFigure& figure,
                                           const PageOptions& page);

}  // namespace iglic::render
