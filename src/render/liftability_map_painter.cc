#include "liftability_map_painter.h"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cairo_handles.h"
#include "diagram_symbols.h"
#include "iglic/render/liftability_map_renderer.h"
#include "object_diagram_painter.h"
#include "style.h"

namespace iglic::render {
namespace {

// The page: its margin, the title's baseline, the key's row under it and the gap below.
constexpr double kMargin = 10;
constexpr double kTitleBaseline = 22;
constexpr double kKeyRowHeight = 18;
constexpr double kKeyGap = 6;
constexpr double kKeySwatch = 11;
constexpr double kKeyItemGap = 18;
// Around the grid: the room for the vertex names above it, the numbers and the axis title
// left of and below it, and the gap between the grid's right-hand vertex names and the
// object panel.
constexpr double kVertexRoom = 16;
constexpr double kLeftRoom = 60;
constexpr double kBottomRoom = 42;
constexpr double kPanelGap = 14;
// The object panel keeps at least this much width beside a grid at least this large, or
// is left out.
constexpr double kNarrowestObjectPanel = 220;
constexpr double kSmallestGridBesideObject = 160;
// The grid's side snaps down to a whole number of pixels per cell where that loses no more
// than this share of it, so that every cell is as wide as every other.
constexpr double kMostSnapLoss = 0.25;
constexpr double kSmallestGrid = 40;
// Vector pages: cells are repeated in the embedded image up to about this many image pixels
// per point, so that a viewer smoothing the image blurs no more than the cells' edges,
// and the image's side is kept within kLargestGridImage.
constexpr double kGridImagePixelsPerPoint = 2;
constexpr double kLargestGridImage = 2048;
// Ticks, vertex marks, markers, and the band along the object's reachable boundary.
constexpr double kTickLength = 4;
constexpr double kVertexFont = 10;
constexpr double kRankFont = 11;
constexpr double kGraspMarkerRadius = 4.2;
// A rank's box farther than this beyond its ring gets a leader line, this wide.
constexpr double kLeaderFrom = 6;
constexpr double kLeaderWidth = 0.8;
constexpr double kBoundaryBand = 5;
// The vertex lines across the grid: a light halo and a dark core, seen on every colour.
constexpr double kVertexLineHalo = 1.8;
constexpr double kVertexLineCore = 0.6;
constexpr std::array<double, 2> kVertexLineDashes{3.0, 2.0};
constexpr double kStretchJoinLine = 1.2;
// The least distance between two vertex lines drawn across the grid, points.
constexpr double kLeastVertexLineGap = 14;
// The key's sample of the object's banded boundary.
constexpr double kBandSample = 16;

std::uint32_t argb_of(const Rgb& colour) {
  const auto channel = [](double c) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
  };
  return 0xff000000U | (channel(colour.red) << 16) | (channel(colour.green) << 8) |
         channel(colour.blue);
}

class MapPainter {
 public:
  MapPainter(Canvas& canvas, const figure::LiftabilityMapFigure& figure, const PageOptions& page)
      : canvas_(canvas), cairo_(canvas.cairo()), figure_(figure), page_(page) {}

  PageLayout draw() {
    canvas_.set_colour(kWhite);
    cairo_paint(cairo_);
    draw_title();
    lay_out();
    draw_key();
    draw_grid();
    draw_vertex_lines();
    draw_frame_and_axes();
    draw_grasps();
    if (with_object_) draw_object_panel();
    return layout_;
  }

 private:
  double n() const { return static_cast<double>(figure_.cells); }
  double x_of(double cells) const { return layout_.frame.x0 + cells * cell_; }
  double y_of(double cells) const { return layout_.frame.y1 - cells * cell_; }

  void draw_title() {
    top_ = kMargin;
    if (figure_.title.empty() && figure_.subtitle.empty()) return;
    canvas_.use_font(kTitleFont, true);
    const std::string title = canvas_.fitted(figure_.title, page_.width - 2 * kMargin);
    Box box = canvas_.show_text(title, kMargin, kTitleBaseline, 0.0, kText);
    layout_.labels.push_back(box);
    canvas_.use_font(kLegendFont);
    const double x = title.empty() ? kMargin : box.x1 + 12;
    const std::string subtitle = canvas_.fitted(figure_.subtitle, page_.width - kMargin - x);
    if (!subtitle.empty()) {
      layout_.labels.push_back(canvas_.show_text(subtitle, x, kTitleBaseline, 0.0, kQuietText));
    }
    top_ = kTitleBaseline + 6;
  }

