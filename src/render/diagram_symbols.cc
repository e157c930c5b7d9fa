#include "diagram_symbols.h"

#include <cairo.h>

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "iglic/core/angles.h"
#include "style.h"

namespace iglic::render {
namespace {

// A key's sample of a line: `width` wide in `colour`, dashed by `dashes`.
LegendPanel::Symbol line_sample(Canvas& canvas, const Rgb& colour, double width,
                                std::span<const double> dashes) {
  return [&canvas, colour, width, dashes](double x, double y) {
    canvas.set_colour(colour);
    cairo_set_line_width(canvas.cairo(), width);
    canvas.set_dashes(dashes);
    cairo_move_to(canvas.cairo(), x - 9, y);
    cairo_line_to(canvas.cairo(), x + 9, y);
    cairo_stroke(canvas.cairo());
    canvas.set_dashes({});
  };
}

}  // namespace

void draw_contact_disc(Canvas& canvas, PagePoint at, double radius, const Rgb& fill) {
  cairo_t* cairo = canvas.cairo();
  cairo_new_path(cairo);
  cairo_arc(cairo, at.x, at.y, radius, 0, kTwoPi);
  canvas.set_colour(fill);
  cairo_fill_preserve(cairo);
  canvas.set_colour(kObjectOutline);
  cairo_set_line_width(cairo, kDiagramMarkerOutlineWidth);
  cairo_stroke(cairo);
}

void draw_centre_of_gravity(Canvas& canvas, PagePoint at) {
  cairo_t* cairo = canvas.cairo();
  draw_contact_disc(canvas, at, kCentreOfGravityRadius, kWhite);
  canvas.set_colour(kObjectOutline);
  for (const double start : {0.0, kPi}) {
    cairo_move_to(cairo, at.x, at.y);
    cairo_arc(cairo, at.x, at.y, kCentreOfGravityRadius, start, start + kHalfPi);
    cairo_close_path(cairo);
  }
  cairo_fill(cairo);
}

void draw_support(Canvas& canvas, double y, double x0, double x1) {
  cairo_t* cairo = canvas.cairo();
  canvas.set_colour(kSupportHatch);
  cairo_set_line_width(cairo, kSupportHatchWidth);
  for (double x = x0 + kSupportHatchDepth; x <= x1; x += kSupportHatchStep) {
    cairo_move_to(cairo, x, y);
    cairo_line_to(cairo, x - kSupportHatchDepth, y + kSupportHatchDepth);
  }
  cairo_stroke(cairo);
  canvas.set_colour(kObjectOutline);
  cairo_set_line_width(cairo, kSupportLineWidth);
  cairo_move_to(cairo, x0, y);
  cairo_line_to(cairo, x1, y);
  cairo_stroke(cairo);
}

void draw_warning_ring(Canvas& canvas, PagePoint at) {
  cairo_t* cairo = canvas.cairo();
  cairo_new_path(cairo);
  cairo_arc(cairo, at.x, at.y, kWarningRingRadius, 0, kTwoPi);
  canvas.set_colour(kWarning);
  cairo_set_line_width(cairo, kWarningRingWidth);
  canvas.set_dashes(kWarningRingDashes);
  cairo_stroke(cairo);
  canvas.set_dashes({});
}

Rgb diagram_motion_colour(const figure::ObjectDiagram& diagram) {
  return diagram.motion.outcome ? outcome_line_colour(*diagram.motion.outcome) : kQuietText;
}

void draw_diagram_key(Canvas& canvas, LegendPanel& key, const figure::ObjectDiagram& diagram,
                      bool with_chart) {
  const bool sized = std::any_of(diagram.fingers.begin(), diagram.fingers.end(),
                                 [](const figure::DiagramFinger& f) { return f.force_size; });
  const char* const scale = !sized                           ? "direction only"
                            : diagram.finger_forces_to_scale ? "to scale, units of mg"
                                                             : "sizes in mg beside them";
  key.entry("finger force", scale,
            [&](double x, double y) {
              canvas.draw_arrow({x - 9, y}, {x + 9, y}, kForceArrow, kForce);
            });
  key.entry("line of action", "",
            line_sample(canvas, kLineOfAction, kLineOfActionWidth, kLineOfActionDashes));
  for (const bool stays : {true, false}) {
    const bool occurs = std::any_of(
        diagram.contacts.begin(), diagram.contacts.end(), [&](const figure::SupportContact& c) {
          return (c.fate == figure::ContactFate::stays) == stays;
        });
    if (!occurs) continue;
    key.entry(stays ? "contact stays" : "contact breaks", "", [&canvas, stays](double x, double y) {
      draw_contact_disc(canvas, {x, y}, 4, stays ? kObjectOutline : kWhite);
    });
  }
  if (std::any_of(diagram.fingers.begin(), diagram.fingers.end(),
                  [](const figure::DiagramFinger& f) { return f.warned; })) {
    key.entry("warned contact", "see the notes", [&canvas](double x, double y) {
      draw_contact_disc(canvas, {x, y}, kFingerContactRadius, kForce);
      draw_warning_ring(canvas, {x, y});
    });
  }
  if (!diagram.motion.rotations.empty() || diagram.motion.translation) {
    key.entry("motion", "when squeezed", [&](double x, double y) {
      canvas.draw_arrow({x - 10, y}, {x + 10, y}, kMotionArrow, diagram_motion_colour(diagram));
    });
  }
  if (with_chart && diagram.chart && !diagram.chart->markers.empty()) {
    // Pairs of fingers may fare differently: each outcome among them has its marker in the
    // key, in the legend's order, and their curves C a neutral sample.
    std::vector<Outcome> outcomes;
    for (const Outcome outcome : kLegendOrder) {
      const auto& markers = diagram.chart->markers;
      if (std::any_of(markers.begin(), markers.end(),
                      [&](const figure::ChartMarker& m) { return m.outcome == outcome; })) {
        outcomes.push_back(outcome);
      }
    }
    const std::string name =
        diagram.multi_finger ? "P of a pair" : "P = (\u03c8\u2082, \u03c8\u2081)";
    for (const Outcome outcome : outcomes) {
      // One line each where there are several: "P: contact 4 (right) breaks".
      key.entry(outcomes.size() > 1 ? "P: " + std::string(outcome_description(outcome)) : name, "",
                [&canvas, outcome](double x, double y) {
                  canvas.draw_marker(outcome_shape(outcome), x, y, 4.5, outcome_colour(outcome),
                                     kMarkerOutlineWidth);
                });
    }
    const Rgb curve = outcomes.size() == 1 ? outcome_line_colour(outcomes.front()) : kMixedOutcomes;
    if (!diagram.chart->grasp_curves.empty()) {
      key.entry("C for r = t\u2082/t\u2083", "below C: 4 can break",
                line_sample(canvas, curve, kDataCurveLineWidth, kLegendDashes));
    } else if (diagram.chart->grasp_curves_omitted) {
      key.entry("no curves C", "too many pairs' ratios to draw");
    }
  }
}

}  // namespace iglic::render
