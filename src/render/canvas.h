#pragma once
// The drawing primitives every painter shares, over one cairo_t: text in the one font with
// fixed options (widths, boxes, fitting with an ellipsis, aligned text, centred baselines),
// paths (polylines, polygons, rectangles, the clip), markers by shape, labels placed where
// they hide nothing, and a legend panel. Everything is in page units with y down. What
// Cairo says well itself (strokes, fills, line widths, save and restore) a painter says to
// Cairo directly, through Canvas::cairo().
//
// The order of calls is the picture: SVG and PDF record every one, so a painter that calls
// these in the same order gets the same bytes.

#include <cairo.h>

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "iglic/render/surface.h"
#include "style.h"

namespace iglic::render {

/// A point on the page.
struct PagePoint {
  double x{};
  double y{};
};

/// Canvas::labels_around's places: rings of this many, this many rings.
inline constexpr std::size_t kLabelsPerRing = 16;
inline constexpr std::size_t kLabelRings = 5;

/// True if `byte` continues a UTF-8 character rather than starting one: text is cut and
/// counted a whole character at a time.
inline bool is_utf8_continuation(char byte) {
  return (static_cast<unsigned char>(byte) & 0xC0U) == 0x80U;
}

/// True if the boxes share more than an edge.
bool overlaps(const Box& a, const Box& b);
/// True if `inner` lies within `outer`, edges included.
bool contains(const Box& outer, const Box& inner);
/// `box` grown by `by` on every side (shrunk for a negative `by`).
Box grown(const Box& box, double by);

/// What a label keeps clear around its text.
inline constexpr double kLabelPadding = 2.0;

/// A piece of text placed on the page, to be drawn once everything it must keep clear of
/// has been placed.
struct Label {
  std::string text{};
  PagePoint baseline{};  ///< The left end of the baseline.
  Box box{};             ///< The text's box with its padding: what must stay clear.
  Rgb colour{};
  double size{};  ///< Font size.
  bool bold{};
  /// Drawn over a halo (Canvas::show_labels): for a label that lies across lines or
  /// markers. A label in the clear needs none.
  bool halo{true};
};

/// Labels placed one at a time, each clear of the others, of what was occupied from the
/// start, and of the edges of the bounds.
class LabelPlacement {
 public:
  LabelPlacement(const Box& bounds, std::vector<Box> occupied);

  /// True if `box` lies within the bounds and overlaps nothing occupied or placed.
  bool is_free(const Box& box) const;
  /// Places the first of `candidates` whose box is free and that `acceptable` (if given)
  /// accepts. Returns false, placing nothing, if there is none.
  bool place_first_free(std::span<const Label> candidates,
                        const std::function<bool(const Label&)>& acceptable = {});
  /// Places the first of `candidates` that lies within the bounds, overlaps no label placed
  /// so far and that `acceptable` accepts, whatever it covers of what was occupied from the
  /// start: for a label that matters more than what it would cover. False if there is none.
  bool place_first_clear_of_labels(std::span<const Label> candidates,
                                   const std::function<bool(const Label&)>& acceptable = {});
  /// Places `label` where it is, free or not: for a label that must be shown somewhere.
  void place_regardless(Label label);

  /// The labels placed, in order.
  const std::vector<Label>& labels() const { return labels_; }

