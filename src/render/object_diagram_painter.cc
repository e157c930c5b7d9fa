#include "object_diagram_painter.h"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "canvas.h"
#include "chart_inset_painter.h"
#include "diagram_symbols.h"
#include "iglic/core/angles.h"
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
// Labels keep clear of the drawing: they test boxes this far apart along its lines, half
// as wide as a thin line, the outline, and an arrow's head.
constexpr double kSampleStep = 5;
constexpr double kThinLineReach = 1.5;
constexpr double kOutlineReach = 2.0;
constexpr double kArcReach = 4.0;
// The gap between a name and the point it names, and between a force's size and its arrow.
constexpr double kNameGap = 7;
constexpr double kForceGap = 4;

// Where a force's size may go, tried in order: within how many rings of places around its
// arrow's middle, and over which of the drawing's lines. A size more than three rings from
// its arrow would seem another's, and is left off.
struct PlacementPass {
  std::size_t rings{};
  bool over_lines{};    // lines of action and the vertical through contact 4
  bool over_outline{};  // the object's outline and the support
  bool over_arrows{};   // forces and the motion
};
constexpr std::size_t kNearRings = 3;
constexpr std::array<PlacementPass, 4> kPlacementPasses{{{2, false, false, false},
                                                         {kNearRings, true, false, false},
                                                         {kNearRings, true, true, false},
                                                         {2, true, true, true}}};

// Where a name may go, tried in order. A name never covers an arrow, and covers the
// outline only where nothing else is left; it stays outside the object where it can. A
// long name is tried only close to its point, where it cannot seem another's; farther out
// only its short form ("finger 1" for "finger 1 (thumb)") is tried, and a leader line
// joins it to its point.
struct NamePass {
  std::size_t rings{};
  bool shortened{};     // the short form, where the name has one
  bool over_lines{};    // lines of action and the vertical through contact 4
  bool inside{};        // over the object's fill
  bool over_outline{};  // the object's outline and the support
  bool leader{};        // farther than kLeaderDistance from its point, with a leader line
};
constexpr std::array<NamePass, 7> kNamePasses{{{2, false, false, false, false, false},
                                               {2, false, true, false, false, false},
                                               {kNearRings, true, true, false, false, false},
                                               {kNearRings, true, true, true, false, false},
                                               {kLabelRings, true, true, false, false, true},
                                               {kLabelRings, true, true, true, false, true},
                                               {kLabelRings, true, true, true, true, true}}};
// A name whose box lies farther than this from its point gets a leader line to it.
constexpr double kLeaderDistance = kNameGap + 8;

// How far the box is from the point, zero where it holds it.
double distance_to_box(PagePoint p, const Box& box) {
  return std::hypot(p.x - std::clamp(p.x, box.x0, box.x1), p.y - std::clamp(p.y, box.y0, box.y1));
}
constexpr double kLeaderWidth = 0.7;

struct TextLine {
  std::string text{};
  double size{};
  bool bold{};
  Rgb colour{};
  double height{};
  double indent{};  // the caption's, past its outcome symbol
};

class ObjectDiagramPainter {
 public:
  ObjectDiagramPainter(Canvas& canvas, const figure::ObjectDiagram& diagram,
                       const PageOptions& page, std::vector<PlacedDiagramLabel>* placed)
      : canvas_(canvas), cairo_(canvas.cairo()), diagram_(diagram), page_(page), placed_(placed) {
    lay_out_page();
  }

  PageLayout draw() {
    canvas_.set_colour(kWhite);
    cairo_paint(cairo_);
    draw_title();
    cairo_save(cairo_);
    canvas_.clip_to(area_);
    draw_object();
    draw_motion();
    draw_forces();
    draw_markers();
    place_labels();
    cairo_restore(cairo_);
    draw_caption();
    if (with_panel_) draw_panel();
    return layout_;
  }

