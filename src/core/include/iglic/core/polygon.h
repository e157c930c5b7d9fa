#pragma once
// The geometry of a planar object's boundary: a simple polygon, convex or not, given in
// either orientation (docs/model.md, "From an object to the chart"). Edge i runs from
// vertex i to vertex i + 1, the last edge back to vertex 0; inward normals follow the
// actual orientation. Which polygons count as simple is decided with kOnBoundaryTolerance
// (core/tolerance.h), relative to the polygon's size, so that the answer does not depend on
// the rounding of decimal coordinates.

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "iglic/core/wrench.h"

namespace iglic {

/// A closed boundary: vertices in order, in the caller's length units.
struct Polygon {
  std::vector<PlanarPoint> vertices{};
};

/// A straight piece of boundary from `start` to `end`.
struct Segment {
  PlanarPoint start{};
  PlanarPoint end{};
};

/// Edge i of `polygon`: from vertex i to vertex i + 1 (the last edge back to vertex 0).
/// Precondition: i < polygon.vertices.size().
Segment polygon_edge(const Polygon& polygon, std::size_t i);

/// (a - origin) x (b - origin): twice the signed area of the triangle origin, a, b, positive
/// where the path origin -> a -> b turns left; squared length units.
double cross_product(PlanarPoint origin, PlanarPoint a, PlanarPoint b);

/// The point of a segment nearest to a given point.
struct SegmentPoint {
  double at{};          ///< Position along the segment: 0 at its start, 1 at its end.
  PlanarPoint point{};  ///< The point itself, length units.
  double distance{};    ///< Its distance from the given point, length units.
};

/// The point of `segment` nearest to `point`.
SegmentPoint nearest_point_on_segment(const Segment& segment, PlanarPoint point);

/// The distance between two closed segments, length units (zero where they meet).
double segment_distance(const Segment& a, const Segment& b);

/// The area enclosed, in squared length units: positive for counter-clockwise vertices.
double signed_area(const Polygon& polygon);
/// signed_area in units of the square of bounding_size's power of two: finite and free of underflow at any
/// scale, as the test for zero area needs.
double unit_signed_area(const Polygon& polygon);

/// The direction in which the vertices run.
enum class Orientation { counter_clockwise, clockwise };

/// counter_clockwise where signed_area is positive. Precondition: polygon_error is empty.
Orientation orientation(const Polygon& polygon);

/// The centroid of the enclosed area (the centre of gravity of a uniform plate), length
/// units. Precondition: polygon_error is empty.
PlanarPoint area_centroid(const Polygon& polygon);

/// The diagonal of the axis-aligned bounding box, length units: the size that every
/// tolerance of the object's geometry is relative to.
double bounding_size(const Polygon& polygon);

/// The length within which points of `polygon` count as coinciding:
/// kOnBoundaryTolerance times bounding_size.
double boundary_reach(const Polygon& polygon);

/// The direction of edge i's inward unit normal, radians in (-pi, pi]: the left normal
/// of a counter-clockwise boundary, the right normal of a clockwise one.
/// Precondition: polygon_error is empty and i < polygon.vertices.size().
double inward_normal_angle(const Polygon& polygon, std::size_t i);
/// The same for a polygon whose orientation is known: O(1), where the one above measures
/// the orientation (O(n)) first; for loops over every edge.
double inward_normal_angle(const Polygon& polygon, std::size_t i, Orientation turn);

/// The convex hull's vertices, counter-clockwise from the lowest-leftmost, without points
/// on the hull's edges (Andrew's monotone chain, O(n log n)).
/// Precondition: polygon_error is empty.
std::vector<PlanarPoint> convex_hull(const Polygon& polygon);

/// How far `point` lies inside the boundary of `hull` (as convex_hull returns it), length
/// units; zero on the hull's boundary.
double depth_inside_hull(const std::vector<PlanarPoint>& hull, PlanarPoint point);

/// The boundary point nearest to a given point.
struct BoundaryPoint {
  std::size_t edge{};   ///< The edge it lies on (the lower index where two edges tie).
  SegmentPoint where{};  ///< Where on that edge, and how far from the given point.
};

/// The boundary point of `polygon` nearest to `point`, by one pass over the edges (O(n)).
/// Precondition: the polygon has at least one vertex.
BoundaryPoint nearest_boundary_point(const Polygon& polygon, PlanarPoint point);

// The reasons a vertex list is not the boundary of an object. Indices count from 0, as the
// input lists vertices and edges.

/// Fewer than three vertices enclose nothing.
struct TooFewVertices {
  std::size_t count{};
};

/// A vertex with a coordinate that is NaN or infinite.
struct NonFiniteVertex {
  std::size_t vertex{};
  PlanarPoint value{};
};

/// An edge no longer than the boundary reach, so without a direction or a normal.
struct ZeroLengthEdge {
  std::size_t edge{};
  double length{};  ///< Length units.
  double reach{};   ///< boundary_reach, length units.
};

/// How two edges that must stay apart meet.
enum class EdgeMeeting {
  cross,      ///< Each passes through the other, away from their endpoints.
  touch,      ///< They come within the boundary reach without crossing.
  fold_back,  ///< Consecutive edges that double back over each other at their vertex.
};

/// Two edges that meet other than consecutive edges at their shared vertex.
struct EdgesMeet {
  std::size_t first_edge{};   ///< The lower index.
  std::size_t second_edge{};  ///< The higher index.
  EdgeMeeting how{EdgeMeeting::cross};
  double distance{};  ///< Between the two edges, length units (zero where they cross).
  double reach{};     ///< boundary_reach, length units.
};

/// A boundary that encloses no area (at most kOnBoundaryTolerance times the squared size).
struct ZeroArea {
  double area{};   ///< |signed_area|, squared length units.
  double limit{};  ///< The largest area that counts as zero, squared length units.
};

/// Why a vertex list is not a simple polygon.
using PolygonError =
    std::variant<TooFewVertices, NonFiniteVertex, ZeroLengthEdge, EdgesMeet, ZeroArea>;

/// Empty when `polygon` is a simple polygon: at least three vertices, every coordinate
/// finite, every edge longer than the boundary reach, consecutive edges meeting only at
/// their shared vertex, other edges farther apart than the reach, and an area above
/// kOnBoundaryTolerance times the squared size. Runs in O(n log n): sweep lines
/// (Shamos-Hoey) along x and along y, and a sweep over nearby vertex pairs; a polygon of
/// up to 32 vertices has every pair of edges measured instead, the sweeps running only to
/// name the pair where some pair meets, so the answer is the same for any size.
std::optional<PolygonError> polygon_error(const Polygon& polygon);

/// polygon_error with the sweeps whatever the size: the independent check of the direct
/// measure of small polygons.
std::optional<PolygonError> polygon_error_by_sweeps(const Polygon& polygon);

/// The error in one plain sentence, without a place ("edges 2 and 5 cross").
std::string describe(const PolygonError& error);

}  // namespace iglic
