#include "iglic/core/object.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

#include "iglic/core/angles.h"
#include "iglic/core/number_format.h"
#include "iglic/core/tolerance.h"

namespace iglic {
namespace {

bool is_finite(PlanarPoint p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// The turn of `angle` radians counter-clockwise about `centre`, applied through its cosine
// and sine.
struct Turn {
  PlanarPoint centre{};
  double angle{};
  double c{1.0};
  double s{0.0};

  PlanarPoint operator()(PlanarPoint p) const {
    if (angle == 0.0) return p;
    const double dx = p.x - centre.x;
    const double dy = p.y - centre.y;
    return {centre.x + c * dx - s * dy, centre.y + s * dx + c * dy};
  }
};

// The vertex farthest beyond edge k's line, on the side away from the object, and how far.
std::pair<std::size_t, double> overhang(const Polygon& polygon, std::size_t k) {
  const double normal = inward_normal_angle(polygon, k);
  const PlanarPoint start = polygon.vertices[k];
  std::pair<std::size_t, double> farthest{k, 0.0};
  for (std::size_t i = 0; i < polygon.vertices.size(); ++i) {
    const PlanarPoint p = polygon.vertices[i];
    const double beyond =
        -((p.x - start.x) * std::cos(normal) + (p.y - start.y) * std::sin(normal));
    if (beyond > farthest.second) farthest = {i, beyond};
  }
  return farthest;
}

// Whether a given normal points out of the object where the finger touches: a
// frictionless finger pushes along its normal, so the normal must point into the object.
// Unit vectors are compared within kOnBoundaryTolerance, so that a normal given along an
// edge's own inward normal (180 degrees on a right side) is accepted despite rounding.
std::optional<FingerNormalPointsOut> normal_points_out(const Polygon& polygon,
                                                       const PlacedFinger& finger) {
  const double given = finger.normal_angle;
  const auto along = [given](double inward) { return std::cos(given - inward); };
  if (!finger.vertex) {
    const double inward = inward_normal_angle(polygon, finger.edge);
    if (along(inward) > kOnBoundaryTolerance) return std::nullopt;
    return FingerNormalPointsOut{given, {inward}, false};
  }
  const std::size_t n = polygon.vertices.size();
  const std::size_t vertex = *finger.vertex;
  const double before = inward_normal_angle(polygon, (vertex + n - 1) % n);
  const double after = inward_normal_angle(polygon, vertex);
  // At a convex vertex the boundary turns the way it runs (left on a counter-clockwise
  // boundary), and the inward normals turn with it: from the normal before to the one
  // after, in the boundary's own sense, lies the cone of normals that push inwards.
  const double sense = orientation(polygon) == Orientation::counter_clockwise ? 1.0 : -1.0;
  const bool convex = sense * std::sin(after - before) > 0.0;
  if (convex) {
    const bool inside = sense * std::sin(given - before) >= -kOnBoundaryTolerance &&
                        sense * std::sin(after - given) >= -kOnBoundaryTolerance &&
                        along(before) + along(after) > 0.0;
    if (inside) return std::nullopt;
  } else if (along(before) > kOnBoundaryTolerance || along(after) > kOnBoundaryTolerance) {
    return std::nullopt;
  }
  return FingerNormalPointsOut{given, {before, after}, convex};
}

// Where a finger touches the boundary of `polygon` (already turned as the object rests),
// or why it cannot.
std::variant<PlacedFinger, FingerProblem> place_finger(const FingerDescription& finger,
                                                       const Polygon& polygon, const Turn& turn,
                                                       double support_height, double reach) {
  const std::size_t n = polygon.vertices.size();
  if (finger.normal_angle && !std::isfinite(*finger.normal_angle)) return FingerNotFinite{};
  PlacedFinger placed;
  placed.name = finger.name;
  if (const auto* on_edge = std::get_if<EdgePosition>(&finger.where)) {
    if (on_edge->edge >= n) return FingerEdgeOutOfRange{on_edge->edge, n};
    if (!(on_edge->at > 0.0 && on_edge->at < 1.0)) return FingerPositionNotInsideEdge{on_edge->at};
    const Segment edge = polygon_edge(polygon, on_edge->edge);
    placed.edge = on_edge->edge;
    placed.at = on_edge->at;
    placed.point = {edge.start.x + on_edge->at * (edge.end.x - edge.start.x),
                    edge.start.y + on_edge->at * (edge.end.y - edge.start.y)};
  } else {
    const PlanarPoint given = std::get<PlanarPoint>(finger.where);
    if (!is_finite(given)) return FingerNotFinite{};
    const BoundaryPoint nearest = nearest_boundary_point(polygon, turn(given));
    if (nearest.where.distance > reach) return FingerOffBoundary{nearest.where.distance, reach};
    placed.edge = nearest.edge;
    placed.at = nearest.where.at;
    placed.point = nearest.where.point;
  }
  // Within the reach of a vertex the finger is at it, whichever way it was given.
  const Segment edge = polygon_edge(polygon, placed.edge);
  const double to_start = std::hypot(placed.point.x - edge.start.x, placed.point.y - edge.start.y);
  const double to_end = std::hypot(placed.point.x - edge.end.x, placed.point.y - edge.end.y);
  if (std::min(to_start, to_end) <= reach) {
    const bool at_start = to_start <= to_end;
    const std::size_t vertex = at_start ? placed.edge : (placed.edge + 1) % n;
    if (!finger.normal_angle) return FingerAtVertex{vertex};
    placed.vertex = vertex;
    placed.point = at_start ? edge.start : edge.end;
    placed.at = at_start ? 0.0 : 1.0;
  }
  if (placed.point.y <= support_height + reach) return FingerOnSupport{placed.point};
  placed.normal_given = finger.normal_angle.has_value();
  placed.normal_angle = finger.normal_angle
                            ? normalize_to_minus_pi_pi(*finger.normal_angle + turn.angle)
                            : inward_normal_angle(polygon, placed.edge);
  if (placed.normal_given) {
    if (auto out = normal_points_out(polygon, placed)) return *out;
  }
  return placed;
}

}  // namespace

std::variant<PlacedObject, ObjectError> place_object(const ObjectDescription& object,
                                                     FingerPlacement fingers) {
  if (auto error = polygon_error(object.polygon)) return ObjectError{*error};
  if (object.centre_of_gravity && !is_finite(*object.centre_of_gravity)) {
    return CentreOfGravityNotFinite{*object.centre_of_gravity};
  }
  PlacedObject placed;
  placed.name = object.name;
  placed.polygon = object.polygon;
  placed.reach = boundary_reach(object.polygon);
  const std::size_t n = object.polygon.vertices.size();

  Turn turn;
  if (object.rest_on_edge) {
    const std::size_t k = *object.rest_on_edge;
    if (k >= n) return RestEdgeOutOfRange{k, n};
    // An edge of the convex hull has every vertex on the object's side of its line.
    const auto [vertex, beyond] = overhang(object.polygon, k);
    if (beyond > placed.reach) return RestEdgeNotOnHull{k, vertex, beyond};
    // Turn the edge's inward normal n = (cos phi, sin phi) to point straight up, +y: by
    // pi/2 - phi, whose cosine is n_y and sine n_x. Taken from the edge's own direction
    // rather than through cos and sin of the angle, an axis-aligned edge turns exactly
    // (cos(pi/2) would leave 6e-17 in every turned coordinate).
    const Segment edge = polygon_edge(object.polygon, k);
    const double dx = edge.end.x - edge.start.x;
    const double dy = edge.end.y - edge.start.y;
    const double length = std::hypot(dx, dy);
    const double sense = orientation(object.polygon) == Orientation::counter_clockwise ? 1 : -1;
    const double normal_x = -sense * dy / length;
    const double normal_y = sense * dx / length;
    turn = {object.polygon.vertices[k],
            normalize_to_minus_pi_pi(kHalfPi - inward_normal_angle(object.polygon, k)),
            normal_y, normal_x};
    std::transform(placed.polygon.vertices.begin(), placed.polygon.vertices.end(),
                   placed.polygon.vertices.begin(), turn);
  }
  placed.turned_by = turn.angle;
  placed.turned_about = turn.centre;
  placed.centre_of_gravity = object.centre_of_gravity ? turn(*object.centre_of_gravity)
                                                      : area_centroid(placed.polygon);

  // Contacts 3 and 4: the extreme vertices on the support line; an edge lying on it
  // contributes its endpoints, which are such vertices.
  const std::vector<PlanarPoint>& v = placed.polygon.vertices;
  placed.support_height =
      std::min_element(v.begin(), v.end(), [](PlanarPoint a, PlanarPoint b) { return a.y < b.y; })
          ->y;
  double x3 = std::numeric_limits<double>::infinity();
  double x4 = -std::numeric_limits<double>::infinity();
  for (const PlanarPoint p : v) {
    if (p.y > placed.support_height + placed.reach) continue;
    x3 = std::min(x3, p.x);
    x4 = std::max(x4, p.x);
  }
  placed.contact_3 = {x3, placed.support_height};
  placed.contact_4 = {x4, placed.support_height};
  if (x4 - x3 <= placed.reach) return RestsOnOnePoint{placed.contact_3};
  // Inequality (7): the weight passes strictly between the support contacts.
  const double xg = placed.centre_of_gravity.x;
  if (!(xg - x3 > placed.reach && x4 - xg > placed.reach)) {
    return WeightOutsideSupport{xg, x3, x4};
  }

  if (fingers == FingerPlacement::ignore) return placed;
  const std::size_t count = object.fingers.size();
  if (count < kMinFingers || count > kMaxFingers) return FingerCountOutOfRange{count};
  for (std::size_t i = 0; i < count; ++i) {
    const FingerDescription& finger = object.fingers[i];
    auto result = place_finger(finger, placed.polygon, turn, placed.support_height, placed.reach);
    if (auto* problem = std::get_if<FingerProblem>(&result)) {
      return FingerError{i, finger.name, *problem};
    }
    placed.fingers.push_back(std::get<PlacedFinger>(std::move(result)));
  }
  return placed;
}

std::string finger_label(std::size_t finger, const std::string& name) {
  std::string label = "finger " + std::to_string(finger);
  if (!name.empty()) label += " (" + name + ")";
  return label;
}

namespace {

constexpr int kSentenceDigits = 3;

std::string number(double value) { return rounded_number(value, kSentenceDigits); }

std::string sentence(const PolygonError& e) { return describe(e); }

std::string sentence(const CentreOfGravityNotFinite&) {
  return "the centre of gravity has a coordinate that is not a finite number";
}

std::string sentence(const RestEdgeOutOfRange& e) {
  return "there is no edge " + std::to_string(e.edge) + " to rest on: the polygon has " +
         std::to_string(e.edge_count) + " edges";
}

std::string sentence(const RestEdgeNotOnHull& e) {
  return "edge " + std::to_string(e.edge) +
         " is not an edge of the convex hull, so the object cannot rest on it (vertex " +
         std::to_string(e.vertex) + " is " + number(e.overhang) + " beyond its line)";
}

std::string sentence(const RestsOnOnePoint& e) {
  return "the object touches the support at one point only (x = " + number(e.point.x) +
         "), so it cannot rest on it";
}

std::string sentence(const WeightOutsideSupport& e) {
  return "the weight's line of action (x = " + number(e.weight_x) +
         ") does not pass strictly between the support contacts (x = " + number(e.contact_3_x) +
         " and " + number(e.contact_4_x) + "): the object would tip over";
}

std::string sentence(const FingerCountOutOfRange& e) {
  return "an object takes " + std::to_string(kMinFingers) + " to " + std::to_string(kMaxFingers) +
         " fingers, not " + std::to_string(e.count);
}

std::string problem(const FingerEdgeOutOfRange& e) {
  return "is on edge " + std::to_string(e.edge) + ", but the polygon has " +
         std::to_string(e.edge_count) + " edges";
}

std::string problem(const FingerPositionNotInsideEdge& e) {
  return "is at " + number(e.at) + " along its edge, which must lie strictly between 0 and 1";
}

std::string problem(const FingerNotFinite&) {
  return "has a coordinate or a normal that is not a finite number";
}

std::string problem(const FingerOffBoundary& e) {
  return "is " + number(e.distance) + " from the boundary (snapping reaches " + number(e.reach) +
         ")";
}

std::string problem(const FingerAtVertex& e) {
  return "is at vertex " + std::to_string(e.vertex) +
         ", where the boundary has no single normal: give its normal";
}

std::string problem(const FingerNormalPointsOut& e) {
  const auto degrees = [](double radians) {
    return rounded_number(radians * 180.0 / kPi, 4) + " deg";
  };
  std::string text = "has a normal (" + degrees(e.normal_angle) +
                     ", as the object rests) that points out of the object: ";
  if (e.inward_normals.size() == 1) {
    text += "its edge's inward normal is " + degrees(e.inward_normals[0]);
  } else if (e.at_convex_vertex) {
    text += "at this vertex it must lie between its edges' inward normals, " +
            degrees(e.inward_normals[0]) + " and " + degrees(e.inward_normals[1]);
  } else {
    text += "it points away from both edges' inward normals, " + degrees(e.inward_normals[0]) +
            " and " + degrees(e.inward_normals[1]);
  }
  return text + "; a frictionless finger can only push into the object";
}

std::string problem(const FingerOnSupport&) {
  return "is on the part of the boundary that rests on the support, which no finger reaches";
}

std::string sentence(const FingerError& e) {
  return finger_label(e.finger, e.name) + " " +
         std::visit([](const auto& p) { return problem(p); }, e.problem);
}

}  // namespace

std::string describe(const ObjectError& error) {
  return std::visit([](const auto& e) { return sentence(e); }, error);
}

}  // namespace iglic
