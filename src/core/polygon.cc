#include "iglic/core/polygon.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "iglic/core/angles.h"
#include "iglic/core/number_format.h"
#include "iglic/core/tolerance.h"

namespace iglic {

Segment polygon_edge(const Polygon& polygon, std::size_t i) {
  assert(i < polygon.vertices.size());
  return {polygon.vertices[i], polygon.vertices[(i + 1) % polygon.vertices.size()]};
}

double cross_product(PlanarPoint origin, PlanarPoint a, PlanarPoint b) {
  return (a.x - origin.x) * (b.y - origin.y) - (a.y - origin.y) * (b.x - origin.x);
}

SegmentPoint nearest_point_on_segment(const Segment& segment, PlanarPoint point) {
  const double dx = segment.end.x - segment.start.x;
  const double dy = segment.end.y - segment.start.y;
  double at = 0.0;
  const double size = std::max(std::abs(dx), std::abs(dy));
  if (size > 0.0) {
    // The projection in units of the power of two nearest below the segment's size: the
    // squares stay near 1, so that a segment 1e155 long (whose squared length overflows)
    // or 1e-155 long (whose squared length underflows) projects like any other, and, the
    // division by a power of two being exact, every other segment exactly as before.
    const double unit = std::ldexp(1.0, std::ilogb(size));
    const double ux = dx / unit;
    const double uy = dy / unit;
    at = ((point.x - segment.start.x) / unit * ux + (point.y - segment.start.y) / unit * uy) /
         (ux * ux + uy * uy);
    // A point so far away that its offset overflows gives NaN: nearest at the start.
    at = std::isnan(at) ? 0.0 : std::clamp(at, 0.0, 1.0);
  }
  // The ends exactly, not start + 1 * (end - start), which may miss the end by rounding.
  const PlanarPoint nearest = at == 0.0   ? segment.start
                              : at == 1.0 ? segment.end
                                          : PlanarPoint{segment.start.x + at * dx,
                                                        segment.start.y + at * dy};
  return {at, nearest, std::hypot(point.x - nearest.x, point.y - nearest.y)};
}

double segment_distance(const Segment& a, const Segment& b) {
  const double b_start = cross_product(a.start, a.end, b.start);
  const double b_end = cross_product(a.start, a.end, b.end);
  const double a_start = cross_product(b.start, b.end, a.start);
  const double a_end = cross_product(b.start, b.end, a.end);
  const auto opposite = [](double u, double v) { return (u < 0.0 && v > 0.0) || (u > 0.0 && v < 0.0); };
  if (opposite(b_start, b_end) && opposite(a_start, a_end)) return 0.0;
  // Segments that do not cross are nearest at an endpoint of one of them.
  return std::min({nearest_point_on_segment(a, b.start).distance,
                   nearest_point_on_segment(a, b.end).distance,
                   nearest_point_on_segment(b, a.start).distance,
                   nearest_point_on_segment(b, a.end).distance});
}

namespace {

// Twice the signed area and the first moments of area, about vertex 0 and in units of
// `unit` (a length of the polygon's own size, within a factor of 2): the shoelace over the triangles
// (v0, vi, vi+1). Summed in the polygon's own unit, the products stay near 1 whatever
// the coordinates' unit, so that neither a polygon 1e-150 across (whose area underflows)
// nor one 1e160 across (whose area overflows) loses its area, and a far-away polygon
// keeps its digits.
struct UnitAreaSums {
  double unit{1.0};
  double twice_area{};  ///< In unit^2.
  double moment_x{};    ///< 6 times the first moment about x = v0.x, in unit^3.
  double moment_y{};
};

UnitAreaSums unit_area_sums(const Polygon& polygon) {
  const std::vector<PlanarPoint>& v = polygon.vertices;
  UnitAreaSums sums;
  // The power of two nearest below the polygon's size: dividing by it is exact, so a
  // polygon whose area and centroid are exact in its coordinates keeps them exact.
  const double size = bounding_size(polygon);
  if (size > 0.0 && std::isfinite(size)) sums.unit = std::ldexp(1.0, std::ilogb(size));
  const auto offset = [&](std::size_t i) {
    return PlanarPoint{(v[i].x - v[0].x) / sums.unit, (v[i].y - v[0].y) / sums.unit};
  };
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    const PlanarPoint a = offset(i);
    const PlanarPoint b = offset(i + 1);
    const double weight = a.x * b.y - a.y * b.x;
    sums.twice_area += weight;
    sums.moment_x += weight * (a.x + b.x);
    sums.moment_y += weight * (a.y + b.y);
  }
  return sums;
}

}  // namespace

double signed_area(const Polygon& polygon) {
  const UnitAreaSums sums = unit_area_sums(polygon);
  return 0.5 * sums.twice_area * sums.unit * sums.unit;
}

double unit_signed_area(const Polygon& polygon) { return 0.5 * unit_area_sums(polygon).twice_area; }

Orientation orientation(const Polygon& polygon) {
  // The sign in the polygon's own unit, which neither overflows nor underflows.
  return unit_area_sums(polygon).twice_area > 0.0 ? Orientation::counter_clockwise
                                                  : Orientation::clockwise;
}

PlanarPoint area_centroid(const Polygon& polygon) {
  // The triangles (v0, vi, vi+1) weighted by their signed areas.
  const UnitAreaSums sums = unit_area_sums(polygon);
  assert(sums.twice_area != 0.0);
  const PlanarPoint origin = polygon.vertices.front();
  return {origin.x + sums.unit * (sums.moment_x / (3.0 * sums.twice_area)),
          origin.y + sums.unit * (sums.moment_y / (3.0 * sums.twice_area))};
}

