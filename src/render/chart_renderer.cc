#include "iglic/render/chart_renderer.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <ctime>
#include <memory>
#include <span>

#include "iglic/core/angles.h"
#include "iglic/core/chart_geometry.h"
#include "style.h"

namespace iglic::render {
namespace {

bool overlaps(const Box& a, const Box& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}
bool contains(const Box& outer, const Box& inner) {
  return inner.x0 >= outer.x0 && inner.x1 <= outer.x1 && inner.y0 >= outer.y0 &&
         inner.y1 <= outer.y1;
}
Box grown(const Box& box, double by) {
  return {box.x0 - by, box.y0 - by, box.x1 + by, box.y1 + by};
}

struct Label {
  std::string text{};
  double x{};  // left end of the baseline
  double y{};
  Box box{};   // with its padding
  Rgb colour{};
  double size{};
  bool backdrop{};
};

class ChartPainter {
 public:
  ChartPainter(cairo_t* cairo, const figure::Chart& chart, const PageOptions& page)
      : cairo_(cairo), chart_(chart), page_(page) {
    cairo_font_options_t* options = cairo_font_options_create();
    cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cairo_, options);
    cairo_font_options_destroy(options);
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
  // ---- text -------------------------------------------------------------------------
  void use_font(double size, bool bold = false) {
    cairo_select_font_face(cairo_, kFont, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cairo_, size);
  }
  double text_width(const std::string& text) {
    cairo_text_extents_t extents;
    cairo_text_extents(cairo_, text.c_str(), &extents);
    return extents.x_advance;
  }
  // The box of `text` with its baseline starting at (x, y), in the current font.
  Box text_box(const std::string& text, double x, double y) {
    cairo_font_extents_t font;
    cairo_font_extents(cairo_, &font);
    cairo_text_extents_t extents;
    cairo_text_extents(cairo_, text.c_str(), &extents);
    return {x + std::min(0.0, extents.x_bearing), y - font.ascent,
            x + std::max(extents.x_advance, extents.x_bearing + extents.width),
            y + font.descent};
  }
  // `text` cut (with an ellipsis) to at most `width`, whole UTF-8 characters at a time.
  std::string fitted(std::string text, double width) {
    if (text_width(text) <= width) return text;
    while (!text.empty()) {
      do {
        text.pop_back();
      } while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0U) == 0x80U);
      if (!text.empty()) text.pop_back();  // the first byte of the character
      if (text_width(text + "\u2026") <= width) return text + "\u2026";
    }
    return text;
  }
  void set_colour(const Rgb& colour, double alpha = 1.0) {
    cairo_set_source_rgba(cairo_, colour.red, colour.green, colour.blue, alpha);
  }
  // Solid lines for no dashes.
  void set_dashes(std::span<const double> dashes) {
    cairo_set_dash(cairo_, dashes.data(), static_cast<int>(dashes.size()), 0.0);
  }
  // Draws `text` with its baseline at y; `align` 0 puts x at its left end, 0.5 at its
  // centre, 1 at its right end. Returns the box, which counts as a label.
  Box show_text(const std::string& text, double x, double y, double align, const Rgb& colour) {
    const double left = x - align * text_width(text);
    const Box box = text_box(text, left, y);
    set_colour(colour);
    cairo_move_to(cairo_, left, y);
    cairo_show_text(cairo_, text.c_str());
    layout_.labels.push_back(box);
    return box;
  }
  // The baseline that centres the current font's capital letters on y.
  double centred_baseline(double y) {
    cairo_font_extents_t font;
    cairo_font_extents(cairo_, &font);
    return y + 0.5 * (font.ascent - font.descent);
  }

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
    side_ = std::min(room_x, room_y);
    const double x0 = left + 0.5 * (room_x - side_);
    const double y0 = top + 0.5 * (room_y - side_);
    layout_.frame = {x0, y0, x0 + side_, y0 + side_};
    layout_.window = {kChartPsi2Min, kChartPsi1Min, kChartPsi2Max, kChartPsi1Max};
    panel_ = {layout_.frame.x1 + 22, y0, std::max(layout_.frame.x1 + 22, width - 8),
              layout_.frame.y1};
  }
  double x(double psi2) const { return layout_.x_of(psi2); }
  double y(double psi1) const { return layout_.y_of(psi1); }

  void fill_background() {
    set_colour(kWhite);
    cairo_paint(cairo_);
  }

  // ---- the plot ---------------------------------------------------------------------
  void clip_to_frame() {
    const Box& f = layout_.frame;
    cairo_rectangle(cairo_, f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
    cairo_clip(cairo_);
  }
  void trace(const std::vector<ChartPoint>& points) {
    cairo_new_path(cairo_);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double px = x(points[i].psi2);
      const double py = y(points[i].psi1);
      if (i == 0) {
        cairo_move_to(cairo_, px, py);
      } else {
        cairo_line_to(cairo_, px, py);
      }
    }
  }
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

  void draw_plot_area() {
    cairo_save(cairo_);
    clip_to_frame();
    if (chart_.shaded) {
      trace(chart_.shaded->polygon);
      cairo_close_path(cairo_);
      set_colour(outcome_colour(Outcome::break4), kShadeAlpha);
      cairo_fill(cairo_);
    }
    draw_grid();
    if (crowded()) draw_markers();
    cairo_set_line_join(cairo_, CAIRO_LINE_JOIN_ROUND);
    for (const figure::ChartCurve& curve : chart_.family) {
      trace(curve.points);
      if (crowded()) {
        set_colour(kWhite, kHaloAlpha);
        cairo_set_line_width(cairo_, kHaloLineWidth);
        cairo_stroke_preserve(cairo_);
      }
      set_colour(family_colour(curve.ratio));
      const double width = data_on_chart() ? kCurveLineWidthBehindData : kCurveLineWidth;
      cairo_set_line_width(cairo_,
                           curve.ratio == 0.0 ? width + kDistinguishedCurveExtraWidth : width);
      cairo_stroke(cairo_);
    }
    set_dashes(kDataCurveDashes);
    cairo_set_line_width(cairo_, kDataCurveLineWidth);
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      trace(curve.curve.points);
      if (crowded()) {
        set_dashes({});
        set_colour(kWhite, kHaloAlpha);
        cairo_set_line_width(cairo_, kDataCurveHaloLineWidth);
        cairo_stroke_preserve(cairo_);
        set_dashes(kDataCurveDashes);
        cairo_set_line_width(cairo_, kDataCurveLineWidth);
      }
      set_colour(grasp_curve_colour(curve));
      cairo_stroke(cairo_);
    }
    set_dashes({});

    // Names first, since they matter most; then the curves' labels where they fit.
    std::vector<Label> labels;
    std::vector<Box> occupied = marker_boxes();
    place_marker_labels(labels, occupied);
    place_curve_labels(labels, occupied);
    for (const Label& label : labels) {
      if (!label.backdrop) continue;
      set_colour(kWhite, kBackdropAlpha);
      cairo_rectangle(cairo_, label.box.x0, label.box.y0, label.box.x1 - label.box.x0,
                      label.box.y1 - label.box.y0);
      cairo_fill(cairo_);
    }
    if (!crowded()) draw_markers();
    for (const Label& label : labels) {
      use_font(label.size);
      set_colour(label.colour);
      cairo_move_to(cairo_, label.x, label.y);
      cairo_show_text(cairo_, label.text.c_str());
    }
    cairo_restore(cairo_);

    set_colour(kBlack);
    cairo_set_line_width(cairo_, kFrameLineWidth);
    const Box& f = layout_.frame;
    cairo_rectangle(cairo_, f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
    cairo_stroke(cairo_);
  }

  void draw_grid() {
    set_colour(kGrid);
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

  void trace_marker(Shape shape, double cx, double cy, double s) {
    switch (shape) {
      case Shape::square:
        cairo_rectangle(cairo_, cx - 0.85 * s, cy - 0.85 * s, 1.7 * s, 1.7 * s);
        break;
      case Shape::triangle_left:
      case Shape::triangle_right: {
        const double d = shape == Shape::triangle_left ? 1.0 : -1.0;
        cairo_move_to(cairo_, cx - d * 1.15 * s, cy);
        cairo_line_to(cairo_, cx + d * 0.85 * s, cy - 1.1 * s);
        cairo_line_to(cairo_, cx + d * 0.85 * s, cy + 1.1 * s);
        cairo_close_path(cairo_);
        break;
      }
      case Shape::diamond:
        cairo_move_to(cairo_, cx, cy - 1.2 * s);
        cairo_line_to(cairo_, cx + 1.05 * s, cy);
        cairo_line_to(cairo_, cx, cy + 1.2 * s);
        cairo_line_to(cairo_, cx - 1.05 * s, cy);
        cairo_close_path(cairo_);
        break;
      case Shape::circle:
        cairo_new_sub_path(cairo_);
        cairo_arc(cairo_, cx, cy, 0.95 * s, 0.0, kTwoPi);
        cairo_close_path(cairo_);
        break;
      case Shape::cross:
        cairo_move_to(cairo_, cx - s, cy - s);
        cairo_line_to(cairo_, cx + s, cy + s);
        cairo_move_to(cairo_, cx + s, cy - s);
        cairo_line_to(cairo_, cx - s, cy + s);
        break;
    }
  }
  // Fills (and outlines) the current path as a marker of `outcome`.
  void paint_marker_path(Outcome outcome, double s, figure::MarkerDensity density) {
    if (outcome_shape(outcome) == Shape::cross) {
      set_colour(outcome_colour(outcome));
      cairo_set_line_width(cairo_, std::max(1.0, 0.35 * s));
      cairo_stroke(cairo_);
      return;
    }
    set_colour(outcome_colour(outcome));
    if (density == figure::MarkerDensity::crowd) {
      cairo_fill(cairo_);
      return;
    }
    cairo_fill_preserve(cairo_);
    set_colour(kMarkerOutline);
    cairo_set_line_width(cairo_, density == figure::MarkerDensity::few ? kMarkerOutlineWidth
                                                                      : kSmallMarkerOutlineWidth);
    cairo_stroke(cairo_);
  }
  void draw_markers() {
    const double s = marker_size();
    if (chart_.density == figure::MarkerDensity::few) {
      // Each on its own, in input order, so that a later grasp lies on top.
      for (const figure::ChartMarker& marker : chart_.markers) {
        cairo_new_path(cairo_);
        trace_marker(outcome_shape(marker.outcome), x(marker.at.psi2), y(marker.at.psi1), s);
        paint_marker_path(marker.outcome, s, chart_.density);
      }
      return;
    }
    // Many: one path per outcome, in the legend's order, which is much faster to draw.
    for (const Outcome outcome : kLegendOrder) {
      cairo_new_path(cairo_);
      bool any = false;
      for (const figure::ChartMarker& marker : chart_.markers) {
        if (marker.outcome != outcome) continue;
        trace_marker(outcome_shape(outcome), x(marker.at.psi2), y(marker.at.psi1), s);
        any = true;
      }
      if (any) paint_marker_path(outcome, s, chart_.density);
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

  // A label of `text` in the label font with the baseline's left end at (left, baseline).
  Label make_label(const std::string& text, double left, double baseline, const Rgb& colour,
                   bool backdrop) {
    Label label{text, left, baseline, grown(text_box(text, left, baseline), 2.0), colour,
                kLabelFont, backdrop};
    return label;
  }
  bool free_at(const Box& box, const std::vector<Box>& occupied) const {
    if (!contains(grown(layout_.frame, -2.0), box)) return false;
    return std::none_of(occupied.begin(), occupied.end(),
                        [&](const Box& other) { return overlaps(box, other); });
  }

  void place_marker_labels(std::vector<Label>& labels, std::vector<Box>& occupied) {
    if (!chart_.labelled_markers) return;
    use_font(kLabelFont);
    const double s = marker_size() + 4.0;
    for (const figure::ChartMarker& marker : chart_.markers) {
      const double cx = x(marker.at.psi2);
      const double cy = y(marker.at.psi1);
      const double width = text_width(marker.name);
      const double middle = centred_baseline(cy);
      // Right, left, above, below; then further up and down beside the marker, so that the
      // names of grasps at one point stack up in a column.
      std::vector<std::array<double, 2>> places{{cx + s, middle},
                                                {cx - s - width, middle},
                                                {cx - 0.5 * width, cy - s - 3},
                                                {cx - 0.5 * width, cy + s + 11}};
      for (int step = 1; step <= 6; ++step) {
        for (const double sign : {1.0, -1.0}) {
          const double dy = sign * step * 17.0;
          places.push_back({cx + s, middle + dy});
          places.push_back({cx - s - width, middle + dy});
        }
      }
      std::optional<Label> chosen;
      for (const auto& place : places) {
        Label label = make_label(marker.name, place[0], place[1], kText, true);
        if (free_at(label.box, occupied)) {
          chosen = std::move(label);
          break;
        }
      }
      if (!chosen) {
        // Nowhere is free: take the first place inside the frame, overlapping if it must.
        for (const auto& place : places) {
          Label label = make_label(marker.name, place[0], place[1], kText, true);
          if (contains(layout_.frame, label.box)) {
            chosen = std::move(label);
            break;
          }
        }
      }
      if (!chosen) continue;
      occupied.push_back(chosen->box);
      labels.push_back(std::move(*chosen));
    }
  }

  // Boxes a curve label must not hide: the other curves' points.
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
  void place_curve_label(const figure::ChartCurve& curve, const Rgb& colour, std::vector<Label>& labels,
                         std::vector<Box>& occupied) {
    use_font(kLabelFont);
    for (const std::string& text : curve.labels) {
      const double width = text_width(text);
      for (const ChartPoint& anchor : curve.label_anchors) {
        const double cx = x(anchor.psi2);
        const double cy = y(anchor.psi1);
        Label label = make_label(text, cx - 0.5 * width, centred_baseline(cy), colour, true);
        if (!free_at(label.box, occupied)) continue;
        if (hides_other_curve(grown(label.box, 1.0), &curve.points)) continue;
        occupied.push_back(label.box);
        labels.push_back(std::move(label));
        return;
      }
    }
  }
  void place_curve_labels(std::vector<Label>& labels, std::vector<Box>& occupied) {
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      // A grasp curve on top of a family curve is labelled once, by the family.
      const bool in_family =
          std::any_of(chart_.family.begin(), chart_.family.end(),
                      [&](const figure::ChartCurve& family) { return family.ratio == curve.curve.ratio; });
      if (!in_family) place_curve_label(curve.curve, grasp_curve_colour(curve), labels, occupied);
    }
    for (const figure::ChartCurve& curve : chart_.family) {
      const Rgb colour = data_on_chart() ? kCurveLabelBehindData : family_colour(curve.ratio);
      place_curve_label(curve, colour, labels, occupied);
    }
  }

  // ---- axes, title, legend ----------------------------------------------------------
  void draw_axes() {
    const Box& f = layout_.frame;
    set_colour(kBlack);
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

    use_font(kTickFont);
    cairo_font_extents_t font;
    cairo_font_extents(cairo_, &font);
    double widest = 0;
    for (const figure::ChartTick& tick : chart_.psi2_ticks) {
      show_text(tick.label, x(tick.position), f.y1 + 6 + font.ascent, 0.5, kText);
    }
    for (const figure::ChartTick& tick : chart_.psi1_ticks) {
      widest = std::max(widest, text_width(tick.label));
      show_text(tick.label, f.x0 - 7, centred_baseline(y(tick.position)), 1.0, kText);
    }

    use_font(kAxisFont);
    cairo_font_extents_t axis;
    cairo_font_extents(cairo_, &axis);
    const std::string across = fitted(chart_.psi2_title, page_.width - 10);
    show_text(across, 0.5 * (f.x0 + f.x1), f.y1 + 6 + font.height + 4 + axis.ascent, 0.5,
              kText);
    // psi1's title reads upwards beside its tick labels.
    const std::string up = fitted(chart_.psi1_title, f.y1 - f.y0);
    const double length = text_width(up);
    const double baseline_x = f.x0 - 7 - widest - 10;
    cairo_save(cairo_);
    cairo_translate(cairo_, baseline_x, 0.5 * (f.y0 + f.y1) + 0.5 * length);
    cairo_rotate(cairo_, -kHalfPi);
    set_colour(kText);
    cairo_move_to(cairo_, 0, 0);
    cairo_show_text(cairo_, up.c_str());
    cairo_restore(cairo_);
    layout_.labels.push_back({baseline_x - axis.ascent, 0.5 * (f.y0 + f.y1) - 0.5 * length - 1,
                              baseline_x + axis.descent, 0.5 * (f.y0 + f.y1) + 0.5 * length + 1});
  }

  void draw_title() {
    if (chart_.title.empty()) return;
    double size = kTitleFont;
    use_font(size, true);
    // A long title gets smaller, then shorter, rather than running off the page.
    while (text_width(chart_.title) > page_.width - 16 && size > 10) {
      size -= 1;
      use_font(size, true);
    }
    const std::string title = fitted(chart_.title, page_.width - 16);
    const double centre = std::clamp(0.5 * (layout_.frame.x0 + layout_.frame.x1),
                                     8 + 0.5 * text_width(title),
                                     page_.width - 8 - 0.5 * text_width(title));
    show_text(title, centre, layout_.frame.y0 - 14, 0.5, kText);
  }

  void draw_panel() {
    const double left = panel_.x0;
    const double width = panel_.x1 - panel_.x0;
    double line = panel_.y0 + 4;
    const double bottom = page_.height - 6;
    const Box start{left, panel_.y0, panel_.x1, panel_.y0};
    const auto room_for = [&](double height) { return line + height <= bottom; };
    const double text_left = left + 24;
    const double text_room = width - 24;
    bool truncated = false;

    const auto heading = [&](const std::string& text) {
      use_font(kLegendFont, true);
      if (!room_for(16)) return false;
      line += 12;
      show_text(fitted(text, width), left, line, 0.0, kText);
      line += 7;
      return true;
    };
    // An entry: a symbol at the left, a name and, below it, a quieter description.
    const auto entry = [&](const std::string& name, const std::string& description,
                           const auto& draw_symbol) {
      if (!room_for(description.empty() ? 16 : 30)) {
        truncated = true;
        return;
      }
      use_font(kLegendFont);
      line += 12;
      draw_symbol(left + 10, line - 4);
      show_text(fitted(name, text_room), text_left, line, 0.0, kText);
      if (!description.empty()) {
        line += 13;
        use_font(kLegendDescriptionFont);
        show_text(fitted(description, text_room), text_left, line, 0.0, kQuietText);
      }
      line += 5;
    };

    const bool any_outcome = chart_.grasp_count > 0;
    if (any_outcome && heading("Outcome")) {
      for (const Outcome outcome : kLegendOrder) {
        const std::size_t count = chart_.outcome_counts[static_cast<std::size_t>(outcome)];
        if (count == 0) continue;
        entry(std::string(outcome_name(outcome)) + "  (" + std::to_string(count) + ")",
              std::string(outcome_description(outcome)), [&](double cx, double cy) {
                cairo_new_path(cairo_);
                trace_marker(outcome_shape(outcome), cx, cy, 5.0);
                paint_marker_path(outcome, 5.0, figure::MarkerDensity::few);
              });
      }
    }
    const auto line_symbol = [&](const Rgb& colour, bool dashed) {
      return [this, colour, dashed](double cx, double cy) {
        set_dashes(dashed ? std::span<const double>(kLegendDashes) : std::span<const double>());
        cairo_set_line_width(cairo_, kDataCurveLineWidth);
        set_colour(colour);
        cairo_move_to(cairo_, cx - 9, cy);
        cairo_line_to(cairo_, cx + 9, cy);
        cairo_stroke(cairo_);
        set_dashes({});
      };
    };
    if (!chart_.grasp_curves.empty() || chart_.grasp_curves_omitted || chart_.shaded ||
        !chart_.family.empty()) {
      if (heading("Curves C (15)")) {
        if (!chart_.family.empty()) {
          entry("C for ratio r", "B4 (contact 4 can break) below",
                line_symbol(family_colour(chart_.family.front().ratio), false));
        }
        if (!chart_.grasp_curves.empty()) {
          entry("C for a grasp's ratio", "its outcome's colour; grey: mixed",
                line_symbol(kMixedOutcomes, true));
        }
        if (chart_.grasp_curves_omitted) {
          entry("grasps' own C omitted",
                "more than " + std::to_string(figure::kMaxGraspCurves) + " distinct ratios",
                [](double, double) {});
        }
      }
    }
    if (chart_.shaded) {
      const figure::ShadedRegion& region = *chart_.shaded;
      if (heading("Regions for " + figure::curve_label(region.ratio))) {
        entry("B4: contact 4 can break", "below C (15)", [&](double cx, double cy) {
          set_colour(outcome_colour(Outcome::break4), kShadeAlpha);
          cairo_rectangle(cairo_, cx - 9, cy - 6, 18, 12);
          cairo_fill(cairo_);
          set_colour(kBlack);
          cairo_set_line_width(cairo_, kSwatchOutlineWidth);
          cairo_rectangle(cairo_, cx - 9, cy - 6, 18, 12);
          cairo_stroke(cairo_);
        });
        entry(region.b3_holds ? "B3 holds everywhere" : "B3 is empty",
              region.b3_holds ? "r > 0: contact 3 can break" : "r \u2264 0: contact 3 cannot break",
              [](double, double) {});
      }
    }
    if (chart_.slide_count > 0 && heading("Outside the chart (" +
                                          std::to_string(chart_.slide_count) + ")")) {
      for (const figure::SlideEntry& slide : chart_.slides) {
        entry(slide.name, slide.position, [&](double cx, double cy) {
          cairo_new_path(cairo_);
          trace_marker(Shape::cross, cx, cy, 4.0);
          paint_marker_path(Outcome::slide, 4.0, figure::MarkerDensity::few);
        });
      }
      if (chart_.slide_count > chart_.slides.size()) {
        entry("\u2026 and " + std::to_string(chart_.slide_count - chart_.slides.size()) +
                  " more",
              "", [](double, double) {});
      }
    }
    if (truncated && room_for(14)) {
      use_font(kLegendDescriptionFont);
      line += 12;
      show_text("(more than fits here)", left, line, 0.0, kQuietText);
    }
    // The whole panel counts as a label: its symbols are drawn outside the frame.
    layout_.labels.push_back({start.x0, start.y0, start.x1, line + 4});
  }

  cairo_t* cairo_;
  const figure::Chart& chart_;
  PageOptions page_;
  PageLayout layout_{};
  double side_{};
  bool has_panel_{};
  Box panel_{};
};

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// "YYYY-MM-DDThh:mm:ssZ", the ISO 8601 form Cairo's PDF metadata takes.
std::string iso_date(std::int64_t seconds) {
  const std::time_t time = static_cast<std::time_t>(seconds);
  std::tm parts{};
  gmtime_r(&time, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &parts);
  return text;
}

void png_append(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data),
                                                         length);
}
void png_no_flush(png_structp) {}

