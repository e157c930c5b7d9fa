#include "iglic/core/contact_warnings.h"

#include <cmath>

#include "iglic/core/number_format.h"

namespace iglic {

std::vector<ContactWarning> contact_warnings(const PlacedObject& object,
                                             double near_vertex_fraction) {
  std::vector<ContactWarning> warnings;
  const std::vector<PlanarPoint> hull = convex_hull(object.polygon);
  const std::size_t n = object.polygon.vertices.size();
  for (std::size_t i = 0; i < object.fingers.size(); ++i) {
    const PlacedFinger& finger = object.fingers[i];
    const double depth = depth_inside_hull(hull, finger.point);
    if (depth > object.reach) warnings.push_back(ContactInConcavity{i, finger.name, depth});
    const Segment edge = polygon_edge(object.polygon, finger.edge);
    const double length = std::hypot(edge.end.x - edge.start.x, edge.end.y - edge.start.y);
    const bool nearer_start = finger.at <= 0.5;
    const PlanarPoint end = nearer_start ? edge.start : edge.end;
    const double distance = std::hypot(finger.point.x - end.x, finger.point.y - end.y);
    // Within the boundary reach of the margin counts as on it, so that a finger at 0.95
    // of its edge is as near its vertex as one at 0.05 (1 - 0.95 is 0.05 + 4e-17).
    if (distance <= near_vertex_fraction * length + object.reach) {
      const std::size_t vertex = nearer_start ? finger.edge : (finger.edge + 1) % n;
      warnings.push_back(ContactNearVertex{i, finger.name, vertex, distance, distance / length});
    }
  }
  return warnings;
}

namespace {

constexpr int kSentenceDigits = 3;

std::string sentence(const ContactInConcavity& w) {
  return finger_label(w.finger, w.name) + " is in a concavity, " +
         rounded_number(w.depth, kSentenceDigits) +
         " inside the convex hull: what it touches first, and the normal there, may differ "
         "from the model's";
}

std::string sentence(const ContactNearVertex& w) {
  return finger_label(w.finger, w.name) + " is " + rounded_number(w.distance, kSentenceDigits) +
         " from vertex " + std::to_string(w.vertex) + " (" +
         rounded_number(w.fraction, kSentenceDigits) +
         " of its edge): a small error in position puts it on the next edge, with another "
         "normal";
}

}  // namespace

std::string describe(const ContactWarning& warning) {
  return std::visit([](const auto& w) { return sentence(w); }, warning);
}

}  // namespace iglic
