#include "chart_inset_painter.h"

#include <cairo.h>

#include <algorithm>
#include <string>
#include <vector>

#include "iglic/core/angles.h"
#include "iglic/core/chart_geometry.h"
#include "style.h"

namespace iglic::render {
namespace {

// Room around the square: psi1's tick labels and title at the left, psi2's below, half a
// tick label beyond the right edge, the heading above.
constexpr double kLeftRoom = 44;
constexpr double kBottomRoom = 32;
constexpr double kRightRoom = 12;
constexpr double kHeadingRoom = 22;
constexpr double kTickLength = 4;
// A curve's label sits this far off its curve.
constexpr double kInsetCurveLabelGap = 2;

class ChartInset {
 public:
  ChartInset(Canvas& canvas, const figure::Chart& chart, const Box& area)
      : canvas_(canvas), cairo_(canvas.cairo()), chart_(chart), area_(area) {
    const double side = std::max(
        20.0, std::min(area.x1 - area.x0 - kLeftRoom - kRightRoom,
                       area.y1 - area.y0 - kHeadingRoom - kBottomRoom));
    const double x0 = area.x0 + kLeftRoom;
    const double y0 = area.y0 + kHeadingRoom;
    square_.frame = {x0, y0, x0 + side, y0 + side};
    square_.window = {kChartPsi2Min, kChartPsi1Min, kChartPsi2Max, kChartPsi1Max};
  }

  Box draw() {
    canvas_.use_font(kLegendFont, true);
    drawn_ = canvas_.show_text(canvas_.fitted("On the chart", area_.x1 - area_.x0),
                               area_.x0, area_.y0 + 13, 0.0, kText);
    draw_plot();
    draw_axes();
    return drawn_;
  }

 private:
  PagePoint on_page(const ChartPoint& point) const {
    return {square_.x_of(point.psi2), square_.y_of(point.psi1)};
  }
  std::vector<PagePoint> on_page(const std::vector<ChartPoint>& points) const {
    std::vector<PagePoint> page;
    page.reserve(points.size());
    for (const ChartPoint& point : points) page.push_back(on_page(point));
    return page;
  }
  static Rgb curve_colour(const figure::GraspCurve& curve) {
    return curve.outcome ? outcome_line_colour(*curve.outcome) : kMixedOutcomes;
  }
  void include(const Box& box) {
    drawn_ = {std::min(drawn_.x0, box.x0), std::min(drawn_.y0, box.y0),
              std::max(drawn_.x1, box.x1), std::max(drawn_.y1, box.y1)};
  }

  void draw_plot() {
    const Box& frame = square_.frame;
    cairo_save(cairo_);
    canvas_.clip_to(frame);
    canvas_.set_colour(kWhite);
    canvas_.add_rectangle(frame);
    cairo_fill(cairo_);
    cairo_set_line_join(cairo_, CAIRO_LINE_JOIN_ROUND);
    for (const figure::ChartCurve& curve : chart_.family) {
      canvas_.trace_polyline(on_page(curve.points));
      canvas_.set_colour(curve.ratio == 0.0 ? kDistinguishedCurveBehindData : kCurveBehindData);
      cairo_set_line_width(cairo_, kCurveLineWidthBehindData);
      cairo_stroke(cairo_);
    }
    canvas_.set_dashes(kLegendDashes);
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      canvas_.trace_polyline(on_page(curve.curve.points));
      canvas_.set_colour(curve_colour(curve));
      cairo_set_line_width(cairo_, kDataCurveLineWidth);
      cairo_stroke(cairo_);
    }
    canvas_.set_dashes({});

