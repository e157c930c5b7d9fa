#include "canvas.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "font_faces.h"
#include "iglic/core/angles.h"

namespace iglic::render {
namespace {
// The gap between a key's columns.
constexpr double kLegendColumnGap = 12;
}  // namespace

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

// ---- label placement --------------------------------------------------------------------

LabelPlacement::LabelPlacement(const Box& bounds, std::vector<Box> occupied)
    : bounds_(bounds), occupied_(std::move(occupied)) {}

bool LabelPlacement::is_free(const Box& box) const {
  if (!contains(bounds_, box)) return false;
  return std::none_of(occupied_.begin(), occupied_.end(),
                      [&](const Box& other) { return overlaps(box, other); });
}

bool LabelPlacement::place_first_free(std::span<const Label> candidates,
                                      const std::function<bool(const Label&)>& acceptable) {
  const auto chosen = std::find_if(candidates.begin(), candidates.end(), [&](const Label& label) {
    return is_free(label.box) && (!acceptable || acceptable(label));
  });
  if (chosen == candidates.end()) return false;
  place_regardless(*chosen);
  return true;
}

bool LabelPlacement::place_first_clear_of_labels(
    std::span<const Label> candidates, const std::function<bool(const Label&)>& acceptable) {
  const auto clear = [&](const Label& label) {
    return contains(bounds_, label.box) &&
           std::none_of(labels_.begin(), labels_.end(),
                        [&](const Label& placed) { return overlaps(label.box, placed.box); });
  };
  const auto chosen = std::find_if(candidates.begin(), candidates.end(), [&](const Label& label) {
    return clear(label) && (!acceptable || acceptable(label));
  });
  if (chosen == candidates.end()) return false;
  place_regardless(*chosen);
  return true;
}

void LabelPlacement::place_regardless(Label label) {
  occupied_.push_back(label.box);
  labels_.push_back(std::move(label));
}

// ---- segments ---------------------------------------------------------------------------

bool crosses(const PageSegment& a, const PageSegment& b) {
  // Each segment's ends on opposite sides of the other's line, or on it.
  const auto side = [](PagePoint p, PagePoint q, PagePoint r) {
    const double cross = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    return (cross > 0) - (cross < 0);
  };
  const int c = side(a.from, a.to, b.from);
  const int d = side(a.from, a.to, b.to);
  const int e = side(b.from, b.to, a.from);
  const int f = side(b.from, b.to, a.to);
  if (c * d > 0 || e * f > 0) return false;
  if (c == 0 && d == 0) {  // on one line: do they overlap?
    return std::max(std::min(a.from.x, a.to.x), std::min(b.from.x, b.to.x)) <=
               std::min(std::max(a.from.x, a.to.x), std::max(b.from.x, b.to.x)) &&
           std::max(std::min(a.from.y, a.to.y), std::min(b.from.y, b.to.y)) <=
               std::min(std::max(a.from.y, a.to.y), std::max(b.from.y, b.to.y));
  }
  return true;
}

bool crosses(const PageSegment& segment, const Box& box) {
  // Liang and Barsky: clip the segment's parameter range to each slab of the box.
  const double dx = segment.to.x - segment.from.x;
  const double dy = segment.to.y - segment.from.y;
  double enter = 0.0;
  double leave = 1.0;
  const auto clip = [&](double direction, double start, double low, double high) {
    if (direction == 0.0) return start >= low && start <= high;
    double t0 = (low - start) / direction;
    double t1 = (high - start) / direction;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    return enter <= leave;
  };
  return clip(dx, segment.from.x, box.x0, box.x1) && clip(dy, segment.from.y, box.y0, box.y1);
}

double distance_to_box(PagePoint point, const Box& box) {
  return std::hypot(point.x - std::clamp(point.x, box.x0, box.x1),
                    point.y - std::clamp(point.y, box.y0, box.y1));
}

double distance_to_segment(PagePoint point, const PageSegment& segment) {
  const double dx = segment.to.x - segment.from.x;
  const double dy = segment.to.y - segment.from.y;
  const double length2 = dx * dx + dy * dy;
  const double t =
      length2 == 0.0
          ? 0.0
          : std::clamp(
                ((point.x - segment.from.x) * dx + (point.y - segment.from.y) * dy) / length2, 0.0,
                1.0);
  return std::hypot(segment.from.x + t * dx - point.x, segment.from.y + t * dy - point.y);
}

SegmentIndex::SegmentIndex(const Box& bounds, double cell)
    : bounds_(bounds),
      cell_(cell),
      columns_(static_cast<std::size_t>(std::max(1.0, std::ceil((bounds.x1 - bounds.x0) / cell)))),
      rows_(static_cast<std::size_t>(std::max(1.0, std::ceil((bounds.y1 - bounds.y0) / cell)))),
      cells_(columns_ * rows_) {}

SegmentIndex::CellRange SegmentIndex::cells_of(const Box& box) const {
  const auto cell = [&](double at, double origin, std::size_t count) {
    const double index = std::floor((at - origin) / cell_);
    return static_cast<std::size_t>(std::clamp(index, 0.0, static_cast<double>(count - 1)));
  };
  return {cell(box.x0, bounds_.x0, columns_), cell(box.y0, bounds_.y0, rows_),
          cell(box.x1, bounds_.x0, columns_), cell(box.y1, bounds_.y0, rows_)};
}

void SegmentIndex::add(const PageSegment& segment, std::size_t owner) {
  const std::size_t index = pieces_.size();
  pieces_.push_back({segment, owner});
  const Box reach{std::min(segment.from.x, segment.to.x), std::min(segment.from.y, segment.to.y),
                  std::max(segment.from.x, segment.to.x), std::max(segment.from.y, segment.to.y)};
  const CellRange range = cells_of(reach);
  for (std::size_t row = range.row0; row <= range.row1; ++row) {
    for (std::size_t column = range.column0; column <= range.column1; ++column) {
      cells_[row * columns_ + column].push_back(index);
    }
  }
}

void SegmentIndex::add_polyline(std::span<const PagePoint> points, std::size_t owner) {
  for (std::size_t i = 1; i < points.size(); ++i) add({points[i - 1], points[i]}, owner);
}

bool SegmentIndex::crosses_any(const Box& box, std::size_t except) const {
  const CellRange range = cells_of(box);
  for (std::size_t row = range.row0; row <= range.row1; ++row) {
    for (std::size_t column = range.column0; column <= range.column1; ++column) {
      for (const std::size_t index : cells_[row * columns_ + column]) {
        const Piece& piece = pieces_[index];
        if (piece.owner != except && crosses(piece.segment, box)) return true;
      }
    }
  }
  return false;
}

double SegmentIndex::nearest(PagePoint point, std::size_t owner, bool of_owner) const {
  // Only the cells within kNearby of the point: a label's line is close by, or none is.
  const Box near{point.x - kNearby, point.y - kNearby, point.x + kNearby, point.y + kNearby};
  const CellRange range = cells_of(near);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t row = range.row0; row <= range.row1; ++row) {
    for (std::size_t column = range.column0; column <= range.column1; ++column) {
      for (const std::size_t index : cells_[row * columns_ + column]) {
        const Piece& piece = pieces_[index];
        if ((piece.owner == owner) != of_owner) continue;
        nearest = std::min(nearest, distance_to_segment(point, piece.segment));
      }
    }
  }
  return nearest <= kNearby ? nearest : std::numeric_limits<double>::infinity();
}

