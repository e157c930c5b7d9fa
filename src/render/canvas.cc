#include "canvas.h"

#include <algorithm>
#include <array>
#include <utility>

#include "iglic/core/angles.h"

namespace iglic::render {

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

void LabelPlacement::place_regardless(Label label) {
  occupied_.push_back(label.box);
  labels_.push_back(std::move(label));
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
  cairo_select_font_face(cairo_, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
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
    } while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0U) == 0x80U);
    if (!text.empty()) text.pop_back();  // the first byte of the character
    if (text_width(text + "\u2026") <= width) return text + "\u2026";
  }
  return text;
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

namespace {
// What a label keeps clear around its text.
constexpr double kLabelPadding = 2.0;
}  // namespace

Label Canvas::label_at(const std::string& text, double x, double y, const Rgb& colour) {
  return {text, {x, y}, grown(text_box(text, x, y), kLabelPadding), colour, font_size_,
          font_bold_};
}

Label Canvas::label_centred_on(const std::string& text, double x, double y,
                               const Rgb& colour) {
  return label_at(text, x - 0.5 * text_width(text), centred_baseline(y), colour);
}

std::vector<Label> Canvas::labels_beside(const std::string& text, double x, double y,
                                         double gap, const Rgb& colour) {
  const double width = text_width(text);
  const double middle = centred_baseline(y);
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
  for (const PagePoint& place : places) labels.push_back(label_at(text, place.x, place.y, colour));
  return labels;
}

void Canvas::paint_backdrops(std::span<const Label> labels) {
  for (const Label& label : labels) {
    set_colour(kWhite, kBackdropAlpha);
    add_rectangle(label.box);
    cairo_fill(cairo_);
  }
}

void Canvas::show_labels(std::span<const Label> labels) {
  for (const Label& label : labels) {
    use_font(label.size, label.bold);
    set_colour(label.colour);
    cairo_move_to(cairo_, label.baseline.x, label.baseline.y);
    cairo_show_text(cairo_, label.text.c_str());
  }
}

// ---- legend panel -----------------------------------------------------------------------

LegendPanel::LegendPanel(Canvas& canvas, const Box& column, double bottom,
                         std::vector<Box>& labels)
    : canvas_(canvas), column_(column), bottom_(bottom), labels_(labels), line_(column.y0 + 4) {}

bool LegendPanel::heading(const std::string& text) {
  canvas_.use_font(kLegendFont, true);
  if (!room_for(16)) return false;
  line_ += 12;
  labels_.push_back(canvas_.show_text(canvas_.fitted(text, column_.x1 - column_.x0), column_.x0,
                                      line_, 0.0, kText));
  line_ += 7;
  return true;
}

void LegendPanel::entry(const std::string& name, const std::string& description,
                        const Symbol& symbol) {
  if (!room_for(description.empty() ? 16 : 30)) {
    truncated_ = true;
    return;
  }
  // The symbol in a column of its own at the left, the text beside it.
  const double text_left = column_.x0 + 24;
  const double text_room = column_.x1 - column_.x0 - 24;
  canvas_.use_font(kLegendFont);
  line_ += 12;
  if (symbol) symbol(column_.x0 + 10, line_ - 4);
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

void LegendPanel::finish() {
  if (truncated_ && room_for(14)) {
    canvas_.use_font(kLegendDescriptionFont);
    line_ += 12;
    labels_.push_back(
        canvas_.show_text("(more than fits here)", column_.x0, line_, 0.0, kQuietText));
  }
  labels_.push_back({column_.x0, column_.y0, column_.x1, line_ + 4});
}

}  // namespace iglic::render
