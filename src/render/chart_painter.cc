#include "chart_painter.h"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "canvas.h"
#include "iglic/core/angles.h"
#include "iglic/core/chart_geometry.h"
#include "style.h"

namespace iglic::render {
namespace {

// The point of `box` nearest to `point`.
PagePoint nearest_point(const Box& box, PagePoint point) {
  return {std::clamp(point.x, box.x0, box.x1), std::clamp(point.y, box.y0, box.y1)};
}

// True if the segments ab and cd cross or touch.
bool segments_cross(PagePoint a, PagePoint b, PagePoint c, PagePoint d) {
  const auto side = [](PagePoint p, PagePoint q, PagePoint r) {
    const double cross = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    return (cross > 0) - (cross < 0);
  };
  const int abc = side(a, b, c);
  const int abd = side(a, b, d);
  const int cda = side(c, d, a);
  const int cdb = side(c, d, b);
  if (abc * abd > 0 || cda * cdb > 0) return false;
  if (abc == 0 && abd == 0) {  // on one line: do they overlap?
    return std::max(std::min(a.x, b.x), std::min(c.x, d.x)) <=
               std::min(std::max(a.x, b.x), std::max(c.x, d.x)) &&
           std::max(std::min(a.y, b.y), std::min(c.y, d.y)) <=
               std::min(std::max(a.y, b.y), std::max(c.y, d.y));
  }
  return true;
}

// True if the segment from `a` to `b` meets `box` (Liang and Barsky's clipping).
bool segment_meets_box(PagePoint a, PagePoint b, const Box& box) {
  double enter = 0;
  double leave = 1;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const std::array<std::array<double, 2>, 4> sides{{{-dx, a.x - box.x0},
                                                    {dx, box.x1 - a.x},
                                                    {-dy, a.y - box.y0},
                                                    {dy, box.y1 - a.y}}};
  for (const auto& [p, q] : sides) {
    if (p == 0) {
      if (q < 0) return false;  // parallel to this side and outside it
      continue;
    }
    const double t = q / p;
    if (p < 0) {
      enter = std::max(enter, t);
    } else {
      leave = std::min(leave, t);
    }
    if (enter > leave) return false;
  }
  return true;
}

/// A legend's entry and section, as data, so that the page's layout can measure the
/// legend before drawing it.
struct LegendItem {
  std::string name{};
  std::string description{};
  LegendPanel::Symbol symbol{};
  /// What a column too narrow for the description says instead (often nothing).
  std::string short_description{};
  const std::string& description_for(bool described) const {
    return described ? description : short_description;
  }
};
struct LegendSection {
  std::string heading{};
  std::vector<LegendItem> items{};
};

/// Curves without a label named one by one in the legend; more share one entry.
constexpr std::size_t kMostCurveNotes = 2;

/// "(eq. 15)", not "(15)", beside headings that count their entries.
constexpr const char* kCurvesHeading = "Curves C (eq. 15)";

class ChartPainter {
 public:
  ChartPainter(Canvas& canvas, const figure::Chart& chart, const PageOptions& page,
               ChartReport* report)
      : canvas_(canvas), cairo_(canvas.cairo()), chart_(chart), page_(page), report_(report) {
    lay_out_page();
    // The legend names the curves that find no label, so the page is laid out again with
    // them in it; the labels are placed once more on the final frame when drawn.
    place_labels();
    if (!unlabelled_curves_.empty()) lay_out_page();
  }

  PageLayout draw() {
    fill_background();
    draw_plot_area();
    draw_axes();
    draw_title();
    // The plot area may have left curves unlabelled, for the legend to name.
    if (!unlabelled_curves_.empty()) legend_ = legend_sections();
    if (has_panel_) draw_panel();
    if (report_) {
      report_->title_lines = title_lines_;
      report_->title_size = title_size_;
      report_->legend_below = legend_below_;
      for (const figure::ChartCurve* curve : unlabelled_curves_) {
        report_->unlabelled_ratios.push_back(curve->ratio);
      }
    }
    return layout_;
  }