 private:
  Box bounds_;
  std::vector<Box> occupied_;
  std::vector<Label> labels_;
};

/// A straight line on the page, from `from` to `to`.
struct PageSegment {
  PagePoint from{};
  PagePoint to{};
};

/// True if the segment passes through `box` (touching its edge counts).
bool crosses(const PageSegment& segment, const Box& box);
/// How far `point` is from `box`: zero where the box holds it.
double distance_to_box(PagePoint point, const Box& box);
/// How far `point` is from the nearest point of `segment`.
double distance_to_segment(PagePoint point, const PageSegment& segment);
/// True if the two segments cross or touch.
bool crosses(const PageSegment& a, const PageSegment& b);

/// Polylines on the page (curves, leader lines) bucketed on a grid, so that whether a box
/// crosses any of them is answered from the few pieces near it.
class SegmentIndex {
 public:
  /// An empty index over `bounds`, in square cells of `cell` page units.
  SegmentIndex(const Box& bounds, double cell);
  /// Adds the pieces of the polyline through `points`, all belonging to `owner`.
  void add_polyline(std::span<const PagePoint> points, std::size_t owner);
  /// Adds one segment belonging to `owner`.
  void add(const PageSegment& segment, std::size_t owner);
  /// True if a segment of an owner other than `except` crosses `box`.
  bool crosses_any(const Box& box, std::size_t except = kNoOwner) const;
  /// The distance from `point` to the nearest segment of `owner`, or to the nearest of any
  /// other owner: for telling which line a label sits beside. Infinite when there is none
  /// within kNearby.
  double distance_to(PagePoint point, std::size_t owner) const;
  double distance_to_others(PagePoint point, std::size_t owner) const;

  static constexpr std::size_t kNoOwner = static_cast<std::size_t>(-1);
  static constexpr double kNearby = 80;

 private:
  struct Piece {
    PageSegment segment{};
    std::size_t owner{};
  };
  // The range of cells a box covers, clamped to the grid.
  struct CellRange {
    std::size_t column0{}, row0{}, column1{}, row1{};
  };
  CellRange cells_of(const Box& box) const;
  double nearest(PagePoint point, std::size_t owner, bool of_owner) const;

  Box bounds_;
  double cell_;
  std::size_t columns_;
  std::size_t rows_;
  std::vector<Piece> pieces_;
  std::vector<std::vector<std::size_t>> cells_;  // indices into pieces_
};

/// A thin layer over a cairo_t, which it does not own.
class Canvas {
 public:
  /// Sets the font options that keep text the same on every machine: greyscale
  /// antialiasing, no hinting of outlines or metrics.
  explicit Canvas(cairo_t* cairo);

  /// The Cairo context, for what this class does not wrap.
  cairo_t* cairo() const { return cairo_; }

  // ---- colour and lines -----------------------------------------------------------------
  void set_colour(const Rgb& colour, double alpha = 1.0);
  /// The dash pattern of lines stroked from now on (lengths in page units); empty for solid
  /// lines.
  void set_dashes(std::span<const double> dashes);

  // ---- text -----------------------------------------------------------------------------
  /// Selects kFont at `size` for the text that follows.
  void use_font(double size, bool bold = false);
  /// The current font's ascent, descent and line height.
  cairo_font_extents_t font_extents();
  /// How far `text` advances in the current font.
  double text_width(const std::string& text);
  /// The box of `text` in the current font with the left end of its baseline at (x, y).
  Box text_box(const std::string& text, double x, double y);
  /// `text` cut, with an ellipsis, to at most `width` in the current font, whole UTF-8
  /// characters at a time.
  std::string fitted(std::string text, double width);
  /// `text` cut in the middle, with an ellipsis, to at most `width` in the current font: its
  /// end (up to two fifths of the width) kept, since names that share a long beginning
  /// differ at their ends.
  std::string fitted_in_middle(const std::string& text, double width);
  /// The baseline that centres the current font's capital letters on y.
  double centred_baseline(double y);
  /// Draws `text` with its baseline at y; `align` 0 puts x at its left end, 0.5 at its
  /// centre, 1 at its right end. Returns its box.
  Box show_text(const std::string& text, double x, double y, double align, const Rgb& colour);
  /// `text` broken at spaces into lines of at most `width` in the current font; a word
  /// wider than that is fitted on a line of its own.
  std::vector<std::string> wrapped(const std::string& text, double width);

  // ---- paths ----------------------------------------------------------------------------
  /// Starts a new path: the polyline through `points`.
  void trace_polyline(std::span<const PagePoint> points);
  /// Starts a new path: the polygon through `points`.
  void trace_polygon(std::span<const PagePoint> points);
  /// Adds `box` to the path as a rectangle.
  void add_rectangle(const Box& box);
  /// Restricts drawing to `box` until the next cairo_restore.
  void clip_to(const Box& box);