 private:
  // ---- page layout ------------------------------------------------------------------
  void lay_out_page() {
    const double top = kMargin + (diagram_.title.empty() ? 0 : kTitleRoom);
    double right = page_.width - kMargin;
    double below = 0;  // the panel's room under the caption, on a portrait page
    with_panel_ = diagram_.chart && panel_fits(top);
    compact_ = std::min(page_.width, page_.height) < kCompactPage;
    const double padding = compact_ ? kCompactPadding : kDiagramPadding;
    portrait_ = with_panel_ && page_.height > kPortraitAspect * page_.width;
    if (portrait_) {
      chart_side_ = std::clamp(0.5 * (page_.width - 2 * kMargin - kPanelGap), kNarrowestPanel,
                               kWidestPanel);
      below = kPanelGap + chart_side_ + kInsetExtraHeight;
    } else if (with_panel_) {
      chart_side_ = std::clamp(kPanelShare * page_.width, kNarrowestPanel, kWidestPanel);
      panel_ = {page_.width - kMargin - chart_side_, top, page_.width - kMargin,
                page_.height - kMargin};
      right = panel_.x0 - kPanelGap;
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
      panel_ = {kMargin, panel_top, page_.width - kMargin,
                std::min(page_.height - kMargin, panel_top + chart_side_ + kInsetExtraHeight)};
    }
  }

  // Whether the chart panel leaves the object enough of the page: on the smallest pages the
  // panel is left out, so that the object, its contacts and arrows and the caption stay
  // legible, rather than all of them squeezed past reading.
  bool panel_fits(double top) const {
    if (page_.height > kPortraitAspect * page_.width) {
      const double side = std::clamp(0.5 * (page_.width - 2 * kMargin - kPanelGap),
                                     kNarrowestPanel, kWidestPanel);
      return page_.height - kMargin - top - (kPanelGap + side + kInsetExtraHeight) >=
             kShortestDrawing + kMostCaptionShare * (page_.height - kMargin - top);
    }
    const double side = std::clamp(kPanelShare * page_.width, kNarrowestPanel, kWidestPanel);
    return page_.width - 2 * kMargin - side - kPanelGap >= kNarrowestDrawing;
  }