double SegmentIndex::distance_to(PagePoint point, std::size_t owner) const {
  return nearest(point, owner, true);
}

double SegmentIndex::distance_to_others(PagePoint point, std::size_t owner) const {
  return nearest(point, owner, false);
}

// ---- canvas -----------------------------------------------------------------------------

Canvas::Canvas(cairo_t* cairo) : cairo_(cairo) {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cairo_, options);
  cairo_font_options_destroy(options);
}

void Canvas::set_colour(const Rgb& colour, double alpha) {
  cairo_set_source_rgba(cairo_, colour.red, colour.green, colour.blue, alpha);
}

void Canvas::set_dashes(std::span<const double> dashes) {
  cairo_set_dash(cairo_, dashes.data(), static_cast<int>(dashes.size()), 0.0);
}

void Canvas::use_font(double size, bool bold) {
  cairo_set_font_face(cairo_, font_face(bold));
  cairo_set_font_size(cairo_, size);
  font_size_ = size;
  font_bold_ = bold;
}

cairo_font_extents_t Canvas::font_extents() {
  cairo_font_extents_t font;
  cairo_font_extents(cairo_, &font);
  return font;
}

double Canvas::text_width(const std::string& text) {
  cairo_text_extents_t extents;
  cairo_text_extents(cairo_, text.c_str(), &extents);
  return extents.x_advance;
}

