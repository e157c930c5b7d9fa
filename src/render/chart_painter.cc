#include "chart_painter.h"

#include <cairo.h>

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "canvas.h"
#include "iglic/core/angles.h"
#include "iglic/core/chart_geometry.h"
#include "style.h"

namespace iglic::render {
namespace {

class ChartPainter {
 public:
  ChartPainter(Canvas& canvas, const figure::Chart& chart, const PageOptions& page)
      : canvas_(canvas), cairo_(canvas.cairo()), chart_(chart), page_(page) {
    lay_out_page();
  }

  PageLayout draw() {
    fill_background();
    draw_plot_area();
    draw_axes();
    draw_title();
    if (has_panel_) draw_panel();
    return layout_;
  }

 private:
  // ---- page layout ------------------------------------------------------------------
  void lay_out_page() {
    has_panel_ = !chart_.markers.empty() || chart_.slide_count > 0 || chart_.shaded ||
                 !chart_.grasp_curves.empty() || chart_.grasp_curves_omitted;
    const double width = page_.width;
    const double height = page_.height;
    const double panel = has_panel_ ? std::clamp(0.27 * width, 150.0, 250.0) : 0.0;
    const double left = 82;
    const double right = has_panel_ ? panel + 12 : 30;
    const double top = chart_.title.empty() ? 18 : 44;
    const double bottom = 58;
    const double room_x = std::max(40.0, width - left - right);
    const double room_y = std::max(40.0, height - top - bottom);
    const double side = std::min(room_x, room_y);
    const double x0 = left + 0.5 * (room_x - side);
    const double y0 = top + 0.5 * (room_y - side);
    layout_.frame = {x0, y0, x0 + side, y0 + side};
    layout_.window = {kChartPsi2Min, kChartPsi1Min, kChartPsi2Max, kChartPsi1Max};
    panel_ = {layout_.frame.x1 + 22, y0, std::max(layout_.frame.x1 + 22, width - 8),
              layout_.frame.y1};
  }
  double x(double psi2) const { return layout_.x_of(psi2); }
  double y(double psi1) const { return layout_.y_of(psi1); }
  std::vector<PagePoint> on_page(const std::vector<ChartPoint>& points) const {
    std::vector<PagePoint> page_points;
    page_points.reserve(points.size());
    for (const ChartPoint& point : points) page_points.push_back({x(point.psi2), y(point.psi1)});
    return page_points;
  }
  // Text drawn outside the frame, which the layout counts as a label.
  void show_label_text(const std::string& text, double at_x, double at_y, double align) {
    layout_.labels.push_back(canvas_.show_text(text, at_x, at_y, align, kText));
  }

  void fill_background() {
    canvas_.set_colour(kWhite);
    cairo_paint(cairo_);
  }

  // ---- the plot ---------------------------------------------------------------------
  // A few grasps are drawn over the curves, which step back in light grey; a crowd of
  // grasps is drawn under them, and the curves stay dark with a white halo to read on it.
  bool data_on_chart() const {
    return !chart_.markers.empty() && chart_.density == figure::MarkerDensity::few;
  }
  bool crowded() const { return chart_.density != figure::MarkerDensity::few; }
  Rgb family_colour(double ratio) const {
    // With grasps on the chart the family steps back so that the data stand out.
    if (data_on_chart()) return ratio == 0.0 ? kDistinguishedCurveBehindData : kCurveBehindData;
    return ratio == 0.0 ? kBlack : kCurve;
  }
  Rgb grasp_curve_colour(const figure::GraspCurve& curve) const {
    return curve.outcome ? outcome_colour(*curve.outcome) : kMixedOutcomes;
  }
  double marker_size() const {
    switch (chart_.density) {
      case figure::MarkerDensity::few: return 5.5;
      case figure::MarkerDensity::many: return 3.0;
      case figure::MarkerDensity::crowd: return 1.2;
    }
    return 3.0;
  }
  static double outline_width(figure::MarkerDensity density) {
    switch (density) {
      case figure::MarkerDensity::few: return kMarkerOutlineWidth;
      case figure::MarkerDensity::many: return kSmallMarkerOutlineWidth;
      case figure::MarkerDensity::crowd: return 0.0;  // dots
    }
    return 0.0;
  }

