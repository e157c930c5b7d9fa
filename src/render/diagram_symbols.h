#pragma once
// The grasp diagram's symbols, shared by its drawing and its key: a support contact's
// disc (filled where it stays, hollow where it breaks), G's quartered disc, the ring of a
// warned contact, the motion's
// colour, and the key that explains them beside the chart panel.

#include "canvas.h"
#include "iglic/figure/object_diagram.h"

namespace iglic::render {

/// A disc of `radius` about `at`, filled with `fill` and outlined in kObjectOutline.
void draw_contact_disc(Canvas& canvas, PagePoint at, double radius, const Rgb& fill);

/// The centre of gravity as mechanics draws it: a disc quartered black and white.
void draw_centre_of_gravity(Canvas& canvas, PagePoint at);

/// The support as mechanics draws a fixed surface: a line at height `y` from `x0` to `x1`
/// (page units), with hatching below it.
void draw_support(Canvas& canvas, double y, double x0, double x1);

/// The dotted ring about a finger's contact that a contact warning names.
void draw_warning_ring(Canvas& canvas, PagePoint at);

/// The colour the diagram's motion is drawn in: its outcome's, or kQuietText for none.
Rgb diagram_motion_colour(const figure::ObjectDiagram& diagram);

/// The key's entries for what `diagram` draws: forces, lines of action, the support
/// contacts' fates that occur, a warned contact's ring, the motion, and the chart's P and C
/// where it has a P and `with_chart`, the chart being drawn.
void draw_diagram_key(Canvas& canvas, LegendPanel& key, const figure::ObjectDiagram& diagram,
                      bool with_chart = true);

}  // namespace iglic::render