  // Breaks the caption, the exact answer and the notes into lines of `width`, keeping as
  // many notes as fit in kMostCaptionShare of the page below `top`; returns their height.
  double caption_height(double width, double top) {
    const auto add = [&](const std::string& text, double size, bool bold, const Rgb& colour,
                         double line, double indent) {
      canvas_.use_font(size, bold);
      for (const std::string& piece : canvas_.wrapped(text, width - indent)) {
        caption_.push_back({piece, size, bold, colour, line, indent});
      }
    };
    add(diagram_.motion.caption, compact_ ? kNoteFont : kCaptionFont, true, kText,
        compact_ ? kNoteLine : kCaptionLine, kSymbolRoom);
    if (diagram_.multi_finger) add(diagram_.multi_finger->answer, kNoteFont, false, kText, kNoteLine, 0);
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

  PagePoint on_page(PlanarPoint p) const { return {layout_.x_of(p.x), layout_.y_of(p.y)}; }

  static double distance_to_segment(PagePoint p, PagePoint a, PagePoint b) {
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double length2 = dx * dx + dy * dy;
    const double t =
        length2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
  }

  // Boxes along the segment from a to b, for labels to keep clear of.
  static void sample(std::vector<Box>& boxes, PagePoint a, PagePoint b, double half) {
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const int steps = std::max(1, static_cast<int>(std::ceil(length / kSampleStep)));
    for (int i = 0; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      const double x = a.x + t * (b.x - a.x);
      const double y = a.y + t * (b.y - a.y);
      boxes.push_back({x - half, y - half, x + half, y + half});
    }
  }

  void draw_title() {
    if (diagram_.title.empty()) return;
    canvas_.use_font(kTitleFont, true);
    const std::string title = canvas_.fitted(diagram_.title, page_.width - 2 * kMargin);
    layout_.labels.push_back(
        canvas_.show_text(title, 0.5 * page_.width, kMargin + 15, 0.5, kText));
  }

  // ---- the object -------------------------------------------------------------------
  void draw_object() {
    std::vector<PagePoint> outline;
    for (const PlanarPoint& v : diagram_.polygon.vertices) outline.push_back(on_page(v));
    canvas_.trace_polygon(outline);
    canvas_.set_colour(kObjectFill);
    cairo_fill(cairo_);

    // The support: a line with hatching below it, as mechanics draws a fixed surface.
    const double y = layout_.y_of(diagram_.support_height);
    const double x0 = layout_.x_of(diagram_.support_x_min);
    const double x1 = layout_.x_of(diagram_.support_x_max);
    canvas_.set_colour(kSupportHatch);
    cairo_set_line_width(cairo_, kSupportHatchWidth);
    for (double x = x0 + kSupportHatchDepth; x <= x1; x += kSupportHatchStep) {
      cairo_move_to(cairo_, x, y);
      cairo_line_to(cairo_, x - kSupportHatchDepth, y + kSupportHatchDepth);
    }
    cairo_stroke(cairo_);
    canvas_.set_colour(kObjectOutline);
    cairo_set_line_width(cairo_, kSupportLineWidth);
    cairo_move_to(cairo_, x0, y);
    cairo_line_to(cairo_, x1, y);
    cairo_stroke(cairo_);
    firm_.push_back({x0, y - 1, x1, y + kSupportHatchDepth});

    // Lines of action under the outline, so that the object's shape stays crisp.
    canvas_.set_colour(kLineOfAction);
    cairo_set_line_width(cairo_, kLineOfActionWidth);
    canvas_.set_dashes(kLineOfActionDashes);
    for (const figure::DiagramFinger& finger : diagram_.fingers) {
      const PagePoint a = on_page(finger.line_of_action.start);
      const PagePoint b = on_page(finger.line_of_action.end);
      cairo_move_to(cairo_, a.x, a.y);
      cairo_line_to(cairo_, b.x, b.y);
      sample(soft_, a, b, kThinLineReach);
    }
    cairo_stroke(cairo_);
    if (diagram_.summing_vertical) {
      const PagePoint a = on_page(diagram_.summing_vertical->start);
      const PagePoint b = on_page(diagram_.summing_vertical->end);
      canvas_.set_dashes(kSummingVerticalDashes);
      cairo_move_to(cairo_, a.x, a.y);
      cairo_line_to(cairo_, b.x, b.y);
      cairo_stroke(cairo_);
      sample(soft_, a, b, kThinLineReach);
    }
    canvas_.set_dashes({});

    canvas_.trace_polygon(outline);
    canvas_.set_colour(kObjectOutline);
    cairo_set_line_width(cairo_, kObjectOutlineWidth);
    cairo_set_line_join(cairo_, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cairo_);
    for (std::size_t i = 0; i < outline.size(); ++i) {
      sample(firm_, outline[i], outline[(i + 1) % outline.size()], kOutlineReach);
    }
    outline_ = std::move(outline);
  }

  Rgb motion_colour() const { return diagram_motion_colour(diagram_); }

  void draw_motion() {
    const figure::PredictedMotion& motion = diagram_.motion;
    // Two rotations are the two that may happen: dashed, since neither is certain.
    const std::span<const double> dashes =
        motion.rotations.size() > 1 ? std::span<const double>(kUncertainMotionDashes)
                                    : std::span<const double>();
    for (const figure::RotationArrow& rotation : motion.rotations) {
      const PagePoint centre = on_page(rotation.pivot);
      const double radius = rotation.radius * scale_;
      canvas_.draw_arc_arrow(centre, radius, rotation.from_angle, rotation.to_angle,
                             kMotionArrow, motion_colour(), dashes);
      constexpr int kSamples = 24;
      for (int i = 0; i < kSamples; ++i) {
        const auto at = [&](int k) {
          const double angle = rotation.from_angle + (rotation.to_angle - rotation.from_angle) *
                                                         static_cast<double>(k) / kSamples;
          return PagePoint{centre.x + radius * std::cos(angle), centre.y - radius * std::sin(angle)};
        };
        sample(hard_, at(i), at(i + 1), kArcReach);
      }
    }
    if (motion.translation) draw_straight(*motion.translation, kMotionArrow, motion_colour());
  }

  void draw_straight(const figure::Arrow& arrow, const ArrowStyle& style, const Rgb& colour) {
    const PagePoint tail = on_page(arrow.tail);
    const PagePoint tip = on_page(arrow.tip);
    canvas_.draw_arrow(tail, tip, style, colour);
    // Labels keep clear of the head's whole width but may come as close to the shaft as to
    // a thin line: a force's size belongs right beside its arrow.
    const double length = std::hypot(tip.x - tail.x, tip.y - tail.y);
    const double head = length > 0 ? std::min(1.0, style.head_length / length) : 1.0;
    const PagePoint neck{tip.x - head * (tip.x - tail.x), tip.y - head * (tip.y - tail.y)};
    sample(hard_, tail, neck, 0.5 * style.line_width + kThinLineReach);
    sample(hard_, neck, tip, 0.5 * style.head_width);
  }

  void draw_forces() {
    draw_straight(diagram_.weight, kForceArrow, kForce);
    for (const figure::DiagramFinger& finger : diagram_.fingers) {
      if (finger.force) draw_straight(*finger.force, kForceArrow, kForce);
    }
  }

  void mark(PagePoint at, double radius) {
    markers_.push_back({at.x - radius - 1, at.y - radius - 1, at.x + radius + 1, at.y + radius + 1});
  }

  // The fingers' contacts first, the support contacts over them: whether a support contact
  // stays or breaks is the diagram's answer, and a finger's contact is still marked by its
  // arrow and name where its dot lies under one. Contacts 3 and 4 closer on the page than
  // their discs are wide (a support far shorter than the object is tall) are drawn side by
  // side about their middle, 3 on the left, so that neither hides the other.
  void draw_markers() {
    for (const figure::DiagramFinger& finger : diagram_.fingers) {
      const PagePoint at = on_page(finger.contact);
      draw_contact_disc(canvas_, at, kFingerContactRadius, kForce);
      mark(at, kFingerContactRadius);
      if (!finger.warned) continue;
      // A warning rings the contact: its shape, not only a colour, says "look at the notes".
      draw_warning_ring(canvas_, at);
      mark(at, kWarningRingRadius);
    }
    std::array<PagePoint, 2> support{on_page(diagram_.contacts[0].point),
                                     on_page(diagram_.contacts[1].point)};
    const double apart = kSupportContactRadius + 0.5 * kDiagramMarkerOutlineWidth;
    if (support[1].x - support[0].x < 2 * apart) {
      const double middle = 0.5 * (support[0].x + support[1].x);
      support[0].x = middle - apart;
      support[1].x = middle + apart;
    }
    for (std::size_t i = 0; i < support.size(); ++i) {
      const figure::SupportContact& contact = diagram_.contacts[i];
      draw_contact_disc(canvas_, support[i], kSupportContactRadius,
                        contact.fate == figure::ContactFate::stays ? kObjectOutline : kWhite);
      mark(support[i], kSupportContactRadius);
    }
    const PagePoint g = on_page(diagram_.centre_of_gravity);
    draw_centre_of_gravity(canvas_, g);
    mark(g, kCentreOfGravityRadius);
    if (diagram_.summing_point) {
      const PagePoint q = on_page(*diagram_.summing_point);
      canvas_.draw_marker(Shape::cross, q.x, q.y, kSummingPointSize, kText, 0);
      mark(q, kSummingPointSize);
    }
  }

  // ---- labels -----------------------------------------------------------------------
  // Whether any of the box's corners, edge middles or centre lies inside the object.
  bool covers_object(const Box& box) const {
    const auto inside = [&](double x, double y) {
      bool in = false;
      for (std::size_t i = 0, j = outline_.size() - 1; i < outline_.size(); j = i++) {
        const PagePoint& p = outline_[i];
        const PagePoint& q = outline_[j];
        if ((p.y > y) != (q.y > y) && x < p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y)) in = !in;
      }
      return in;
    };
    for (const double fx : {0.0, 0.5, 1.0}) {
      for (const double fy : {0.0, 0.5, 1.0}) {
        if (inside(box.x0 + fx * (box.x1 - box.x0), box.y0 + fy * (box.y1 - box.y0))) return true;
      }
    }
    return false;
  }

