// The geometry of an object's boundary (core/polygon.h): measures, normals, the convex
// hull, and which vertex lists are simple polygons, decided within the boundary reach.

#include "iglic/core/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/random_polygons.h"
#include "iglic/core/angles.h"
#include "iglic/core/tolerance.h"

namespace iglic {
namespace {

// Measures of small polygons are sums of a few products of small numbers: a few ulps.
constexpr double kExact = 8 * std::numeric_limits<double>::epsilon();

const Polygon kBlock{{{0, 0}, {3, 0}, {3, 2}, {0, 2}}};
const Polygon kTrapezoid{{{0, 0}, {4, 0}, {3, 2}, {1, 2}}};

Polygon reversed(Polygon polygon) {
  std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  return polygon;
}

template <class Error>
bool is(const std::optional<PolygonError>& error) {
  return error && std::holds_alternative<Error>(*error);
}

// The O(n^2) definition of a simple polygon that the sweeps must reproduce: no two edges
// that do not share a vertex within the reach, no consecutive edges folding back.
bool simple_by_every_pair(const Polygon& polygon) {
  const std::size_t n = polygon.vertices.size();
  const double reach = boundary_reach(polygon);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Segment a = polygon_edge(polygon, i);
      const Segment b = polygon_edge(polygon, j);
      if (j == i + 1 || (i == 0 && j == n - 1)) {
        const Segment& first = j == i + 1 ? a : b;
        const Segment& second = j == i + 1 ? b : a;
        if (nearest_point_on_segment(second, first.start).distance <= reach ||
            nearest_point_on_segment(first, second.end).distance <= reach) {
          return false;
        }
      } else if (segment_distance(a, b) <= reach) {
        return false;
      }
    }
  }
  return true;
}

// The shoelace area is positive counter-clockwise and changes sign with the orientation.
TEST(Polygon, SignedAreaFollowsTheOrientation) {
  const Polygon block = kBlock;
  EXPECT_NEAR(signed_area(block), 6.0, kExact);
  EXPECT_NEAR(signed_area(reversed(block)), -6.0, kExact);
  EXPECT_EQ(orientation(block), Orientation::counter_clockwise);
  EXPECT_EQ(orientation(reversed(block)), Orientation::clockwise);
}

// The area centroid of the trapezoid is (2, h (b1 + 2 b2) / (3 (b1 + b2))) = (2, 8/9).
TEST(Polygon, AreaCentroidOfTheTrapezoid) {
  const PlanarPoint centroid = area_centroid(kTrapezoid);
  EXPECT_NEAR(centroid.x, 2.0, kExact);
  EXPECT_NEAR(centroid.y, 8.0 / 9.0, kExact);
  const PlanarPoint reversed_centroid = area_centroid(reversed(kTrapezoid));
  EXPECT_NEAR(reversed_centroid.x, 2.0, kExact);
  EXPECT_NEAR(reversed_centroid.y, 8.0 / 9.0, kExact);
}

// Coordinates may be in any unit: the trapezoid scaled by 2^-1000 or 2^1000, whose area
// underflows or overflows a double, is still valid, keeps its orientation, and its centroid
// scales with it exactly (the sums run in the polygon's own power-of-two unit).
TEST(Polygon, AnyScaleKeepsAreaOrientationAndCentroid) {
  for (const int exponent : {-1000, -500, 0, 500, 1000}) {
    Polygon scaled = kTrapezoid;
    for (PlanarPoint& p : scaled.vertices) p = {std::ldexp(p.x, exponent), std::ldexp(p.y, exponent)};
    EXPECT_FALSE(polygon_error(scaled).has_value()) << "2^" << exponent;
    EXPECT_EQ(orientation(scaled), Orientation::counter_clockwise) << "2^" << exponent;
    EXPECT_EQ(orientation(reversed(scaled)), Orientation::clockwise) << "2^" << exponent;
    const PlanarPoint centroid = area_centroid(scaled);
    EXPECT_NEAR(std::ldexp(centroid.x, -exponent), 2.0, kExact) << "2^" << exponent;
    EXPECT_NEAR(std::ldexp(centroid.y, -exponent), 8.0 / 9.0, kExact) << "2^" << exponent;
  }
}

