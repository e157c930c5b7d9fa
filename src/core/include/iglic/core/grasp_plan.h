#pragma once
// Choosing an initial grasp (the paper's Conclusion, and Section III on position errors):
// sweep finger contacts along the reachable boundary of an object, classify every pair,
// and rank the pairs that give the wanted outcome, most insensitive to position errors
// first (margin_arc, core/arc_margin.h) or needing the least squeeze (c2*). The outcome of
// every pair is the liftability map: the paper's liftability regions made visible, finger
// 1's arc length across and finger 2's up. With three fingers the plan ranks triples that
// can lift clear (the fingers alone hold the object) by the least finger force, which
// with c3 = c4 = 0 the three equations of (1) fix.
//
// Positions lie at the centres of `resolution` equal cells of arc length over the
// reachable stretches (core/boundary_path.h), so that none is at a vertex or on the
// support, and each is given as {edge, at}, so that analyze reproduces it exactly: the
// planned grasps carry analyze's own answer for them.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "iglic/core/boundary_path.h"
#include "iglic/core/object.h"
#include "iglic/core/object_analysis.h"
#include "iglic/core/outcome.h"

namespace iglic {

/// What the plan looks for.
enum class WantedOutcome {
  break3,      ///< Contact 3 breaks.
  break4,      ///< Contact 4 breaks.
  lift,        ///< Any outcome in which a support contact breaks.
  lift_clear,  ///< Three fingers that hold the object off the support.
};

/// How the grasps with the wanted outcome are ranked.
enum class PlanRanking {
  /// margin_arc, largest first, grasps with a contact warning after all others; three
  /// fingers: how far every finger force stays above zero (the least), largest first.
  margin,
  /// c2*, smallest first; three fingers: the total finger force, smallest first.
  force,
};

/// The fewest and most positions per finger, and the defaults for two and three fingers.
inline constexpr std::size_t kMinPlanResolution = 2;
inline constexpr std::size_t kMaxPlanResolution = 4096;
inline constexpr std::size_t kDefaultPlanResolution = 200;
inline constexpr std::size_t kDefaultTripleResolution = 40;

struct PlanRequest {
  WantedOutcome want{WantedOutcome::lift};
  std::size_t fingers{2};  ///< 2 or 3; three fingers only with lift_clear.
  std::size_t resolution{kDefaultPlanResolution};
  std::size_t top{5};
  PlanRanking rank{PlanRanking::margin};
  double near_vertex_fraction{kNearVertexFraction};
};

/// True where `outcome` is what `want` asks of two fingers.
bool is_wanted(Outcome outcome, WantedOutcome want);

/// One position of the sweep, the same for every finger.
struct SweepPosition {
  double arc_length{};      ///< From vertex 0, in [0, perimeter).
  /// Along the reachable boundary: from the start of the first reachable stretch, the
  /// stretches laid end to end, so that two positions of one stretch are |along| apart.
  double along{};
  std::size_t stretch{};     ///< The reachable stretch it lies on.
  BoundaryLocation where{};  ///< Edge, at, point and the edge's inward normal.
  bool in_concavity{};       ///< A contact here would be warned about (Fig. 12) ...
  bool near_vertex{};        ///< ... or (Fig. 11).
};

/// The outcome of every pair of sweep positions, two fingers.
struct LiftabilityMap {
  std::vector<SweepPosition> positions{};  ///< In order of arc length.
  /// outcomes[j * n + i]: the first finger at position i, the second at j. Symmetric;
  /// the diagonal (both fingers at one point) is slide.
  std::vector<Outcome> outcomes{};
  /// Per position, the best outcome any pair through it gives: the wanted outcome where
  /// some pair gives it, else by the order break3, break4, break34, jam, slide of what
  /// lifts first. What the reachable boundary is coloured by.
  std::vector<Outcome> best_from{};

  std::size_t size() const { return positions.size(); }
  Outcome at(std::size_t i, std::size_t j) const { return outcomes[j * size() + i]; }
};

/// One planned grasp: where the fingers go, and analyze's answer for it.
struct PlannedGrasp {
  std::vector<std::size_t> positions{};  ///< Indices in the sweep's positions, one per finger.
  ObjectAnalysis analysis{};             ///< analyze_object of the object with these fingers.
  /// The ranking's figure: margin_arc or c2* (two fingers), the least or the total finger
  /// force (three), in the units of those fields.
  double score{};
  bool warned{};  ///< Some finger is in a concavity or near a vertex.
};

/// What plan_grasps found for one object.
struct GraspPlan {
  std::vector<SweepPosition> positions{};  ///< The sweep, for either finger count.
  std::optional<LiftabilityMap> map{};     ///< Two fingers only.
  std::vector<PlannedGrasp> best{};        ///< At most request.top, best first.
  std::size_t candidates{};                ///< Pairs (triples) with the wanted outcome.
  std::size_t combinations{};              ///< Pairs (triples) classified.
};

/// The sweep's positions on `path`: `resolution` cell centres of equal arc length over the
/// reachable stretches, nudged off any vertex they would lie within the boundary reach of.
std::vector<SweepPosition> sweep_positions(const PlacedObject& object, const BoundaryPath& path,
                                           std::size_t resolution, double near_vertex_fraction);

/// The plan for `description`, whose fingers are ignored. Splits its work over `threads`
/// threads (at least 1) with the same answer for any number. `progress`, where given, is
/// called now and then from the calling thread with the fraction done.
/// Precondition: place_object(description) succeeds (with any two fingers), and the
/// request is valid (fingers 2 or 3; 3 only with lift_clear; resolution within bounds).
GraspPlan plan_grasps(const ObjectDescription& description, const PlanRequest& request,
                      std::size_t threads = 1, void (*progress)(double, void*) = nullptr,
                      void* progress_context = nullptr);

}  // namespace iglic
