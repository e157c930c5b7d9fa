#pragma once
// An object placed for the chart (docs/model.md, "From an object to the chart"): a
// frictionless planar object resting on the support line y = min y under its weight, and
// the fingers that touch its boundary. Contact 3 is the leftmost and contact 4 the
// rightmost boundary point on the support; the object rests only if the weight's line of
// action passes strictly between them, inequality (7). A finger touches the boundary at a
// point with the boundary's inward normal there, unless the input gives the normal.
// "On the support", "at a vertex" and "on the boundary" are decided with the boundary
// reach of core/polygon.h (kOnBoundaryTolerance times the object's size).

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "iglic/core/polygon.h"
#include "iglic/core/wrench.h"

namespace iglic {

/// The fewest and the most fingers an object may carry.
inline constexpr std::size_t kMinFingers = 2;
inline constexpr std::size_t kMaxFingers = 8;

/// A finger given on an edge: `at` is the fraction of the way from vertex `edge` to the
/// next vertex, strictly between 0 and 1.
struct EdgePosition {
  std::size_t edge{};
  double at{};
};

/// A finger as the input describes it.
struct FingerDescription {
  /// On an edge, or a point snapped to the nearest boundary point (length units).
  std::variant<EdgePosition, PlanarPoint> where{};
  std::string name{};  ///< Empty when the input names none.
  /// The inward normal's direction, radians, in the object's frame as given; replaces the
  /// boundary's normal, and is required at a vertex, where the boundary has none.
  std::optional<double> normal_angle{};
};

/// An object as the input describes it, in its own frame.
struct ObjectDescription {
  std::string name{};
  Polygon polygon{};
  /// Length units; the area centroid when not given.
  std::optional<PlanarPoint> centre_of_gravity{};
  /// The edge to turn the object onto before it rests; it must lie on the convex hull.
  std::optional<std::size_t> rest_on_edge{};
  std::vector<FingerDescription> fingers{};
};

/// A finger on the boundary of a placed object.
struct PlacedFinger {
  std::string name{};
  PlanarPoint point{};    ///< On the boundary, length units.
  double normal_angle{};  ///< psi, the inward normal's direction, radians in (-pi, pi].
  std::size_t edge{};     ///< The edge the point lies on.
  double at{};            ///< Where on it: 0 at vertex `edge`, 1 at the next vertex.
  /// The vertex the finger is at, where it is at one (then its normal was given).
  std::optional<std::size_t> vertex{};
  bool normal_given{};  ///< The normal came from the input, not from the boundary.
};

/// An object resting on the support with its fingers, every point in the support's frame.
struct PlacedObject {
  std::string name{};
  Polygon polygon{};             ///< As it rests (turned onto rest_on_edge if given).
  double turned_by{};            ///< The turn applied, radians counter-clockwise.
  PlanarPoint turned_about{};    ///< The point it was turned about (vertex rest_on_edge).
  PlanarPoint centre_of_gravity{};
  double support_height{};       ///< The support line's y, the lowest y of the polygon.
  PlanarPoint contact_3{};       ///< The leftmost boundary point on the support.
  PlanarPoint contact_4{};       ///< The rightmost.
  std::vector<PlacedFinger> fingers{};
  double reach{};                ///< boundary_reach of the polygon, length units.
};

// Why an object cannot be placed. Indices count from 0, as the input lists them.

/// The centre of gravity has a coordinate that is NaN or infinite.
struct CentreOfGravityNotFinite {
  PlanarPoint value{};
};

/// rest_on_edge names an edge the polygon does not have.
struct RestEdgeOutOfRange {
  std::size_t edge{};
  std::size_t edge_count{};
};

/// rest_on_edge names an edge off the convex hull: a vertex lies beyond its line.
struct RestEdgeNotOnHull {
  std::size_t edge{};
  std::size_t vertex{};  ///< The vertex farthest beyond the edge's line.
  double overhang{};     ///< How far beyond, length units.
};

/// The object touches the support at one point only, so it cannot rest.
struct RestsOnOnePoint {
  PlanarPoint point{};
};

/// The weight's line of action does not pass strictly between the support contacts,
/// inequality (7): the object would tip.
struct WeightOutsideSupport {
  double weight_x{};     ///< x of the centre of gravity, length units.
  double contact_3_x{};
  double contact_4_x{};
};

/// Fewer than kMinFingers or more than kMaxFingers fingers.
struct FingerCountOutOfRange {
  std::size_t count{};
};

/// A finger names an edge the polygon does not have.
struct FingerEdgeOutOfRange {
  std::size_t edge{};
  std::size_t edge_count{};
};

/// A finger's `at` is not strictly between 0 and 1 (or is not a number).
struct FingerPositionNotInsideEdge {
  double at{};
};

/// A finger's point or normal has a value that is NaN or infinite.
struct FingerNotFinite {};

/// A finger's point is farther from the boundary than the reach that snaps it.
struct FingerOffBoundary {
  double distance{};  ///< Length units.
  double reach{};     ///< Length units.
};

/// A finger at a vertex without a normal: the boundary has no single normal there.
struct FingerAtVertex {
  std::size_t vertex{};
};

/// A finger on the part of the boundary that rests on the support: no finger reaches it.
struct FingerOnSupport {
  PlanarPoint point{};
};

/// A finger's given normal points out of the object: on an edge, away from the edge's
/// inward normal; at a convex vertex, outside the cone of its two edges' inward normals;
/// at a reflex vertex, away from both. A frictionless finger can push only inwards.
struct FingerNormalPointsOut {
  double normal_angle{};                 ///< The given normal, radians, as the object rests.
  std::vector<double> inward_normals{};  ///< The touched edges' inward normals, radians.
  bool at_convex_vertex{};
};

/// What is wrong with one finger.
using FingerProblem = std::variant<FingerEdgeOutOfRange, FingerPositionNotInsideEdge,
                                   FingerNotFinite, FingerOffBoundary, FingerAtVertex,
                                   FingerOnSupport, FingerNormalPointsOut>;

/// A finger that cannot be placed, by its index in the input and its name.
struct FingerError {
  std::size_t finger{};
  std::string name{};
  FingerProblem problem{};
};

/// Why an object cannot be placed: its polygon, its centre of gravity, its resting, the
/// number of fingers or one finger.
using ObjectError =
    std::variant<PolygonError, CentreOfGravityNotFinite, RestEdgeOutOfRange, RestEdgeNotOnHull,
                 RestsOnOnePoint, WeightOutsideSupport, FingerCountOutOfRange, FingerError>;

/// Whether place_object places the description's fingers too, or the object alone (for
/// the planner, which brings its own fingers and ignores any the input gives).
enum class FingerPlacement { place, ignore };

/// The placed object, or the first reason it cannot be placed: the polygon
/// (polygon_error), the centre of gravity, the edge to rest on, the resting (7), the number
/// of fingers, then each finger in order (the last two unless fingers are ignored).
std::variant<PlacedObject, ObjectError> place_object(
    const ObjectDescription& object, FingerPlacement fingers = FingerPlacement::place);

/// "finger 2 (thumb)", or "finger 2" where it has no name: how sentences name a finger.
std::string finger_label(std::size_t finger, const std::string& name);

/// The error in one plain sentence, without a place.
std::string describe(const ObjectError& error);

}  // namespace iglic
