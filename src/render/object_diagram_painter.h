#pragma once
// The grasp diagram's painter: the object on its hatched support at equal scales in x and y
// (y up), the lines of action dashed, the motion in its outcome's colour, the forces, the
// markers (a support contact filled where it stays and hollow where it breaks, G's
// quartered disc, q's cross), the names placed where they hide nothing, the caption and
// notes under the object, the title, and on the right, unless the diagram has no chart,
// the small chart with P and C and a key. Colour is never the only difference: lines differ
// by dashes, contacts by fill, outcomes by shape.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "canvas.h"
#include "iglic/figure/object_diagram.h"
#include "iglic/render/surface.h"

namespace iglic::render {

/// A label of the diagram as placed on the page.
struct PlacedDiagramLabel {
  std::size_t label{};  ///< Its index in ObjectDiagram::labels.
  std::string text{};   ///< As shown: the label's text, or its short form.
  Box box{};
  /// The leader line from its point to its box, where it has one; both ends (0, 0) where
  /// it has none.
  PagePoint leader_from{};
  PagePoint leader_to{};
};

/// What the panel's key shows: its entries' names, those left out for want of room, and
/// whether the chart itself found room.
struct DiagramKeyReport {
  std::vector<std::string> shown{};
  std::vector<std::string> left_out{};
  bool chart_shown{false};
};

/// Drawn over the object and under everything placed on it (the motion, the forces, the
/// markers and the labels), in the diagram's page units, with the layout that maps the
/// object's plane onto them: for a figure that shows more on the object, such as the
/// liftability map's coloured boundary.
using ObjectOverlay = std::function<void(Canvas& canvas, const PageLayout& layout)>;

/// Draws `diagram` on `canvas` across a page of `page.width` by `page.height`. The layout's
/// frame is where the object is drawn, its window the part of the object's plane the frame
/// shows (diagram.window widened to the frame's shape, so that x and y have one scale),
/// its labels the boxes of the text placed on and around the object, the caption and
/// notes, the title, the chart panel and the key, none overlapping another. The labels of
/// the diagram placed on and around the object go to `placed`, where given, in page units.
PageLayout paint_object_diagram(Canvas& canvas, const figure::ObjectDiagram& diagram,
                                const PageOptions& page,
                                std::vector<PlacedDiagramLabel>* placed = nullptr,
                                DiagramKeyReport* key = nullptr,
                                const ObjectOverlay& overlay = {});

}  // namespace iglic::render