 private:
  // ---- page layout ------------------------------------------------------------------
  // The legend sits beside the plot, or below it where that leaves the plot larger (a
  // portrait page); on a narrow column its entries lose their descriptions.
  void lay_out_page() {
    const double width = page_.width;
    const double height = page_.height;
    legend_ = legend_sections();
    has_panel_ = !legend_.empty();
    lay_out_title();
    const double top =
        title_lines_.empty() ? 18 : 27 + kTitleLineHeight * static_cast<double>(title_lines_.size());
    canvas_.use_font(kTickFont);
    const cairo_font_extents_t tick = canvas_.font_extents();
    canvas_.use_font(kAxisFont);
    const cairo_font_extents_t axis = canvas_.font_extents();
    canvas_.use_font(kTickFont);
    double widest_psi1_tick = 0;
    for (const figure::ChartTick& t : chart_.psi1_ticks) {
      widest_psi1_tick = std::max(widest_psi1_tick, canvas_.text_width(t.label));
    }
    // Tick labels, the axis title beside them, and a margin to the page's edge.
    const double left = kTickLabelGap + widest_psi1_tick + kPsi1TitleGap + axis.ascent + 12;
    const double bottom = kTickLabelGap + tick.height + kAxisTitleGap + axis.height + 8;
    const double right_of_plot = 30;

    // Beside: the panel takes a share of the width.
    const double beside_panel =
        has_panel_ ? std::clamp(kLegendShare * width, kNarrowestLegend, kWidestLegend) : 0.0;
    const double beside_side =
        std::min(width - left - (has_panel_ ? beside_panel + 12 : right_of_plot),
                 height - top - bottom);
    // Below: the sections side by side in columns, as many rows as they need.
    const std::size_t sections = legend_.size();
    const std::size_t per_row = std::clamp<std::size_t>(
        static_cast<std::size_t>((width - 16) / kNarrowestDescribedLegend), 1, sections);
    const double below_height = has_panel_ ? below_legend_height(per_row) + 8 : 0.0;
    const double below_side = std::min(width - left - right_of_plot,
                                       height - top - bottom - below_height);
    legend_below_ = has_panel_ && below_side > kBelowLegendGain * beside_side;

    const double room_x =
        width - left - (legend_below_ || !has_panel_ ? right_of_plot : beside_panel + 12);
    const double room_y = height - top - bottom - (legend_below_ ? below_height : 0.0);
    const double side = std::max(kSmallestPlot, std::min(room_x, room_y));
    const double x0 = left + 0.5 * std::max(0.0, room_x - side);
    const double y0 = top + 0.5 * std::max(0.0, room_y - side);
    layout_.frame = {x0, y0, x0 + side, y0 + side};
    layout_.window = {kChartPsi2Min, kChartPsi1Min, kChartPsi2Max, kChartPsi1Max};
    if (legend_below_) {
      const double panel_top = layout_.frame.y1 + bottom + 4;
      panel_ = {8, panel_top, width - 8, height - 6};
      legend_columns_ = per_row;
    } else {
      panel_ = {layout_.frame.x1 + 22, y0, std::max(layout_.frame.x1 + 22, width - 8),
                layout_.frame.y1};
      legend_columns_ = 1;
    }
  }

  // The title in at most two lines, each broken between words; a title too long for that
  // gets smaller, down to kSmallestTitleFont, and then ends in an ellipsis after a word.
  void lay_out_title() {
    title_lines_.clear();
    if (chart_.title.empty()) return;
    const double room = page_.width - 16;
    title_size_ = kTitleFont;
    for (;; title_size_ -= 1) {
      canvas_.use_font(title_size_, true);
      title_lines_ = canvas_.wrapped(chart_.title, room);
      if (title_lines_.size() <= 2 || title_size_ <= kSmallestTitleFont) break;
    }
    if (title_lines_.size() > 2) {
      title_lines_.resize(2);
      title_lines_[1] = ended_at_word(title_lines_[1] + " \u2026", room);
    }
  }
  // `line` and an ellipsis, saying that the text goes on, with words taken off its end
  // until it fits in `room`.
  std::string ended_at_word(std::string line, double room) {
    while (true) {
      const std::string ended = line + " \u2026";
      if (canvas_.text_width(ended) <= room) return ended;
      const std::size_t space = line.rfind(' ');
      if (space == std::string::npos) return canvas_.fitted(line, room);
      line.resize(space);
    }
  }

