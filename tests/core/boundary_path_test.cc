// The boundary walked by arc length (core/boundary_path.h), as a finger slides along it.

#include "iglic/core/boundary_path.h"

#include <gtest/gtest.h>

#include <limits>

#include "iglic/core/angles.h"
#include "iglic/core/object.h"
#include "iglic/core/two_finger_grasp.h"

namespace iglic {
namespace {

constexpr double kExact = 16 * std::numeric_limits<double>::epsilon();

PlacedObject placed(Polygon polygon) {
  ObjectDescription description{"", std::move(polygon), {}, {},
                                {{EdgePosition{1, 0.5}, "", std::nullopt},
                                 {EdgePosition{3, 0.5}, "", std::nullopt}}};
  return std::get<PlacedObject>(place_object(description));
}

// A 2 x 1 box resting on edge 0: the rest of the boundary, from vertex 1 round to vertex 0,
// is one stretch a finger can reach.
TEST(BoundaryPath, MeasuresEdgesAndTheReachableStretch) {
  const BoundaryPath path(placed({{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}));
  EXPECT_DOUBLE_EQ(path.perimeter(), 6.0);
  EXPECT_DOUBLE_EQ(path.edge_start(2), 3.0);
  EXPECT_TRUE(path.edge_on_support(0));
  EXPECT_FALSE(path.edge_on_support(1));
  ASSERT_EQ(path.reachable().size(), 1U);
  EXPECT_DOUBLE_EQ(path.reachable()[0].start, 2.0);
  EXPECT_DOUBLE_EQ(path.reachable()[0].end, 6.0);
  EXPECT_DOUBLE_EQ(path.arc_length(1, 0.5), 2.5);
}

// Sliding past a vertex puts the finger on the next edge with that edge's normal.
TEST(BoundaryPath, CrossingAVertexTurnsTheNormal) {
  const BoundaryPath path(placed({{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}));
  const BoundaryLocation on_side = path.locate(2.9);
  EXPECT_EQ(on_side.edge, 1U);
  EXPECT_NEAR(on_side.point.y, 0.9, kExact);
  EXPECT_NEAR(on_side.normal_angle, kPi, kExact);
  const BoundaryLocation on_top = path.locate(3.1);
  EXPECT_EQ(on_top.edge, 2U);
  EXPECT_NEAR(on_top.point.x, 1.9, kExact);
  EXPECT_NEAR(on_top.normal_angle, -kHalfPi, kExact);
  // Arc lengths wrap round the perimeter either way.
  EXPECT_EQ(path.locate(-0.5).edge, 3U);
  EXPECT_EQ(path.locate(6.0 + 2.5).edge, 1U);
}

// A finger keeps the normal the input gave it while it stays on its edge; a finger
// given at a vertex takes the normal of the edge it slides onto.
TEST(BoundaryPath, AGivenNormalStaysOnItsOwnEdge) {
  ObjectDescription description{"", {{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}, {}, {},
                                {{EdgePosition{1, 0.5}, "", 3.0},
                                 {PlanarPoint{0, 1}, "", -0.5}}};
  const PlacedObject object = std::get<PlacedObject>(place_object(description));
  const BoundaryPath path(object);
  EXPECT_EQ(path.slide(object.fingers[0], 0.2).normal_angle, 3.0);
  EXPECT_NEAR(path.slide(object.fingers[0], 0.6).normal_angle, -kHalfPi, kExact);
  EXPECT_EQ(path.slide(object.fingers[1], 0.0).normal_angle, -0.5);
  EXPECT_NEAR(path.slide(object.fingers[1], -0.1).normal_angle, -kHalfPi, kExact);
  EXPECT_NEAR(path.slide(object.fingers[1], 0.1).normal_angle, 0.0, kExact);
}

// A slide that ends on, or passes over, the part resting on the support leaves the
// reachable boundary.
TEST(BoundaryPath, SlidesOntoTheSupportAreNotReachable) {
  const BoundaryPath path(placed({{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}));
  EXPECT_TRUE(path.slide_stays_reachable(2.5, 0.4));
  EXPECT_TRUE(path.slide_stays_reachable(2.5, 3.0));
  EXPECT_FALSE(path.slide_stays_reachable(2.5, -0.5));
  EXPECT_FALSE(path.slide_stays_reachable(2.5, -0.6));
  EXPECT_FALSE(path.slide_stays_reachable(5.5, 0.7));
  EXPECT_FALSE(path.slide_stays_reachable(1.0, 0.1));
}

// A table with two feet rests on both: the boundary between the feet is a second stretch.
TEST(BoundaryPath, ATableHasAStretchBetweenItsFeet) {
  const BoundaryPath path(
      placed({{{0, 0}, {1, 0}, {1, 1}, {3, 1}, {3, 0}, {4, 0}, {4, 2}, {0, 2}}}));
  ASSERT_EQ(path.reachable().size(), 2U);
  EXPECT_DOUBLE_EQ(path.reachable()[0].start, 1.0);
  EXPECT_DOUBLE_EQ(path.reachable()[0].end, 5.0);
  EXPECT_DOUBLE_EQ(path.reachable()[1].start, 6.0);
  EXPECT_DOUBLE_EQ(path.reachable()[1].end, 14.0);
  EXPECT_FALSE(path.slide_stays_reachable(3.0, 2.5));
}

// The closed-form labelling is analyze_two_fingers' own.
TEST(BoundaryPath, LabellingForTheChartIsAnalyzeTwoFingers) {
  const PlacedObject object = placed({{{0, 0}, {2, 0}, {2, 1}, {0.5, 1.5}}});
  const TwoFingerGrasp grasp = std::get<TwoFingerGrasp>(analyze_two_fingers(object, 0, 1));
  const std::optional<ChartLabelling> labelling = label_for_chart(
      {{{object.fingers[0].point, object.fingers[0].normal_angle},
        {object.fingers[1].point, object.fingers[1].normal_angle}}},
      {object.contact_3, object.contact_4, object.centre_of_gravity});
  ASSERT_TRUE(labelling);
  EXPECT_EQ(labelling->configuration.ratio, grasp.configuration.ratio);
  EXPECT_EQ(labelling->configuration.psi1, grasp.configuration.psi1);
  EXPECT_FALSE(label_for_chart({{{{0, 1}, kHalfPi}, {{1, 1}, 0.0}}},
                               {object.contact_3, object.contact_4, object.centre_of_gravity}));
}

}  // namespace
}  // namespace iglic