double bounding_size(const Polygon& polygon) {
  if (polygon.vertices.empty()) return 0.0;
  const auto [min_x, max_x] = std::minmax_element(
      polygon.vertices.begin(), polygon.vertices.end(),
      [](PlanarPoint a, PlanarPoint b) { return a.x < b.x; });
  const auto [min_y, max_y] = std::minmax_element(
      polygon.vertices.begin(), polygon.vertices.end(),
      [](PlanarPoint a, PlanarPoint b) { return a.y < b.y; });
  return std::hypot(max_x->x - min_x->x, max_y->y - min_y->y);
}

double boundary_reach(const Polygon& polygon) {
  return kOnBoundaryTolerance * bounding_size(polygon);
}

double inward_normal_angle(const Polygon& polygon, std::size_t i) {
  return inward_normal_angle(polygon, i, orientation(polygon));
}

double inward_normal_angle(const Polygon& polygon, std::size_t i, Orientation turn) {
  const Segment edge = polygon_edge(polygon, i);
  const double dx = edge.end.x - edge.start.x;
  const double dy = edge.end.y - edge.start.y;
  // The left normal (-dy, dx) points inwards on a counter-clockwise boundary.
  const double angle =
      turn == Orientation::counter_clockwise ? std::atan2(dx, -dy) : std::atan2(-dx, dy);
  return normalize_to_minus_pi_pi(angle);
}

std::vector<PlanarPoint> convex_hull(const Polygon& polygon) {
  std::vector<PlanarPoint> points = polygon.vertices;
  std::sort(points.begin(), points.end(),
            [](PlanarPoint a, PlanarPoint b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  // Andrew's monotone chain: the lower hull left to right, then the upper right to left,
  // dropping every point that does not turn left (so none on a hull edge). The turns are
  // measured in the polygon's own power-of-two unit, as its area is, so that their
  // products neither underflow (every turn reading as straight) nor overflow.
  const double size_of_polygon = bounding_size(polygon);
  const double unit = size_of_polygon > 0.0 && std::isfinite(size_of_polygon)
                          ? std::ldexp(1.0, std::ilogb(size_of_polygon))
                          : 1.0;
  const auto not_left = [unit](PlanarPoint origin, PlanarPoint a, PlanarPoint b) {
    return ((a.x - origin.x) / unit) * ((b.y - origin.y) / unit) -
               ((a.y - origin.y) / unit) * ((b.x - origin.x) / unit) <=
           0.0;
  };
  std::vector<PlanarPoint> hull(2 * points.size());
  std::size_t size = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (size >= 2 && not_left(hull[size - 2], hull[size - 1], points[i])) --size;
    hull[size++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = size + 1; i-- > 0;) {
    while (size >= lower && not_left(hull[size - 2], hull[size - 1], points[i])) --size;
    hull[size++] = points[i];
  }
  hull.resize(size - 1);  // the last point is the first again
  return hull;
}

double depth_inside_hull(const std::vector<PlanarPoint>& hull, PlanarPoint point) {
  // Inside a convex polygon the nearest boundary point lies on the nearest edge.
  double depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Segment edge{hull[i], hull[(i + 1) % hull.size()]};
    depth = std::min(depth, nearest_point_on_segment(edge, point).distance);
  }
  return depth;
}

BoundaryPoint nearest_boundary_point(const Polygon& polygon, PlanarPoint point) {
  assert(!polygon.vertices.empty());
  BoundaryPoint best{0, nearest_point_on_segment(polygon_edge(polygon, 0), point)};
  for (std::size_t i = 1; i < polygon.vertices.size(); ++i) {
    const SegmentPoint candidate = nearest_point_on_segment(polygon_edge(polygon, i), point);
    if (candidate.distance < best.where.distance) best = {i, candidate};
  }
  return best;
}

namespace {

constexpr int kSentenceDigits = 3;

std::string number(double value) { return rounded_number(value, kSentenceDigits); }

std::string sentence(const TooFewVertices& e) {
  return "a polygon needs at least 3 vertices, not " + std::to_string(e.count);
}

std::string sentence(const NonFiniteVertex& e) {
  return "vertex " + std::to_string(e.vertex) + " has a coordinate that is not a finite number";
}

std::string sentence(const ZeroLengthEdge& e) {
  return "edge " + std::to_string(e.edge) + " has no length (" + number(e.length) +
         ", and up to " + number(e.reach) + " counts as none)";
}

std::string sentence(const EdgesMeet& e) {
  const std::string edges =
      "edges " + std::to_string(e.first_edge) + " and " + std::to_string(e.second_edge);
  switch (e.how) {
    case EdgeMeeting::cross: return edges + " cross";
    case EdgeMeeting::touch:
      return edges + " touch (" + number(e.distance) + " apart, and touching reaches " +
             number(e.reach) + ")";
    case EdgeMeeting::fold_back: return edges + " fold back over each other";
  }
  assert(false && "unknown EdgeMeeting");
  return edges;
}

std::string sentence(const ZeroArea& e) {
  return "the polygon encloses no area (" + number(e.area) + ", and up to " + number(e.limit) +
         " counts as none)";
}

}  // namespace

std::string describe(const PolygonError& error) {
  return std::visit([](const auto& e) { return sentence(e); }, error);
}

}  // namespace iglic