  void lay_out() {
    key_top_ = top_;
    const double grid_top = key_top_ + kKeyRowHeight + kKeyGap + kVertexRoom;
    // The vertex names right of the grid, as wide as the widest.
    canvas_.use_font(kVertexFont);
    double widest = 0;
    for (const figure::MapVertexMark& mark : figure_.vertices) {
      widest = std::max(widest, canvas_.text_width(mark.text));
    }
    right_room_ = kTickLength + 4 + widest + 4;
    const double tall = page_.height - kMargin - kBottomRoom - grid_top;
    const double around = kMargin + kLeftRoom + right_room_ + kPanelGap;
    // The grid square takes the page's height, less where the object needs the width
    // beside it; where that would leave the grid too small, the object is left out.
    double side = std::min(tall, page_.width - around - kMargin - kNarrowestObjectPanel);
    with_object_ = side >= kSmallestGridBesideObject;
    if (!with_object_) side = std::min(tall, page_.width - around + kPanelGap - kMargin);
    side = std::max(kSmallestGrid, side);
    // Whole pixels per cell where that costs little.
    const double per_cell = std::floor(side * page_.scale / n()) / page_.scale;
    if (per_cell > 0 && per_cell * n() >= (1 - kMostSnapLoss) * side) side = per_cell * n();
    cell_ = side / n();
    const double x0 = kMargin + kLeftRoom;
    layout_.frame = {x0, grid_top, x0 + side, grid_top + side};
    layout_.window = {0, 0, n(), n()};
    object_box_ = {layout_.frame.x1 + right_room_ + kPanelGap, key_top_ + kKeyRowHeight,
                   page_.width - kMargin, page_.height - kMargin};
  }

  // One row under the title: a swatch for each outcome on the map with its count of pairs,
  // then what the markers and the vertex lines are.
  void draw_key() {
    double x = kMargin;
    const double middle = key_top_ + 0.5 * kKeyRowHeight;
    canvas_.use_font(kLegendFont);
    const double baseline = canvas_.centred_baseline(middle);
    const auto room_for = [&](double width) { return x + width <= page_.width - kMargin; };
    for (const Outcome outcome : kLegendOrder) {
      const auto found =
          std::find_if(figure_.present.begin(), figure_.present.end(),
                       [&](const figure::MapOutcomeCount& count) { return count.outcome == outcome; });
      if (found == figure_.present.end()) continue;
      std::string text(outcome_name(outcome));
      text.append(" (").append(std::to_string(found->pairs)).append(")");
      const double width = kKeySwatch + 5 + canvas_.text_width(text);
      if (!room_for(width)) break;
      const Box swatch{x, middle - 0.5 * kKeySwatch, x + kKeySwatch, middle + 0.5 * kKeySwatch};
      canvas_.add_rectangle(swatch);
      canvas_.set_colour(map_cell_colour(outcome));
      cairo_fill_preserve(cairo_);
      canvas_.set_colour(kMarkerOutline);
      cairo_set_line_width(cairo_, kSwatchOutlineWidth);
      cairo_stroke(cairo_);
      Box box = canvas_.show_text(text, x + kKeySwatch + 5, baseline, 0.0, kText);
      box.x0 = x;
      layout_.labels.push_back(box);
      x = box.x1 + kKeyItemGap;
    }
    if (!figure_.grasps.empty()) {
      const std::string text = figure_.grasps.size() == 1
                                   ? std::string("the best grasp")
                                   : std::string("best grasps, by rank");
      const double width = 2 * kGraspMarkerRadius + 5 + canvas_.text_width(text);
      if (room_for(width)) {
        draw_grasp_marker({x + kGraspMarkerRadius, middle});
        canvas_.use_font(kLegendFont);
        Box box = canvas_.show_text(text, x + 2 * kGraspMarkerRadius + 5, baseline, 0.0, kText);
        box.x0 = x;
        layout_.labels.push_back(box);
        x = box.x1 + kKeyItemGap;
      }
    }
    if (!figure_.vertices.empty()) {
      const std::string text = "vertex";
      const double sample = 16;
      if (room_for(sample + 5 + canvas_.text_width(text))) {
        trace_vertex_line({x, middle}, {x + sample, middle});
        canvas_.use_font(kLegendFont);
        Box box = canvas_.show_text(text, x + sample + 5, baseline, 0.0, kText);
        box.x0 = x;
        layout_.labels.push_back(box);
        x = box.x1 + kKeyItemGap;
      }
    }
    // The band along the object's boundary, where the object is drawn: a neutral sample,
    // since it takes every outcome's colour.
    if (with_object_ && !figure_.boundary.empty()) {
      const std::string text = "object's edge: the best outcome from there";
      if (room_for(kBandSample + 5 + canvas_.text_width(text))) {
        cairo_move_to(cairo_, x, middle - 0.5);
        cairo_line_to(cairo_, x + kBandSample, middle - 0.5);
        canvas_.set_colour(kQuietText);
        cairo_set_line_width(cairo_, kBoundaryBand);
        cairo_stroke(cairo_);
        cairo_move_to(cairo_, x, middle + 0.5 * kBoundaryBand + 0.5);
        cairo_line_to(cairo_, x + kBandSample, middle + 0.5 * kBoundaryBand + 0.5);
        canvas_.set_colour(kObjectOutline);
        cairo_set_line_width(cairo_, kObjectOutlineWidth);
        cairo_stroke(cairo_);
        canvas_.use_font(kLegendFont);
        Box box = canvas_.show_text(text, x + kBandSample + 5, baseline, 0.0, kText);
        box.x0 = x;
        layout_.labels.push_back(box);
      }
    }
  }

