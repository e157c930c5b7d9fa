#include "chart_painter.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "canvas.h"
#include "crowd_raster.h"
#include "iglic/core/angles.h"
#include "iglic/core/chart_geometry.h"
#include "style.h"

namespace iglic::render {
namespace {

// Markers closer than this share of their size to one another would hide each other: they
// are spread out on a ring, as many as kMostOnARing; a larger group shows one marker of each
// outcome and its count.
constexpr double kCoincidentShare = 1.0;
constexpr std::size_t kMostOnARing = 8;
// The ring of a group of markers and the dot at the point they share.
constexpr double kCoincidentRingWidth = 0.7;
constexpr double kCoincidentDotRadius = 1.3;
// A name placed away from its marker is joined to it by a leader line at most this long,
// so that it still reads as that marker's.
constexpr double kLongestLeader = 48;
constexpr double kLeaderLineWidth = 0.8;
// A marker's number, the last resort, may go farther off, on a leader up to this long.
constexpr double kFartherNumber = 70;
constexpr double kLongestFarLeader = 150;
// A name is cut short to no fewer characters than this, and only where what is kept still
// tells it apart from every other name; beyond that it becomes a number.
constexpr std::size_t kShortestName = 8;
// A curve's label sits this far beside the curve, off it, so that no label cuts a gap in
// its own curve.
constexpr double kCurveLabelGap = 2.0;
// A curve's label is this many times nearer its own curve than any other, so that it cannot
// be read as another's.
constexpr double kOwnCurveMargin = 1.6;
// The cells in which curves are indexed for keeping labels off them.
constexpr double kCurveIndexCell = 24;
constexpr double kQuarterPi = 0.25 * kPi;
// The curves traced again over a crowd of dots: well under a dot's width (2.3).
constexpr double kCrowdCurveTraceWidth = 0.7;
// The halo of a label over a crowd of dots.
constexpr double kCrowdLabelHaloWidth = 4.0;
constexpr double kCrowdLabelHaloAlpha = 0.9;

/// A legend's entry and section, as data, so that the page's layout can measure the
/// legend before drawing it.
struct LegendItem {
  /// An entry with a symbol; a quiet note across the column (its text the name); an entry
  /// keyed by a number on the chart (the name), its text the description.
  enum class Kind { entry, note, keyed };
  std::string name{};
  std::string description{};
  LegendPanel::Symbol symbol{};
  /// What a column too narrow for the description says instead (often nothing).
  std::string short_description{};
  Kind kind{Kind::entry};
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
    // them in it; the labels are placed once more if that moved the frame.
    plan_ = plan_plot();
    if (!unlabelled_curves_.empty() || names_shortened_ > 0 || !numbered_names_.empty() ||
        shared_dots_ > 0) {
      relay_out_page();
    }
    // Numbers on the chart are no use without their names in the legend: where the list
    // does not fit, its names take fewer lines, down to one; only where even that does not
    // fit are the names that found no room left off.
    while (!numbered_names_.empty() && !names_fit_in_legend()) {
      if (keyed_lines_ > 1) {
        --keyed_lines_;
        legend_ = legend_sections();
        continue;
      }
      may_number_ = false;
      plan_ = plan_plot();
      relay_out_page();
      break;
    }
  }