  // Each force's size takes the first place around its arrow that the first pass of
  // kPlacementPasses that has one allows, each name the first that kNamePasses allows. A
  // label with no free place at all is left off rather than drawn over another.
  void place_labels() {
    LabelPlacement placement(area_, markers_);
    const auto hides = [](const Box& box, const std::vector<Box>& drawn) {
      return std::any_of(drawn.begin(), drawn.end(),
                         [&](const Box& other) { return overlaps(box, other); });
    };
    // A force's size goes only where its own arrow is the nearest force arrow.
    std::vector<std::pair<PagePoint, PagePoint>> forces;
    for (const figure::DiagramLabel& label : diagram_.labels) {
      if (label.arrow) forces.emplace_back(on_page(label.arrow->tail), on_page(label.arrow->tip));
    }
    const auto nearest_is_own = [&](const Box& box, const figure::DiagramLabel& label) {
      if (!label.arrow) return true;
      const PagePoint centre{0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1)};
      const double own = distance_to_segment(centre, on_page(label.arrow->tail),
                                             on_page(label.arrow->tip));
      return std::all_of(forces.begin(), forces.end(), [&](const auto& other) {
        return distance_to_segment(centre, other.first, other.second) >= own;
      });
    };
    std::vector<std::size_t> owners;  // the diagram's label each placed label shows
    for (std::size_t index = 0; index < diagram_.labels.size(); ++index) {
      const figure::DiagramLabel& label = diagram_.labels[index];
      const bool name = label.kind == figure::LabelKind::name;
      canvas_.use_font(name ? kDiagramNameFont : kDiagramForceFont);
      const PagePoint at = on_page(label.anchor);
      bool placed = false;
      if (name) {
        std::vector<Label> places[2];
        for (const NamePass& pass : kNamePasses) {
          const bool shortened = pass.shortened && !label.short_text.empty();
          std::vector<Label>& ring = places[shortened ? 1 : 0];
          if (ring.empty()) {
            ring = canvas_.labels_around(shortened ? label.short_text : label.text, at.x, at.y,
                                         label.direction, kNameGap, kText);
          }
          placed = placement.place_first_free(
              std::span<const Label>(ring.data(), pass.rings * kLabelsPerRing),
              [&](const Label& candidate) {
                return (pass.leader || distance_to_box(at, candidate.box) <= kLeaderDistance) &&
                       !hides(candidate.box, hard_) &&
                       (pass.over_outline || !hides(candidate.box, firm_)) &&
                       (pass.over_lines || !hides(candidate.box, soft_)) &&
                       (pass.inside || !covers_object(candidate.box)) &&
                       !hides(grown(candidate.box, kLabelSpacing), named_);
              });
          if (placed) break;
        }
      } else {
        const std::vector<Label> places = canvas_.labels_around(label.text, at.x, at.y,
                                                                label.direction, kForceGap, kText);
        for (const PlacementPass& pass : kPlacementPasses) {
          const std::span<const Label> ring(places.data(), pass.rings * kLabelsPerRing);
          placed = placement.place_first_free(ring, [&](const Label& candidate) {
            return (pass.over_arrows || !hides(candidate.box, hard_)) &&
                   (pass.over_outline || !hides(candidate.box, firm_)) &&
                   (pass.over_lines || !hides(candidate.box, soft_)) &&
                   !hides(grown(candidate.box, kLabelSpacing), named_) &&
                   nearest_is_own(candidate.box, label);
          });
          if (placed) break;
        }
      }
      if (placed) owners.push_back(index);
      named_.clear();
      for (const Label& kept : placement.labels()) named_.push_back(kept.box);
    }
    // A name placed away from its point is joined to it by a thin line, from the rim of
    // the point's marker to the nearest point of the name's box.
    std::vector<std::pair<PagePoint, PagePoint>> leaders(owners.size());
    for (std::size_t i = 0; i < owners.size(); ++i) {
      const figure::DiagramLabel& label = diagram_.labels[owners[i]];
      if (label.kind != figure::LabelKind::name) continue;
      const Box& box = placement.labels()[i].box;
      const PagePoint at = on_page(label.anchor);
      const PagePoint near{std::clamp(at.x, box.x0, box.x1), std::clamp(at.y, box.y0, box.y1)};
      const double distance = std::hypot(near.x - at.x, near.y - at.y);
      if (distance <= kLeaderDistance) continue;
      const double rim = kSupportContactRadius / distance;
      leaders[i] = {{at.x + rim * (near.x - at.x), at.y + rim * (near.y - at.y)}, near};
      canvas_.set_colour(kQuietText);
      cairo_set_line_width(cairo_, kLeaderWidth);
      cairo_move_to(cairo_, leaders[i].first.x, leaders[i].first.y);
      cairo_line_to(cairo_, near.x, near.y);
      cairo_stroke(cairo_);
    }
    canvas_.paint_backdrops(placement.labels());
    canvas_.show_labels(placement.labels());
    for (std::size_t i = 0; i < owners.size(); ++i) {
      const Label& label = placement.labels()[i];
      layout_.labels.push_back(label.box);
      if (placed_) placed_->push_back({owners[i], label.text, label.box, leaders[i].first,
                                       leaders[i].second});
    }
  }

  // ---- the caption and the panel ----------------------------------------------------
  void draw_caption() {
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

  // The chart at the panel's top and its note and key below it; on a portrait page the
  // note and key in a column to the right of the chart.
  void draw_panel() {
    const Box chart{panel_.x0, panel_.y0, panel_.x0 + chart_side_,
                    std::min(panel_.y1, panel_.y0 + chart_side_ + kInsetExtraHeight)};
    const Box inset = paint_chart_inset(canvas_, *diagram_.chart, chart);
    layout_.labels.push_back(inset);
    const Box column = portrait_ ? Box{std::max(chart.x1, inset.x1) + kPanelGap, panel_.y0,
                                       panel_.x1, panel_.y1}
                                 : Box{panel_.x0, inset.y1 + 8, panel_.x1, panel_.y1};
    double top = column.y0;
    if (!diagram_.chart_note.empty()) {
      canvas_.use_font(kNoteFont);
      for (const std::string& line : canvas_.wrapped(diagram_.chart_note, column.x1 - column.x0)) {
        top += kNoteLine;
        layout_.labels.push_back(canvas_.show_text(line, column.x0, top - 3, 0.0, kQuietText));
      }
      top += 6;
    }
    std::vector<Box> drawn;
    LegendPanel key(canvas_, {column.x0, top, column.x1, column.y1}, column.y1, drawn);
    if (key.heading("Key")) draw_diagram_key(canvas_, key, diagram_);
    key.finish();
    layout_.labels.push_back(drawn.back());  // the whole key, symbols and all
  }

  Canvas& canvas_;
  cairo_t* cairo_;
  const figure::ObjectDiagram& diagram_;
  PageOptions page_;
  PageLayout layout_{};
  Box area_{};   // where the object and its labels go
  Box panel_{};  // the chart and the key
  bool with_panel_{false};
  bool compact_{false};     // a small page: see kCompactPage  // the chart panel is drawn: the diagram has one and it fits
  bool portrait_{false};  // the panel under the caption rather than beside the object
  double chart_side_{0};  // the chart's square in the panel
  double scale_{1};  // page units per length unit
  std::vector<TextLine> caption_;
  // What labels keep clear of: markers always; as room runs out they may cover lines of
  // action (soft), then the outline and the support (firm), and last arrows (hard).
  std::vector<Box> markers_;
  std::vector<Box> soft_;
  std::vector<Box> firm_;
  std::vector<Box> hard_;
  std::vector<Box> named_;  // the labels placed so far
  std::vector<PagePoint> outline_;  // the object's, on the page
  std::vector<PlacedDiagramLabel>* placed_;
};

}  // namespace