  // The height of the legend below the plot, `per_row` sections to a row.
  double below_legend_height(std::size_t per_row) const {
    const bool described = (page_.width - 16) / static_cast<double>(per_row) >=
                           kNarrowestDescribedLegend;
    double total = 0;
    for (std::size_t first = 0; first < legend_.size(); first += per_row) {
      double row = 0;
      for (std::size_t i = first; i < std::min(legend_.size(), first + per_row); ++i) {
        row = std::max(row, section_height(legend_[i], described));
      }
      total += row + 2 * LegendPanel::kPadding;
    }
    return total;
  }
  static double section_height(const LegendSection& section, bool described) {
    double height = LegendPanel::kHeadingHeight;
    for (const LegendItem& item : section.items) {
      height += item.description_for(described).empty() ? LegendPanel::kEntryHeight
                                                         : LegendPanel::kDescribedEntryHeight;
    }
    return height;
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
    return curve.outcome ? outcome_line_colour(*curve.outcome) : kMixedOutcomes;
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

    const LabelPlacement placement = place_labels();
    canvas_.paint_backdrops(placement.labels());
    draw_curve_leaders();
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

  // Names first, since they matter most; then the curves' labels where they fit. Notes
  // which curves got none, for the legend.
  LabelPlacement place_labels() {
    curve_leaders_.clear();
    unlabelled_curves_.clear();
    LabelPlacement placement(grown(layout_.frame, -2.0), marker_boxes());
    place_marker_labels(placement);
    place_curve_labels(placement);
    return placement;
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

  // True if the polyline `points` (chart coordinates) passes through `box` (page).
  bool crosses(const Box& box, const std::vector<ChartPoint>& points) const {
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      if (segment_meets_box({x(points[i].psi2), y(points[i].psi1)},
                            {x(points[i + 1].psi2), y(points[i + 1].psi1)}, box)) {
        return true;
      }
    }
    return points.size() == 1 && segment_meets_box({x(points[0].psi2), y(points[0].psi1)},
                                                   {x(points[0].psi2), y(points[0].psi1)}, box);
  }
  // True if `box` hides part of a curve other than `own`: one of another ratio, since a
  // grasp's curve of a ratio in the family is drawn on top of the family's.
  bool hides_other_curve(const Box& box, const figure::ChartCurve& own) const {
    for (const figure::ChartCurve& curve : chart_.family) {
      if (curve.ratio != own.ratio && crosses(box, curve.points)) return true;
    }
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      if (curve.curve.ratio != own.ratio && crosses(box, curve.curve.points)) return true;
    }
    return false;
  }
  // The curve's label: the first of its texts, longest first, that fits on the curve at
  // one of its anchors; else the shortest beside the curve, joined to it by a leader line.
  // False if neither fits (the legend then names the curve).
  bool place_curve_label(const figure::ChartCurve& curve, const Rgb& colour,
                         LabelPlacement& placement) {
    if (curve.labels.empty()) return true;  // a curve drawn without a name
    if (curve.along_edge != figure::ChartEdge::none) return false;  // the legend notes it
    canvas_.use_font(kLabelFont);
    std::vector<Label> places;
    for (const std::string& text : curve.labels) {
      for (const ChartPoint& anchor : curve.label_anchors) {
        places.push_back(canvas_.label_centred_on(text, x(anchor.psi2), y(anchor.psi1), colour));
      }
    }
    if (placement.place_first_free(places, [&](const Label& label) {
          return !hides_other_curve(grown(label.box, 1.0), curve);
        })) {
      return true;
    }
    for (const ChartPoint& anchor : curve.label_anchors) {
      const PagePoint from{x(anchor.psi2), y(anchor.psi1)};
      const std::vector<Label> around = canvas_.labels_around(
          curve.labels.back(), from.x, from.y, kHalfPi, kCurveLeaderGap, colour);
      const bool placed = placement.place_first_free(around, [&](const Label& label) {
        const PagePoint to = nearest_point(label.box, from);
        return !hides_other_curve(grown(label.box, 1.0), curve) &&
               !crosses(label.box, curve.points) && !leader_crosses_other_curve(from, to, curve) &&
               !leader_hides_marker(from, to);
      });
      if (placed) {
        const Box& box = placement.labels().back().box;
        curve_leaders_.push_back({from, nearest_point(box, from), colour});
        return true;
      }
    }
    return false;
  }
  // A leader that crosses another curve would seem to name that one.
  bool leader_crosses_other_curve(PagePoint from, PagePoint to,
                                  const figure::ChartCurve& own) const {
    const auto crossed = [&](const figure::ChartCurve& curve) {
      if (curve.ratio == own.ratio) return false;
      const std::vector<ChartPoint>& points = curve.points;
      for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        if (segments_cross(from, to, {x(points[i].psi2), y(points[i].psi1)},
                           {x(points[i + 1].psi2), y(points[i + 1].psi1)})) {
          return true;
        }
      }
      return false;
    };
    for (const figure::ChartCurve& curve : chart_.family) {
      if (crossed(curve)) return true;
    }
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      if (crossed(curve.curve)) return true;
    }
    return false;
  }
  bool leader_hides_marker(PagePoint from, PagePoint to) const {
    const std::vector<Box> markers = marker_boxes();
    return std::any_of(markers.begin(), markers.end(),
                       [&](const Box& box) { return segment_meets_box(from, to, box); });
  }
  // Labels the grasps' own curves, then the family's; what finds no place is noted in the
  // legend, by the curves it lies between, since C falls as r grows everywhere on the chart.
  void place_curve_labels(LabelPlacement& placement) {
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      // A grasp curve on top of a family curve is labelled once, by the family.
      const bool in_family = std::any_of(
          chart_.family.begin(), chart_.family.end(),
          [&](const figure::ChartCurve& family) { return family.ratio == curve.curve.ratio; });
      if (!in_family && !place_curve_label(curve.curve, grasp_curve_colour(curve), placement)) {
        unlabelled_curves_.push_back(&curve.curve);
      }
    }
    for (const figure::ChartCurve& curve : chart_.family) {
      const Rgb colour = data_on_chart() ? kCurveLabelBehindData : family_colour(curve.ratio);
      if (!place_curve_label(curve, colour, placement)) unlabelled_curves_.push_back(&curve);
    }
  }
  void draw_curve_leaders() {
    cairo_set_line_width(cairo_, kLeaderLineWidth);
    for (const Leader& leader : curve_leaders_) {
      canvas_.set_colour(leader.colour);
      cairo_move_to(cairo_, leader.from.x, leader.from.y);
      cairo_line_to(cairo_, leader.to.x, leader.to.y);
      cairo_stroke(cairo_);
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
    const std::size_t psi2_step = tick_label_step(chart_.psi2_ticks, true);
    for (std::size_t i = 0; i < chart_.psi2_ticks.size(); i += psi2_step) {
      const figure::ChartTick& tick = chart_.psi2_ticks[i];
      show_label_text(tick.label, x(tick.position), f.y1 + kTickLabelGap + font.ascent, 0.5);
    }
    const std::size_t psi1_step = tick_label_step(chart_.psi1_ticks, false);
    for (std::size_t i = 0; i < chart_.psi1_ticks.size(); i += psi1_step) {
      const figure::ChartTick& tick = chart_.psi1_ticks[i];
      widest = std::max(widest, canvas_.text_width(tick.label));
      show_label_text(tick.label, f.x0 - kTickLabelGap,
                      canvas_.centred_baseline(y(tick.position)), 1.0);
    }

    canvas_.use_font(kAxisFont);
    const cairo_font_extents_t axis = canvas_.font_extents();
    const std::string across = canvas_.fitted(chart_.psi2_title, page_.width - 10);
    show_label_text(across, 0.5 * (f.x0 + f.x1),
                    f.y1 + kTickLabelGap + font.height + kAxisTitleGap + axis.ascent, 0.5);
    // psi1's title reads upwards beside its tick labels.
    const std::string up = canvas_.fitted(chart_.psi1_title, f.y1 - f.y0);
    const double length = canvas_.text_width(up);
    const double baseline_x = f.x0 - kTickLabelGap - widest - kPsi1TitleGap;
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

  // Every tick is marked; its labels, in the current font, are thinned to every second
  // (fourth, ...) from the first where neighbours would come closer than kTickLabelSpacing.
  std::size_t tick_label_step(const std::vector<figure::ChartTick>& ticks, bool across) {
    const double font_height = canvas_.font_extents().height;
    for (std::size_t step = 1; step < ticks.size(); step *= 2) {
      bool clear = true;
      for (std::size_t i = 0; i + step < ticks.size() && clear; i += step) {
        const figure::ChartTick& a = ticks[i];
        const figure::ChartTick& b = ticks[i + step];
        const double apart = across ? std::abs(x(b.position) - x(a.position))
                                    : std::abs(y(b.position) - y(a.position));
        const double needed = across ? 0.5 * (canvas_.text_width(a.label) +
                                              canvas_.text_width(b.label))
                                     : font_height;
        clear = apart >= needed + kTickLabelSpacing;
      }
      if (clear) return step;
    }
    return std::max<std::size_t>(1, ticks.size());
  }

  void draw_title() {
    if (title_lines_.empty()) return;
    canvas_.use_font(title_size_, true);
    // The last line sits just above the frame, wherever the frame is on the page.
    double baseline = layout_.frame.y0 - 14 -
                      kTitleLineHeight * static_cast<double>(title_lines_.size() - 1);
    for (const std::string& line : title_lines_) {
      const double half = 0.5 * canvas_.text_width(line);
      const double centre = std::clamp(0.5 * (layout_.frame.x0 + layout_.frame.x1), 8 + half,
                                       page_.width - 8 - half);
      show_label_text(line, centre, baseline, 0.5);
      baseline += kTitleLineHeight;
    }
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

  // What the legend says, section by section: the outcomes with their counts, what the
  // curves mean, the shaded region, and the grasps outside the chart.
  std::vector<LegendSection> legend_sections() {
    std::vector<LegendSection> sections;
    if (chart_.grasp_count > 0) {
      LegendSection& outcomes = sections.emplace_back(LegendSection{"Outcome", {}});
      for (const Outcome outcome : kLegendOrder) {
        const std::size_t count = chart_.outcome_counts[outcome_index(outcome)];
        if (count == 0) continue;
        outcomes.items.push_back({std::string(outcome_name(outcome)) + "  (" +
                                      std::to_string(count) + ")",
                                  std::string(outcome_description(outcome)),
                                  marker_symbol(outcome, 5.0)});
      }
    }
    LegendSection curves{kCurvesHeading, {}};
    if (!chart_.family.empty()) {
      curves.items.push_back({"C for ratio r", "B4 (contact 4 can break) below",
                              line_symbol(family_colour(chart_.family.front().ratio), false),
                              "B4 below"});
    }
    if (!chart_.grasp_curves.empty()) {
      curves.items.push_back({"C for a grasp's ratio", "its outcome's colour; grey: mixed",
                              line_symbol(kMixedOutcomes, true)});
    }
    if (chart_.grasp_curves_omitted) {
      curves.items.push_back(
          {"grasps' own C omitted",
           "more than " + std::to_string(figure::kMaxGraspCurves) + " distinct ratios", {}});
    }
    add_curve_notes(curves);
    if (!curves.items.empty()) sections.push_back(std::move(curves));
    if (chart_.shaded) {
      const figure::ShadedRegion& region = *chart_.shaded;
      LegendSection regions{"Regions for " + figure::curve_label(region.ratio), {}};
      regions.items.push_back({"B4: contact 4 can break", "below C (eq. 15)",
                               [this](double cx, double cy) { draw_shade_swatch(cx, cy); }});
      regions.items.push_back({region.b3_holds ? "B3 holds everywhere" : "B3 is empty",
                               region.b3_holds ? "r > 0: contact 3 can break"
                                               : "r \u2264 0: contact 3 cannot break",
                               {}});
      sections.push_back(std::move(regions));
    }
    if (chart_.slide_count > 0) {
      LegendSection outside{"Outside the chart (" + std::to_string(chart_.slide_count) + ")", {}};
      for (const figure::SlideEntry& slide : chart_.slides) {
        outside.items.push_back({slide.name, slide.position, marker_symbol(Outcome::slide, 4.0)});
      }
      if (chart_.slide_count > chart_.slides.size()) {
        outside.items.push_back(
            {"\u2026 and " + std::to_string(chart_.slide_count - chart_.slides.size()) + " more",
             "", {}});
      }
      sections.push_back(std::move(outside));
    }
    return sections;
  }
  // The curves with no label on the chart: each by where it lies, or, more than
  // kMostCurveNotes of them, those off the edges in one entry in the order they lie.
  void add_curve_notes(LegendSection& curves) const {
    std::vector<const figure::ChartCurve*> inside;
    for (const figure::ChartCurve* curve : unlabelled_curves_) {
      if (curve->along_edge == figure::ChartEdge::none) {
        inside.push_back(curve);
      } else {
        curves.items.push_back(curve_note(*curve));
      }
    }
    if (inside.size() <= kMostCurveNotes) {
      for (const figure::ChartCurve* curve : inside) curves.items.push_back(curve_note(*curve));
      return;
    }
    std::sort(inside.begin(), inside.end(),
              [](const auto* a, const auto* b) { return a->ratio < b->ratio; });
    std::string ratios = "r = ";
    for (const figure::ChartCurve* curve : inside) {
      if (curve != inside.front()) ratios += ", ";
      ratios += curve->labels.back().substr(std::string("r = ").size());
    }
    curves.items.push_back({"unlabelled: " + ratios, "each lower than the one before", {},
                            "top to bottom"});
  }
  // A legend entry for a curve that has no label on the chart: along which edge it lies,
  // or which curves it lies between (C falls as r grows, at every psi2 of the chart).
  LegendItem curve_note(const figure::ChartCurve& curve) const {
    const std::string label = curve.labels.back();
    if (curve.along_edge == figure::ChartEdge::bottom) {
      return {label + ", at the bottom edge", "B4 below it: almost nothing", {}, "at the bottom"};
    }
    if (curve.along_edge == figure::ChartEdge::top) {
      return {label + ", at the top edge", "B4 below it: almost all the chart", {}, "at the top"};
    }
    const figure::ChartCurve* above = nullptr;  // the nearest smaller ratio drawn
    const figure::ChartCurve* below = nullptr;  // the nearest larger one
    const auto consider = [&](const figure::ChartCurve& other) {
      if (other.ratio < curve.ratio && (!above || other.ratio > above->ratio)) above = &other;
      if (other.ratio > curve.ratio && (!below || other.ratio < below->ratio)) below = &other;
    };
    for (const figure::ChartCurve& other : chart_.family) consider(other);
    for (const figure::GraspCurve& other : chart_.grasp_curves) consider(other.curve);
    std::string where = above && below ? "between " + above->labels.back() + " and " +
                                             below->labels.back()
                        : above ? "the lowest, below " + above->labels.back()
                        : below ? "the highest, above " + below->labels.back()
                                : "the only curve";
    return {label + ", unlabelled", where, {}, where};
  }
  void draw_shade_swatch(double cx, double cy) {
    canvas_.set_colour(outcome_colour(Outcome::break4), kShadeAlpha);
    cairo_rectangle(cairo_, cx - 9, cy - 6, 18, 12);
    cairo_fill(cairo_);
    canvas_.set_colour(kBlack);
    cairo_set_line_width(cairo_, kSwatchOutlineWidth);
    cairo_rectangle(cairo_, cx - 9, cy - 6, 18, 12);
    cairo_stroke(cairo_);
  }

  // Beside the plot, one panel down a column; below it, one panel per section, side by
  // side, in rows.
  void draw_panel() {
    if (!legend_below_) {
      LegendPanel legend(canvas_, panel_, page_.height - 6, layout_.labels);
      fill_panel(legend, legend_, panel_.x1 - panel_.x0 >= kNarrowestDescribedLegend);
      legend.finish();
      report_legend(legend);
      return;
    }
    const double column_width = (panel_.x1 - panel_.x0) / static_cast<double>(legend_columns_);
    const bool described = column_width >= kNarrowestDescribedLegend;
    double row_top = panel_.y0;
    for (std::size_t first = 0; first < legend_.size(); first += legend_columns_) {
      const std::size_t last = std::min(legend_.size(), first + legend_columns_);
      double row_height = 0;
      for (std::size_t i = first; i < last; ++i) {
        row_height = std::max(row_height, section_height(legend_[i], described));
      }
      for (std::size_t i = first; i < last; ++i) {
        const double left = panel_.x0 + static_cast<double>(i - first) * column_width;
        const Box column{left, row_top, left + column_width - kLegendColumnSpacing,
                         panel_.y1};
        LegendPanel legend(canvas_, column, panel_.y1, layout_.labels);
        fill_panel(legend, std::span<const LegendSection>(&legend_[i], 1), described);
        legend.finish();
        report_legend(legend);
      }
      row_top += row_height + 2 * LegendPanel::kPadding;
    }
  }
  void report_legend(const LegendPanel& legend) {
    if (!report_) return;
    report_->shown.insert(report_->shown.end(), legend.shown().begin(), legend.shown().end());
    report_->left_out.insert(report_->left_out.end(), legend.left_out().begin(),
                             legend.left_out().end());
  }
  void fill_panel(LegendPanel& legend, std::span<const LegendSection> sections,
                  bool described) {
    for (const LegendSection& section : sections) {
      if (!legend.heading(section.heading)) continue;
      if (report_) report_->headings.push_back(section.heading);
      for (const LegendItem& item : section.items) {
        legend.entry(item.name, item.description_for(described), item.symbol);
      }
    }
  }

  Canvas& canvas_;
  cairo_t* cairo_;
  const figure::Chart& chart_;
  PageOptions page_;
  ChartReport* report_;
  PageLayout layout_{};
  struct Leader {
    PagePoint from{};
    PagePoint to{};
    Rgb colour{};
  };
  std::vector<Leader> curve_leaders_;
  std::vector<const figure::ChartCurve*> unlabelled_curves_;
  std::vector<LegendSection> legend_;
  bool has_panel_{};
  bool legend_below_{};
  std::size_t legend_columns_{1};
  Box panel_{};
  std::vector<std::string> title_lines_;
  double title_size_{kTitleFont};
};

}  // namespace

double chart_drawing_scale(const PageOptions& page) {
  const double scale =
      std::min(page.width / kNominalChartWidth, page.height / kNominalChartHeight);
  // Shrinking text with the page would soon make it unreadable, so below the nominal size
  // it shrinks more slowly (sqrt) and no further than kSmallestChartTextScale.
  return scale >= 1 ? scale : std::max(kSmallestChartTextScale, std::sqrt(scale));
}

PageLayout paint_chart(Canvas& canvas, const figure::Chart& chart, const PageOptions& page,
                       ChartReport* report) {
  return paint_scaled(canvas, page, chart_drawing_scale(page), [&](const PageOptions& drawn) {
    return ChartPainter(canvas, chart, drawn, report).draw();
  });
}

}  // namespace iglic::render