  PageLayout draw() {
    fill_background();
    draw_plot_area();
    draw_axes();
    draw_title();
    // The plot, planned again on the final frame, may note other things for the legend.
    legend_ = legend_sections();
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
    const double below_width = width - 8 - (left - kTickLabelGap - widest_psi1_tick -
                                            kPsi1TitleGap - axis.ascent);
    const std::size_t per_row = std::clamp<std::size_t>(
        static_cast<std::size_t>(below_width / kNarrowestDescribedLegend), 1, sections);
    const double below_height = has_panel_ ? below_legend_height(per_row, below_width) + 8 : 0.0;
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
      // Under the plot and its tick labels, from the margin of the axis title.
      panel_ = {left - kTickLabelGap - widest_psi1_tick - kPsi1TitleGap - axis.ascent, panel_top,
                width - 8, height - 6};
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

  // The page laid out again for a legend that changed; the plot's plan kept only if the
  // frame stayed where it was.
  void relay_out_page() {
    const Box frame = layout_.frame;
    lay_out_page();
    const Box& now = layout_.frame;
    if (now.x0 != frame.x0 || now.y0 != frame.y0 || now.x1 != frame.x1 || now.y1 != frame.y1) {
      plan_.reset();
    }
  }

  // True if the legend's outcomes and its list of numbered names fit where the layout put
  // the legend; what follows them gives way, with a note, where room runs out.
  bool names_fit_in_legend() {
    const double width = legend_below_
                             ? (panel_.x1 - panel_.x0) / static_cast<double>(legend_columns_) -
                                   kLegendColumnSpacing
                             : panel_.x1 - panel_.x0;
    double height = 2 * LegendPanel::kPadding;
    for (const LegendSection& section : legend_) {
      if (section.heading != "Outcome" && section.heading.rfind("Names", 0) != 0) continue;
      const double section_tall = section_height(section, width);
      height = legend_below_ ? std::max(height, section_tall + 2 * LegendPanel::kPadding)
                             : height + section_tall;
    }
    return panel_.y0 + height <= page_.height - 6;
  }

  // The height of the legend below the plot, `per_row` sections to a row.
  double below_legend_height(std::size_t per_row, double below_width) {
    const double column = below_width / static_cast<double>(per_row) - kLegendColumnSpacing;
    double total = 0;
    for (std::size_t first = 0; first < legend_.size(); first += per_row) {
      double row = 0;
      for (std::size_t i = first; i < std::min(legend_.size(), first + per_row); ++i) {
        row = std::max(row, section_height(legend_[i], column));
      }
      total += row + 2 * LegendPanel::kPadding;
    }
    return total;
  }
  double section_height(const LegendSection& section, double width) {
    double height = LegendPanel::kHeadingHeight;
    for (const LegendItem& item : section.items) height += item_height(item, width);
    return height;
  }
  // An entry's description in a column `width` wide: the whole one where it fits, else its
  // short form if it has one; else, in a narrow column, none, and in a wider one the whole
  // one cut short.
  const std::string& description_in(const LegendItem& item, double width) {
    static const std::string kNone;
    canvas_.use_font(kLegendDescriptionFont);
    const double room = width - LegendPanel::kTextIndent;
    if (canvas_.text_width(item.description) <= room) return item.description;
    if (!item.short_description.empty()) return item.short_description;
    return width >= kNarrowestDescribedLegend ? item.description : kNone;
  }
  double item_height(const LegendItem& item, double width) {
    switch (item.kind) {
      case LegendItem::Kind::note: return LegendPanel::note_height(canvas_, item.name, width);
      case LegendItem::Kind::keyed:
        return LegendPanel::keyed_entry_height(canvas_, item.description, width, keyed_lines_);
      case LegendItem::Kind::entry: break;
    }
    return description_in(item, width).empty() ? LegendPanel::kEntryHeight
                                               : LegendPanel::kDescribedEntryHeight;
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
  // Grasps are always drawn over the curves. With a few, the curves step back in light
  // grey; with many, they stay dark on a white halo beneath the markers, so as to read
  // among them.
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
    draw_curves();

    PlotPlan plan = plan_ ? std::move(*plan_) : plan_plot();
    const std::vector<MarkerGroup>& groups = plan.groups;
    const std::vector<Box>& boxes = plan.boxes;
    const std::vector<PageSegment>& leaders = plan.leaders;
    const SegmentIndex& curves = plan.curves;
    const LabelPlacement& placement = plan.placement;

    draw_rings(groups);
    if (chart_.density == figure::MarkerDensity::crowd) {
      draw_dots();
      draw_curve_traces();
    } else {
      draw_markers(plan.drawn);
    }
    draw_leaders(leaders);
    // A halo only for the labels that lie across something dark: a curve (but for the
    // family's light grey behind data, which text reads over as it is), a leader, a marker
    // (many markers leave some curves' labels no other place), any dot of a crowd.
    const SegmentIndex dark_curves = data_on_chart() ? curve_index(false) : curves;
    std::vector<Label> labels = placement.labels();
    for (Label& label : labels) {
      // The text itself, without the padding that its own leader ends on.
      const Box text = grown(label.box, -kLabelPadding);
      label.halo = chart_.density == figure::MarkerDensity::crowd ||
                   dark_curves.crosses_any(text) ||
                   std::any_of(leaders.begin(), leaders.end(),
                               [&](const PageSegment& leader) { return crosses(leader, text); }) ||
                   std::any_of(boxes.begin(), boxes.end(),
                               [&](const Box& marker) { return overlaps(marker, text); });
    }
    if (chart_.density == figure::MarkerDensity::crowd) {
      // A crowd is a density rather than markers to read one by one: the labels take the
      // wider halo that they need to read on it.
      canvas_.show_labels(labels, kCrowdLabelHaloWidth, kCrowdLabelHaloAlpha);
    } else {
      canvas_.show_labels(labels);
    }
    cairo_restore(cairo_);

    layout_.markers = boxes;
    for (const Label& label : placement.labels()) {
      layout_.plot_labels.push_back({label.text, label.box});
    }

    canvas_.set_colour(kBlack);
    cairo_set_line_width(cairo_, kFrameLineWidth);
    canvas_.add_rectangle(layout_.frame);
    cairo_stroke(cairo_);
  }

  // The family, then the grasps' own curves dashed. Over a crowd of markers a curve gets a
  // white halo: the markers are drawn after it, so the halo lightens only the background
  // and the grid where the crowd is thin, and erases no marker.
  void draw_curves() {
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

  // ---- markers ----------------------------------------------------------------------
  // A marker where it is drawn: at its grasp's point, or spread out on its group's ring.
  struct DrawnMarker {
    PagePoint at{};
    Outcome outcome{Outcome::jam};
    std::size_t marker{};  // index into chart_.markers
  };
  // Markers whose points (nearly) coincide, so that drawn as they are one would hide the
  // others: their centre, the ring they are spread out on (0 for a marker on its own), and
  // which of them it shows.
  struct MarkerGroup {
    PagePoint centre{};
    double ring{};
    std::vector<std::size_t> members{};  // indices into chart_.markers, in input order
    std::vector<std::size_t> shown{};    // those drawn on the ring
  };

  // Where everything in the plot goes before anything is drawn: markers that coincide
  // spread out on a ring, so that each shows; names first, since they matter most; then the
  // counts of markers that coincide, then the curves' labels where they fit. What could not
  // be shown as it is (names shortened or numbered, curves without a label, dots shared) is
  // noted for the legend, which is why the page's layout plans the plot too.
  struct PlotPlan {
    std::vector<MarkerGroup> groups;
    std::vector<DrawnMarker> drawn;
    std::vector<Box> boxes;
    SegmentIndex curves;
    LabelPlacement placement;
    std::vector<PageSegment> leaders;
  };
  PlotPlan plan_plot() {
    names_beside_ = names_led_ = names_shortened_ = names_overlapping_ = shared_dots_ = 0;
    names_left_off_ = 0;
    numbered_names_.clear();
    unlabelled_curves_.clear();
    std::vector<MarkerGroup> groups = grouped_markers();
    names_in_groups_ = 0;
    for (const MarkerGroup& group : groups) {
      for (const std::size_t i : group.members) {
        const bool shown =
            std::find(group.shown.begin(), group.shown.end(), i) != group.shown.end();
        if (!shown && !chart_.markers[i].name.empty()) ++names_in_groups_;
      }
    }
    std::vector<DrawnMarker> drawn = spread_out(groups);
    std::vector<Box> boxes;
    boxes.reserve(drawn.size());
    for (const DrawnMarker& marker : drawn) boxes.push_back(marker_box(marker.at));
    PlotPlan plan{std::move(groups), std::move(drawn), boxes, curve_index(),
                  LabelPlacement(grown(layout_.frame, -2.0), boxes), {}};
    place_marker_labels(plan.placement, plan.drawn, plan.boxes, plan.curves, plan.leaders);
    place_count_labels(plan.placement, plan.groups, plan.curves);
    place_curve_labels(plan.placement, plan.curves);
    // A crowd's dots are not spread out: the legend says how many grasps share a point.
    if (chart_.density == figure::MarkerDensity::crowd) shared_dots_ = chart_.coincident_count;
    return plan;
  }

  Box marker_box(PagePoint at) const {
    const double s = 1.3 * marker_size();
    return {at.x - s, at.y - s, at.x + s, at.y + s};
  }

  // Groups of markers closer than a marker's size to the first of them, found on a grid of
  // cells that size. A crowd of dots is a density, not markers to count: it is not grouped.
  std::vector<MarkerGroup> grouped_markers() const {
    std::vector<MarkerGroup> groups;
    if (chart_.density == figure::MarkerDensity::crowd) return groups;
    const std::size_t count = chart_.markers.size();
    const double near = kCoincidentShare * marker_size();
    std::vector<PagePoint> points(count);
    for (std::size_t i = 0; i < count; ++i) {
      points[i] = {x(chart_.markers[i].at.psi2), y(chart_.markers[i].at.psi1)};
    }
    const auto cell_of = [&](PagePoint p) {
      return std::pair<long, long>{std::lround(std::floor((p.x - layout_.frame.x0) / near)),
                                   std::lround(std::floor((p.y - layout_.frame.y0) / near))};
    };
    std::map<std::pair<long, long>, std::vector<std::size_t>> cells;
    for (std::size_t i = 0; i < count; ++i) cells[cell_of(points[i])].push_back(i);
    // In input order, each marker not yet in a group starts one, which takes in the others
    // near it; never the markers near those, or a line of markers each close to the next
    // would become one group.
    std::vector<bool> grouped(count, false);
    for (std::size_t i = 0; i < count; ++i) {
      if (grouped[i]) continue;
      MarkerGroup group;
      const auto [column, row] = cell_of(points[i]);
      for (long dy = -1; dy <= 1; ++dy) {
        for (long dx = -1; dx <= 1; ++dx) {
          const auto cell = cells.find({column + dx, row + dy});
          if (cell == cells.end()) continue;
          for (const std::size_t j : cell->second) {
            if (grouped[j] ||
                std::hypot(points[i].x - points[j].x, points[i].y - points[j].y) >= near) {
              continue;
            }
            grouped[j] = true;
            group.members.push_back(j);
          }
        }
      }
      std::sort(group.members.begin(), group.members.end());
      groups.push_back(std::move(group));
    }
    const double s = marker_size();
    for (MarkerGroup& group : groups) {
      for (const std::size_t i : group.members) {
        group.centre.x += points[i].x / static_cast<double>(group.members.size());
        group.centre.y += points[i].y / static_cast<double>(group.members.size());
      }
      if (group.members.size() == 1) {
        group.centre = points[group.members.front()];
        group.shown = group.members;
        continue;
      }
      if (group.members.size() <= kMostOnARing) {
        group.shown = group.members;
      } else {
        // Too many to spread out: one of each outcome, and the count says how many.
        for (const Outcome outcome : kLegendOrder) {
          const auto first =
              std::find_if(group.members.begin(), group.members.end(),
                           [&](std::size_t i) { return chart_.markers[i].outcome == outcome; });
          if (first != group.members.end()) group.shown.push_back(*first);
        }
      }
      // Round the ring, markers a little more than their width apart.
      const double around = 2.5 * s * static_cast<double>(group.shown.size());
      group.ring = std::max(1.5 * s, around / kTwoPi);
    }
    return groups;
  }

  // The markers as drawn: a group's on its ring, the first at the top, clockwise.
  std::vector<DrawnMarker> spread_out(const std::vector<MarkerGroup>& groups) const {
    std::vector<DrawnMarker> drawn;
    for (const MarkerGroup& group : groups) {
      const std::size_t count = group.shown.size();
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = group.shown[k];
        PagePoint at = group.centre;
        if (group.ring > 0) {
          const double angle = kTwoPi * static_cast<double>(k) / static_cast<double>(count);
          at = {group.centre.x + group.ring * std::sin(angle),
                group.centre.y - group.ring * std::cos(angle)};
        }
        drawn.push_back({at, chart_.markers[i].outcome, i});
      }
    }
    // In input order, so that a later grasp lies on top as before.
    std::sort(drawn.begin(), drawn.end(),
              [](const DrawnMarker& a, const DrawnMarker& b) { return a.marker < b.marker; });
    return drawn;
  }

  // A group's ring, thin and quiet, with a dot at the point its markers share; among many
  // small markers, where rings would be clutter, the markers side by side say it alone.
  void draw_rings(const std::vector<MarkerGroup>& groups) {
    if (chart_.density != figure::MarkerDensity::few) return;
    cairo_set_line_width(cairo_, kCoincidentRingWidth);
    for (const MarkerGroup& group : groups) {
      if (group.ring == 0) continue;
      canvas_.set_colour(kQuietText);
      cairo_new_path(cairo_);
      cairo_arc(cairo_, group.centre.x, group.centre.y, group.ring, 0.0, kTwoPi);
      cairo_stroke(cairo_);
      cairo_arc(cairo_, group.centre.x, group.centre.y, kCoincidentDotRadius, 0.0, kTwoPi);
      cairo_fill(cairo_);
    }
  }

  void draw_markers(const std::vector<DrawnMarker>& drawn) {
    const double s = marker_size();
    const double outline = outline_width(chart_.density);
    if (chart_.density == figure::MarkerDensity::few) {
      // Each on its own, in input order, so that a later grasp lies on top.
      for (const DrawnMarker& marker : drawn) {
        canvas_.draw_marker(outcome_shape(marker.outcome), marker.at.x, marker.at.y, s,
                            outcome_colour(marker.outcome), outline);
      }
      return;
    }
    // Many: one path per outcome, in the legend's order, which is much faster to draw.
    for (const Outcome outcome : kLegendOrder) {
      cairo_new_path(cairo_);
      bool any = false;
      for (const DrawnMarker& marker : drawn) {
        if (marker.outcome != outcome) continue;
        canvas_.trace_marker(outcome_shape(outcome), marker.at.x, marker.at.y, s);
        any = true;
      }
      if (any) {
        canvas_.paint_marker_path(outcome_shape(outcome), outcome_colour(outcome), s, outline);
      }
    }
  }

  // A crowd: its dots rasterised, whose cost grows with the cells of the chart that hold
  // grasps, not with the grasps.
  void draw_dots() { paint_crowd(cairo_, *chart_.crowd, layout_, marker_size()); }

  // Over a crowd of dots, which would hide the curves beneath them, each curve again as a
  // thin line without a halo: narrower than a dot, so that a dot on a curve still shows on
  // both sides of it, and the family still reads through the crowd.
  void draw_curve_traces() {
    cairo_set_line_width(cairo_, kCrowdCurveTraceWidth);
    for (const figure::ChartCurve& curve : chart_.family) {
      canvas_.trace_polyline(on_page(curve.points));
      canvas_.set_colour(family_colour(curve.ratio));
      cairo_stroke(cairo_);
    }
  }

  // ---- labels -----------------------------------------------------------------------
  // Every curve on the page, for keeping labels off them: the family's curve i is owner i,
  // the grasps' curve j owner family.size() + j unless it is one of the family's.
  SegmentIndex curve_index(bool with_family = true) const {
    SegmentIndex index(layout_.frame, kCurveIndexCell);
    for (std::size_t i = 0; i < chart_.family.size() && with_family; ++i) {
      index.add_polyline(on_page(chart_.family[i].points), i);
    }
    for (std::size_t j = 0; j < chart_.grasp_curves.size(); ++j) {
      index.add_polyline(on_page(chart_.grasp_curves[j].curve.points), grasp_curve_owner(j));
    }
    return index;
  }
  // A grasp's curve with a ratio of the family is that family curve, drawn twice: one owner.
  std::size_t grasp_curve_owner(std::size_t j) const {
    const auto same = std::find_if(chart_.family.begin(), chart_.family.end(),
                                   [&](const figure::ChartCurve& family) {
                                     return family.ratio == chart_.grasp_curves[j].curve.ratio;
                                   });
    return same != chart_.family.end() ? static_cast<std::size_t>(same - chart_.family.begin())
                                       : chart_.family.size() + j;
  }

  // How a name was shown, from the most readable way to the least: whole beside its
  // marker, whole a little away with a leader line, cut short with an ellipsis, or as a
  // number that the legend lists with the whole name.
  enum class NameShown { beside, led, shortened, numbered };

  // Places a name, or its shortened form or number, for each marker that has one, trying
  // each way of showing names for every marker before the next way, so that no marker's
  // second best takes another's best.
  void place_marker_labels(LabelPlacement& placement, const std::vector<DrawnMarker>& drawn,
                           const std::vector<Box>& boxes, const SegmentIndex& curves,
                           std::vector<PageSegment>& leaders) {
    if (!chart_.labelled_markers) return;
    canvas_.use_font(kLabelFont);
    const double gap = marker_size() + 4.0;
    std::vector<bool> done(drawn.size(), false);
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      done[i] = chart_.markers[drawn[i].marker].name.empty();
    }
    // True if a label at `box`, joined to marker `i` by `leader` if any, hides nothing,
    // reads as that marker's and crosses no leader; the leader, unless `over_markers`,
    // passes over no other marker or label.
    const auto clear = [&](std::size_t i, const Box& box, const std::optional<PageSegment>& leader,
                           bool over_curves, bool over_markers = false) {
      if (!over_curves && curves.crosses_any(grown(box, -1.0))) return false;
      for (const PageSegment& other : leaders) {
        if (crosses(other, box)) return false;
      }
      if (!leader) return nearest_marker_is(i, box, drawn);
      // Two leaders that cross would seem to swap their labels.
      for (std::size_t k = 0; k < leaders.size() && !over_markers; ++k) {
        if (crosses(*leader, leaders[k])) return false;
      }
      for (std::size_t j = 0; j < boxes.size() && !over_markers; ++j) {
        if (j != i && crosses(*leader, boxes[j])) return false;
      }
      for (const Label& placed : placement.labels()) {
        if (!over_markers && crosses(*leader, placed.box)) return false;
      }
      return true;
    };
    // The first of `places` from `first` on that is free and clear, joined to marker i by a
    // leader line at most `longest` long.
    const auto place_led = [&](std::size_t i, const std::vector<Label>& places, std::size_t first,
                               double longest, bool over_curves, bool over_markers = false) {
      const PagePoint at = drawn[i].at;
      for (std::size_t k = first; k < places.size(); ++k) {
        const Label& label = places[k];
        if (!placement.is_free(label.box)) continue;
        const std::optional<PageSegment> leader = leader_to(at, label.box, longest);
        if (!leader || !clear(i, label.box, leader, over_curves, over_markers)) continue;
        placement.place_regardless(label);
        leaders.push_back(*leader);
        return true;
      }
      return false;
    };
    // Tries `text` beside marker i, then (if `led`) a little away with a leader line.
    const auto try_text = [&](std::size_t i, const std::string& text, bool led, bool bold,
                              bool over_curves) {
      canvas_.use_font(kLabelFont, bold);
      const PagePoint at = drawn[i].at;
      std::vector<Label> near = canvas_.labels_beside(text, at.x, at.y, gap, kText);
      near.resize(std::min<std::size_t>(near.size(), 4));
      if (placement.place_first_free(near, [&](const Label& label) {
            return clear(i, label.box, std::nullopt, over_curves);
          })) {
        return true;
      }
      if (!led) return false;
      const std::vector<Label> around = canvas_.labels_around(text, at.x, at.y, 0.0, gap, kText);
      return place_led(i, around, kLabelsPerRing, kLongestLeader, over_curves);
    };
    // Whole names beside, then with a leader; off the curves if they can be, else across
    // one, which the text's halo keeps in view (a whole name reads better than a cut one).
    for (const bool over_curves : {false, true}) {
      for (const bool led : {false, true}) {
        for (std::size_t i = 0; i < drawn.size(); ++i) {
          if (done[i]) continue;
          done[i] = try_text(i, chart_.markers[drawn[i].marker].name, led, false, over_curves);
          if (done[i]) (led ? names_led_ : names_beside_) += 1;
        }
      }
    }
    // Shortened, longest first, but never so short that it reads as another's name.
    for (const bool over_curves : {false, true}) {
      for (std::size_t i = 0; i < drawn.size(); ++i) {
        if (done[i]) continue;
        canvas_.use_font(kLabelFont);
        for (const std::string& text : shortened_names(drawn[i].marker)) {
          if ((done[i] = try_text(i, text, true, false, over_curves))) {
            ++names_shortened_;
            break;
          }
        }
      }
    }
    // A legend too small for the list of numbered names: the rest are left off, and the
    // legend says how many.
    if (!may_number_) {
      names_left_off_ = static_cast<std::size_t>(std::count(done.begin(), done.end(), false));
      return;
    }
    // Numbered, in input order; over a curve if it must, since a number is small and the
    // text's halo keeps the curve visible.
    for (const bool over_curves : {false, true}) {
      for (std::size_t i = 0; i < drawn.size(); ++i) {
        if (done[i]) continue;
        const std::string number = std::to_string(numbered_names_.size() + 1);
        if ((done[i] = try_text(i, number, true, true, over_curves))) {
          numbered_names_.push_back(chart_.markers[drawn[i].marker].name);
        }
      }
    }
    // Markers packed shoulder to shoulder: the number farther off, on a longer leader,
    // which may pass over the marker's neighbours and their labels to get out of the pack
    // (drawn under the labels, whose halos keep them legible over it).
    for (const bool over_markers : {false, true}) {
      for (std::size_t i = 0; i < drawn.size(); ++i) {
        if (done[i]) continue;
        canvas_.use_font(kLabelFont, true);
        const std::string number = std::to_string(numbered_names_.size() + 1);
        std::vector<Label> far =
            canvas_.labels_around(number, drawn[i].at.x, drawn[i].at.y, 0.0, gap, kText);
        const std::vector<Label> farther = canvas_.labels_around(
            number, drawn[i].at.x, drawn[i].at.y, 0.0, gap + kFartherNumber, kText);
        far.insert(far.end(), farther.begin(), farther.end());
        if ((done[i] = place_led(i, far, 0, kLongestFarLeader, true, over_markers))) {
          numbered_names_.push_back(chart_.markers[drawn[i].marker].name);
        }
      }
    }
    // A name with no free place at all is still numbered and listed, its number beside the
    // marker, overlapping what it must.
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      if (done[i]) continue;
      canvas_.use_font(kLabelFont, true);
      const std::string number = std::to_string(numbered_names_.size() + 1);
      const std::vector<Label> near =
          canvas_.labels_beside(number, drawn[i].at.x, drawn[i].at.y, gap, kText);
      placement.place_regardless(near.front());
      numbered_names_.push_back(chart_.markers[drawn[i].marker].name);
      ++names_overlapping_;
    }
  }

