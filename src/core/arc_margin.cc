#include "iglic/core/arc_margin.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "iglic/core/chart_margins.h"
#include "iglic/core/two_finger_grasp.h"

namespace iglic {
namespace {

SupportedWeight support_of(const PlacedObject& object) {
  return {object.contact_3, object.contact_4, object.centre_of_gravity};
}

std::array<FingerContact, 2> with_moved(std::size_t finger, const FingerContact& moved,
                                        const FingerContact& other) {
  std::array<FingerContact, 2> contacts;
  contacts[finger] = moved;
  contacts[1 - finger] = other;
  return contacts;
}

// Where, as `finger` slides straight from `start` to `end` along one edge with one normal,
// the outcome first differs from `reference`. The labelling depends on the normals alone,
// so it holds along the whole slide, and with it the angles; the ratio moves linearly.
std::optional<RatioChange> change_along_edge(std::size_t finger, const FingerContact& start,
                                             const FingerContact& end,
                                             const FingerContact& other,
                                             const SupportedWeight& support,
                                             Outcome reference) {
  const std::optional<ChartLabelling> from = label_for_chart(with_moved(finger, start, other), support);
  if (!from) {
    if (reference == Outcome::slide) return std::nullopt;
    return RatioChange{0.0, Outcome::slide};
  }
  // Fingers that oppose put P inside the chart, where nothing slides.
  if (reference == Outcome::slide) return RatioChange{0.0, classify(from->configuration).outcome};
  const std::optional<ChartLabelling> to = label_for_chart(with_moved(finger, end, other), support);
  const double r0 = from->configuration.ratio;
  const double r1 = to->configuration.ratio;
  // Most edges of a finely divided boundary hold no breakpoint of chart_margins.h: where
  // the outcome at the start is the reference and none of r = 0, -f and rho_g f (f =
  // n24 - r) lies within the slide's ratios, with room for rounding, nothing changes on it.
  const LiftabilityResult at_start = classify(from->configuration);
  if (at_start.outcome == reference && at_start.n24) {
    const double f = *at_start.n24 - r0;
    const double rho = from->configuration.tg_ratio.value_or(0.0);
    const double lo = std::min(r0, r1);
    const double hi = std::max(r0, r1);
    bool breakpoint_within = false;
    for (const double b : {0.0, -f, rho * f}) {
      const double room = 1e-9 * (1.0 + std::abs(b) + std::abs(f));
      if (b >= lo - room && b <= hi + room) breakpoint_within = true;
    }
    if (!breakpoint_within) return std::nullopt;
  }
  return first_outcome_change(from->configuration, r0, r1, reference);
}

}  // namespace

std::optional<ArcMargin> arc_margin(const PlacedObject& object, const BoundaryPath& path,
                                    Outcome outcome) {
  if (object.fingers.size() != 2) return std::nullopt;
  return arc_margin(path, support_of(object), {&object.fingers[0], &object.fingers[1]}, outcome);
}

std::optional<ArcMargin> arc_margin(const BoundaryPath& path, const SupportedWeight& support,
                                    const std::array<const PlacedFinger*, 2>& fingers,
                                    Outcome outcome) {
  const std::size_t n = path.edge_count();
  std::optional<ArcMargin> best;
  for (std::size_t finger = 0; finger < 2; ++finger) {
    const PlacedFinger& moving = *fingers[finger];
    const PlacedFinger& still = *fingers[1 - finger];
    const FingerContact other{still.point, still.normal_angle};
    for (const bool forward : {true, false}) {
      // The first edge: the finger's own, or from a vertex the edge on that side of it;
      // `offset` is the arc length from that edge's start.
      std::size_t edge = moving.edge;
      double offset = moving.at * path.edge_length(edge);
      if (moving.vertex) {
        edge = forward ? *moving.vertex : (*moving.vertex + n - 1) % n;
        offset = forward ? 0.0 : path.edge_length(edge);
      }
      const std::size_t toward_vertex = forward ? (edge + 1) % n : edge;
      double travelled = 0.0;
      for (std::size_t step = 0; step <= n; ++step) {
        if (best && travelled >= best->distance) break;
        const double length = path.edge_length(edge);
        const double remaining = forward ? length - offset : offset;
        const double normal =
            edge == moving.edge && !moving.vertex ? moving.normal_angle : path.edge_normal(edge);
        const BoundaryLocation start = path.locate_on_edge(edge, offset / length);
        const BoundaryLocation end = path.locate_on_edge(edge, forward ? 1.0 : 0.0);
        const std::optional<RatioChange> change = change_along_edge(
            finger, {start.point, normal}, {end.point, normal}, other, support, outcome);
        const std::size_t end_vertex = forward ? (edge + 1) % n : edge;
        std::optional<double> found;
        std::optional<Outcome> beyond;
        if (change) {
          found = travelled + change->fraction * remaining;
          beyond = change->outcome;
        } else if (path.vertex_on_support(end_vertex)) {
          found = travelled + remaining;  // beyond lies the part resting on the support
        }
        if (found) {
          if (!best || *found < best->distance) {
            const double signed_distance = forward ? *found : -*found;
            best = ArcMargin{*found, finger, forward, toward_vertex,
                             path.locate(path.arc_length(moving) + signed_distance), beyond};
          }
          break;
        }
        travelled += remaining;
        edge = forward ? (edge + 1) % n : (edge + n - 1) % n;
        offset = forward ? 0.0 : path.edge_length(edge);
      }
    }
  }
  if (best && !(best->distance > 0.0)) return std::nullopt;
  return best;
}

std::optional<Outcome> outcome_after_slide(const PlacedObject& object, const BoundaryPath& path,
                                           std::size_t finger, double distance) {
  const PlacedFinger& moving = object.fingers[finger];
  if (!path.slide_stays_reachable(path.arc_length(moving), distance)) return std::nullopt;
  const BoundaryLocation landed = path.slide(moving, distance);
  const PlacedFinger& still = object.fingers[1 - finger];
  const std::optional<ChartLabelling> labelling =
      label_for_chart(with_moved(finger, {landed.point, landed.normal_angle},
                                 {still.point, still.normal_angle}),
                      support_of(object));
  if (!labelling) return Outcome::slide;
  return classify(labelling->configuration).outcome;
}

}  // namespace iglic
