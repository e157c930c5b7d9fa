#pragma once
// How far one finger may slide along the boundary before the outcome changes (the paper's
// Section III and Fig. 11; docs/model.md, "Margins"). On an edge the finger's normal is
// constant and its point moves linearly, so q (finger 1) or p2 (finger 2) moves linearly,
// and with it t2 and the ratio t2/t3, while psi1, psi2 and t_g/t3 stay fixed: along an
// edge the outcome is a function of the ratio alone, whose breakpoints chart_margins.h
// finds exactly. At a vertex the finger moves onto the next edge and its normal jumps,
// which may change the labelling of the fingers or put them out of opposition (slide).
// A finger that would reach the part of the boundary resting on the support leaves the
// reachable boundary, and that counts as a change too.

#include <array>
#include <cstddef>
#include <optional>

#include "iglic/core/boundary_path.h"
#include "iglic/core/object.h"
#include "iglic/core/outcome.h"
#include "iglic/core/two_finger_grasp.h"

namespace iglic {

/// The smallest slide of one finger along the boundary that changes the outcome.
struct ArcMargin {
  double distance{};        ///< Arc length, the object's length unit; always > 0.
  std::size_t finger{};     ///< Index in PlacedObject::fingers of the finger that slides.
  bool with_vertex_order{}; ///< It slides the way the vertices run (else against it).
  std::size_t toward_vertex{};  ///< The vertex at the end of the edge it starts along.
  BoundaryLocation where{};     ///< Where the outcome changes.
  /// The outcome there; empty where the finger reaches the part resting on the support.
  std::optional<Outcome> beyond{};
};

/// The arc margin of a two-finger object whose grasp has outcome `outcome` (as
/// analyze_two_fingers gives it, slide included). Empty where the outcome changes at zero
/// displacement (a finger given at a vertex whose edges' normals change the answer), and
/// for objects with other than two fingers. Precondition: `object` came from
/// place_object.
std::optional<ArcMargin> arc_margin(const PlacedObject& object, const BoundaryPath& path,
                                    Outcome outcome);

/// The same for two fingers on the boundary of `path` with the support and weight of
/// `support`, without a whole object: what the planner asks of every pair it sweeps.
/// ArcMargin::finger is 0 or 1, the index in `fingers`.
std::optional<ArcMargin> arc_margin(const BoundaryPath& path, const SupportedWeight& support,
                                    const std::array<const PlacedFinger*, 2>& fingers,
                                    Outcome outcome);

/// Where finger `finger` of a two-finger object touches after a slide of `distance` (either
/// sign), and the outcome of the grasp then: BoundaryPath::slide for the point and normal,
/// then the chart. Empty where the slide leaves the reachable boundary. The independent
/// check of arc_margin, and what a brute-force search or the planner samples.
std::optional<Outcome> outcome_after_slide(const PlacedObject& object, const BoundaryPath& path,
                                           std::size_t finger, double distance);

}  // namespace iglic