PageLayout paint_object_diagram(Canvas& canvas, const figure::ObjectDiagram& diagram,
                                const PageOptions& page, std::vector<PlacedDiagramLabel>* placed) {
  const double enlarge = std::max(1.0, std::min(page.width / kNominalDiagramWidth,
                                                page.height / kNominalDiagramHeight));
  PageOptions drawn = page;
  drawn.width /= enlarge;
  drawn.height /= enlarge;
  cairo_save(canvas.cairo());
  cairo_scale(canvas.cairo(), enlarge, enlarge);
  const std::size_t first = placed ? placed->size() : 0;
  PageLayout layout = ObjectDiagramPainter(canvas, diagram, drawn, placed).draw();
  cairo_restore(canvas.cairo());
  const auto enlarged = [&](const Box& box) {
    return Box{box.x0 * enlarge, box.y0 * enlarge, box.x1 * enlarge, box.y1 * enlarge};
  };
  layout.frame = enlarged(layout.frame);
  for (Box& box : layout.labels) box = enlarged(box);
  if (placed) {
    for (std::size_t i = first; i < placed->size(); ++i) {
      PlacedDiagramLabel& label = (*placed)[i];
      label.box = enlarged(label.box);
      for (PagePoint* p : {&label.leader_from, &label.leader_to}) *p = {p->x * enlarge, p->y * enlarge};
    }
  }
  return layout;
}

}  // namespace iglic::render
