#include "object_diagram_painter.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "canvas.h"
#include "chart_inset_painter.h"
#include "diagram_symbols.h"
#include "object_diagram_painting.h"
#include "style.h"

namespace iglic::render {
namespace {

// The page: its margin, the title's row, the gap between the object and the panel, the
// line heights of the caption and the notes, and the most of the height they may take.
constexpr double kMargin = 10;
constexpr double kTitleRoom = 24;
constexpr double kPanelGap = 16;
constexpr double kCaptionLine = 17;
constexpr double kNoteLine = 14;
constexpr double kMostCaptionShare = 0.4;
// The caption's outcome symbol, in a column of its own at the left, and its size.
constexpr double kSymbolRoom = 20;
constexpr double kSymbolSize = 5;
// The chart panel's square: as wide as the panel, with room for its heading and ticks.
constexpr double kInsetExtraHeight = 40;
// A page this much taller than wide puts the panel under the caption, the chart beside its
// key: beside the object, the panel would leave it a narrow strip of a tall page.
constexpr double kPortraitAspect = 1.25;
// The least room the object and its caption need beside the panel, and the least height of
// the drawing above the caption under a portrait page's panel; with less, the panel goes.
constexpr double kNarrowestDrawing = 180;
constexpr double kShortestDrawing = 120;
// A page narrower or lower than this is compact: the caption in the notes' size, the notes
// in less of the height, and less padding about the drawing, so that the object keeps
// room to be seen on the smallest pages.
constexpr double kCompactPage = 300;
constexpr double kCompactCaptionShare = 0.2;
constexpr double kCompactPadding = 14;
// The key's columns where it goes beside the chart or across a portrait page: their width,
// the gap between them (as LegendPanel's), and how many at most.
constexpr double kKeyColumnWidth = 150;
constexpr double kKeyColumnGap = 12;
constexpr std::size_t kMostKeyColumns = 3;
// A column beside a portrait page's chart narrower than this would cut the key's names
// short: the key goes under the chart instead.
constexpr double kNarrowestKeyColumn = 120;

// Whether a page puts the panel under the caption (see kPortraitAspect).
bool is_portrait(const PageOptions& page) { return page.height > kPortraitAspect * page.width; }

// The chart's square in the panel: on a portrait page half the width, beside the key;
// otherwise kPanelShare of the width.
double chart_side_for(const PageOptions& page, bool portrait) {
  return portrait ? std::clamp(0.5 * (page.width - 2 * kMargin - kPanelGap), kNarrowestPanel,
                               kWidestPanel)
                  : std::clamp(kPanelShare * page.width, kNarrowestPanel, kWidestPanel);
}

}  // namespace

PageLayout ObjectDiagramPainter::draw() {
  canvas_.set_colour(kWhite);
  cairo_paint(cairo_);
  draw_title();
  cairo_save(cairo_);
  canvas_.clip_to(area_);
  draw_object();
  if (overlay_ != nullptr && *overlay_) (*overlay_)(canvas_, layout_);
  draw_motion();
  draw_forces();
  draw_markers();
  place_labels();
  cairo_restore(cairo_);
  draw_caption();
  if (with_panel_) draw_panel();
  return layout_;
}

void ObjectDiagramPainter::lay_out_page() {
  const double top = kMargin + (diagram_.title.empty() ? 0 : kTitleRoom);
  double right = page_.width - kMargin;
  double below = 0;  // the panel's room under the caption, on a portrait page
  with_panel_ = diagram_.chart && panel_fits(top);
  compact_ = std::min(page_.width, page_.height) < kCompactPage;
  const double padding = compact_ ? kCompactPadding : kDiagramPadding;
  portrait_ = with_panel_ && is_portrait(page_);
  if (portrait_) {
    chart_side_ = chart_side_for(page_, true);
    below = kPanelGap + chart_side_ + kInsetExtraHeight;
  } else if (with_panel_) {
    chart_side_ = chart_side_for(page_, false);
    right = lay_out_side_panel(top) - kPanelGap;
  }
  const double caption = caption_height(right - kMargin, top);
  const double bottom = page_.height - kMargin - below - caption;
  area_ = {kMargin, top, right, std::max(top + 40, bottom)};
  // Half the widest name at the sides, so that a name beside a contact at the drawing's
  // edge fits there more often.
  canvas_.use_font(kDiagramNameFont);
  double widest = 0;
  for (const figure::DiagramLabel& label : diagram_.labels) {
    if (label.kind == figure::LabelKind::name) {
      widest = std::max(widest, canvas_.text_width(label.text));
    }
  }
  const double side = std::clamp(0.5 * widest, padding, kMostSidePadding * (area_.x1 - area_.x0));
  const Box room{area_.x0 + side, area_.y0 + padding, area_.x1 - side, area_.y1 - padding};
  const figure::DiagramBounds& w = diagram_.window;
  const double room_width = std::max(1.0, room.x1 - room.x0);
  const double room_height = std::max(1.0, room.y1 - room.y0);
  // One scale for x and y. The drawing sits at the top of its room with the caption
  // right under it, and the window widens to the room's width.
  scale_ = std::min(room_width / (w.x_max - w.x_min), room_height / (w.y_max - w.y_min));
  const double half_width = 0.5 * room_width / scale_;
  const double cx = 0.5 * (w.x_min + w.x_max);
  layout_.frame = {room.x0, room.y0, room.x1, room.y0 + (w.y_max - w.y_min) * scale_};
  layout_.window = {cx - half_width, w.y_min, cx + half_width, w.y_max};
  area_.y1 = layout_.frame.y1 + padding;
  if (portrait_) {
    const double panel_top = area_.y1 + caption + kPanelGap;
    // Down to the page's foot: the key beside the chart may run below it.
    panel_ = {kMargin, panel_top, page_.width - kMargin, page_.height - kMargin};
  }
}

double ObjectDiagramPainter::lay_out_side_panel(double top) {
  const double bottom = page_.height - kMargin;
  const double right = page_.width - kMargin;
  // The chart above its key.
  panel_ = {right - chart_side_, top, right, bottom};
  chart_box_ = {panel_.x0, top, right, std::min(bottom, top + chart_side_ + kInsetExtraHeight)};
  key_box_ = {panel_.x0, chart_box_.y1 + 8, right, bottom};
  if (key_fits(key_box_, 1)) return panel_.x0;
  // The key beside the chart, in columns, the chart as large as the page's height allows;
  // the object keeps at least kNarrowestDrawing.
  const double side = std::min(chart_side_, bottom - top - kInsetExtraHeight);
  if (side >= kNarrowestPanel) {
    for (std::size_t columns = 1; columns <= kMostKeyColumns; ++columns) {
      const double key_width = static_cast<double>(columns) * kKeyColumnWidth +
                               static_cast<double>(columns - 1) * kKeyColumnGap;
      const double width = side + kPanelGap + key_width;
      if (page_.width - 2 * kMargin - width - kPanelGap < kNarrowestDrawing) break;
      const Box key{right - key_width, top, right, bottom};
      if (!key_fits(key, columns)) continue;
      chart_side_ = side;
      panel_ = {right - width, top, right, bottom};
      chart_box_ = {panel_.x0, top, panel_.x0 + side, top + side + kInsetExtraHeight};
      key_box_ = key;
      key_columns_ = columns;
      key_beside_ = true;
      return panel_.x0;
    }
  }
  // The key alone: what the drawing shows is explained before the chart is shown.
  chart_shown_ = false;
  key_box_ = {panel_.x0, top, right, bottom};
  return panel_.x0;
}

bool ObjectDiagramPainter::key_fits(const Box& region, std::size_t columns) {
  // Drawn into a group that is thrown away: only where the entries would go counts.
  cairo_push_group(cairo_);
  std::vector<Box> drawn;
  LegendPanel key(canvas_, region, region.y1, drawn, columns);
  const bool headed = key.heading("Key");
  if (headed) draw_diagram_key(canvas_, key, diagram_, chart_shown_);
  cairo_pattern_destroy(cairo_pop_group(cairo_));
  return headed && key.left_out().empty();
}

bool ObjectDiagramPainter::panel_fits(double top) const {
  if (is_portrait(page_)) {
    const double side = chart_side_for(page_, true);
    return page_.height - kMargin - top - (kPanelGap + side + kInsetExtraHeight) >=
           kShortestDrawing + kMostCaptionShare * (page_.height - kMargin - top);
  }
  const double side = chart_side_for(page_, false);
  return page_.width - 2 * kMargin - side - kPanelGap >= kNarrowestDrawing;
}

double ObjectDiagramPainter::caption_height(double width, double top) {
  const auto add = [&](const std::string& text, double size, bool bold, const Rgb& colour,
                       double line, double indent) {
    canvas_.use_font(size, bold);
    for (const std::string& piece : canvas_.wrapped(text, width - indent)) {
      caption_.push_back({piece, size, bold, colour, line, indent});
    }
  };
  add(diagram_.motion.caption, compact_ ? kNoteFont : kCaptionFont, true, kText,
      compact_ ? kNoteLine : kCaptionLine, kSymbolRoom);
  if (diagram_.multi_finger) {
    add(diagram_.multi_finger->answer, kNoteFont, false, kText, kNoteLine, 0);
  }
  const double most =
      (compact_ ? kCompactCaptionShare : kMostCaptionShare) * (page_.height - kMargin - top);
  const auto height = [&] {
    double sum = 0;
    for (const TextLine& line : caption_) sum += line.height;
    return sum;
  };
  // Whole notes only, as many as fit, and where some do not, one line more that says so;
  // the caption and the answer are always shown.
  std::size_t kept = 0;
  for (const std::string& note : diagram_.notes) {
    const std::size_t start = caption_.size();
    add(note, kNoteFont, false, kQuietText, kNoteLine, 0);
    if (height() > most) {
      caption_.resize(start);
      break;
    }
    ++kept;
  }
  if (kept < diagram_.notes.size()) {
    const std::size_t left_off = diagram_.notes.size() - kept;
    std::string more = std::to_string(left_off);
    more.append(left_off == 1 ? " more note does not fit here" : " more notes do not fit here");
    add(more, kNoteFont, false, kQuietText, kNoteLine, 0);
  }
  return height() + 4;
}

void ObjectDiagramPainter::draw_title() {
  if (diagram_.title.empty()) return;
  canvas_.use_font(kTitleFont, true);
  const std::string title = canvas_.fitted(diagram_.title, page_.width - 2 * kMargin);
  layout_.labels.push_back(
      canvas_.show_text(title, 0.5 * page_.width, kMargin + 15, 0.5, kText));
}

void ObjectDiagramPainter::draw_caption() {
  double y = area_.y1 + 4;
  for (std::size_t i = 0; i < caption_.size(); ++i) {
    const TextLine& line = caption_[i];
    canvas_.use_font(line.size, line.bold);
    y += line.height;
    const double baseline = y - 4;
    Box box = canvas_.show_text(line.text, kMargin + line.indent, baseline, 0.0, line.colour);
    if (i == 0 && diagram_.motion.outcome) {
      // The outcome's marker, as on the chart, centred on the caption's capitals.
      const Outcome outcome = *diagram_.motion.outcome;
      const double middle = baseline - 0.5 * (box.y1 - box.y0 - 2 * (box.y1 - baseline));
      canvas_.draw_marker(outcome_shape(outcome), kMargin + 0.5 * kSymbolRoom - 2, middle,
                          kSymbolSize, outcome_colour(outcome), kMarkerOutlineWidth);
      box.x0 = kMargin;
    }
    layout_.labels.push_back(box);
  }
}

void ObjectDiagramPainter::draw_panel() {
  Box column = key_box_;
  if (portrait_) {
    const Box chart{panel_.x0, panel_.y0, panel_.x0 + chart_side_,
                    std::min(panel_.y1, panel_.y0 + chart_side_ + kInsetExtraHeight)};
    const Box inset = paint_chart_inset(canvas_, *diagram_.chart, chart);
    layout_.labels.push_back(inset);
    column = {std::max(chart.x1, inset.x1) + kPanelGap, panel_.y0, panel_.x1, panel_.y1};
    // Too narrow or short beside the chart: under it, across the page, in columns.
    const bool narrow = column.x1 - column.x0 < kNarrowestKeyColumn;
    if (narrow || !key_fits(column, 1)) {
      const Box under{panel_.x0, inset.y1 + 8, panel_.x1, panel_.y1};
      const auto columns = static_cast<std::size_t>(std::clamp(
          std::floor((under.x1 - under.x0 + kKeyColumnGap) / (kKeyColumnWidth + kKeyColumnGap)),
          1.0, static_cast<double>(kMostKeyColumns)));
      if (narrow || key_fits(under, columns)) {
        column = under;
        key_columns_ = columns;
      }
    }
  } else if (chart_shown_) {
    const Box inset = paint_chart_inset(canvas_, *diagram_.chart, chart_box_);
    layout_.labels.push_back(inset);
    if (!key_beside_) column.y0 = inset.y1 + 8;
  }
  // The chart's note, or where the chart is left out a line that says so, in what the key
  // leaves: as many lines as fit, the last saying so where some do not.
  const std::string note =
      chart_shown_ ? diagram_.chart_note : "The chart does not fit on this page.";
  double top = column.y0;
  if (!note.empty()) {
    canvas_.use_font(kNoteFont);
    std::vector<std::string> lines = canvas_.wrapped(note, column.x1 - column.x0);
    std::size_t kept = lines.size();
    const auto key_below = [&](std::size_t count) {
      return Box{column.x0, column.y0 + static_cast<double>(count) * kNoteLine + 6, column.x1,
                 column.y1};
    };
    while (kept > 0 && !key_fits(key_below(kept), key_columns_)) --kept;
    if (kept < lines.size()) {
      lines.resize(kept);
      if (!lines.empty()) lines.back() = canvas_.fitted("(more than fits here)", column.x1 - column.x0);
    }
    canvas_.use_font(kNoteFont);
    for (const std::string& line : lines) {
      top += kNoteLine;
      layout_.labels.push_back(canvas_.show_text(line, column.x0, top - 3, 0.0, kQuietText));
    }
    if (!lines.empty()) top += 6;
  }
  std::vector<Box> drawn;
  LegendPanel key(canvas_, {column.x0, top, column.x1, column.y1}, column.y1, drawn, key_columns_);
  if (key.heading("Key")) draw_diagram_key(canvas_, key, diagram_, chart_shown_);
  key.finish();
  layout_.labels.push_back(drawn.back());  // the whole key, symbols and all
  if (key_report_) {
    key_report_->shown = key.shown();
    key_report_->left_out = key.left_out();
    key_report_->chart_shown = chart_shown_;
  }
}

PageLayout paint_object_diagram(Canvas& canvas, const figure::ObjectDiagram& diagram,
                                const PageOptions& page, std::vector<PlacedDiagramLabel>* placed,
                                DiagramKeyReport* key, const ObjectOverlay& overlay) {
  const double enlarge = std::max(1.0, std::min(page.width / kNominalDiagramWidth,
                                                page.height / kNominalDiagramHeight));
  const std::size_t first = placed ? placed->size() : 0;
  PageLayout layout = paint_scaled(canvas, page, enlarge, [&](const PageOptions& drawn) {
    return ObjectDiagramPainter(canvas, diagram, drawn, placed, key, &overlay).draw();
  });
  if (placed) {
    const auto enlarged = [&](const Box& box) {
      return Box{box.x0 * enlarge, box.y0 * enlarge, box.x1 * enlarge, box.y1 * enlarge};
    };
    for (std::size_t i = first; i < placed->size(); ++i) {
      PlacedDiagramLabel& label = (*placed)[i];
      label.box = enlarged(label.box);
      for (PagePoint* p : {&label.leader_from, &label.leader_to}) {
        *p = {p->x * enlarge, p->y * enlarge};
      }
    }
  }
  return layout;
}

}  // namespace iglic::render
