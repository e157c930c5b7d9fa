// Warnings about where fingers touch (core/contact_warnings.h), Figs. 11 and 12.

#include "iglic/core/contact_warnings.h"

#include <gtest/gtest.h>

#include <limits>

#include "iglic/core/angles.h"
#include "iglic/core/object.h"

namespace iglic {
namespace {

// Distances on a small hand-made object come out within a few ulps.
constexpr double kExact = 16 * std::numeric_limits<double>::epsilon();

// Fig. 12: a finger in the arrow's notch is in a concavity; Fig. 11: a finger a
// twentieth of its edge from a vertex is near it. Both name the finger.
TEST(ContactWarnings, NameFingersInConcavitiesAndNearVertices) {
  ObjectDescription arrow{"arrow",
                          {{{0, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}},
                          {},
                          {},
                          {{EdgePosition{2, 0.5}, "notch", std::nullopt},
                           {EdgePosition{4, 0.04}, "", std::nullopt},
                           {EdgePosition{1, 0.5}, "", std::nullopt}}};
  const PlacedObject object = std::get<PlacedObject>(place_object(arrow));
  const std::vector<ContactWarning> warnings = contact_warnings(object);
  ASSERT_EQ(warnings.size(), 2U);
  const auto& concavity = std::get<ContactInConcavity>(warnings[0]);
  EXPECT_EQ(concavity.finger, 0U);
  EXPECT_NEAR(concavity.depth, 0.5, kExact);
  const auto& near = std::get<ContactNearVertex>(warnings[1]);
  EXPECT_EQ(near.finger, 1U);
  EXPECT_EQ(near.vertex, 4U);
  EXPECT_NEAR(near.fraction, 0.04, kExact);
  EXPECT_EQ(describe(warnings[0]).rfind("finger 0 (notch) is in a concavity, 0.5 inside", 0), 0U);
  EXPECT_EQ(describe(warnings[1]),
            "finger 1 is 0.08 from vertex 4 (0.04 of its edge): a small error in position puts "
            "it on the next edge, with another normal");
  // A smaller fraction leaves the second finger alone.
  EXPECT_EQ(contact_warnings(object, 0.03).size(), 1U);
}

// The margin is symmetric: at 0.95 of its edge a finger is as near vertex i + 1 as one at
// 0.05 is near vertex i, although 1 - 0.95 is 0.05 + 4e-17 in floating point.
TEST(ContactWarnings, TheVertexMarginIsTheSameAtBothEnds) {
  const ObjectDescription block{"block",
                                {{{0, 0}, {3, 0}, {3, 2}, {0, 2}}},
                                {},
                                {},
                                {{EdgePosition{1, 0.95}, "", std::nullopt},
                                 {EdgePosition{3, 0.05}, "", std::nullopt}}};
  const std::vector<ContactWarning> warnings =
      contact_warnings(std::get<PlacedObject>(place_object(block)), 0.05);
  ASSERT_EQ(warnings.size(), 2U);
  EXPECT_EQ(std::get<ContactNearVertex>(warnings[0]).vertex, 2U);
  EXPECT_EQ(std::get<ContactNearVertex>(warnings[1]).vertex, 3U);
}

// A finger placed at a vertex with its normal given is as near the vertex as can be.
TEST(ContactWarnings, AFingerAtAVertexIsNearIt) {
  const ObjectDescription block{"block",
                                {{{0, 0}, {3, 0}, {3, 2}, {0, 2}}},
                                {},
                                {},
                                {{PlanarPoint{3, 2}, "", 200.0 * kPi / 180.0},
                                 {EdgePosition{3, 0.5}, "", std::nullopt}}};
  const std::vector<ContactWarning> warnings =
      contact_warnings(std::get<PlacedObject>(place_object(block)));
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_EQ(std::get<ContactNearVertex>(warnings[0]).vertex, 2U);
  EXPECT_EQ(std::get<ContactNearVertex>(warnings[0]).distance, 0.0);
}

}  // namespace
}  // namespace iglic