Box Canvas::text_box(const std::string& text, double x, double y) {
  const cairo_font_extents_t font = font_extents();
  cairo_text_extents_t extents;
  cairo_text_extents(cairo_, text.c_str(), &extents);
  return {x + std::min(0.0, extents.x_bearing), y - font.ascent,
          x + std::max(extents.x_advance, extents.x_bearing + extents.width), y + font.descent};
}

std::string Canvas::fitted(std::string text, double width) {
  if (text_width(text) <= width) return text;
  while (!text.empty()) {
    do {
      text.pop_back();
    } while (!text.empty() && is_utf8_continuation(text.back()));
    if (!text.empty()) text.pop_back();  // the first byte of the character
    if (text_width(text + "\u2026") <= width) return text + "\u2026";
  }
  return text;
}

std::string Canvas::fitted_in_middle(const std::string& text, double width) {
  if (text_width(text) <= width) return text;
  // Whole UTF-8 characters from the end while they take at most two fifths of the width.
  std::size_t tail_start = text.size();
  while (tail_start > 0) {
    std::size_t start = tail_start - 1;
    while (start > 0 && is_utf8_continuation(text[start])) --start;
    if (text_width(text.substr(start)) > 0.4 * width) break;
    tail_start = start;
  }
  const std::string tail = text.substr(tail_start);
  const std::string head = fitted(text.substr(0, tail_start), width - text_width(tail));
  return head + tail;  // the head ends in the ellipsis
}

double Canvas::centred_baseline(double y) {
  const cairo_font_extents_t font = font_extents();
  return y + 0.5 * (font.ascent - font.descent);
}

Box Canvas::show_text(const std::string& text, double x, double y, double align,
                      const Rgb& colour) {
  const double left = x - align * text_width(text);
  const Box box = text_box(text, left, y);
  set_colour(colour);
  cairo_move_to(cairo_, left, y);
  cairo_show_text(cairo_, text.c_str());
  return box;
}

std::vector<std::string> Canvas::wrapped(const std::string& text, double width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(' ', start), text.size());
    const std::string word = text.substr(start, end - start);
    start = end + 1;
    if (word.empty()) continue;
    const std::string longer = line.empty() ? word : line + " " + word;
    if (text_width(longer) <= width) {
      line = longer;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    line = fitted(word, width);
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

void Canvas::trace_polyline(std::span<const PagePoint> points) {
  cairo_new_path(cairo_);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0) {
      cairo_move_to(cairo_, points[i].x, points[i].y);
    } else {
      cairo_line_to(cairo_, points[i].x, points[i].y);
    }
  }
}

void Canvas::trace_polygon(std::span<const PagePoint> points) {
  trace_polyline(points);
  cairo_close_path(cairo_);
}