  void draw_plot_area() {
    cairo_save(cairo_);
    canvas_.clip_to(layout_.frame);
    if (chart_.shaded) {
      canvas_.trace_polygon(on_page(chart_.shaded->polygon));
      canvas_.set_colour(outcome_colour(Outcome::break4), kShadeAlpha);
      cairo_fill(cairo_);
    }
    draw_grid();
    if (crowded()) draw_markers();
    cairo_set_line_join(cairo_, CAIRO_LINE_JOIN_ROUND);
    for (const figure::ChartCurve& curve : chart_.family) {
      canvas_.trace_polyline(on_page(curve.points));
      if (crowded()) {
        canvas_.set_colour(kWhite, kHaloAlpha);
        cairo_set_line_width(cairo_, kHaloLineWidth);
        cairo_stroke_preserve(cairo_);
      }
      canvas_.set_colour(family_colour(curve.ratio));
      const double width = data_on_chart() ? kCurveLineWidthBehindData : kCurveLineWidth;
      cairo_set_line_width(cairo_,
                           curve.ratio == 0.0 ? width + kDistinguishedCurveExtraWidth : width);
      cairo_stroke(cairo_);
    }
    canvas_.set_dashes(kDataCurveDashes);
    cairo_set_line_width(cairo_, kDataCurveLineWidth);
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      canvas_.trace_polyline(on_page(curve.curve.points));
      if (crowded()) {
        canvas_.set_dashes({});
        canvas_.set_colour(kWhite, kHaloAlpha);
        cairo_set_line_width(cairo_, kDataCurveHaloLineWidth);
        cairo_stroke_preserve(cairo_);
        canvas_.set_dashes(kDataCurveDashes);
        cairo_set_line_width(cairo_, kDataCurveLineWidth);
      }
      canvas_.set_colour(grasp_curve_colour(curve));
      cairo_stroke(cairo_);
    }
    canvas_.set_dashes({});

    // Names first, since they matter most; then the curves' labels where they fit.
    LabelPlacement placement(grown(layout_.frame, -2.0), marker_boxes());
    place_marker_labels(placement);
    place_curve_labels(placement);
    canvas_.paint_backdrops(placement.labels());
    if (!crowded()) draw_markers();
    canvas_.show_labels(placement.labels());
    cairo_restore(cairo_);

    canvas_.set_colour(kBlack);
    cairo_set_line_width(cairo_, kFrameLineWidth);
    canvas_.add_rectangle(layout_.frame);
    cairo_stroke(cairo_);
  }

  void draw_grid() {
    canvas_.set_colour(kGrid);
    cairo_set_line_width(cairo_, kGridLineWidth);
    for (const figure::ChartTick& tick : chart_.psi2_ticks) {
      cairo_move_to(cairo_, x(tick.position), layout_.frame.y0);
      cairo_line_to(cairo_, x(tick.position), layout_.frame.y1);
    }
    for (const figure::ChartTick& tick : chart_.psi1_ticks) {
      cairo_move_to(cairo_, layout_.frame.x0, y(tick.position));
      cairo_line_to(cairo_, layout_.frame.x1, y(tick.position));
    }
    cairo_stroke(cairo_);
  }