  // ---- arrows ---------------------------------------------------------------------------
  /// A straight arrow from `tail` to `tip`, the head's point at `tip`; the shaft dashed by
  /// `dashes` (solid if empty). An arrow too short for its head gets a smaller one.
  void draw_arrow(PagePoint tail, PagePoint tip, const ArrowStyle& style, const Rgb& colour,
                  std::span<const double> dashes = {});
  /// An arrow along the circle of `radius` about `centre`, from angle `from` to angle `to`
  /// (radians, counter-clockwise as seen on the page), the head's point at `to`.
  void draw_arc_arrow(PagePoint centre, double radius, double from, double to,
                      const ArrowStyle& style, const Rgb& colour,
                      std::span<const double> dashes = {});

  // ---- markers --------------------------------------------------------------------------
  /// Adds a marker of `shape` centred on (x, y) to the path; `size` is about its radius.
  void trace_marker(Shape shape, double x, double y, double size);
  /// Paints the path as markers of `shape` and `size` in `colour`: crosses are stroked, the
  /// other shapes filled and, unless `outline_width` is 0, outlined in kMarkerOutline.
  void paint_marker_path(Shape shape, const Rgb& colour, double size, double outline_width);
  /// One marker on a new path: trace_marker, then paint_marker_path.
  void draw_marker(Shape shape, double x, double y, double size, const Rgb& colour,
                   double outline_width);

  // ---- labels ---------------------------------------------------------------------------
  /// A label of `text` in the current font with the left end of its baseline at (x, y).
  Label label_at(const std::string& text, double x, double y, const Rgb& colour);
  /// A label of `text` in the current font centred on (x, y).
  Label label_centred_on(const std::string& text, double x, double y, const Rgb& colour);
  /// Places for a label of `text` beside a point (x, y) with `gap` left clear around it, best
  /// first: right, left, above, below, then further up and down on either side, so that
  /// the labels of points that coincide stack up in a column.
  std::vector<Label> labels_beside(const std::string& text, double x, double y, double gap,
                                   const Rgb& colour);
  /// Places for a label of `text` around a point (x, y), best first, in rings of
  /// kLabelsPerRing: the box's nearest side `gap` from the point in `direction` (radians,
  /// counter-clockwise as seen on the page), then turning either way by eighths of pi; then
  /// the same farther out, kLabelRings rings in all.
  std::vector<Label> labels_around(const std::string& text, double x, double y,
                                   double direction, double gap, const Rgb& colour);
  /// Places for a label of `text` just beside the polyline `curve` at `anchor` (a point on
  /// it), best first: its box `gap` off the curve straight across it on either side, then
  /// turned a little either way, then the same farther off. A label placed at one of these
  /// and crossing no line leaves the curve whole, with no gap cut for its text.
  std::vector<Label> labels_beside_curve(const std::string& text, std::span<const PagePoint> curve,
                                         PagePoint anchor, double gap, const Rgb& colour);
  /// The text of `labels`, each in its own font and colour, those that ask for one over a
  /// thin translucent white halo that follows the glyphs' outlines: it keeps a label legible where a line
  /// crosses it, yet only lightens, never erases, what lies under the text, and leaves the
  /// rest of the label's box (a region's shading, a curve beside it) as it was. Over a
  /// crowd of dots a painter may ask for a halo wider and more opaque.
  void show_labels(std::span<const Label> labels, double halo_width = kLabelHaloWidth,
                   double halo_alpha = kLabelHaloAlpha);

 private:
  // Strokes the shaft that `trace_shaft` traces and fills the head from `base` to `tip`, each
  // over its halo first.
  void paint_arrow(const std::function<void()>& trace_shaft, PagePoint base, PagePoint tip,
                   double half_width, const ArrowStyle& style, const Rgb& colour,
                   std::span<const double> dashes);