  // True if marker i's box is the nearest of all markers' to `box`, so the label reads as
  // its own.
  static bool nearest_marker_is(std::size_t i, const Box& box,
                                const std::vector<DrawnMarker>& drawn) {
    const double own = distance_to_box(drawn[i].at, box);
    for (std::size_t j = 0; j < drawn.size(); ++j) {
      if (j != i && distance_to_box(drawn[j].at, box) < own) return false;
    }
    return true;
  }

  // The leader from a marker's rim to the nearest point of a label's box; none if the label
  // is too far for a short one.
  std::optional<PageSegment> leader_to(PagePoint at, const Box& box, double longest) const {
    const PagePoint near{std::clamp(at.x, box.x0, box.x1), std::clamp(at.y, box.y0, box.y1)};
    const double distance = std::hypot(near.x - at.x, near.y - at.y);
    if (distance > longest || distance == 0.0) return std::nullopt;
    const double rim = 1.3 * marker_size() / distance;
    if (rim >= 1.0) return PageSegment{near, near};
    return PageSegment{{at.x + rim * (near.x - at.x), at.y + rim * (near.y - at.y)}, near};
  }

  void draw_leaders(const std::vector<PageSegment>& leaders) {
    canvas_.set_colour(kQuietText);
    cairo_set_line_width(cairo_, kLeaderLineWidth);
    for (const PageSegment& leader : leaders) {
      cairo_move_to(cairo_, leader.from.x, leader.from.y);
      cairo_line_to(cairo_, leader.to.x, leader.to.y);
    }
    cairo_stroke(cairo_);
  }