  void draw_markers() {
    const double s = marker_size();
    const double outline = outline_width(chart_.density);
    if (chart_.density == figure::MarkerDensity::few) {
      // Each on its own, in input order, so that a later grasp lies on top.
      for (const figure::ChartMarker& marker : chart_.markers) {
        canvas_.draw_marker(outcome_shape(marker.outcome), x(marker.at.psi2), y(marker.at.psi1),
                            s, outcome_colour(marker.outcome), outline);
      }
      return;
    }
    // Many: one path per outcome, in the legend's order, which is much faster to draw.
    for (const Outcome outcome : kLegendOrder) {
      cairo_new_path(cairo_);
      bool any = false;
      for (const figure::ChartMarker& marker : chart_.markers) {
        if (marker.outcome != outcome) continue;
        canvas_.trace_marker(outcome_shape(outcome), x(marker.at.psi2), y(marker.at.psi1), s);
        any = true;
      }
      if (any) {
        canvas_.paint_marker_path(outcome_shape(outcome), outcome_colour(outcome), s, outline);
      }
    }
  }
  std::vector<Box> marker_boxes() const {
    std::vector<Box> boxes;
    if (chart_.density != figure::MarkerDensity::few) return boxes;  // too many to keep clear of
    const double s = 1.3 * marker_size();
    for (const figure::ChartMarker& marker : chart_.markers) {
      const double cx = x(marker.at.psi2);
      const double cy = y(marker.at.psi1);
      boxes.push_back({cx - s, cy - s, cx + s, cy + s});
    }
    return boxes;
  }

  void place_marker_labels(LabelPlacement& placement) {
    if (!chart_.labelled_markers) return;
    canvas_.use_font(kLabelFont);
    const double gap = marker_size() + 4.0;
    for (const figure::ChartMarker& marker : chart_.markers) {
      const std::vector<Label> places =
          canvas_.labels_beside(marker.name, x(marker.at.psi2), y(marker.at.psi1), gap, kText);
      if (placement.place_first_free(places)) continue;
      // Nowhere is free: take the first place inside the frame, overlapping if it must.
      const auto inside = std::find_if(places.begin(), places.end(), [&](const Label& label) {
        return contains(layout_.frame, label.box);
      });
      if (inside != places.end()) placement.place_regardless(*inside);
    }
  }