// Nearest points and the convex hull hold at any scale too: at 2^+-520 a segment's squared
// length overflows or underflows a double, and so do the hull's turn products.
TEST(Polygon, AnyScaleKeepsNearestPointsAndTheHull) {
  for (const int exponent : {-1000, -520, 0, 520, 1000}) {
    const auto scaled = [exponent](PlanarPoint p) {
      return PlanarPoint{std::ldexp(p.x, exponent), std::ldexp(p.y, exponent)};
    };
    const SegmentPoint on_side =
        nearest_point_on_segment({scaled({3, 0}), scaled({3, 2})}, scaled({3, 0.5}));
    EXPECT_EQ(on_side.at, 0.25) << "2^" << exponent;
    EXPECT_EQ(on_side.distance, 0.0) << "2^" << exponent;
    Polygon u{{{0, 0}, {4, 0}, {4, 3}, {3, 3}, {3, 1.5}, {1, 1.5}, {1, 3}, {0, 3}}};
    for (PlanarPoint& p : u.vertices) p = scaled(p);
    EXPECT_EQ(convex_hull(u).size(), 4U) << "2^" << exponent;
    EXPECT_EQ(depth_inside_hull(convex_hull(u), scaled({4, 1})), 0.0) << "2^" << exponent;
    EXPECT_NEAR(std::ldexp(depth_inside_hull(convex_hull(u), scaled({2, 1.5})), -exponent), 1.5,
                kExact)
        << "2^" << exponent;
  }
}

// The bounding size is the bounding box's diagonal: 5 for a 3 by 4 box.
TEST(Polygon, BoundingSizeIsTheDiagonal) {
  EXPECT_DOUBLE_EQ(bounding_size({{{0, 0}, {3, 0}, {3, 4}}}), 5.0);
  EXPECT_DOUBLE_EQ(boundary_reach({{{0, 0}, {3, 0}, {3, 4}}}), 5.0 * kOnBoundaryTolerance);
}

// Inward normals point into the object in either orientation: the block's bottom edge
// has normal +y, its right side -x.
TEST(Polygon, InwardNormalsFollowTheActualOrientation) {
  const Polygon block = kBlock;
  EXPECT_NEAR(inward_normal_angle(block, 0), kHalfPi, kExact);
  EXPECT_NEAR(inward_normal_angle(block, 1), kPi, kExact);
  EXPECT_NEAR(inward_normal_angle(block, 2), -kHalfPi, kExact);
  EXPECT_NEAR(inward_normal_angle(block, 3), 0.0, kExact);
  // Reversed, edge 3 - 1 - i runs along the same side the other way.
  const Polygon turned = reversed(block);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(inward_normal_angle(turned, (4 + 2 - i) % 4), inward_normal_angle(block, i),
                kExact);
  }
}

// The hull of a non-convex polygon leaves out its reflex vertex and the points on its
// edges, and runs counter-clockwise.
TEST(Polygon, ConvexHullDropsConcaveAndCollinearVertices) {
  const Polygon arrow{{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}};
  const std::vector<PlanarPoint> hull = convex_hull(arrow);
  ASSERT_EQ(hull.size(), 4U);
  EXPECT_GT(signed_area({hull}), 0.0);
  EXPECT_NEAR(depth_inside_hull(hull, {1, 1}), 1.0, kExact);
  EXPECT_NEAR(depth_inside_hull(hull, {1, 0}), 0.0, kExact);
}

// The nearest boundary point of an outside point is its projection on the nearest edge.
TEST(Polygon, NearestBoundaryPoint) {
  const BoundaryPoint nearest = nearest_boundary_point(kBlock, {3.5, 0.5});
  EXPECT_EQ(nearest.edge, 1U);
  EXPECT_NEAR(nearest.where.at, 0.25, kExact);
  EXPECT_NEAR(nearest.where.distance, 0.5, kExact);
}