  cairo_t* cairo_;
  double font_size_{};
  bool font_bold_{};
};

/// Draws what `paint` lays out on a page `factor` times smaller than `page`, enlarged by
/// `factor` (below 1, shrunk): text, lines and markers grow with the page as the layout
/// does. The layout returned is in `page`'s units.
PageLayout paint_scaled(Canvas& canvas, const PageOptions& page, double factor,
                        const std::function<PageLayout(const PageOptions& drawn)>& paint);

/// A legend drawn down a column of the page: headings, entries with a symbol, and a note
/// when not every entry fitted. The box of every text it draws, and at the end the whole
/// panel's box, go to `labels`.
class LegendPanel {
 public:
  /// Draws a sample (a marker, a line, a swatch) centred on (x, y).
  using Symbol = std::function<void(double x, double y)>;

  /// A panel from the top of `column`, as wide as it, down to `bottom` at most; with more
  /// than one column, the entries that find no room in one go on at the top of the next.
  LegendPanel(Canvas& canvas, const Box& column, double bottom, std::vector<Box>& labels,
              std::size_t columns = 1);

  /// The height a heading and an entry take, without and with a description, and the
  /// padding above the first line and below the last: what a layout reserves for a panel.
  static constexpr double kHeadingHeight = 19;
  static constexpr double kEntryHeight = 17;
  static constexpr double kDescribedEntryHeight = 30;
  static constexpr double kPadding = 4;
  /// Where an entry's text starts, past its symbol's column.
  static constexpr double kTextIndent = 24;

  /// Starts a section headed `text`; false, drawing nothing, if it has no room, or none for
  /// its first entry, `first_entry` high, below it (so that a heading never ends a column
  /// alone).
  bool heading(const std::string& text, double first_entry = 0);
  /// An entry: `symbol` at the left, then `name` and, below it, a quieter `description`
  /// unless that is empty. Left out, for the closing note, if it has no room.
  void entry(const std::string& name, const std::string& description, const Symbol& symbol = {});
  /// A quiet note across the column, wrapped onto as many lines as it needs; left out, for
  /// the closing note, if it has no room.
  void note(const std::string& text);
  /// An entry keyed by a short `key` (a number on the figure) in the symbol's column, its
  /// `text` wrapped onto at most kKeyedEntryLines lines, the last cut short if need be.
  /// At most `lines` lines (kKeyedEntryLines unless given).
  void keyed_entry(const std::string& key, const std::string& text,
                   std::size_t lines = kKeyedEntryLines);
  static constexpr std::size_t kKeyedEntryLines = 3;
  /// The height that note(text) and keyed_entry(key, text, lines) take in a column `width`
  /// wide.
  static double note_height(Canvas& canvas, const std::string& text, double width);
  static double keyed_entry_height(Canvas& canvas, const std::string& text, double width,
                                   std::size_t lines = kKeyedEntryLines);

  /// Ends the panel: says "(more than fits here)" if an entry was left out and the note has
  /// room, and adds the whole panel's box to the labels, since its symbols are drawn too.
  void finish();

  /// The entries' names as shown, and those left out for want of room.
  const std::vector<std::string>& shown() const { return shown_; }
  const std::vector<std::string>& left_out() const { return left_out_; }

 private:
  bool room_for(double height) const { return line_ + height <= bottom_; }
  // Moves to the top of the next column, if there is one.
  bool next_column();

  Canvas& canvas_;
  Box column_;
  double bottom_;
  std::vector<Box>& labels_;
  double line_;
  std::size_t columns_;
  std::size_t current_{0};
  double width_;          // of one column
  double left_;           // the current column's left edge
  double entries_top_;    // where a column's entries start, under the heading
  double lowest_;         // the lowest line of any column so far
  bool truncated_{};
  std::vector<std::string> shown_;
  std::vector<std::string> left_out_;
};

}  // namespace iglic::render