  // True if `box` hides a point of a curve other than `own`.
  bool hides_other_curve(const Box& box, const std::vector<ChartPoint>* own) const {
    const auto hides = [&](const std::vector<ChartPoint>& points) {
      if (&points == own) return false;
      return std::any_of(points.begin(), points.end(), [&](const ChartPoint& point) {
        const double px = x(point.psi2);
        const double py = y(point.psi1);
        return px >= box.x0 && px <= box.x1 && py >= box.y0 && py <= box.y1;
      });
    };
    for (const figure::ChartCurve& curve : chart_.family) {
      if (hides(curve.points)) return true;
    }
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      if (hides(curve.curve.points)) return true;
    }
    return false;
  }
  // The first of the curve's labels, longest first, that fits at one of its anchors.
  void place_curve_label(const figure::ChartCurve& curve, const Rgb& colour,
                         LabelPlacement& placement) {
    canvas_.use_font(kLabelFont);
    std::vector<Label> places;
    for (const std::string& text : curve.labels) {
      for (const ChartPoint& anchor : curve.label_anchors) {
        places.push_back(canvas_.label_centred_on(text, x(anchor.psi2), y(anchor.psi1), colour));
      }
    }
    placement.place_first_free(places, [&](const Label& label) {
      return !hides_other_curve(grown(label.box, 1.0), &curve.points);
    });
  }
  void place_curve_labels(LabelPlacement& placement) {
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      // A grasp curve on top of a family curve is labelled once, by the family.
      const bool in_family = std::any_of(
          chart_.family.begin(), chart_.family.end(),
          [&](const figure::ChartCurve& family) { return family.ratio == curve.curve.ratio; });
      if (!in_family) place_curve_label(curve.curve, grasp_curve_colour(curve), placement);
    }
    for (const figure::ChartCurve& curve : chart_.family) {
      const Rgb colour = data_on_chart() ? kCurveLabelBehindData : family_colour(curve.ratio);
      place_curve_label(curve, colour, placement);
    }
  }

  // ---- axes, title, legend ----------------------------------------------------------
  void draw_axes() {
    const Box& f = layout_.frame;
    canvas_.set_colour(kBlack);
    cairo_set_line_width(cairo_, kFrameLineWidth);
    // Ticks point inwards, so that nothing but text is drawn outside the frame.
    for (const figure::ChartTick& tick : chart_.psi2_ticks) {
      cairo_move_to(cairo_, x(tick.position), f.y1);
      cairo_line_to(cairo_, x(tick.position), f.y1 - 5);
      cairo_move_to(cairo_, x(tick.position), f.y0);
      cairo_line_to(cairo_, x(tick.position), f.y0 + 5);
    }
    for (const figure::ChartTick& tick : chart_.psi1_ticks) {
      cairo_move_to(cairo_, f.x0, y(tick.position));
      cairo_line_to(cairo_, f.x0 + 5, y(tick.position));
      cairo_move_to(cairo_, f.x1, y(tick.position));
      cairo_line_to(cairo_, f.x1 - 5, y(tick.position));
    }
    cairo_stroke(cairo_);

    canvas_.use_font(kTickFont);
    const cairo_font_extents_t font = canvas_.font_extents();
    double widest = 0;
    for (const figure::ChartTick& tick : chart_.psi2_ticks) {
      show_label_text(tick.label, x(tick.position), f.y1 + 6 + font.ascent, 0.5);
    }
    for (const figure::ChartTick& tick : chart_.psi1_ticks) {
      widest = std::max(widest, canvas_.text_width(tick.label));
      show_label_text(tick.label, f.x0 - 7, canvas_.centred_baseline(y(tick.position)), 1.0);
    }

    canvas_.use_font(kAxisFont);
    const cairo_font_extents_t axis = canvas_.font_extents();
    const std::string across = canvas_.fitted(chart_.psi2_title, page_.width - 10);
    show_label_text(across, 0.5 * (f.x0 + f.x1), f.y1 + 6 + font.height + 4 + axis.ascent, 0.5);
    // psi1's title reads upwards beside its tick labels.
    const std::string up = canvas_.fitted(chart_.psi1_title, f.y1 - f.y0);
    const double length = canvas_.text_width(up);
    const double baseline_x = f.x0 - 7 - widest - 10;
    cairo_save(cairo_);
    cairo_translate(cairo_, baseline_x, 0.5 * (f.y0 + f.y1) + 0.5 * length);
    cairo_rotate(cairo_, -kHalfPi);
    canvas_.set_colour(kText);
    cairo_move_to(cairo_, 0, 0);
    cairo_show_text(cairo_, up.c_str());
    cairo_restore(cairo_);
    layout_.labels.push_back({baseline_x - axis.ascent, 0.5 * (f.y0 + f.y1) - 0.5 * length - 1,
                              baseline_x + axis.descent, 0.5 * (f.y0 + f.y1) + 0.5 * length + 1});
  }

  void draw_title() {
    if (chart_.title.empty()) return;
    double size = kTitleFont;
    canvas_.use_font(size, true);
    // A long title gets smaller, then shorter, rather than running off the page.
    while (canvas_.text_width(chart_.title) > page_.width - 16 && size > 10) {
      size -= 1;
      canvas_.use_font(size, true);
    }
    const std::string title = canvas_.fitted(chart_.title, page_.width - 16);
    const double centre = std::clamp(0.5 * (layout_.frame.x0 + layout_.frame.x1),
                                     8 + 0.5 * canvas_.text_width(title),
                                     page_.width - 8 - 0.5 * canvas_.text_width(title));
    show_label_text(title, centre, layout_.frame.y0 - 14, 0.5);
  }

  // A legend sample of a curve.
  LegendPanel::Symbol line_symbol(const Rgb& colour, bool dashed) {
    return [this, colour, dashed](double cx, double cy) {
      canvas_.set_dashes(dashed ? std::span<const double>(kLegendDashes)
                                : std::span<const double>());
      cairo_set_line_width(cairo_, kDataCurveLineWidth);
      canvas_.set_colour(colour);
      cairo_move_to(cairo_, cx - 9, cy);
      cairo_line_to(cairo_, cx + 9, cy);
      cairo_stroke(cairo_);
      canvas_.set_dashes({});
    };
  }
  // A legend sample of an outcome's marker.
  LegendPanel::Symbol marker_symbol(Outcome outcome, double size) {
    return [this, outcome, size](double cx, double cy) {
      canvas_.draw_marker(outcome_shape(outcome), cx, cy, size, outcome_colour(outcome),
                          kMarkerOutlineWidth);
    };
  }

  void draw_panel() {
    LegendPanel legend(canvas_, panel_, page_.height - 6, layout_.labels);
    const bool any_outcome = chart_.grasp_count > 0;
    if (any_outcome && legend.heading("Outcome")) {
      for (const Outcome outcome : kLegendOrder) {
        const std::size_t count = chart_.outcome_counts[outcome_index(outcome)];
        if (count == 0) continue;
        legend.entry(std::string(outcome_name(outcome)) + "  (" + std::to_string(count) + ")",
                     std::string(outcome_description(outcome)), marker_symbol(outcome, 5.0));
      }
    }
    if (!chart_.grasp_curves.empty() || chart_.grasp_curves_omitted || chart_.shaded ||
        !chart_.family.empty()) {
      if (legend.heading("Curves C (15)")) {
        if (!chart_.family.empty()) {
          legend.entry("C for ratio r", "B4 (contact 4 can break) below",
                       line_symbol(family_colour(chart_.family.front().ratio), false));
        }
        if (!chart_.grasp_curves.empty()) {
          legend.entry("C for a grasp's ratio", "its outcome's colour; grey: mixed",
                       line_symbol(kMixedOutcomes, true));
        }
        if (chart_.grasp_curves_omitted) {
          legend.entry("grasps' own C omitted",
                       "more than " + std::to_string(figure::kMaxGraspCurves) + " distinct ratios");
        }
      }
    }
    if (chart_.shaded) {
      const figure::ShadedRegion& region = *chart_.shaded;
      if (legend.heading("Regions for " + figure::curve_label(region.ratio))) {
        legend.entry("B4: contact 4 can break", "below C (15)", [&](double cx, double cy) {
          canvas_.set_colour(outcome_colour(Outcome::break4), kShadeAlpha);
          cairo_rectangle(cairo_, cx - 9, cy - 6, 18, 12);
          cairo_fill(cairo_);
          canvas_.set_colour(kBlack);
          cairo_set_line_width(cairo_, kSwatchOutlineWidth);
          cairo_rectangle(cairo_, cx - 9, cy - 6, 18, 12);
          cairo_stroke(cairo_);
        });
        legend.entry(region.b3_holds ? "B3 holds everywhere" : "B3 is empty",
                     region.b3_holds ? "r > 0: contact 3 can break"
                                     : "r \u2264 0: contact 3 cannot break");
      }
    }
    if (chart_.slide_count > 0 &&
        legend.heading("Outside the chart (" + std::to_string(chart_.slide_count) + ")")) {
      for (const figure::SlideEntry& slide : chart_.slides) {
        legend.entry(slide.name, slide.position, marker_symbol(Outcome::slide, 4.0));
      }
      if (chart_.slide_count > chart_.slides.size()) {
        legend.entry("\u2026 and " + std::to_string(chart_.slide_count - chart_.slides.size()) +
                         " more",
                     "");
      }
    }
    legend.finish();
  }

  Canvas& canvas_;
  cairo_t* cairo_;
  const figure::Chart& chart_;
  PageOptions page_;
  PageLayout layout_{};
  bool has_panel_{};
  Box panel_{};
};

}  // namespace

PageLayout paint_chart(Canvas& canvas, const figure::Chart& chart, const PageOptions& page) {
  return ChartPainter(canvas, chart, page).draw();
}

}  // namespace iglic::render