// Fewer than three vertices enclose nothing; the count is in the error.
TEST(PolygonError, RefusesFewerThanThreeVertices) {
  const auto error = polygon_error({{{0, 0}, {1, 0}}});
  ASSERT_TRUE(is<TooFewVertices>(error));
  EXPECT_EQ(std::get<TooFewVertices>(*error).count, 2U);
  EXPECT_EQ(describe(*error), "a polygon needs at least 3 vertices, not 2");
}

// NaN or infinity in a coordinate is refused, naming the vertex.
TEST(PolygonError, RefusesANonFiniteCoordinate) {
  const auto error = polygon_error({{{0, 0}, {1, 0}, {1, NAN}, {0, 1}}});
  ASSERT_TRUE(is<NonFiniteVertex>(error));
  EXPECT_EQ(std::get<NonFiniteVertex>(*error).vertex, 2U);
  EXPECT_TRUE(is<NonFiniteVertex>(polygon_error({{{0, 0}, {INFINITY, 0}, {0, 1}}})));
}

// A repeated vertex, or one within the reach of the next, leaves an edge without length.
TEST(PolygonError, RefusesAZeroLengthEdge) {
  const auto error = polygon_error({{{0, 0}, {1, 0}, {1, 0}, {0, 1}}});
  ASSERT_TRUE(is<ZeroLengthEdge>(error));
  EXPECT_EQ(std::get<ZeroLengthEdge>(*error).edge, 1U);
  // Shorter than the reach counts as no length.
  EXPECT_TRUE(is<ZeroLengthEdge>(polygon_error({{{0, 0}, {1, 0}, {1, 1e-10}, {0, 1}}})));
}

// Collinear vertices fold back at a vertex; a sliver just wider than the reach but with
// area below the limit has zero area.
TEST(PolygonError, RefusesFoldsAndZeroArea) {
  const auto fold = polygon_error({{{0, 0}, {1, 0}, {2, 0}}});
  ASSERT_TRUE(is<EdgesMeet>(fold));
  EXPECT_EQ(std::get<EdgesMeet>(fold.value()).how, EdgeMeeting::fold_back);
  // Height 1.5 reach: no vertex within the reach of another edge, area 0.75 reach * size.
  const double size = std::hypot(1.0, 1.5e-9);
  const auto sliver = polygon_error({{{0, 0}, {1, 0}, {0.5, 1.5e-9 * size}}});
  ASSERT_TRUE(is<ZeroArea>(sliver)) << describe(*sliver);
}

// A sliver is refused as having no area at any scale, not only near 1.
TEST(PolygonError, RefusesZeroAreaAtAnyScale) {
  for (const double scale : {1e-200, 1.0, 1e200}) {
    const auto sliver = polygon_error({{{0, 0}, {scale, 0}, {0.5 * scale, 1e-12 * scale}}});
    EXPECT_TRUE(is<ZeroArea>(sliver) || is<EdgesMeet>(sliver)) << scale;
  }
}

// A bow tie's edges cross, named by index.
TEST(PolygonError, RefusesCrossingEdges) {
  const auto error = polygon_error({{{0, 0}, {2, 2}, {2, 0}, {0, 2}}});
  ASSERT_TRUE(is<EdgesMeet>(error));
  const EdgesMeet& meet = std::get<EdgesMeet>(*error);
  EXPECT_EQ(meet.first_edge, 0U);
  EXPECT_EQ(meet.second_edge, 2U);
  EXPECT_EQ(meet.how, EdgeMeeting::cross);
  EXPECT_EQ(describe(*error), "edges 0 and 2 cross");
}