  // The grid as one image, a pixel per cell (repeated on a vector page), scaled onto the
  // frame without smoothing.
  void draw_grid() {
    const std::size_t cells = figure_.cells;
    const bool on_pixels =
        cairo_surface_get_type(cairo_get_target(cairo_)) == CAIRO_SURFACE_TYPE_IMAGE;
    const double side = layout_.frame.x1 - layout_.frame.x0;
    std::size_t repeat = 1;
    if (!on_pixels) {
      const double wanted = std::min(kLargestGridImage, side * kGridImagePixelsPerPoint);
      repeat = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(wanted / n())));
    }
    const int pixels = static_cast<int>(cells * repeat);
    const Surface image(cairo_image_surface_create(CAIRO_FORMAT_RGB24, pixels, pixels));
    unsigned char* data = cairo_image_surface_get_data(image.get());
    if (data == nullptr) return;  // Cairo could not make the surface: no memory
    const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(image.get()));
    cairo_surface_flush(image.get());
    PerOutcome<std::uint32_t> colours{};
    for (const Outcome outcome : kAllOutcomes) {
      colours[outcome_index(outcome)] = argb_of(map_cell_colour(outcome));
    }
    for (std::size_t y = 0; y < cells * repeat; ++y) {
      // Image rows run down; the grid's rows up.
      const std::size_t row = cells - 1 - y / repeat;
      auto* line = reinterpret_cast<std::uint32_t*>(data + y * stride);
      for (std::size_t x = 0; x < cells * repeat; ++x) {
        line[x] = colours[outcome_index(figure_.at(x / repeat, row))];
      }
    }
    cairo_surface_mark_dirty(image.get());
    cairo_save(cairo_);
    canvas_.clip_to(layout_.frame);
    cairo_translate(cairo_, layout_.frame.x0, layout_.frame.y0);
    cairo_scale(cairo_, side / pixels, side / pixels);
    cairo_set_source_surface(cairo_, image.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cairo_), CAIRO_FILTER_NEAREST);
    cairo_paint(cairo_);
    cairo_restore(cairo_);
  }

  // A dashed line, light under dark, that shows on every outcome's colour; solid and
  // heavier where the axis jumps from one reachable stretch to the next.
  void trace_vertex_line(PagePoint a, PagePoint b, bool stretch_join = false) {
    cairo_move_to(cairo_, a.x, a.y);
    cairo_line_to(cairo_, b.x, b.y);
    canvas_.set_colour(kWhite, 0.7);
    cairo_set_line_width(cairo_, kVertexLineHalo + (stretch_join ? 1.0 : 0.0));
    cairo_stroke_preserve(cairo_);
    if (!stretch_join) canvas_.set_dashes(kVertexLineDashes);
    canvas_.set_colour(kText, 0.8);
    cairo_set_line_width(cairo_, stretch_join ? kStretchJoinLine : kVertexLineCore);
    cairo_stroke(cairo_);
    canvas_.set_dashes({});
  }

  void draw_vertex_lines() {
    const Box& f = layout_.frame;
    // On an object of many short edges the lines would hatch the grid over: a line closer
    // than kLeastVertexLineGap to the one before is left off (its name is thinned the same
    // way), but every join of two stretches is drawn.
    double last = -1e9;
    for (const figure::MapVertexMark& mark : figure_.vertices) {
      // The grid's edges are the frame already.
      if (mark.at <= 0 || mark.at >= n()) continue;
      const double x = x_of(mark.at);
      if (!mark.on_support && x - last < kLeastVertexLineGap) continue;
      last = x;
      trace_vertex_line({x, f.y0}, {x, f.y1}, mark.on_support);
      trace_vertex_line({f.x0, y_of(mark.at)}, {f.x1, y_of(mark.at)}, mark.on_support);
    }
  }

  void draw_frame_and_axes() {
    const Box& f = layout_.frame;
    canvas_.add_rectangle(f);
    canvas_.set_colour(kText);
    cairo_set_line_width(cairo_, kFrameLineWidth);
    cairo_stroke(cairo_);

    // The arc length's numbers below and left of the grid; a number that would touch the
    // one before is left off, its tick kept.
    canvas_.use_font(kTickFont);
    const double number_baseline = f.y1 + kTickLength + 4 + 11;
    double last_right = -1e9;
    double last_top = 1e9;
    for (const figure::MapAxisTick& tick : figure_.ticks) {
      const double x = x_of(tick.at);
      const double y = y_of(tick.at);
      cairo_move_to(cairo_, x, f.y1);
      cairo_line_to(cairo_, x, f.y1 + kTickLength);
      cairo_move_to(cairo_, f.x0, y);
      cairo_line_to(cairo_, f.x0 - kTickLength, y);
      canvas_.set_colour(kText);
      cairo_stroke(cairo_);
      const double width = canvas_.text_width(tick.text);
      if (x - 0.5 * width >= last_right + kTickLabelSpacing) {
        const Box box = canvas_.show_text(tick.text, x, number_baseline, 0.5, kText);
        layout_.labels.push_back(box);
        last_right = box.x1;
      }
      const double baseline = canvas_.centred_baseline(y);
      const Box probe = canvas_.text_box(tick.text, f.x0 - kTickLength - 3 - width, baseline);
      if (probe.y1 <= last_top - 2) {
        const Box box =
            canvas_.show_text(tick.text, f.x0 - kTickLength - 3, baseline, 1.0, kText);
        layout_.labels.push_back(box);
        last_top = box.y0;
      }
    }

    // The vertices above and right of the grid, small, a name that would touch the one
    // before left off.
    canvas_.use_font(kVertexFont);
    last_right = -1e9;
    last_top = 1e9;
    for (const figure::MapVertexMark& mark : figure_.vertices) {
      const double x = x_of(mark.at);
      const double y = y_of(mark.at);
      cairo_move_to(cairo_, x, f.y0);
      cairo_line_to(cairo_, x, f.y0 - kTickLength);
      cairo_move_to(cairo_, f.x1, y);
      cairo_line_to(cairo_, f.x1 + kTickLength, y);
      canvas_.set_colour(kText);
      cairo_set_line_width(cairo_, kFrameLineWidth);
      cairo_stroke(cairo_);
      const Rgb colour = mark.on_support ? kQuietText : kText;
      const double width = canvas_.text_width(mark.text);
      const double left = std::clamp(x - 0.5 * width, kMargin, page_.width - kMargin - width);
      if (left >= last_right + 4) {
        const Box box = canvas_.show_text(mark.text, left, f.y0 - kTickLength - 3, 0.0, colour);
        layout_.labels.push_back(box);
        last_right = box.x1;
      }
      const double baseline = canvas_.centred_baseline(y);
      const Box probe = canvas_.text_box(mark.text, f.x1 + kTickLength + 3, baseline);
      if (probe.y1 <= last_top - 1) {
        const Box box = canvas_.show_text(mark.text, f.x1 + kTickLength + 3, baseline, 0.0, colour);
        layout_.labels.push_back(box);
        last_top = box.y0;
      }
    }

    // The axis titles.
    canvas_.use_font(kAxisFont);
    layout_.labels.push_back(canvas_.show_text(figure_.column_title, 0.5 * (f.x0 + f.x1),
                                               f.y1 + kBottomRoom - 6, 0.5, kText));
    cairo_save(cairo_);
    const double title_x = kMargin + 12;
    const double middle = 0.5 * (f.y0 + f.y1);
    cairo_translate(cairo_, title_x, middle);
    cairo_rotate(cairo_, -0.5 * M_PI);
    const Box rotated = canvas_.show_text(figure_.row_title, 0, 0, 0.5, kText);
    cairo_restore(cairo_);
    // The rotated text's box on the page: x across is its y, y down is minus its x.
    layout_.labels.push_back({title_x + rotated.y0, middle - rotated.x1, title_x + rotated.y1,
                              middle - rotated.x0});
  }

  // A ring, white inside a dark outline, that shows on every outcome's colour.
  void draw_grasp_marker(PagePoint at) {
    cairo_new_path(cairo_);
    cairo_arc(cairo_, at.x, at.y, kGraspMarkerRadius, 0, 2 * M_PI);
    canvas_.set_colour(kText);
    cairo_set_line_width(cairo_, 3.4);
    cairo_stroke_preserve(cairo_);
    canvas_.set_colour(kWhite);
    cairo_set_line_width(cairo_, 1.6);
    cairo_stroke(cairo_);
  }

  // Each grasp's ring at its cell's centre, and its rank beside it in a white box, placed
  // clear of the other rings and ranks, the best placed first.
  void draw_grasps() {
    if (figure_.grasps.empty()) return;
    std::vector<Box> rings;
    std::vector<PagePoint> centres;
    for (const figure::MapGraspMarker& grasp : figure_.grasps) {
      const PagePoint at{x_of(static_cast<double>(grasp.column) + 0.5),
                         y_of(static_cast<double>(grasp.row) + 0.5)};
      centres.push_back(at);
      const double reach = kGraspMarkerRadius + 1.7;
      rings.push_back({at.x - reach, at.y - reach, at.x + reach, at.y + reach});
    }
    LabelPlacement placement(grown(layout_.frame, -1), rings);
    canvas_.use_font(kRankFont, true);
    std::vector<std::size_t> owner;  // the grasp of each label placed
    for (std::size_t k = 0; k < figure_.grasps.size(); ++k) {
      const std::string text = std::to_string(figure_.grasps[k].rank);
      // Up and to the right first, then turning either way: beside the ring, never on it.
      const std::vector<Label> candidates =
          canvas_.labels_around(text, centres[k].x, centres[k].y, 0.25 * M_PI, 3, kText);
      if (placement.place_first_free(candidates) ||
          placement.place_first_clear_of_labels(candidates)) {
        owner.push_back(k);
      }
    }
    // Rings from the last to the best, so that the best lies on top.
    for (std::size_t k = figure_.grasps.size(); k-- > 0;) {
      draw_grasp_marker(centres[k]);
      layout_.markers.push_back(rings[k]);
    }
    // A rank pushed out past the first ring of places is tied to its ring by a leader.
    canvas_.set_colour(kText);
    cairo_set_line_width(cairo_, kLeaderWidth);
    for (std::size_t l = 0; l < placement.labels().size(); ++l) {
      const Box& box = placement.labels()[l].box;
      const PagePoint centre = centres[owner[l]];
      if (distance_to_box(centre, box) <= kGraspMarkerRadius + kLeaderFrom) continue;
      const PagePoint middle{0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1)};
      const double length = std::hypot(middle.x - centre.x, middle.y - centre.y);
      const double start = (kGraspMarkerRadius + 1) / length;
      cairo_move_to(cairo_, centre.x + start * (middle.x - centre.x),
                    centre.y + start * (middle.y - centre.y));
      cairo_line_to(cairo_, middle.x, middle.y);
    }
    cairo_stroke(cairo_);
    for (const Label& label : placement.labels()) {
      const Box back = grown(label.box, -0.5);
      canvas_.add_rectangle(back);
      canvas_.set_colour(kWhite, 0.9);
      cairo_fill_preserve(cairo_);
      canvas_.set_colour(kText);
      cairo_set_line_width(cairo_, 0.6);
      cairo_stroke(cairo_);
      canvas_.use_font(kRankFont, true);
      canvas_.set_colour(kText);
      cairo_move_to(cairo_, label.baseline.x, label.baseline.y);
      cairo_show_text(cairo_, label.text.c_str());
      layout_.plot_labels.push_back({label.text, label.box});
    }
  }

  // The reachable boundary's band, just outside the outline, in the best outcome's colour
  // from each point (none where that is slide); short dark ticks across it where the outcome changes, so that the
  // pieces stay apart where colours do not.
  void draw_boundary(Canvas& canvas, const PageLayout& layout) {
    cairo_t* cairo = canvas.cairo();
    const auto on_page = [&](PlanarPoint p) {
      return PagePoint{layout.x_of(p.x), layout.y_of(p.y)};
    };
    std::vector<PagePoint> outline;
    for (const PlanarPoint& v : figure_.polygon.vertices) outline.push_back(on_page(v));
    cairo_save(cairo);
    // Outside the object only: the whole page less the polygon.
    cairo_new_path(cairo);
    cairo_rectangle(cairo, -1e5, -1e5, 2e5, 2e5);
    for (std::size_t i = 0; i < outline.size(); ++i) {
      if (i == 0) {
        cairo_move_to(cairo, outline[i].x, outline[i].y);
      } else {
        cairo_line_to(cairo, outline[i].x, outline[i].y);
      }
    }
    cairo_close_path(cairo);
    cairo_set_fill_rule(cairo, CAIRO_FILL_RULE_EVEN_ODD);
    cairo_clip(cairo);
    cairo_set_line_join(cairo, CAIRO_LINE_JOIN_MITER);
    cairo_set_line_cap(cairo, CAIRO_LINE_CAP_BUTT);
    cairo_set_line_width(cairo, 2 * kBoundaryBand);
    for (const figure::BoundarySegment& segment : figure_.boundary) {
      // Where every pair slides the boundary is left plain, as the grid's ground is.
      if (segment.outcome == Outcome::slide) continue;
      std::vector<PagePoint> points;
      for (const PlanarPoint& p : segment.points) points.push_back(on_page(p));
      canvas.trace_polyline(points);
      canvas.set_colour(map_cell_colour(segment.outcome));
      cairo_stroke(cairo);
    }
    // Where one piece ends and the next begins.
    cairo_set_line_width(cairo, 1.2);
    canvas.set_colour(kText);
    for (std::size_t k = 1; k < figure_.boundary.size(); ++k) {
      const std::vector<PlanarPoint>& points = figure_.boundary[k].points;
      if (points.size() < 2) continue;
      const PagePoint a = on_page(points[0]);
      const PagePoint b = on_page(points[1]);
      const double length = std::hypot(b.x - a.x, b.y - a.y);
      if (length <= 0) continue;
      const double nx = -(b.y - a.y) / length;
      const double ny = (b.x - a.x) / length;
      const double reach = kBoundaryBand + 2;
      cairo_move_to(cairo, a.x - nx * reach, a.y - ny * reach);
      cairo_line_to(cairo, a.x + nx * reach, a.y + ny * reach);
    }
    cairo_stroke(cairo);
    cairo_restore(cairo);
  }

  void draw_object_panel() {
    const Box& box = object_box_;
    const PageOptions panel{box.x1 - box.x0, box.y1 - box.y0, page_.scale, page_.document_time};
    cairo_save(cairo_);
    canvas_.clip_to(box);
    cairo_translate(cairo_, box.x0, box.y0);
    if (figure_.best_grasp) {
      const ObjectOverlay overlay = [&](Canvas& canvas, const PageLayout& layout) {
        draw_boundary(canvas, layout);
      };
      paint_object_diagram(canvas_, *figure_.best_grasp, panel, nullptr, nullptr, overlay);
    } else {
      draw_object_alone(panel);
    }
    cairo_restore(cairo_);
    layout_.labels.push_back(box);
  }

  // With no grasp to draw, the object on its support with its banded boundary, laid out as
  // the grasp diagram lays out its object (at the top, one scale, x and y), and why, under
  // it where the diagram has its caption.
  void draw_object_alone(const PageOptions& panel) {
    constexpr double kTitleRoom = 24;
    constexpr double kPadding = 26;
    constexpr double kCaptionLine = 17;
    canvas_.use_font(kCaptionFont, true);
    const std::vector<std::string> lines =
        canvas_.wrapped(figure_.object_note, panel.width - 2 * kMargin);
    const double caption = kCaptionLine * static_cast<double>(lines.size()) + 8;
    const figure::DiagramBounds& w = figure_.object_window;
    const Box room{kMargin + kPadding, kMargin + kTitleRoom + kPadding,
                   panel.width - kMargin - kPadding, panel.height - kMargin - caption - kPadding};
    const double scale =
        std::max(1e-9, std::min((room.x1 - room.x0) / (w.x_max - w.x_min),
                                (room.y1 - room.y0) / (w.y_max - w.y_min)));
    const double half_width = 0.5 * (room.x1 - room.x0) / scale;
    const double cx = 0.5 * (w.x_min + w.x_max);
    PageLayout object;
    object.frame = {room.x0, room.y0, room.x1, room.y0 + (w.y_max - w.y_min) * scale};
    object.window = {cx - half_width, w.y_min, cx + half_width, w.y_max};
    std::vector<PagePoint> outline;
    for (const PlanarPoint& v : figure_.polygon.vertices) {
      outline.push_back({object.x_of(v.x), object.y_of(v.y)});
    }
    canvas_.trace_polygon(outline);
    canvas_.set_colour(kObjectFill);
    cairo_fill(cairo_);
    // The support as the diagram draws it: a line with hatching below, across the window.
    const double y = object.y_of(figure_.support_height);
    const double x0 = object.x_of(w.x_min);
    const double x1 = object.x_of(w.x_max);
    draw_support(canvas_, y, x0, x1);
    draw_boundary(canvas_, object);
    canvas_.trace_polygon(outline);
    canvas_.set_colour(kObjectOutline);
    cairo_set_line_width(cairo_, kObjectOutlineWidth);
    cairo_set_line_join(cairo_, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cairo_);
    canvas_.use_font(kCaptionFont, true);
    double baseline = object.frame.y1 + kPadding + kCaptionLine;
    for (const std::string& line : lines) {
      canvas_.show_text(line, kMargin, baseline, 0.0, kText);
      baseline += kCaptionLine;
    }
  }

  Canvas& canvas_;
  cairo_t* cairo_;
  const figure::LiftabilityMapFigure& figure_;
  PageOptions page_;
  PageLayout layout_{};
  double top_{kMargin};
  double key_top_{kMargin};
  double right_room_{0};
  double cell_{1};
  bool with_object_{true};
  Box object_box_{};
};

}  // namespace

PageLayout paint_liftability_map(Canvas& canvas, const figure::LiftabilityMapFigure& figure,
                                 const PageOptions& page) {
  const double enlarge =
      std::max(1.0, std::min(page.width / kMapPageWidth, page.height / kMapPageHeight));
  return paint_scaled(canvas, page, enlarge, [&](const PageOptions& drawn) {
    return MapPainter(canvas, figure, drawn).draw();
  });
}

}  // namespace iglic::render
