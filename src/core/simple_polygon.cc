// polygon_error: is a vertex list a simple polygon, within the boundary reach?
//
// Two edges that do not share a vertex must stay farther apart than the reach r
// (kOnBoundaryTolerance times the size); consecutive edges must not fold back, that is the
// far end of neither may lie within r of the other. Checking every pair is quadratic, so
// the pairs are found by sweeps, each O(n log n):
//
// 1. A sweep line along x in the manner of Shamos and Hoey: the edges that the line meets,
//    ordered from bottom to top, in a balanced tree; each pair that becomes neighbours in
//    that order has its distance measured. Two edges that cross are neighbours just before
//    the leftmost crossing, as in Shamos and Hoey. For edges that come within r without
//    crossing, take the nearest such pair, a vertex v and an edge e at distance d <= r.
//    Where the vertical through v meets e, nothing lies between v and e (it would be nearer
//    to v, or have a vertex nearer to e), so an edge at v is e's neighbour on the line and
//    its distance to e, at most d, is measured.
// 2. The same sweep along y, for an e steeper than 45 degrees, where the horizontal
//    through v is the one that stays within d of the perpendicular from v.
// 3. Where the vertical (horizontal) through v misses e, the perpendicular from v meets e
//    within d of one of e's vertices, w, so |v - w| <= 2 d. A sweep over the vertices in x
//    with a window of 2 r holds every such pair; while no pair is found the vertices in
//    the window are more than r apart, so the window holds a bounded number of them.
//
// Comparisons inside the tree are exact in sign for edges farther apart than r, which is
// all that the argument needs: any nearer pair is itself a finding.
//
// For a small polygon (up to kMostVerticesForAllPairs) the sweeps' trees cost more than
// they save: every pair of edges is measured directly, with no allocation, and only where
// some pair is found within reach do the sweeps run, so that the pair named in the error
// is the one the sweeps name for any size.

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <numeric>
#include <set>
#include <span>
#include <utility>

#include "iglic/core/polygon.h"
#include "iglic/core/tolerance.h"

