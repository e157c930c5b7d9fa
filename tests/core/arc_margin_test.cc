// Margins along the boundary (core/arc_margin.h): the smallest slide of one finger that
// changes the outcome, on a hand-computed box and against a brute-force search of slides
// on random objects.

#include "iglic/core/arc_margin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "iglic/core/angles.h"
#include "iglic/core/object_analysis.h"
#include "object_fixtures.h"
#include "random_polygons.h"

namespace iglic {
namespace {

PlacedObject box_with_fingers(PlanarPoint right, PlanarPoint left) {
  ObjectDescription box{"box", {{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}, {}, {},
                        {{right, "right", std::nullopt}, {left, "left", std::nullopt}}};
  return std::get<PlacedObject>(place_object(box));
}

// A 2 x 1 box squeezed on its sides: psi1 = pi, psi2 = 0, q at the right finger, and
// t2/t3 = (h_left - h_right)/2. The left finger higher breaks contact 3 (t2/t3 > 0); level
// fingers jam. Sliding either finger 0.2 levels them, the nearest change: the right finger
// would reach the support only 0.3 down, the left one the top 0.5 up.
TEST(ArcMargin, LevellingTheFingersOfABoxJamsIt) {
  const PlacedObject box = box_with_fingers({2, 0.3}, {0, 0.5});
  const ObjectAnalysis analysis = analyze_object(box);
  ASSERT_EQ(outcome_of(*analysis.two_fingers), Outcome::break3);
  const ArcMargin margin = *analysis.arc_margin;
  EXPECT_NEAR(margin.distance, 0.2, 1e-15);
  EXPECT_EQ(margin.finger, 0U);  // the first of the two that tie
  EXPECT_TRUE(margin.with_vertex_order);
  EXPECT_EQ(margin.toward_vertex, 2U);
  EXPECT_EQ(margin.beyond, Outcome::jam);
  EXPECT_NEAR(margin.where.point.y, 0.5, 1e-15);
}

// Where nothing on the chart changes first, the finger reaching the support does; where
// it crosses onto the top, the fingers no longer oppose and the object slides.
TEST(ArcMargin, TheSupportAndAVertexAreChangesToo) {
  // Right finger 0.05 above the support, the left one 0.95 up: t2/t3 = 0.45.
  const ObjectAnalysis low = analyze_object(box_with_fingers({2, 0.05}, {0, 0.95}));
  ASSERT_EQ(outcome_of(*low.two_fingers), Outcome::break3);
  EXPECT_NEAR(low.arc_margin->distance, 0.05, 1e-15);
  EXPECT_FALSE(low.arc_margin->beyond);
  // Fingers near the top: the left finger reaches vertex 3 0.02 up, onto the top edge.
  const ObjectAnalysis high = analyze_object(box_with_fingers({2, 0.6}, {0, 0.98}));
  ASSERT_EQ(outcome_of(*high.two_fingers), Outcome::break3);
  EXPECT_NEAR(high.arc_margin->distance, 0.02, 1e-15);
  EXPECT_EQ(high.arc_margin->finger, 1U);
  EXPECT_EQ(high.arc_margin->beyond, Outcome::slide);
}

// A finger given at a vertex with its own normal changes the outcome the moment it slides
// onto an edge whose normal does not oppose the other finger: no margin at all.
TEST(ArcMargin, NoMarginWhereTheOutcomeChangesAtOnce) {
  ObjectDescription box{"box", {{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}, {}, {},
                        {{PlanarPoint{2, 1}, "corner", -3 * kPi / 4},
                         {PlanarPoint{0, 0.5}, "", std::nullopt}}};
  const PlacedObject object = std::get<PlacedObject>(place_object(box));
  const ObjectAnalysis analysis = analyze_object(object);
  ASSERT_NE(outcome_of(*analysis.two_fingers), Outcome::slide);
  EXPECT_FALSE(analysis.arc_margin);
}

// The outcome after slides of every length up to a bound, both ways, both fingers, in
// steps of `step`: the smallest slide after which the outcome differs (or the finger left
// the reachable boundary).
double searched_margin(const PlacedObject& object, Outcome outcome, double step, double bound) {
  const BoundaryPath path(object);
  double nearest = bound;
  for (std::size_t finger = 0; finger < 2; ++finger) {
    for (const double sign : {1.0, -1.0}) {
      for (int k = 1; k * step < nearest; ++k) {
        const double d = k * step;
        if (outcome_after_slide(object, path, finger, sign * d) != outcome) {
          nearest = std::min(nearest, d);
          break;
        }
      }
    }
  }
  return nearest;
}

// On random objects: a slide of 0.99 of the margin of either finger either way keeps the
// outcome, 1.01 of it by the finger and way reported changes it, and a search of slides in
// steps of a two-hundredth of the margin finds the first change within one step of it.
TEST(ArcMargin, AgreesWithABruteForceSearchOnRandomObjects) {
  std::mt19937_64 random{4049};
  int checked = 0;
  for (int trial = 0; trial < 400 && checked < 150; ++trial) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(5, 24)(random);
    ObjectDescription description{"random", test::random_resting_polygon(random, n), {}, {},
                                  test::random_fingers(random, n, 2)};
    const auto placed = test::place(description);
    if (!placed) continue;
    const ObjectAnalysis analysis = analyze_object(*placed);
    const Outcome outcome = outcome_of(*analysis.two_fingers);
    if (!analysis.arc_margin) continue;
    ++checked;
    const ArcMargin& margin = *analysis.arc_margin;
    const BoundaryPath path(*placed);
    const std::string context = "trial " + std::to_string(trial) + " outcome " +
                                std::string(outcome_name(outcome)) + " margin " +
                                std::to_string(margin.distance);
    for (std::size_t finger = 0; finger < 2; ++finger) {
      for (const double sign : {1.0, -1.0}) {
        EXPECT_EQ(outcome_after_slide(*placed, path, finger, sign * 0.99 * margin.distance),
                  outcome)
            << context << " finger " << finger << " sign " << sign;
      }
    }
    const double way = margin.with_vertex_order ? 1.0 : -1.0;
    EXPECT_NE(outcome_after_slide(*placed, path, margin.finger, way * 1.01 * margin.distance),
              outcome)
        << context;
    const double step = margin.distance / 200;
    const double searched = searched_margin(*placed, outcome, step, 2 * margin.distance);
    EXPECT_GE(searched, margin.distance * (1 - 1e-12)) << context;
    EXPECT_LE(searched, margin.distance + step * (1 + 1e-9)) << context;
  }
  EXPECT_GE(checked, 150) << "of " << 400;
}

}  // namespace
}  // namespace iglic
