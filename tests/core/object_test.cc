// Placing an object (core/object.h): resting on the support, fingers on the boundary, and
// every refusal as a value.

#include "iglic/core/object.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/object_fixtures.h"
#include "iglic/core/angles.h"
#include "iglic/core/tolerance.h"

namespace iglic {
namespace {

// Coordinates of small hand-made objects come out within a few ulps.
constexpr double kExact = 16 * std::numeric_limits<double>::epsilon();

PlacedObject placed(const ObjectDescription& object) {
  auto result = place_object(object);
  if (const auto* error = std::get_if<ObjectError>(&result)) {
    ADD_FAILURE() << describe(*error);
    return {};
  }
  return std::get<PlacedObject>(std::move(result));
}

ObjectError error_of(const ObjectDescription& object) {
  auto result = place_object(object);
  EXPECT_TRUE(std::holds_alternative<ObjectError>(result));
  if (std::holds_alternative<PlacedObject>(result)) return CentreOfGravityNotFinite{};
  return std::get<ObjectError>(result);
}

template <class Problem>
const Problem* finger_problem(const ObjectError& error, std::size_t finger) {
  const auto* finger_error = std::get_if<FingerError>(&error);
  if (!finger_error || finger_error->finger != finger) return nullptr;
  return std::get_if<Problem>(&finger_error->problem);
}

// The block rests on its bottom edge: contacts 3 and 4 are its ends, the fingers lie on the
// sides with normals -x and +x.
TEST(PlaceObject, TheBlockRestsOnItsBottomEdge) {
  const PlacedObject block = placed(test::rectangle());
  EXPECT_EQ(block.support_height, 0.0);
  EXPECT_EQ(block.contact_3.x, 0.0);
  EXPECT_EQ(block.contact_4.x, 3.0);
  ASSERT_EQ(block.fingers.size(), 2U);
  EXPECT_NEAR(block.fingers[0].point.x, 3.0, kExact);
  EXPECT_NEAR(block.fingers[0].point.y, 1.5, kExact);
  EXPECT_NEAR(block.fingers[0].normal_angle, kPi, kExact);
  EXPECT_NEAR(block.fingers[1].point.y, 0.5, kExact);
  EXPECT_NEAR(block.fingers[1].normal_angle, 0.0, kExact);
  EXPECT_EQ(block.fingers[0].name, "right");
}

// Without a centre of gravity the area centroid is the weight's point.
TEST(PlaceObject, DefaultsTheCentreOfGravityToTheAreaCentroid) {
  const PlacedObject trapezoid = placed(test::trapezoid());
  EXPECT_NEAR(trapezoid.centre_of_gravity.x, 2.0, kExact);
  EXPECT_NEAR(trapezoid.centre_of_gravity.y, 8.0 / 9.0, kExact);
}

// A point within the snapping reach lands on the boundary; a point at a vertex with a
// normal keeps it (turned to radians by the caller) and records the vertex.
TEST(PlaceObject, SnapsPointsAndKeepsGivenNormals) {
  ObjectDescription block = test::rectangle();
  block.fingers = {{PlanarPoint{3.0 + 1e-10, 1.0}, "", std::nullopt},
                   {PlanarPoint{3.0, 2.0}, "corner", 200.0 * kPi / 180.0}};
  const PlacedObject object = placed(block);
  EXPECT_EQ(object.fingers[0].point.x, 3.0);
  EXPECT_EQ(object.fingers[0].edge, 1U);
  EXPECT_EQ(object.fingers[1].vertex, std::optional<std::size_t>{2});
  EXPECT_TRUE(object.fingers[1].normal_given);
  EXPECT_NEAR(object.fingers[1].normal_angle, 200.0 * kPi / 180.0 - kTwoPi, kExact);
}

// rest_on_edge turns the object so that the edge lies on the support with the object
// above it; the given centre of gravity and the fingers' points turn with it.
TEST(PlaceObject, RestOnEdgeTurnsTheObject) {
  ObjectDescription block = test::rectangle();
  block.rest_on_edge = 1;  // the right side, from (3, 0) to (3, 2)
  block.fingers = {{PlanarPoint{0.0, 1.0}, "", std::nullopt},  // left side: now on top
                   {EdgePosition{2, 0.25}, "", std::nullopt}};
  const PlacedObject object = placed(block);
  EXPECT_NEAR(object.turned_by, -kHalfPi, kExact);
  EXPECT_NEAR(object.support_height, 0.0, kExact);
  EXPECT_NEAR(object.contact_3.x, 3.0, kExact);
  EXPECT_NEAR(object.contact_4.x, 5.0, kExact);
  EXPECT_NEAR(object.centre_of_gravity.x, 4.0, kExact);
  EXPECT_NEAR(object.centre_of_gravity.y, 1.5, kExact);
  EXPECT_NEAR(object.fingers[0].point.y, 3.0, kExact);
  EXPECT_NEAR(object.fingers[0].normal_angle, -kHalfPi, kExact);
  EXPECT_NEAR(object.fingers[1].point.x, 5.0, kExact);  // the old top, now the right side
  EXPECT_NEAR(object.fingers[1].point.y, 0.75, kExact);
  EXPECT_NEAR(object.fingers[1].normal_angle, kPi, kExact);
}

// Resting on an axis-aligned edge turns the object exactly: every turned coordinate is
// what it is on paper, with no 6e-17 left over from cos(pi/2).
TEST(PlaceObject, RestOnAnAxisAlignedEdgeTurnsExactly) {
  ObjectDescription block = test::rectangle();
  block.rest_on_edge = 1;
  block.fingers = {{EdgePosition{0, 0.5}, "", std::nullopt},
                   {EdgePosition{2, 0.5}, "", std::nullopt}};
  const PlacedObject object = placed(block);
  const std::vector<PlanarPoint> expected{{3, 3}, {3, 0}, {5, 0}, {5, 3}};
  ASSERT_EQ(object.polygon.vertices.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(object.polygon.vertices[i].x, expected[i].x) << "vertex " << i;
    EXPECT_EQ(object.polygon.vertices[i].y, expected[i].y) << "vertex " << i;
  }
  EXPECT_EQ(object.centre_of_gravity.x, 4.0);
  EXPECT_EQ(object.centre_of_gravity.y, 1.5);
}

// A polygon that polygon_error refuses is refused as a PolygonError.
TEST(PlaceObjectError, RefusesABadPolygon) {
  ObjectDescription object = test::rectangle();
  object.polygon.vertices.resize(2);
  EXPECT_TRUE(std::holds_alternative<PolygonError>(error_of(object)));
}

// A centre of gravity given with NaN or infinity is refused.
TEST(PlaceObjectError, RefusesANonFiniteCentreOfGravity) {
  ObjectDescription object = test::rectangle();
  object.centre_of_gravity = PlanarPoint{NAN, 1.0};
  EXPECT_TRUE(std::holds_alternative<CentreOfGravityNotFinite>(error_of(object)));
}

// rest_on_edge must name an edge of the polygon; the sentence says how many there are.
TEST(PlaceObjectError, RefusesARestEdgeItDoesNotHave) {
  ObjectDescription object = test::rectangle();
  object.rest_on_edge = 4;
  const ObjectError error = error_of(object);
  ASSERT_TRUE(std::holds_alternative<RestEdgeOutOfRange>(error));
  EXPECT_EQ(describe(error), "there is no edge 4 to rest on: the polygon has 4 edges");
}

// The notch of an arrow is not on the convex hull.
TEST(PlaceObjectError, RefusesARestEdgeOffTheConvexHull) {
  ObjectDescription arrow{"arrow", {{{0, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}}, {}, 2, {}};
  const ObjectError error = error_of(arrow);
  ASSERT_TRUE(std::holds_alternative<RestEdgeNotOnHull>(error));
  EXPECT_EQ(std::get<RestEdgeNotOnHull>(error).edge, 2U);
  EXPECT_EQ(describe(error),
            "edge 2 is not an edge of the convex hull, so the object cannot rest on it (vertex "
            "4 is 1.41 beyond its line)");
}

// A diamond stands on its lowest vertex only.
TEST(PlaceObjectError, RefusesRestingOnOnePoint) {
  const ObjectDescription diamond{"diamond", {{{1, 0}, {2, 1}, {1, 2}, {0, 1}}}, {}, {}, {}};
  EXPECT_TRUE(std::holds_alternative<RestsOnOnePoint>(error_of(diamond)));
}

// Inequality (7): a weight over contact 3 or beyond it tips the object.
TEST(PlaceObjectError, RefusesAWeightOutsideTheSupport) {
  for (const double x : {-0.5, 0.0, 3.0, 4.0}) {
    ObjectDescription object = test::rectangle();
    object.centre_of_gravity = PlanarPoint{x, 1.0};
    const ObjectError error = error_of(object);
    ASSERT_TRUE(std::holds_alternative<WeightOutsideSupport>(error)) << x;
    EXPECT_EQ(std::get<WeightOutsideSupport>(error).weight_x, x);
  }
}

// One finger cannot squeeze, and more than kMaxFingers are refused, naming the limit.
TEST(PlaceObjectError, RefusesTooFewOrTooManyFingers) {
  ObjectDescription object = test::rectangle();
  object.fingers.resize(1);
  EXPECT_TRUE(std::holds_alternative<FingerCountOutOfRange>(error_of(object)));
  object.fingers.assign(kMaxFingers + 1, {EdgePosition{1, 0.5}});
  const ObjectError error = error_of(object);
  ASSERT_TRUE(std::holds_alternative<FingerCountOutOfRange>(error));
  EXPECT_EQ(describe(error), "an object takes 2 to 8 fingers, not 9");
}

// A finger on an edge the polygon does not have is refused, naming the finger.
TEST(PlaceObjectError, RefusesAFingerOnAnEdgeItDoesNotHave) {
  ObjectDescription object = test::rectangle();
  object.fingers[1].where = EdgePosition{9, 0.5};
  EXPECT_TRUE(finger_problem<FingerEdgeOutOfRange>(error_of(object), 1));
}

// `at` must lie strictly inside (0, 1): the ends are vertices, and NaN is no position.
TEST(PlaceObjectError, RefusesAFingerNotStrictlyInsideItsEdge) {
  for (const double at : {0.0, 1.0, -0.2, 1.5, double{NAN}}) {
    ObjectDescription object = test::rectangle();
    object.fingers[0].where = EdgePosition{1, at};
    EXPECT_TRUE(finger_problem<FingerPositionNotInsideEdge>(error_of(object), 0)) << at;
  }
}

// A finger's point or normal with NaN or infinity is refused, naming the finger.
TEST(PlaceObjectError, RefusesANonFiniteFinger) {
  ObjectDescription object = test::rectangle();
  object.fingers[0].where = PlanarPoint{INFINITY, 1.0};
  EXPECT_TRUE(finger_problem<FingerNotFinite>(error_of(object), 0));
  object = test::rectangle();
  object.fingers[1].normal_angle = NAN;
  EXPECT_TRUE(finger_problem<FingerNotFinite>(error_of(object), 1));
}

// A point off the boundary by more than the reach is refused, saying how far it is.
TEST(PlaceObjectError, RefusesAFingerOffTheBoundary) {
  ObjectDescription object = test::rectangle();
  object.fingers[1] = {PlanarPoint{-0.031, 1.0}, "thumb", std::nullopt};
  const ObjectError error = error_of(object);
  const auto* problem = finger_problem<FingerOffBoundary>(error, 1);
  ASSERT_TRUE(problem);
  EXPECT_NEAR(problem->distance, 0.031, kExact);
  EXPECT_EQ(describe(error),
            "finger 1 (thumb) is 0.031 from the boundary (snapping reaches 3.61e-09)");
}

// At a vertex the boundary has no single normal: refused unless the finger gives one,
// whether it was given as a point or on an edge within the reach of its end.
TEST(PlaceObjectError, RefusesAFingerAtAVertexWithoutANormal) {
  ObjectDescription object = test::rectangle();
  object.fingers[0].where = PlanarPoint{3.0, 2.0};
  const ObjectError error = error_of(object);
  const auto* problem = finger_problem<FingerAtVertex>(error, 0);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->vertex, 2U);
  object.fingers[0].where = EdgePosition{1, 1.0 - 1e-12};
  EXPECT_TRUE(finger_problem<FingerAtVertex>(error_of(object), 0));
}

// No finger reaches the part of the boundary that rests on the support.
TEST(PlaceObjectError, RefusesAFingerOnTheSupport) {
  ObjectDescription object = test::rectangle();
  object.fingers[1].where = EdgePosition{0, 0.5};
  EXPECT_TRUE(finger_problem<FingerOnSupport>(error_of(object), 1));
}

}  // namespace
}  // namespace iglic
