// The grasp diagram's drawing in the object's plane: the object on its support, the lines
// of action, the motion, the forces and the markers, each leaving behind the boxes that
// labels keep clear of.

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "canvas.h"
#include "diagram_symbols.h"
#include "object_diagram_painting.h"
#include "style.h"

namespace iglic::render {
namespace {

// Labels keep clear of the drawing: they test boxes this far apart along its lines, half
// as wide as a thin line, the outline, and an arrow's head.
constexpr double kSampleStep = 5;
constexpr double kThinLineReach = 1.5;
constexpr double kOutlineReach = 2.0;
constexpr double kArcReach = 4.0;

// Boxes along the segment from a to b, for labels to keep clear of.
void sample(std::vector<Box>& boxes, PagePoint a, PagePoint b, double half) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kSampleStep)));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const double x = a.x + t * (b.x - a.x);
    const double y = a.y + t * (b.y - a.y);
    boxes.push_back({x - half, y - half, x + half, y + half});
  }
}

}  // namespace

void ObjectDiagramPainter::draw_object() {
  std::vector<PagePoint> outline;
  for (const PlanarPoint& v : diagram_.polygon.vertices) outline.push_back(on_page(v));
  canvas_.trace_polygon(outline);
  canvas_.set_colour(kObjectFill);
  cairo_fill(cairo_);

  // The support: a line with hatching below it, as mechanics draws a fixed surface.
  const double y = layout_.y_of(diagram_.support_height);
  const double x0 = layout_.x_of(diagram_.support_x_min);
  const double x1 = layout_.x_of(diagram_.support_x_max);
  draw_support(canvas_, y, x0, x1);
  firm_.push_back({x0, y - 1, x1, y + kSupportHatchDepth});

  // Lines of action under the outline, so that the object's shape stays crisp.
  canvas_.set_colour(kLineOfAction);
  cairo_set_line_width(cairo_, kLineOfActionWidth);
  canvas_.set_dashes(kLineOfActionDashes);
  for (const figure::DiagramFinger& finger : diagram_.fingers) {
    const PagePoint a = on_page(finger.line_of_action.start);
    const PagePoint b = on_page(finger.line_of_action.end);
    cairo_move_to(cairo_, a.x, a.y);
    cairo_line_to(cairo_, b.x, b.y);
    sample(soft_, a, b, kThinLineReach);
  }
  cairo_stroke(cairo_);
  if (diagram_.summing_vertical) {
    const PagePoint a = on_page(diagram_.summing_vertical->start);
    const PagePoint b = on_page(diagram_.summing_vertical->end);
    canvas_.set_dashes(kSummingVerticalDashes);
    cairo_move_to(cairo_, a.x, a.y);
    cairo_line_to(cairo_, b.x, b.y);
    cairo_stroke(cairo_);
    sample(soft_, a, b, kThinLineReach);
  }
  canvas_.set_dashes({});

  canvas_.trace_polygon(outline);
  canvas_.set_colour(kObjectOutline);
  cairo_set_line_width(cairo_, kObjectOutlineWidth);
  cairo_set_line_join(cairo_, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cairo_);
  for (std::size_t i = 0; i < outline.size(); ++i) {
    sample(firm_, outline[i], outline[(i + 1) % outline.size()], kOutlineReach);
  }
  outline_ = std::move(outline);
}

void ObjectDiagramPainter::draw_motion() {
  const figure::PredictedMotion& motion = diagram_.motion;
  // Two rotations are the two that may happen: dashed, since neither is certain.
  const std::span<const double> dashes =
      motion.rotations.size() > 1 ? std::span<const double>(kUncertainMotionDashes)
                                  : std::span<const double>();
  for (const figure::RotationArrow& rotation : motion.rotations) {
    const PagePoint centre = on_page(rotation.pivot);
    const double radius = rotation.radius * scale_;
    canvas_.draw_arc_arrow(centre, radius, rotation.from_angle, rotation.to_angle,
                           kMotionArrow, motion_colour(), dashes);
    constexpr int kSamples = 24;
    for (int i = 0; i < kSamples; ++i) {
      const auto at = [&](int k) {
        const double angle = rotation.from_angle + (rotation.to_angle - rotation.from_angle) *
                                                       static_cast<double>(k) / kSamples;
        return PagePoint{centre.x + radius * std::cos(angle), centre.y - radius * std::sin(angle)};
      };
      sample(hard_, at(i), at(i + 1), kArcReach);
    }
  }
  if (motion.translation) draw_straight(*motion.translation, kMotionArrow, motion_colour());
}

void ObjectDiagramPainter::draw_straight(const figure::Arrow& arrow, const ArrowStyle& style,
                                         const Rgb& colour) {
  const PagePoint tail = on_page(arrow.tail);
  const PagePoint tip = on_page(arrow.tip);
  canvas_.draw_arrow(tail, tip, style, colour);
  // Labels keep clear of the head's whole width but may come as close to the shaft as to
  // a thin line: a force's size belongs right beside its arrow.
  const double length = std::hypot(tip.x - tail.x, tip.y - tail.y);
  const double head = length > 0 ? std::min(1.0, style.head_length / length) : 1.0;
  const PagePoint neck{tip.x - head * (tip.x - tail.x), tip.y - head * (tip.y - tail.y)};
  sample(hard_, tail, neck, 0.5 * style.line_width + kThinLineReach);
  sample(hard_, neck, tip, 0.5 * style.head_width);
}

void ObjectDiagramPainter::draw_forces() {
  draw_straight(diagram_.weight, kForceArrow, kForce);
  for (const figure::DiagramFinger& finger : diagram_.fingers) {
    if (finger.force) draw_straight(*finger.force, kForceArrow, kForce);
  }
}

void ObjectDiagramPainter::mark(PagePoint at, double radius) {
  markers_.push_back({at.x - radius - 1, at.y - radius - 1, at.x + radius + 1, at.y + radius + 1});
}

void ObjectDiagramPainter::draw_markers() {
  for (const figure::DiagramFinger& finger : diagram_.fingers) {
    const PagePoint at = on_page(finger.contact);
    draw_contact_disc(canvas_, at, kFingerContactRadius, kForce);
    mark(at, kFingerContactRadius);
    if (!finger.warned) continue;
    // A warning rings the contact: its shape, not only a colour, says "look at the notes".
    draw_warning_ring(canvas_, at);
    mark(at, kWarningRingRadius);
  }
  std::array<PagePoint, 2> support{on_page(diagram_.contacts[0].point),
                                   on_page(diagram_.contacts[1].point)};
  const double apart = kSupportContactRadius + 0.5 * kDiagramMarkerOutlineWidth;
  if (support[1].x - support[0].x < 2 * apart) {
    const double middle = 0.5 * (support[0].x + support[1].x);
    support[0].x = middle - apart;
    support[1].x = middle + apart;
  }
  for (std::size_t i = 0; i < support.size(); ++i) {
    const figure::SupportContact& contact = diagram_.contacts[i];
    draw_contact_disc(canvas_, support[i], kSupportContactRadius,
                      contact.fate == figure::ContactFate::stays ? kObjectOutline : kWhite);
    mark(support[i], kSupportContactRadius);
  }
  const PagePoint g = on_page(diagram_.centre_of_gravity);
  draw_centre_of_gravity(canvas_, g);
  mark(g, kCentreOfGravityRadius);
  if (diagram_.summing_point) {
    const PagePoint q = on_page(*diagram_.summing_point);
    canvas_.draw_marker(Shape::cross, q.x, q.y, kSummingPointSize, kText, 0);
    mark(q, kSummingPointSize);
  }
}

}  // namespace iglic::render
