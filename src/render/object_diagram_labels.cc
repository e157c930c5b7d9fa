// The grasp diagram's labels: the names and the forces' sizes placed on and around the
// object where they hide nothing the drawing needs, and leader lines to names placed away
// from their points.

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "canvas.h"
#include "object_diagram_painting.h"
#include "style.h"

namespace iglic::render {
namespace {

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

constexpr double kLeaderWidth = 0.7;

}  // namespace

bool ObjectDiagramPainter::covers_object(const Box& box) const {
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

void ObjectDiagramPainter::place_labels() {
  LabelPlacement placement(area_, markers_);
  const auto hides = [](const Box& box, const std::vector<Box>& drawn) {
    return std::any_of(drawn.begin(), drawn.end(),
                       [&](const Box& other) { return overlaps(box, other); });
  };
  // A force's size goes only where its own arrow is the nearest force arrow.
  std::vector<PageSegment> forces;
  for (const figure::DiagramLabel& label : diagram_.labels) {
    if (label.arrow) forces.push_back({on_page(label.arrow->tail), on_page(label.arrow->tip)});
  }
  const auto nearest_is_own = [&](const Box& box, const figure::DiagramLabel& label) {
    if (!label.arrow) return true;
    const PagePoint centre{0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1)};
    const double own =
        distance_to_segment(centre, {on_page(label.arrow->tail), on_page(label.arrow->tip)});
    return std::all_of(forces.begin(), forces.end(), [&](const PageSegment& other) {
      return distance_to_segment(centre, other) >= own;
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
  canvas_.show_labels(placement.labels());
  for (std::size_t i = 0; i < owners.size(); ++i) {
    const Label& label = placement.labels()[i];
    layout_.labels.push_back(label.box);
    if (placed_) placed_->push_back({owners[i], label.text, label.box, leaders[i].first,
                                     leaders[i].second});
  }
}

}  // namespace iglic::render