void Canvas::add_rectangle(const Box& box) {
  cairo_rectangle(cairo_, box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
}

void Canvas::clip_to(const Box& box) {
  add_rectangle(box);
  cairo_clip(cairo_);
}

namespace {

// The head of an arrow with its point at `tip`, coming from `base`, `half_width` either
// side of its axis.
void trace_arrow_head(cairo_t* cairo, PagePoint base, PagePoint tip, double half_width) {
  const double length = std::hypot(tip.x - base.x, tip.y - base.y);
  const double across_x = -(tip.y - base.y) / length * half_width;
  const double across_y = (tip.x - base.x) / length * half_width;
  cairo_new_path(cairo);
  cairo_move_to(cairo, tip.x, tip.y);
  cairo_line_to(cairo, base.x + across_x, base.y + across_y);
  cairo_line_to(cairo, base.x - across_x, base.y - across_y);
  cairo_close_path(cairo);
}

// An arrow's head no longer than this share of the arrow, so a short one keeps a shaft.
constexpr double kLongestHeadShare = 0.6;
// The shaft stops this far into the head, hidden under it, so that no gap shows.
constexpr double kShaftIntoHead = 0.2;

}  // namespace

void Canvas::paint_arrow(const std::function<void()>& trace_shaft, PagePoint base, PagePoint tip,
                         double half_width, const ArrowStyle& style, const Rgb& colour,
                         std::span<const double> dashes) {
  if (style.hollow) {
    // Square caps close the tail: the outline's reaches past the white inside's by exactly
    // the outline's width.
    cairo_save(cairo_);
    cairo_set_line_cap(cairo_, CAIRO_LINE_CAP_SQUARE);
  }
  if (style.halo_width > 0) {
    set_colour(kWhite, kHaloAlpha);
    cairo_set_line_width(cairo_, style.line_width + 2 * style.halo_width);
    trace_shaft();
    cairo_stroke(cairo_);
    trace_arrow_head(cairo_, base, tip, half_width);
    cairo_set_line_width(cairo_, 2 * style.halo_width);
    cairo_stroke(cairo_);
  }
  set_colour(colour);
  cairo_set_line_width(cairo_, style.line_width);
  set_dashes(dashes);
  trace_shaft();
  cairo_stroke(cairo_);
  set_dashes({});
  if (!style.hollow) {
    trace_arrow_head(cairo_, base, tip, half_width);
    cairo_fill(cairo_);
    return;
  }
  // The white inside, then the head over the shaft's end, outlined.
  set_colour(kWhite);
  cairo_set_line_width(cairo_, style.line_width - 2 * kHollowArrowOutline);
  trace_shaft();
  cairo_stroke(cairo_);
  trace_arrow_head(cairo_, base, tip, half_width);
  cairo_fill_preserve(cairo_);
  set_colour(colour);
  cairo_set_line_width(cairo_, kHollowArrowOutline);
  cairo_stroke(cairo_);
  cairo_restore(cairo_);
}

void Canvas::draw_arrow(PagePoint tail, PagePoint tip, const ArrowStyle& style,
                        const Rgb& colour, std::span<const double> dashes) {
  const double length = std::hypot(tip.x - tail.x, tip.y - tail.y);
  if (length == 0.0) return;
  const double ux = (tip.x - tail.x) / length;
  const double uy = (tip.y - tail.y) / length;
  const double head = std::min(style.head_length, kLongestHeadShare * length);
  const double half_width = 0.5 * style.head_width * head / style.head_length;
  const PagePoint base{tip.x - head * ux, tip.y - head * uy};
  const PagePoint shaft_end{base.x + kShaftIntoHead * head * ux,
                            base.y + kShaftIntoHead * head * uy};
  const auto trace_shaft = [&] {
    cairo_new_path(cairo_);
    cairo_move_to(cairo_, tail.x, tail.y);
    cairo_line_to(cairo_, shaft_end.x, shaft_end.y);
  };
  paint_arrow(trace_shaft, base, tip, half_width, style, colour, dashes);
}

void Canvas::draw_arc_arrow(PagePoint centre, double radius, double from, double to,
                            const ArrowStyle& style, const Rgb& colour,
                            std::span<const double> dashes) {
  const double sweep = std::abs(to - from);
  if (radius <= 0.0 || sweep == 0.0) return;
  const double sense = to > from ? 1.0 : -1.0;
  const double head = std::min(style.head_length, kLongestHeadShare * radius * sweep);
  const double half_width = 0.5 * style.head_width * head / style.head_length;
  const double head_angle = head / radius;
  // Page y runs down: the angle theta counter-clockwise as seen is Cairo's -theta.
  const auto at = [&](double angle) {
    return PagePoint{centre.x + radius * std::cos(angle), centre.y - radius * std::sin(angle)};
  };
  const double shaft_end = to - sense * (1.0 - kShaftIntoHead) * head_angle;
  const auto trace_shaft = [&] {
    cairo_new_path(cairo_);
    if (sense > 0) {
      cairo_arc_negative(cairo_, centre.x, centre.y, radius, -from, -shaft_end);
    } else {
      cairo_arc(cairo_, centre.x, centre.y, radius, -from, -shaft_end);
    }
  };
  const PagePoint tip = at(to);
  const PagePoint base = at(to - sense * head_angle);
  paint_arrow(trace_shaft, base, tip, half_width, style, colour, dashes);
}

void Canvas::trace_marker(Shape shape, double x, double y, double size) {
  const double s = size;
  switch (shape) {
    case Shape::square:
      cairo_rectangle(cairo_, x - 0.85 * s, y - 0.85 * s, 1.7 * s, 1.7 * s);
      break;
    case Shape::triangle_left:
    case Shape::triangle_right: {
      const double d = shape == Shape::triangle_left ? 1.0 : -1.0;
      cairo_move_to(cairo_, x - d * 1.15 * s, y);
      cairo_line_to(cairo_, x + d * 0.85 * s, y - 1.1 * s);
      cairo_line_to(cairo_, x + d * 0.85 * s, y + 1.1 * s);
      cairo_close_path(cairo_);
      break;
    }
    case Shape::diamond:
      cairo_move_to(cairo_, x, y - 1.2 * s);
      cairo_line_to(cairo_, x + 1.05 * s, y);
      cairo_line_to(cairo_, x, y + 1.2 * s);
      cairo_line_to(cairo_, x - 1.05 * s, y);
      cairo_close_path(cairo_);
      break;
    case Shape::circle:
      cairo_new_sub_path(cairo_);
      cairo_arc(cairo_, x, y, 0.95 * s, 0.0, kTwoPi);
      cairo_close_path(cairo_);
      break;
    case Shape::cross:
      cairo_move_to(cairo_, x - s, y - s);
      cairo_line_to(cairo_, x + s, y + s);
      cairo_move_to(cairo_, x + s, y - s);
      cairo_line_to(cairo_, x - s, y + s);
      break;
  }
}

void Canvas::paint_marker_path(Shape shape, const Rgb& colour, double size,
                               double outline_width) {
  set_colour(colour);
  if (shape == Shape::cross) {
    cairo_set_line_width(cairo_, std::max(1.0, 0.35 * size));
    cairo_stroke(cairo_);
    return;
  }
  if (outline_width == 0.0) {
    cairo_fill(cairo_);
    return;
  }
  cairo_fill_preserve(cairo_);
  set_colour(kMarkerOutline);
  cairo_set_line_width(cairo_, outline_width);
  cairo_stroke(cairo_);
}

void Canvas::draw_marker(Shape shape, double x, double y, double size, const Rgb& colour,
                         double outline_width) {
  cairo_new_path(cairo_);
  trace_marker(shape, x, y, size);
  paint_marker_path(shape, colour, size, outline_width);
}

// ---- labels -----------------------------------------------------------------------------

Label Canvas::label_at(const std::string& text, double x, double y, const Rgb& colour) {
  return {text, {x, y}, grown(text_box(text, x, y), kLabelPadding), colour, font_size_,
          font_bold_};
}

namespace {
// A text measured once, for the many places a label of it may go: measuring is most of
// the cost of placing labels.
struct MeasuredText {
  Box at_origin{};  // its text_box with the left end of the baseline at (0, 0)
  double width{};
  double centring{};  // what centred_baseline adds to y
};

MeasuredText measure(Canvas& canvas, const std::string& text) {
  const cairo_font_extents_t font = canvas.font_extents();
  return {canvas.text_box(text, 0, 0), canvas.text_width(text), 0.5 * (font.ascent - font.descent)};
}

Label label_of(const MeasuredText& measured, const std::string& text, double x, double y,
               const Rgb& colour, double size, bool bold) {
  const Box& b = measured.at_origin;
  const Box box{x + b.x0, y + b.y0, x + b.x1, y + b.y1};
  return {text, {x, y}, grown(box, kLabelPadding), colour, size, bold};
}
}  // namespace

Label Canvas::label_centred_on(const std::string& text, double x, double y,
                               const Rgb& colour) {
  return label_at(text, x - 0.5 * text_width(text), centred_baseline(y), colour);
}

std::vector<Label> Canvas::labels_beside(const std::string& text, double x, double y,
                                         double gap, const Rgb& colour) {
  const MeasuredText measured = measure(*this, text);
  const double width = measured.width;
  const double middle = y + measured.centring;
  // Above, the baseline sits about the label font's descent over the gap, below about its
  // ascent under it; the column's rows are a padded label's height apart.
  std::vector<PagePoint> places{{x + gap, middle},
                                {x - gap - width, middle},
                                {x - 0.5 * width, y - gap - 3},
                                {x - 0.5 * width, y + gap + 11}};
  for (int step = 1; step <= 6; ++step) {
    for (const double sign : {1.0, -1.0}) {
      const double dy = sign * step * 17.0;
      places.push_back({x + gap, middle + dy});
      places.push_back({x - gap - width, middle + dy});
    }
  }
  std::vector<Label> labels;
  labels.reserve(places.size());
  for (const PagePoint& place : places) {
    labels.push_back(label_of(measured, text, place.x, place.y, colour, font_size_, font_bold_));
  }
  return labels;
}

namespace {
// A label of measured text whose box's nearest point is `reach` from (x, y) in the
// direction `angle` (radians, counter-clockwise as seen on the page): the box slides along
// it, to one side past the diagonals and centred straight on. Centring it on a line
// through the point instead would swing a wide box back over the point at the diagonals,
// onto whatever the point lies on.
Label label_toward(const MeasuredText& measured, double height, const std::string& text, double x,
                   double y, double angle, double reach, const Rgb& colour, double size,
                   bool bold) {
  const double ux = std::cos(angle);
  const double uy = -std::sin(angle);
  const auto side = [](double u) { return std::clamp(u * std::sqrt(2.0), -1.0, 1.0); };
  // Centred there, as label_centred_on places it.
  const double centre_x = x + reach * ux + 0.5 * measured.width * side(ux);
  const double centre_y = y + reach * uy + 0.5 * height * side(uy);
  return label_of(measured, text, centre_x - 0.5 * measured.width, centre_y + measured.centring,
                  colour, size, bold);
}
}  // namespace

std::vector<Label> Canvas::labels_around(const std::string& text, double x, double y,
                                         double direction, double gap, const Rgb& colour) {
  const MeasuredText measured = measure(*this, text);
  const cairo_font_extents_t font = font_extents();
  const double height = font.ascent + font.descent;
  // Farther out in steps that grow, so that a crowded point still finds room nearby.
  static constexpr std::array<double, kLabelRings> kFarther{0, 10, 24, 42, 66};
  std::vector<Label> labels;
  labels.reserve(kLabelsPerRing * kLabelRings);
  for (const double farther : kFarther) {
    for (int turn = 0; turn <= 8; ++turn) {
      for (const double sign : {1.0, -1.0}) {
        if ((turn == 0 || turn == 8) && sign < 0) continue;
        labels.push_back(label_toward(measured, height, text, x, y,
                                      direction + sign * turn * kPi / 8, gap + farther, colour,
                                      font_size_, font_bold_));
      }
    }
  }
  return labels;
}

std::vector<Label> Canvas::labels_beside_curve(const std::string& text,
                                               std::span<const PagePoint> curve, PagePoint anchor,
                                               double gap, const Rgb& colour) {
  std::vector<Label> labels;
  if (curve.size() < 2) return labels;
  // The curve's direction at the anchor, from the samples either side of the nearest.
  const auto distance2 = [&](PagePoint p) {
    return (p.x - anchor.x) * (p.x - anchor.x) + (p.y - anchor.y) * (p.y - anchor.y);
  };
  const auto nearest = std::min_element(curve.begin(), curve.end(), [&](PagePoint a, PagePoint b) {
    return distance2(a) < distance2(b);
  });
  const auto index = static_cast<std::size_t>(nearest - curve.begin());
  const PagePoint& before = curve[index == 0 ? 0 : index - 1];
  const PagePoint& after = curve[std::min(index + 1, curve.size() - 1)];
  // Across the curve, as an angle counter-clockwise as seen (page y runs down).
  const double across = std::atan2(after.x - before.x, after.y - before.y);
  const MeasuredText measured = measure(*this, text);
  const cairo_font_extents_t font = font_extents();
  const double height = font.ascent + font.descent;
  // Straight across on either side, then turned an eighth of pi either way; then the same
  // 10 farther off, as labels_around's first two rings.
  for (const double farther : {0.0, 10.0}) {
    for (const double side : {0.0, kPi}) {
      for (const double turn : {0.0, kPi / 8, -kPi / 8}) {
        labels.push_back(label_toward(measured, height, text, anchor.x, anchor.y,
                                      across + side + turn, gap + farther, colour, font_size_,
                                      font_bold_));
      }
    }
  }
  return labels;
}

void Canvas::show_labels(std::span<const Label> labels, double halo_width, double halo_alpha) {
  const bool any_halo =
      std::any_of(labels.begin(), labels.end(), [](const Label& label) { return label.halo; });
  if (!any_halo) {
    // Nothing to lighten.
  } else if (cairo_surface_get_type(cairo_get_target(cairo_)) == CAIRO_SURFACE_TYPE_IMAGE) {
    // Pixels: the halos opaque in a group of their own, each its text drawn again a little
    // off in eight directions (an outline of half the halo's width, at a fraction of the
    // cost of rasterising the glyphs' stroked outlines), then the group painted translucent
    // at once, so that where neighbouring glyphs' halos overlap they do not whiten twice.
    cairo_push_group(cairo_);
    set_colour(kWhite);
    const double reach = 0.5 * halo_width;
    const double diagonal = reach * std::sqrt(0.5);
    const std::array<PagePoint, 8> offsets{{{reach, 0},
                                            {-reach, 0},
                                            {0, reach},
                                            {0, -reach},
                                            {diagonal, diagonal},
                                            {-diagonal, diagonal},
                                            {diagonal, -diagonal},
                                            {-diagonal, -diagonal}}};
    for (const Label& label : labels) {
      if (!label.halo) continue;
      use_font(label.size, label.bold);
      for (const PagePoint& offset : offsets) {
        cairo_move_to(cairo_, label.baseline.x + offset.x, label.baseline.y + offset.y);
        cairo_show_text(cairo_, label.text.c_str());
      }
    }
    cairo_pop_group_to_source(cairo_);
    cairo_paint_with_alpha(cairo_, halo_alpha);
  } else {
    // SVG and PDF: each halo one stroked outline of its glyphs, a path rather than more
    // copies of the text, so that a PDF's text reads once when searched or copied.
    cairo_save(cairo_);
    cairo_set_line_join(cairo_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_width(cairo_, halo_width);
    set_colour(kWhite, halo_alpha);
    for (const Label& label : labels) {
      if (!label.halo) continue;
      use_font(label.size, label.bold);
      cairo_new_path(cairo_);
      cairo_move_to(cairo_, label.baseline.x, label.baseline.y);
      cairo_text_path(cairo_, label.text.c_str());
      cairo_stroke(cairo_);
    }
    cairo_restore(cairo_);
  }
  for (const Label& label : labels) {
    use_font(label.size, label.bold);
    set_colour(label.colour);
    cairo_move_to(cairo_, label.baseline.x, label.baseline.y);
    cairo_show_text(cairo_, label.text.c_str());
  }
}

PageLayout paint_scaled(Canvas& canvas, const PageOptions& page, double factor,
                        const std::function<PageLayout(const PageOptions& drawn)>& paint) {
  PageOptions drawn = page;
  drawn.width /= factor;
  drawn.height /= factor;
  cairo_save(canvas.cairo());
  cairo_scale(canvas.cairo(), factor, factor);
  PageLayout layout = paint(drawn);
  cairo_restore(canvas.cairo());
  const auto scaled = [&](const Box& box) {
    return Box{box.x0 * factor, box.y0 * factor, box.x1 * factor, box.y1 * factor};
  };
  layout.frame = scaled(layout.frame);
  for (Box& box : layout.labels) box = scaled(box);
  for (PlacedText& text : layout.plot_labels) text.box = scaled(text.box);
  for (Box& box : layout.markers) box = scaled(box);
  return layout;
}

// ---- legend panel -----------------------------------------------------------------------

LegendPanel::LegendPanel(Canvas& canvas, const Box& column, double bottom,
                         std::vector<Box>& labels, std::size_t columns)
    : canvas_(canvas),
      column_(column),
      bottom_(bottom),
      labels_(labels),
      line_(column.y0 + 4),
      columns_(std::max<std::size_t>(1, columns)),
      width_((column.x1 - column.x0 - kLegendColumnGap * static_cast<double>(columns_ - 1)) /
             static_cast<double>(columns_)),
      left_(column.x0),
      entries_top_(column.y0 + 4),
      lowest_(column.y0 + 4) {}

bool LegendPanel::next_column() {
  if (current_ + 1 >= columns_) return false;
  lowest_ = std::max(lowest_, line_);
  ++current_;
  left_ = column_.x0 + static_cast<double>(current_) * (width_ + kLegendColumnGap);
  line_ = entries_top_;
  return true;
}

bool LegendPanel::heading(const std::string& text, double first_entry) {
  canvas_.use_font(kLegendFont, true);
  if (!room_for(first_entry > 0 ? kHeadingHeight + first_entry : 16)) {
    if (first_entry > 0) {
      truncated_ = true;
      left_out_.push_back(text);
    }
    return false;
  }
  line_ += 12;
  labels_.push_back(canvas_.show_text(canvas_.fitted(text, column_.x1 - column_.x0), column_.x0,
                                      line_, 0.0, kText));
  line_ += 7;
  entries_top_ = line_;
  return true;
}

void LegendPanel::entry(const std::string& name, const std::string& description,
                        const Symbol& symbol) {
  const double height = description.empty() ? 16 : 30;
  if (!room_for(height) && !(next_column() && room_for(height))) {
    truncated_ = true;
    left_out_.push_back(name);
    return;
  }
  shown_.push_back(name);
  // The symbol in a column of its own at the left, the text beside it.
  const double text_left = left_ + kTextIndent;
  const double text_room = width_ - kTextIndent;
  canvas_.use_font(kLegendFont);
  line_ += 12;
  if (symbol) symbol(left_ + 10, line_ - 4);
  labels_.push_back(
      canvas_.show_text(canvas_.fitted(name, text_room), text_left, line_, 0.0, kText));
  if (!description.empty()) {
    line_ += 13;
    canvas_.use_font(kLegendDescriptionFont);
    labels_.push_back(canvas_.show_text(canvas_.fitted(description, text_room), text_left,
                                        line_, 0.0, kQuietText));
  }
  line_ += 5;
}

double LegendPanel::note_height(Canvas& canvas, const std::string& text, double width) {
  canvas.use_font(kLegendDescriptionFont);
  return 12.0 * static_cast<double>(canvas.wrapped(text, width).size()) + 3;
}

double LegendPanel::keyed_entry_height(Canvas& canvas, const std::string& text, double width,
                                       std::size_t lines) {
  canvas.use_font(kLegendFont);
  const std::size_t used = std::min(lines, canvas.wrapped(text, width - kTextIndent).size());
  return 13.0 * static_cast<double>(used) + 4;
}

void LegendPanel::note(const std::string& text) {
  const double height = note_height(canvas_, text, width_);
  canvas_.use_font(kLegendDescriptionFont);
  const std::vector<std::string> lines = canvas_.wrapped(text, width_);
  if (!room_for(height) && !(next_column() && room_for(height))) {
    truncated_ = true;
    left_out_.push_back(text);
    return;
  }
  shown_.push_back(text);
  for (const std::string& line : lines) {
    line_ += 12;
    labels_.push_back(canvas_.show_text(line, left_, line_, 0.0, kQuietText));
  }
  line_ += 3;
}

void LegendPanel::keyed_entry(const std::string& key, const std::string& text,
                              std::size_t most_lines) {
  const double text_room = width_ - kTextIndent;
  canvas_.use_font(kLegendFont);
  std::vector<std::string> lines = canvas_.wrapped(text, text_room);
  most_lines = std::max<std::size_t>(1, most_lines);
  if (lines.size() > most_lines) {
    // The last line kept runs on into the first left off, cut short where it fits.
    std::string last = lines[most_lines - 1];
    for (std::size_t i = most_lines; i < lines.size(); ++i) last += " " + lines[i];
    lines.resize(most_lines);
    lines.back() = canvas_.fitted_in_middle(last, text_room);
  }
  const double height = keyed_entry_height(canvas_, text, width_, most_lines);
  if (!room_for(height) && !(next_column() && room_for(height))) {
    truncated_ = true;
    left_out_.push_back(text);
    return;
  }
  shown_.push_back(text);
  line_ += 12;
  canvas_.use_font(kLegendFont, true);
  labels_.push_back(canvas_.show_text(key, left_ + 10, line_, 0.5, kText));
  canvas_.use_font(kLegendFont);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) line_ += 13;
    labels_.push_back(canvas_.show_text(lines[i], left_ + kTextIndent, line_, 0.0, kText));
  }
  line_ += 5;
}

void LegendPanel::finish() {
  if (truncated_ && room_for(14)) {
    canvas_.use_font(kLegendDescriptionFont);
    line_ += 12;
    labels_.push_back(
        canvas_.show_text("(more than fits here)", left_, line_, 0.0, kQuietText));
  }
  lowest_ = std::max(lowest_, line_);
  labels_.push_back({column_.x0, column_.y0, column_.x1, lowest_ + 4});
}

}  // namespace iglic::render