  // Marker i's name cut short with an ellipsis, longest first, down to kShortestName
  // characters; only cuts whose kept part begins no other marker's name, so that two
  // shortened names never read alike. Empty when even that is not unique.
  std::vector<std::string> shortened_names(std::size_t i) {
    const std::string& name = chart_.markers[i].name;
    std::vector<std::string> cuts;
    std::string kept = name;
    std::size_t characters = 0;
    for (const char c : name) characters += !is_utf8_continuation(c);
    const bool has_spaces = name.find(' ', 1) != std::string::npos;
    while (characters > kShortestName) {
      // One whole UTF-8 character off the end: its continuation bytes, then its first.
      while (!kept.empty()) {
        const bool continuation = is_utf8_continuation(kept.back());
        kept.pop_back();
        if (!continuation) break;
      }
      --characters;
      // Cut between words where the name has them: "grasp 04: wooden…", not "grasp 04: wo…".
      if (kept.empty() || kept.back() == ' ') continue;
      if (has_spaces && name[kept.size()] != ' ') continue;
      const bool unique = std::none_of(
          chart_.markers.begin(), chart_.markers.end(), [&](const figure::ChartMarker& other) {
            return &other != &chart_.markers[i] && other.name.rfind(kept, 0) == 0;
          });
      if (!unique) break;  // shorter cuts are no more unique
      cuts.push_back(kept + "\u2026");
    }
    return cuts;
  }

