#pragma once
// One object analysed as `iglic analyze` reports it (docs/model.md, "From an object to
// the chart" and "Three or more fingers"): placed on the support (inequality (7)), its
// two fingers on the chart through the wrench matrix of Eq. (1), or, with three fingers or
// more, the exact feasibility of (1)-(2) beside the paper's rule; and the warnings of
// Figs. 11 and 12 about where the fingers touch.

#include <optional>
#include <vector>

#include "iglic/core/arc_margin.h"
#include "iglic/core/contact_warnings.h"
#include "iglic/core/finger_feasibility.h"
#include "iglic/core/object.h"
#include "iglic/core/two_finger_grasp.h"

namespace iglic {

/// Everything analyze says about one placed object.
struct ObjectAnalysis {
  PlacedObject object{};
  /// With two fingers: the grasp on the chart, or why the object slides.
  std::optional<TwoFingerAnalysis> two_fingers{};
  /// With three fingers or more: the exact answers and the paper's rule.
  std::optional<MultiFingerAnalysis> fingers{};
  std::vector<ContactWarning> warnings{};
  /// With two fingers: the smallest slide of one finger that changes the outcome; empty
  /// where it changes at zero displacement.
  std::optional<ArcMargin> arc_margin{};
};

/// The analysis of `object`, which came from place_object. Contacts within
/// `near_vertex_fraction` of their edge's length from a vertex are warned about.
ObjectAnalysis analyze_object(PlacedObject object,
                              double near_vertex_fraction = kNearVertexFraction);

/// The grasp on the chart, where the object has two fingers that oppose; else null.
const TwoFingerGrasp* chart_grasp(const ObjectAnalysis& analysis);

}  // namespace iglic