// libpng reports errors by longjmp back here; this frame holds nothing that needs
// destroying.
bool write_png_rows(png_structp png, png_infop info, std::string& out, png_uint_32 width,
                    png_uint_32 height, png_bytepp row_pointers, bool bgrx_rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &out, png_append, png_no_flush);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // A chart is mostly flat colour: without row filters and at a low zlib level the file is
  // as small as Cairo's own PNG writer makes it, in a third of the time.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  if (bgrx_rows) {
    png_set_bgr(png);
    png_set_filler(png, 0, PNG_FILLER_AFTER);
  }
  png_write_image(png, row_pointers);
  png_write_end(png, info);
  return true;
}

// The image surface (CAIRO_FORMAT_RGB24) as a PNG file; empty on failure.
std::string encode_png(cairo_surface_t* surface) {
  const int width = cairo_image_surface_get_width(surface);
  const int height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  // Each pixel is a native-endian 0x00RRGGBB word. On a little-endian machine its bytes
  // are B, G, R, unused, which libpng turns into RGB itself (png_set_bgr, png_set_filler),
  // so the rows go out straight from the surface; elsewhere they are copied to RGB first.
  std::vector<unsigned char> rgb;
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  constexpr bool kLittleEndian = std::endian::native == std::endian::little;
  if constexpr (kLittleEndian) {
    for (int row = 0; row < height; ++row) rows[static_cast<std::size_t>(row)] = data + row * stride;
  } else {
    const auto row_bytes = static_cast<std::size_t>(width) * 3;
    rgb.resize(row_bytes * static_cast<std::size_t>(height));
    for (int row = 0; row < height; ++row) {
      const auto* pixels = reinterpret_cast<const std::uint32_t*>(data + row * stride);
      unsigned char* target = rgb.data() + row_bytes * static_cast<std::size_t>(row);
      rows[static_cast<std::size_t>(row)] = target;
      for (int column = 0; column < width; ++column) {
        *target++ = static_cast<unsigned char>(pixels[column] >> 16);
        *target++ = static_cast<unsigned char>(pixels[column] >> 8);
        *target++ = static_cast<unsigned char>(pixels[column]);
      }
    }
  }
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return out;
  png_infop info = png_create_info_struct(png);
  const bool written = info != nullptr &&
                       write_png_rows(png, info, out, static_cast<png_uint_32>(width),
                                      static_cast<png_uint_32>(height), rows.data(),
                                      kLittleEndian);
  png_destroy_write_struct(&png, &info);
  if (!written) out.clear();
  return out;
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
struct ContextDeleter {
  void operator()(cairo_t* cairo) const { cairo_destroy(cairo); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

PageLayout draw_on(cairo_surface_t* surface, const figure::Chart& chart, const PageOptions& page,
                   double scale, std::string& error) {
  const Context cairo(cairo_create(surface));
  cairo_scale(cairo.get(), scale, scale);
  const PageLayout layout = ChartPainter(cairo.get(), chart, page).draw();
  if (cairo_status(cairo.get()) != CAIRO_STATUS_SUCCESS) {
    error = cairo_status_to_string(cairo_status(cairo.get()));
  }
  return layout;
}

int device_pixels(double size, double scale) {
  return static_cast<int>(std::lround(size * scale));
}

}  // namespace

RenderResult render_chart(const figure::Chart& chart, const PageOptions& page, ImageFormat format) {
  assert(page.width >= kSmallestPage && page.width <= kLargestPage);
  assert(page.height >= kSmallestPage && page.height <= kLargestPage);
  assert(page.scale > 0 && page.scale <= 8);
  RenderResult result;
  // Each file gets a fresh surface: Cairo numbers SVG ids per process, so drawing one
  // file per surface, in a fixed order, keeps the bytes the same from run to run.
  Surface surface;
  double scale = 1.0;
  switch (format) {
    case ImageFormat::png:
      scale = page.scale;
      surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24,
                                               device_pixels(page.width, scale),
                                               device_pixels(page.height, scale)));
      break;
    case ImageFormat::svg:
      surface.reset(cairo_svg_surface_create_for_stream(append_bytes, &result.bytes, page.width,
                                                        page.height));
      break;
    case ImageFormat::pdf: {
      surface.reset(cairo_pdf_surface_create_for_stream(append_bytes, &result.bytes, page.width,
                                                        page.height));
      const std::string date = iso_date(page.document_time);
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, date.c_str());
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, date.c_str());
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "iglic");
      if (!chart.title.empty()) {
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE,
                                       chart.title.c_str());
      }
      break;
    }
  }
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    result.error = cairo_status_to_string(cairo_surface_status(surface.get()));
    return result;
  }
  result.layout = draw_on(surface.get(), chart, page, scale, result.error);
  if (!result.error.empty()) return result;
  if (format == ImageFormat::png) {
    cairo_surface_flush(surface.get());
    result.bytes = encode_png(surface.get());
    if (result.bytes.empty()) result.error = "the PNG encoder failed";
  }
  cairo_surface_finish(surface.get());
  if (result.error.empty() && cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    result.error = cairo_status_to_string(cairo_surface_status(surface.get()));
  }
  return result;
}

RenderedImage render_image(const figure::Chart& chart, const PageOptions& page) {
  RenderedImage image;
  image.width = device_pixels(page.width, page.scale);
  image.height = device_pixels(page.height, page.scale);
  const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height));
  std::string error;
  image.layout = draw_on(surface.get(), chart, page, page.scale, error);
  cairo_surface_flush(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  image.rgb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  for (int row = 0; row < image.height; ++row) {
    const auto* pixels = reinterpret_cast<const std::uint32_t*>(data + row * stride);
    for (int column = 0; column < image.width; ++column) {
      image.rgb[static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
                static_cast<std::size_t>(column)] = pixels[column] & 0xffffffU;
    }
  }
  return image;
}

}  // namespace iglic::render
