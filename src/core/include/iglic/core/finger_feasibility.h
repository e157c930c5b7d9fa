#pragma once
// Grasps of two to eight fingers, exactly (docs/model.md, "Three or more fingers"). The
// unknowns are the finger forces c_1..c_k and the support forces c3 and c4, all >= 0, in
// units of mg; equilibrium (1)-(2) is three equations, W c = -w. Each question is linear
// feasibility: "can break 3" asks for a solution with c3 = 0 and c4 > 0, "can break 4"
// the mirror, "can lift clear" one with c3 = c4 = 0 (the fingers alone hold the object,
// Fig. 10). A non-empty feasible set {c >= 0 : A c = b} is its vertices plus the cone of
// its rays, and with three equations each vertex has at most rank(A) non-zero forces on
// independent columns and each extreme ray at most rank(A) + 1, so enumerating those
// column sets (at most 120 and 210 for eight fingers) answers exactly; a ray is a pure
// squeeze, W c = 0, which may press a support contact harder without end.
//
// Beside it, the paper's own rule (Section III): judge the grasp from its two-finger pairs
// on the chart, "one pair in B3 and another in B4" lifting clear. It is a heuristic, kept
// for comparison, never instead of the exact answer.

#include <cstddef>
#include <optional>
#include <vector>

#include "iglic/core/object.h"
#include "iglic/core/two_finger_grasp.h"

namespace iglic {

/// Contact forces that hold the object in equilibrium, all >= 0, in units of mg.
struct ForceWitness {
  std::vector<double> finger_forces{};  ///< c_i for each finger of the object, in order.
  double contact_3{};                    ///< c3, the left support contact's force.
  double contact_4{};                    ///< c4, the right one's.
};

/// What some choice of finger forces can do, each with forces that do it.
struct FingerFeasibility {
  std::optional<ForceWitness> can_break3{};      ///< A solution with c3 = 0 and c4 > 0.
  std::optional<ForceWitness> can_break4{};      ///< A solution with c4 = 0 and c3 > 0.
  std::optional<ForceWitness> can_lift_clear{};  ///< A solution with c3 = c4 = 0.
};

/// The exact answers for every finger of `object`. Forces count as zero within
/// kBoundaryTolerance of the size of the solution (at least mg); where several vertex
/// solutions answer, the witness is the one with the least total finger force; where only
/// a pure squeeze does, the witness adds that squeeze until the contact carries mg.
/// Precondition: `object` came from place_object.
FingerFeasibility finger_feasibility(const PlacedObject& object);

/// One pair of fingers judged on the chart.
struct FingerPair {
  std::size_t first{};   ///< Index in PlacedObject::fingers.
  std::size_t second{};  ///< A higher index.
  TwoFingerAnalysis analysis{};
};

/// The paper's rule, Section III, from the pairs' outcomes on the chart.
struct PaperRule {
  std::vector<FingerPair> pairs{};  ///< Every pair, (0, 1), (0, 2), ..., (1, 2), ...
  bool breaks3{};                   ///< Some pair's outcome is break3.
  bool breaks4{};                   ///< Some pair's outcome is break4.
  bool lifts_clear{};               ///< One pair breaks 3 and another 4, or one breaks both.
};

/// The rule for every pair of fingers of `object`.
PaperRule paper_rule(const PlacedObject& object);

/// Both answers for a grasp of two or more fingers, and where they agree.
struct MultiFingerAnalysis {
  FingerFeasibility exact{};
  PaperRule rule{};
  bool rule_agrees_on_break3{};
  bool rule_agrees_on_break4{};
  bool rule_agrees_on_lift_clear{};
};

/// finger_feasibility and paper_rule side by side.
MultiFingerAnalysis analyze_fingers(const PlacedObject& object);

}  // namespace iglic