    std::vector<Box> markers;
    for (const figure::ChartMarker& marker : chart_.markers) {
      const PagePoint at = on_page(marker.at);
      const double s = 1.3 * kPanelMarkerSize;
      markers.push_back({at.x - s, at.y - s, at.x + s, at.y + s});
    }
    LabelPlacement placement(grown(frame, -2.0), markers);
    canvas_.use_font(kPanelTickFont);
    for (const figure::ChartMarker& marker : chart_.markers) {
      if (marker.name.empty()) continue;
      const PagePoint at = on_page(marker.at);
      // Right, left, above or below it: farther off, a name would seem another marker's.
      const std::vector<Label> places =
          canvas_.labels_beside(marker.name, at.x, at.y, kPanelMarkerSize + 3, kText);
      placement.place_first_free(std::span<const Label>(places.data(), 4));
    }
    // Curves' labels beside their curves, crossing none, so that no curve shows a gap.
    SegmentIndex curves(frame, 16);
    for (const figure::ChartCurve& curve : chart_.family) {
      curves.add_polyline(on_page(curve.points), 0);
    }
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      curves.add_polyline(on_page(curve.curve.points), 0);
    }
    for (const figure::GraspCurve& curve : chart_.grasp_curves) {
      const std::vector<PagePoint> points = on_page(curve.curve.points);
      std::vector<Label> places;
      for (const std::string& text : curve.curve.labels) {
        for (const ChartPoint& anchor : curve.curve.label_anchors) {
          const std::vector<Label> beside = canvas_.labels_beside_curve(
              text, points, on_page(anchor), kInsetCurveLabelGap, curve_colour(curve));
          places.insert(places.end(), beside.begin(), beside.end());
        }
      }
      placement.place_first_free(
          places, [&](const Label& label) { return !curves.crosses_any(label.box); });
    }
    for (const figure::ChartMarker& marker : chart_.markers) {
      const PagePoint at = on_page(marker.at);
      canvas_.draw_marker(outcome_shape(marker.outcome), at.x, at.y, kPanelMarkerSize,
                          outcome_colour(marker.outcome), kMarkerOutlineWidth);
    }
    canvas_.show_labels(placement.labels());
    cairo_restore(cairo_);

    canvas_.set_colour(kBlack);
    cairo_set_line_width(cairo_, kFrameLineWidth);
    canvas_.add_rectangle(frame);
    cairo_stroke(cairo_);
  }

  void draw_axes() {
    const Box& f = square_.frame;
    canvas_.set_colour(kBlack);
    cairo_set_line_width(cairo_, kFrameLineWidth);
    for (const figure::ChartTick& tick : chart_.psi2_ticks) {
      cairo_move_to(cairo_, square_.x_of(tick.position), f.y1);
      cairo_line_to(cairo_, square_.x_of(tick.position), f.y1 - kTickLength);
    }
    for (const figure::ChartTick& tick : chart_.psi1_ticks) {
      cairo_move_to(cairo_, f.x0, square_.y_of(tick.position));
      cairo_line_to(cairo_, f.x0 + kTickLength, square_.y_of(tick.position));
    }
    cairo_stroke(cairo_);

    // Small as it is, the square has room for the labels of its ends and middle only.
    canvas_.use_font(kPanelTickFont);
    const cairo_font_extents_t font = canvas_.font_extents();
    const auto labelled = [](std::size_t i, std::size_t count) {
      return i == 0 || 2 * i + 1 == count || i + 1 == count;
    };
    for (std::size_t i = 0; i < chart_.psi2_ticks.size(); ++i) {
      if (!labelled(i, chart_.psi2_ticks.size())) continue;
      const figure::ChartTick& tick = chart_.psi2_ticks[i];
      include(canvas_.show_text(tick.label, square_.x_of(tick.position), f.y1 + 3 + font.ascent,
                                0.5, kText));
    }
    for (std::size_t i = 0; i < chart_.psi1_ticks.size(); ++i) {
      if (!labelled(i, chart_.psi1_ticks.size())) continue;
      const figure::ChartTick& tick = chart_.psi1_ticks[i];
      include(canvas_.show_text(tick.label, f.x0 - 4,
                                canvas_.centred_baseline(square_.y_of(tick.position)), 1.0,
                                kText));
    }
    canvas_.use_font(kLegendFont);
    include(canvas_.show_text("\u03c8\u2082", 0.5 * (f.x0 + f.x1),
                              f.y1 + 3 + font.height + 2 + font.ascent, 0.5, kText));
    include(canvas_.show_text("\u03c8\u2081", area_.x0,
                              canvas_.centred_baseline(0.5 * (f.y0 + f.y1)), 0.0, kText));
    include(f);
  }

  Canvas& canvas_;
  cairo_t* cairo_;
  const figure::Chart& chart_;
  Box area_;
  PageLayout square_{};
  Box drawn_{};
};

}  // namespace

Box paint_chart_inset(Canvas& canvas, const figure::Chart& chart, const Box& area) {
  return ChartInset(canvas, chart, area).draw();
}

}  // namespace iglic::render