  // "×3" beside each group of three or more markers, and beside each group that shows
  // only one marker of each outcome.
  void place_count_labels(LabelPlacement& placement, const std::vector<MarkerGroup>& groups,
                          const SegmentIndex& curves) {
    canvas_.use_font(kLabelFont, true);
    for (const MarkerGroup& group : groups) {
      if (group.members.size() < 3 && group.shown.size() == group.members.size()) continue;
      const std::string text = "\u00d7" + std::to_string(group.members.size());
      const double gap = group.ring + marker_size() + 3.0;
      // Only close by, so that the count reads as this group's.
      std::vector<Label> places =
          canvas_.labels_around(text, group.centre.x, group.centre.y, kQuarterPi, gap, kText);
      places.resize(2 * kLabelsPerRing);
      if (!placement.place_first_free(places, [&](const Label& label) {
            return !curves.crosses_any(grown(label.box, -1.0));
          })) {
        placement.place_first_free(places);
      }
    }
  }

  // The first of the curve's labels, longest first, that fits beside it at one of its
  // anchors: just off the curve on either side, crossing no curve (its own included, so
  // that no label cuts a gap in a curve), and clearly nearer its own curve than any other.
  // False if it fits nowhere (the legend then names the curve), or the curve lies along an
  // edge, where no label could say which it is (the legend notes it).
  bool place_curve_label(const figure::ChartCurve& curve, std::size_t owner, const Rgb& colour,
                         LabelPlacement& placement, const SegmentIndex& curves) {
    if (curve.labels.empty()) return true;  // a curve drawn without a name
    if (curve.along_edge != figure::ChartEdge::none) return false;
    canvas_.use_font(kLabelFont);
    const std::vector<PagePoint> points = on_page(curve.points);
    if (points.size() < 2) return false;
    std::vector<Label> places;
    for (const std::string& text : curve.labels) {
      for (const ChartPoint& anchor : curve.label_anchors) {
        const std::vector<Label> beside = canvas_.labels_beside_curve(
            text, points, {x(anchor.psi2), y(anchor.psi1)}, kCurveLabelGap, colour);
        places.insert(places.end(), beside.begin(), beside.end());
      }
    }
    const auto beside_own = [&](const Label& label) {
      if (curves.crosses_any(label.box)) return false;
      const PagePoint centre{0.5 * (label.box.x0 + label.box.x1),
                             0.5 * (label.box.y0 + label.box.y1)};
      return kOwnCurveMargin * curves.distance_to(centre, owner) <
             curves.distance_to_others(centre, owner);
    };
    if (placement.place_first_free(places, beside_own)) return true;
    // Where curves run too close for a label beside one (the middle of the family), on the
    // curve itself, as a contour's label: the text's translucent halo lightens the curve
    // only between its glyphs, so the curve still runs on through it, and the label
    // crosses no other curve.
    std::vector<Label> on_curve;
    for (const std::string& text : curve.labels) {
      for (const ChartPoint& anchor : curve.label_anchors) {
        on_curve.push_back(canvas_.label_centred_on(text, x(anchor.psi2), y(anchor.psi1), colour));
      }
    }
    const auto crosses_no_other = [&](const Label& label) {
      return !curves.crosses_any(grown(label.box, 1.0), owner);
    };
    if (placement.place_first_free(on_curve, crosses_no_other)) return true;
    // Among many markers there may be no free place at all; a curve that says which it is
    // matters more than the few markers its text lies over, which the halo only lightens.
    return chart_.density != figure::MarkerDensity::few &&
           (placement.place_first_clear_of_labels(places, beside_own) ||
            placement.place_first_clear_of_labels(on_curve, crosses_no_other));
  }
  void place_curve_labels(LabelPlacement& placement, const SegmentIndex& curves) {
    for (std::size_t j = 0; j < chart_.grasp_curves.size(); ++j) {
      const figure::GraspCurve& curve = chart_.grasp_curves[j];
      // A grasp curve on top of a family curve is labelled once, by the family.
      const bool in_family = std::any_of(
          chart_.family.begin(), chart_.family.end(),
          [&](const figure::ChartCurve& family) { return family.ratio == curve.curve.ratio; });
      if (!in_family && !place_curve_label(curve.curve, grasp_curve_owner(j),
                                           grasp_curve_colour(curve), placement, curves)) {
        unlabelled_curves_.push_back(&curve.curve);
      }
    }
    for (std::size_t i = 0; i < chart_.family.size(); ++i) {
      const figure::ChartCurve& curve = chart_.family[i];
      const Rgb colour = data_on_chart() ? kCurveLabelBehindData : family_colour(curve.ratio);
      if (!place_curve_label(curve, i, colour, placement, curves)) {
        unlabelled_curves_.push_back(&curve);
      }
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
    add_plot_notes(sections);
    return sections;
  }
  // What the plot could not show as it is: the grasps of a crowd that share a dot, and the
  // names it could not show whole (a note that names were cut short, and the numbered
  // markers' whole names).
  void add_plot_notes(std::vector<LegendSection>& sections) const {
    const auto note = [](std::string text) {
      return LegendItem{std::move(text), {}, {}, {}, LegendItem::Kind::note};
    };
    if (shared_dots_ > 0) {
      // After the outcomes: it says what the dots hide.
      const bool after = !sections.empty() && sections.front().heading == "Outcome";
      LegendSection dots{"Dots",
                         {note((chart_.coincident_exact ? "" : "at least ") +
                               std::to_string(shared_dots_) +
                               " grasps lie at the same point as another, one dot for each "
                               "point")}};
      sections.insert(sections.begin() + (after ? 1 : 0), std::move(dots));
    }
    if (names_shortened_ == 0 && numbered_names_.empty() && names_left_off_ == 0 &&
        names_in_groups_ == 0) {
      return;
    }
    LegendSection names{numbered_names_.empty() ? "Names" : "Names by number", {}};
    if (names_in_groups_ > 0) {
      names.items.push_back(note(std::to_string(names_in_groups_) +
                                 (names_in_groups_ == 1 ? " name" : " names") +
                                 " not shown: more than " + std::to_string(kMostOnARing) +
                                 " grasps at one point show one marker per outcome and a count"));
    }
    if (names_left_off_ > 0) {
      names.items.push_back(note(std::to_string(names_left_off_) +
                                 (names_left_off_ == 1 ? " name" : " names") +
                                 " left off for want of room"));
    }
    if (names_shortened_ > 0) {
      names.items.push_back(note(std::to_string(names_shortened_) +
                                 (names_shortened_ == 1 ? " name" : " names") +
                                 " cut short (\u2026) to fit beside " +
                                 (names_shortened_ == 1 ? "its marker" : "their markers")));
    }
    if (!numbered_names_.empty()) {
      names.items.push_back(note("numbered on the chart where a name found no room"));
      for (std::size_t i = 0; i < numbered_names_.size(); ++i) {
        names.items.push_back(
            {std::to_string(i + 1), numbered_names_[i], {}, {}, LegendItem::Kind::keyed});
      }
    }
    // Right after the outcomes: a number on the chart means nothing without its name, so
    // where the legend runs out of room the curves' explanations go first.
    const bool after_outcomes = !sections.empty() && sections.front().heading == "Outcome";
    sections.insert(sections.begin() + (after_outcomes ? 1 : 0), std::move(names));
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
    // A note, which wraps, since the list may be long.
    curves.items.push_back({"Unlabelled, from the top: " + ratios + " (C falls as r grows)", {},
                            {}, {}, LegendItem::Kind::note});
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
      fill_panel(legend, legend_, panel_.x1 - panel_.x0);
      legend.finish();
      report_legend(legend);
      return;
    }
    const double column_width = (panel_.x1 - panel_.x0) / static_cast<double>(legend_columns_);
    const double text_width = column_width - kLegendColumnSpacing;
    double row_top = panel_.y0;
    for (std::size_t first = 0; first < legend_.size(); first += legend_columns_) {
      const std::size_t last = std::min(legend_.size(), first + legend_columns_);
      double row_height = 0;
      for (std::size_t i = first; i < last; ++i) {
        row_height = std::max(row_height, section_height(legend_[i], text_width));
      }
      for (std::size_t i = first; i < last; ++i) {
        const double left = panel_.x0 + static_cast<double>(i - first) * column_width;
        const Box column{left, row_top, left + column_width - kLegendColumnSpacing,
                         panel_.y1};
        LegendPanel legend(canvas_, column, panel_.y1, layout_.labels);
        fill_panel(legend, std::span<const LegendSection>(&legend_[i], 1), text_width);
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
                  double width) {
    for (const LegendSection& section : sections) {
      // The heading with room for its first entry, or not at all.
      const double first = section.items.empty() ? 0.0 : item_height(section.items.front(), width);
      if (!legend.heading(section.heading, first)) continue;
      if (report_) report_->headings.push_back(section.heading);
      for (const LegendItem& item : section.items) {
        switch (item.kind) {
          case LegendItem::Kind::note: legend.note(item.name); break;
          case LegendItem::Kind::keyed:
            legend.keyed_entry(item.name, item.description, keyed_lines_);
            break;
          case LegendItem::Kind::entry:
            legend.entry(item.name, description_in(item, width), item.symbol);
            break;
        }
      }
    }
  }

  Canvas& canvas_;
  cairo_t* cairo_;
  const figure::Chart& chart_;
  PageOptions page_;
  ChartReport* report_;
  PageLayout layout_{};
  std::vector<const figure::ChartCurve*> unlabelled_curves_;
  // The plot's plan on the final frame, once made, for draw_plot_area.
  std::optional<PlotPlan> plan_;
  std::vector<LegendSection> legend_;
  bool has_panel_{};
  bool legend_below_{};
  std::size_t legend_columns_{1};
  Box panel_{};
  std::vector<std::string> title_lines_;
  double title_size_{kTitleFont};
  // How the markers' names were shown (place_marker_labels), for the legend's note; the
  // numbered ones' whole names, number 1 first.
  std::size_t names_beside_{};
  std::size_t names_led_{};
  std::size_t names_shortened_{};
  std::size_t names_overlapping_{};
  std::vector<std::string> numbered_names_{};
  // False when the legend has no room to list numbered names: names that fit nowhere are
  // left off instead, and counted.
  bool may_number_{true};
  // The most lines a numbered name takes in the legend.
  std::size_t keyed_lines_{LegendPanel::kKeyedEntryLines};
  std::size_t names_left_off_{};
  // Names of grasps in a group too large to spread out, where one marker of each outcome
  // stands for them all.
  std::size_t names_in_groups_{};
  // Grasps of a crowd at the same point as another (figure::Chart::coincident_count).
  std::size_t shared_dots_{};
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