namespace iglic {
namespace {

using EdgePair = std::pair<std::size_t, std::size_t>;

// True where a comes before b in the sweep: by x, then by y, then by index, so that the
// sweep treats a vertical edge as if the line were turned by an infinitesimal angle.
bool sweeps_before(const std::vector<PlanarPoint>& points, std::size_t a, std::size_t b) {
  const PlanarPoint p = points[a];
  const PlanarPoint q = points[b];
  if (p.x != q.x) return p.x < q.x;
  if (p.y != q.y) return p.y < q.y;
  return a < b;
}

bool consecutive(std::size_t a, std::size_t b, std::size_t n) {
  return (a + 1) % n == b || (b + 1) % n == a;
}

int sign(double value) { return (value > 0.0) - (value < 0.0); }

// The squared distance from `point` to `segment`: the sweeps compare squares with the
// squared reach, on coordinates scaled to the unit size, sparing a square root per test.
double squared_distance(PlanarPoint point, const Segment& segment) {
  const double dx = segment.end.x - segment.start.x;
  const double dy = segment.end.y - segment.start.y;
  const double px = point.x - segment.start.x;
  const double py = point.y - segment.start.y;
  const double at = std::clamp((px * dx + py * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  const double ex = px - at * dx;
  const double ey = py - at * dy;
  return ex * ex + ey * ey;
}

// True where two edges (of non-zero length) come within `reach` of each other. Most pairs
// the sweeps measure are far apart, so their bounding boxes, widened by the reach, settle
// it first; then crossing, then the nearest endpoint, as in segment_distance.
bool within_reach(const Segment& a, const Segment& b, double reach) {
  const auto apart = [reach](double a0, double a1, double b0, double b1) {
    return std::min(a0, a1) - reach > std::max(b0, b1) || std::min(b0, b1) - reach > std::max(a0, a1);
  };
  if (apart(a.start.x, a.end.x, b.start.x, b.end.x) || apart(a.start.y, a.end.y, b.start.y, b.end.y)) {
    return false;
  }
  const auto opposite = [](double u, double v) { return (u < 0.0 && v > 0.0) || (u > 0.0 && v < 0.0); };
  if (opposite(cross_product(a.start, a.end, b.start), cross_product(a.start, a.end, b.end)) &&
      opposite(cross_product(b.start, b.end, a.start), cross_product(b.start, b.end, a.end))) {
    return true;
  }
  const double squared_reach = reach * reach;
  return squared_distance(b.start, a) <= squared_reach || squared_distance(b.end, a) <= squared_reach ||
         squared_distance(a.start, b) <= squared_reach || squared_distance(a.end, b) <= squared_reach;
}

Segment edge_of(const std::vector<PlanarPoint>& points, std::size_t e) {
  return {points[e], points[(e + 1) % points.size()]};
}

class EdgeSweep {
 public:
  EdgeSweep(const std::vector<PlanarPoint>& points, double reach)
      : points_(points), reach_(reach), first_(points.size()), last_(points.size()),
        status_(Below{this}), places_(points.size()) {
    const std::size_t n = points.size();
    for (std::size_t e = 0; e < n; ++e) {
      const std::size_t next = (e + 1) % n;
      const bool forwards = sweeps_before(points, e, next);
      first_[e] = forwards ? e : next;
      last_[e] = forwards ? next : e;
    }
  }

  // The first pair of edges, not consecutive, found within the reach of each other.
  std::optional<EdgePair> run(const std::vector<std::size_t>& vertex_order) {
    const std::size_t n = points_.size();
    for (const std::size_t v : vertex_order) {
      const std::size_t incident[2] = {(v + n - 1) % n, v};
      for (const std::size_t e : incident) {
        if (last_[e] == v) remove(e);
        if (found_) return found_;
      }
      for (const std::size_t e : incident) {
        if (first_[e] == v) insert(e);
        if (found_) return found_;
      }
    }
    return std::nullopt;
  }

 private:
  // Orders the edges on the sweep line from bottom to top. Both are on the line where the
  // later of their first endpoints is, so that point is compared with the other edge.
  struct Below {
    const EdgeSweep* sweep;
    bool operator()(std::size_t a, std::size_t b) const {
      if (a == b) return false;
      if (sweep->starts_before(b, a)) return sweep->side(b, a) < 0;
      return sweep->side(a, b) > 0;
    }
  };

  bool starts_before(std::size_t a, std::size_t b) const {
    return first_[a] != first_[b] && sweeps_before(points_, first_[a], first_[b]);
  }

  // Which side of edge `base` edge `other` lies on (-1 below, +1 above): its first endpoint
  // decides, or its last where the first lies on base's line (a shared vertex).
  int side(std::size_t base, std::size_t other) const {
    const PlanarPoint from = points_[first_[base]];
    const PlanarPoint to = points_[last_[base]];
    const int by_first = sign(cross_product(from, to, points_[first_[other]]));
    if (by_first != 0) return by_first;
    const int by_last = sign(cross_product(from, to, points_[last_[other]]));
    if (by_last != 0) return by_last;
    return other < base ? -1 : 1;  // collinear: a fixed order, and the pair is a finding
  }

  void insert(std::size_t e) {
    const auto place = status_.insert(e).first;
    places_[e] = place;
    if (std::next(place) != status_.end()) measure(e, *std::next(place));
    if (place != status_.begin()) measure(*std::prev(place), e);
  }

  void remove(std::size_t e) {
    const auto place = places_[e];
    const auto above = std::next(place);
    if (place != status_.begin() && above != status_.end()) measure(*std::prev(place), *above);
    status_.erase(place);
  }

  void measure(std::size_t a, std::size_t b) {
    if (found_ || consecutive(a, b, points_.size())) return;
    if (within_reach(edge_of(points_, a), edge_of(points_, b), reach_)) found_ = EdgePair{a, b};
  }

  const std::vector<PlanarPoint>& points_;
  double reach_;
  std::vector<std::size_t> first_;  // per edge, the endpoint the sweep meets first
  std::vector<std::size_t> last_;
  std::set<std::size_t, Below> status_;
  std::vector<std::set<std::size_t, Below>::iterator> places_;
  std::optional<EdgePair> found_{};
};

std::vector<std::size_t> sweep_order(const std::vector<PlanarPoint>& points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&points](std::size_t a, std::size_t b) { return sweeps_before(points, a, b); });
  return order;
}

// Step 3 of the file comment: the vertex pairs within twice the reach, by a sweep in x
// with a window ordered by y; for each, the edges at one vertex against those at the other.
std::optional<EdgePair> nearby_vertices(const std::vector<PlanarPoint>& points,
                                        const std::vector<std::size_t>& order, double reach) {
  const std::size_t n = points.size();
  const double window = 2.0 * reach;
  std::set<std::pair<double, std::size_t>> by_height;
  std::size_t oldest = 0;
  for (const std::size_t v : order) {
    const PlanarPoint p = points[v];
    while (points[order[oldest]].x < p.x - window) {
      by_height.erase({points[order[oldest]].y, order[oldest]});
      ++oldest;
    }
    for (auto it = by_height.lower_bound({p.y - window, 0});
         it != by_height.end() && it->first <= p.y + window; ++it) {
      const std::size_t w = it->second;
      for (const std::size_t a : {(v + n - 1) % n, v}) {
        for (const std::size_t b : {(w + n - 1) % n, w}) {
          if (a == b || consecutive(a, b, n)) continue;
          if (within_reach(edge_of(points, a), edge_of(points, b), reach)) {
            return EdgePair{a, b};
          }
        }
      }
    }
    by_height.insert({p.y, v});
  }
  return std::nullopt;
}

// True where some two edges that are not consecutive come within `reach`: every pair
// measured.
bool any_edges_within_reach(std::span<const PlanarPoint> points, double reach) {
  const std::size_t n = points.size();
  const auto edge = [&points, n](std::size_t e) { return Segment{points[e], points[(e + 1) % n]}; };
  for (std::size_t a = 0; a + 2 < n; ++a) {
    const Segment first = edge(a);
    // Edge n - 1 follows edge 0 round the boundary.
    for (std::size_t b = a + 2; b < (a == 0 ? n - 1 : n); ++b) {
      if (within_reach(first, edge(b), reach)) return true;
    }
  }
  return false;
}

std::optional<EdgePair> nearby_edges(const std::vector<PlanarPoint>& points, double reach) {
  const std::vector<std::size_t> order = sweep_order(points);
  if (auto found = EdgeSweep(points, reach).run(order)) return found;
  std::vector<PlanarPoint> turned(points.size());
  std::transform(points.begin(), points.end(), turned.begin(),
                 [](PlanarPoint p) { return PlanarPoint{p.y, p.x}; });
  if (auto found = EdgeSweep(turned, reach).run(sweep_order(turned))) return found;
  return nearby_vertices(points, order, reach);
}

EdgesMeet meeting(const Polygon& polygon, EdgePair edges, double reach) {
  const auto [first, second] = std::minmax(edges.first, edges.second);
  const Segment a = polygon_edge(polygon, first);
  const Segment b = polygon_edge(polygon, second);
  const double distance = segment_distance(a, b);
  // A crossing away from the endpoints; an endpoint within reach of the other edge is a
  // touch, whichever side of it rounding puts the endpoint.
  const bool endpoint_near = std::min({nearest_point_on_segment(a, b.start).distance,
                                       nearest_point_on_segment(a, b.end).distance,
                                       nearest_point_on_segment(b, a.start).distance,
                                       nearest_point_on_segment(b, a.end).distance}) <= reach;
  const EdgeMeeting how = distance == 0.0 && !endpoint_near ? EdgeMeeting::cross : EdgeMeeting::touch;
  return {first, second, how, distance, reach};
}

}  // namespace

namespace {

// Up to this many vertices every pair of edges is measured directly (see the file comment):
// below it that beats the sweeps' trees (32 vertices: 464 pairs, mostly settled by their
// bounding boxes).
constexpr std::size_t kMostVerticesForAllPairs = 32;

enum class EdgePairSearch { by_size, sweeps };

std::optional<PolygonError> find_polygon_error(const Polygon& polygon, EdgePairSearch search) {
  const std::vector<PlanarPoint>& v = polygon.vertices;
  const std::size_t n = v.size();
  if (n < 3) return TooFewVertices{n};
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y)) return NonFiniteVertex{i, v[i]};
  }
  const double size = bounding_size(polygon);
  const double reach = kOnBoundaryTolerance * size;
  for (std::size_t i = 0; i < n; ++i) {
    const Segment edge = polygon_edge(polygon, i);
    const double length = std::hypot(edge.end.x - edge.start.x, edge.end.y - edge.start.y);
    if (length <= reach) return ZeroLengthEdge{i, length, reach};
  }
  // The remaining tests on coordinates scaled to the unit size (edges are longer than the
  // reach, so the size is not zero), where squares neither overflow nor underflow. A small
  // polygon's are kept on the stack.
  std::array<PlanarPoint, kMostVerticesForAllPairs> small_unit;
  std::vector<PlanarPoint> large_unit(n > kMostVerticesForAllPairs ? n : 0);
  const std::span<PlanarPoint> unit = n > kMostVerticesForAllPairs
                                          ? std::span<PlanarPoint>(large_unit)
                                          : std::span<PlanarPoint>(small_unit.data(), n);
  const PlanarPoint corner{
      std::min_element(v.begin(), v.end(), [](PlanarPoint a, PlanarPoint b) { return a.x < b.x; })->x,
      std::min_element(v.begin(), v.end(), [](PlanarPoint a, PlanarPoint b) { return a.y < b.y; })->y};
  std::transform(v.begin(), v.end(), unit.begin(), [&](PlanarPoint p) {
    return PlanarPoint{(p.x - corner.x) / size, (p.y - corner.y) / size};
  });
  constexpr double kSquaredReach = kOnBoundaryTolerance * kOnBoundaryTolerance;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    const Segment edge{unit[i], unit[next]};
    const Segment next_edge{unit[next], unit[(next + 1) % n]};
    if (squared_distance(edge.start, next_edge) <= kSquaredReach ||
        squared_distance(next_edge.end, edge) <= kSquaredReach) {
      const auto [first, second] = std::minmax(i, next);
      return EdgesMeet{first, second, EdgeMeeting::fold_back, 0.0, reach};
    }
  }
  std::optional<EdgePair> edges;
  if (n > kMostVerticesForAllPairs || search == EdgePairSearch::sweeps) {
    if (large_unit.empty()) large_unit.assign(unit.begin(), unit.end());
    edges = nearby_edges(large_unit, kOnBoundaryTolerance);
  } else if (any_edges_within_reach(unit, kOnBoundaryTolerance)) {
    edges = nearby_edges(std::vector<PlanarPoint>(unit.begin(), unit.end()), kOnBoundaryTolerance);
  }
  if (edges) return meeting(polygon, *edges, reach);
  // Compared in the polygon's own unit, so that the area's square of a length neither
  // overflows nor underflows for very large or very small objects.
  if (std::abs(unit_signed_area(polygon)) <= kOnBoundaryTolerance) {
    return ZeroArea{std::abs(signed_area(polygon)), kOnBoundaryTolerance * size * size};
  }
  return std::nullopt;
}

}  // namespace

std::optional<PolygonError> polygon_error(const Polygon& polygon) {
  return find_polygon_error(polygon, EdgePairSearch::by_size);
}

std::optional<PolygonError> polygon_error_by_sweeps(const Polygon& polygon) {
  return find_polygon_error(polygon, EdgePairSearch::sweeps);
}

}  // namespace iglic
