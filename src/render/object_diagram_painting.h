#pragma once
// The grasp diagram's painter as its parts share it: the page's layout, what labels keep
// clear of as the drawing grows, and the labels placed. The page, the caption and the
// panel are drawn in object_diagram_painter.cc, the object, the motion, the forces and the
// markers in object_diagram_drawing.cc, the labels on and around the object in
// object_diagram_labels.cc.

#include <cairo.h>

#include <string>
#include <vector>

#include "canvas.h"
#include "diagram_symbols.h"
#include "iglic/figure/object_diagram.h"
#include "iglic/render/surface.h"
#include "object_diagram_painter.h"
#include "style.h"

namespace iglic::render {

struct TextLine {
  std::string text{};
  double size{};
  bool bold{};
  Rgb colour{};
  double height{};
  double indent{};  // the caption's, past its outcome symbol
};

class ObjectDiagramPainter {
 public:
  ObjectDiagramPainter(Canvas& canvas, const figure::ObjectDiagram& diagram,
                       const PageOptions& page, std::vector<PlacedDiagramLabel>* placed,
                       DiagramKeyReport* key = nullptr, const ObjectOverlay* overlay = nullptr)
      : canvas_(canvas),
        cairo_(canvas.cairo()),
        diagram_(diagram),
        page_(page),
        placed_(placed),
        key_report_(key),
        overlay_(overlay) {
    lay_out_page();
  }

  PageLayout draw();

 private:
  // ---- page layout (object_diagram_painter.cc) --------------------------------------
  void lay_out_page();

  // Whether the chart panel leaves the object enough of the page: on the smallest pages the
  // panel is left out, so that the object, its contacts and arrows and the caption stay
  // legible, rather than all of them squeezed past reading.
  bool panel_fits(double top) const;

  // The panel beside the object on a page that is not portrait: the chart above its key
  // where both fit the page's height; else the key beside the chart, in as many columns as
  // it needs, where the object keeps room; else the key alone, with a line saying that the
  // chart does not fit. Sets panel_, chart_box_, key_box_ and key_columns_; returns the
  // panel's left edge.
  double lay_out_side_panel(double top);

  // Whether the key's entries all find room in `region`, in `columns` columns.
  bool key_fits(const Box& region, std::size_t columns);

  // Breaks the caption, the exact answer and the notes into lines of `width`, keeping as
  // many notes as fit in kMostCaptionShare of the page below `top`; returns their height.
  double caption_height(double width, double top);

  PagePoint on_page(PlanarPoint p) const { return {layout_.x_of(p.x), layout_.y_of(p.y)}; }

  void draw_title();

  // ---- the object (object_diagram_drawing.cc) ---------------------------------------
  void draw_object();

  Rgb motion_colour() const { return diagram_motion_colour(diagram_); }

  void draw_motion();

  void draw_straight(const figure::Arrow& arrow, const ArrowStyle& style, const Rgb& colour);

  void draw_forces();

  void mark(PagePoint at, double radius);

  // The fingers' contacts first, the support contacts over them: whether a support contact
  // stays or breaks is the diagram's answer, and a finger's contact is still marked by its
  // arrow and name where its dot lies under one. Contacts 3 and 4 closer on the page than
  // their discs are wide (a support far shorter than the object is tall) are drawn side by
  // side about their middle, 3 on the left, so that neither hides the other.
  void draw_markers();

  // ---- labels (object_diagram_labels.cc) --------------------------------------------
  // Whether any of the box's corners, edge middles or centre lies inside the object.
  bool covers_object(const Box& box) const;

  // Each force's size takes the first place around its arrow that the first pass of
  // kPlacementPasses that has one allows, each name the first that kNamePasses allows. A
  // label with no free place at all is left off rather than drawn over another.
  void place_labels();

  // ---- the caption and the panel (object_diagram_painter.cc) ------------------------
  void draw_caption();

  // The chart at the panel's top and its note and key below it; on a portrait page the
  // note and key in a column to the right of the chart.
  void draw_panel();

  Canvas& canvas_;
  cairo_t* cairo_;
  const figure::ObjectDiagram& diagram_;
  PageOptions page_;
  PageLayout layout_{};
  Box area_{};   // where the object and its labels go
  Box panel_{};  // the chart and the key
  bool with_panel_{false};  // the chart panel is drawn: the diagram has one and it fits
  bool compact_{false};     // a small page: see kCompactPage
  bool portrait_{false};  // the panel under the caption rather than beside the object
  double chart_side_{0};  // the chart's square in the panel
  bool chart_shown_{true};  // the panel has room for the chart as well as the key
  bool key_beside_{false};  // the key in columns right of the chart, not under it
  Box chart_box_{};          // where the chart goes, on a page that is not portrait
  Box key_box_{};            // where the chart's note and the key go, ditto
  std::size_t key_columns_{1};
  double scale_{1};  // page units per length unit
  std::vector<TextLine> caption_;
  // What labels keep clear of: markers always; as room runs out they may cover lines of
  // action (soft), then the outline and the support (firm), and last arrows (hard).
  std::vector<Box> markers_;
  std::vector<Box> soft_;
  std::vector<Box> firm_;
  std::vector<Box> hard_;
  std::vector<Box> named_;  // the labels placed so far
  std::vector<PagePoint> outline_;  // the object's, on the page
  std::vector<PlacedDiagramLabel>* placed_;
  DiagramKeyReport* key_report_;
  const ObjectOverlay* overlay_;  // drawn right after the object, where given
};

}  // namespace iglic::render