// A vertex within the reach of an edge it is not on touches it; ten reaches away it does
// not; two vertices at one point (a pinch) touch.
TEST(PolygonError, RefusesTouchingWithinTheReachOnly) {
  // An arrow whose notch vertex (1, y) comes down towards the bottom edge, size sqrt 8.
  const double reach = std::sqrt(8.0) * kOnBoundaryTolerance;
  const auto near = polygon_error({{{0, 0}, {2, 0}, {2, 2}, {1, 0.5 * reach}, {0, 2}}});
  ASSERT_TRUE(is<EdgesMeet>(near));
  EXPECT_EQ(std::get<EdgesMeet>(*near).how, EdgeMeeting::touch);
  EXPECT_FALSE(polygon_error({{{0, 0}, {2, 0}, {2, 2}, {1, 10 * reach}, {0, 2}}}));
  const auto pinch = polygon_error({{{0, 0}, {1, 1}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}});
  ASSERT_TRUE(is<EdgesMeet>(pinch));
  EXPECT_EQ(std::get<EdgesMeet>(*pinch).how, EdgeMeeting::touch);
  // Collinear edges that overlap touch too.
  EXPECT_TRUE(is<EdgesMeet>(polygon_error({{{0, 0}, {3, 0}, {3, 1}, {2, 1}, {2, 0}, {1, 0},
                                            {1, 1}, {0, 1}}})));
}

// The same error, field by field.
bool same_error(const std::optional<PolygonError>& a, const std::optional<PolygonError>& b) {
  if (!a || !b) return !a && !b;
  if (a->index() != b->index()) return false;
  if (const auto* meet = std::get_if<EdgesMeet>(&*a)) {
    const EdgesMeet& other = std::get<EdgesMeet>(*b);
    return meet->first_edge == other.first_edge && meet->second_edge == other.second_edge &&
           meet->how == other.how && meet->distance == other.distance &&
           meet->reach == other.reach;
  }
  return describe(*a) == describe(*b);
}

// The sweeps agree with checking every pair, on random polygons (most of which cross
// themselves) and on star polygons with one vertex moved to within a few reaches of a
// random edge, either side of the reach, in either orientation; and polygon_error, which
// measures every pair of a small polygon directly, gives exactly the error the sweeps
// give, on both sides of the size where it changes method.
TEST(PolygonError, SweepsAgreeWithEveryPair) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::uniform_int_distribution<std::size_t> count(4, 40);
  int simple = 0;
  int not_simple = 0;
  for (int i = 0; i < 6000; ++i) {
    Polygon polygon;
    if (i % 2 == 0) {
      polygon.vertices.resize(count(random));
      for (PlanarPoint& p : polygon.vertices) p = {coordinate(random), coordinate(random)};
    } else {
      polygon = test::random_resting_polygon(random, count(random) + 4);
      const std::size_t n = polygon.vertices.size();
      std::uniform_int_distribution<std::size_t> index(0, n - 1);
      const std::size_t moved = index(random);
      const std::size_t edge = index(random);
      const Segment target = polygon_edge(polygon, edge);
      const double at = std::uniform_real_distribution<double>(0.0, 1.0)(random);
      const double reaches = std::uniform_real_distribution<double>(-3.0, 3.0)(random);
      const double length = std::hypot(target.end.x - target.start.x, target.end.y - target.start.y);
      const double offset = reaches * kOnBoundaryTolerance * 2.5;  // about the size
      polygon.vertices[moved] = {
          target.start.x + at * (target.end.x - target.start.x) - offset * (target.end.y - target.start.y) / length,
          target.start.y + at * (target.end.y - target.start.y) + offset * (target.end.x - target.start.x) / length};
    }
    if (i % 3 == 0) polygon = reversed(polygon);
    const auto error = polygon_error(polygon);
    ASSERT_TRUE(same_error(error, polygon_error_by_sweeps(polygon)))
        << "polygon " << i << ": " << (error ? describe(*error) : "simple");
    if (error && !is<EdgesMeet>(error)) continue;
    const bool expected = simple_by_every_pair(polygon);
    ASSERT_EQ(!error, expected) << "polygon " << i << ": " << (error ? describe(*error) : "simple");
    (expected ? simple : not_simple)++;
  }
  EXPECT_GT(simple, 500);
  EXPECT_GT(not_simple, 500);
}

// A 100,000-vertex star polygon validates (the check is O(n log n); not timed here).
TEST(PolygonError, ValidatesAHundredThousandVertices) {
  std::mt19937_64 random(100000);
  const Polygon polygon = test::random_resting_polygon(random, 100000);
  EXPECT_FALSE(polygon_error(polygon));
  EXPECT_FALSE(polygon_error(reversed(polygon)));
}

}  // namespace
}  // namespace iglic
