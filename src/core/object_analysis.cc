#include "iglic/core/object_analysis.h"

#include <utility>

namespace iglic {

ObjectAnalysis analyze_object(PlacedObject object, double near_vertex_fraction) {
  ObjectAnalysis analysis;
  analysis.warnings = contact_warnings(object, near_vertex_fraction);
  if (object.fingers.size() == 2) {
    analysis.two_fingers = analyze_two_fingers(object, 0, 1);
    analysis.arc_margin = arc_margin(object, BoundaryPath(object), outcome_of(*analysis.two_fingers));
  } else {
    analysis.fingers = analyze_fingers(object);
  }
  analysis.object = std::move(object);
  return analysis;
}

const TwoFingerGrasp* chart_grasp(const ObjectAnalysis& analysis) {
  if (!analysis.two_fingers) return nullptr;
  return std::get_if<TwoFingerGrasp>(&*analysis.two_fingers);
}

}  // namespace iglic
