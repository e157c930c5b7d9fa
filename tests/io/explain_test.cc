#include "iglic/io/explain.h"

#include <gtest/gtest.h>

#include <numbers>

namespace iglic::io {
namespace {

constexpr double kPi = std::numbers::pi;

std::string explained(GraspConfiguration grasp) {
  return explain_classification(GraspInput{"g", grasp}, classify(grasp));
}

bool contains(const std::string& text, std::string_view part) {
  return text.find(part) != std::string::npos;
}

// Step 4 of Fig. 5 ends the walk for a point outside the chart.
TEST(ExplainClassification, SlideStopsAtStep4) {
  const std::string text = explained({kPi / 3, 0.0, 0.5, std::nullopt});
  EXPECT_TRUE(contains(text, "4. P lies outside the chart")) << text;
  EXPECT_FALSE(contains(text, "\n5."));
  EXPECT_TRUE(text.ends_with("outcome: slide\n"));
}

// A jam says that neither contact can break, in steps 2, 5, 6 and 7.
TEST(ExplainClassification, JamWalksEveryStep) {
  const std::string text = explained({kPi, 0.0, 0.0, -0.5});
  for (const std::string_view step : {"\n1. ", "\n2. ", "cannot break (not in B3)", "\n3. ",
                                      "\n4. P lies inside", "cannot break (not in B4)",
                                      "\n6. P is in neither B3 nor B4", "\n7. Neither"}) {
    EXPECT_TRUE(contains(text, step)) << step << "\n" << text;
  }
  EXPECT_FALSE(contains(text, "c2*"));
  EXPECT_TRUE(text.ends_with("outcome: jam\n"));
}

// In B3 and B4 without t_g/t3, step 6 says what is missing.
TEST(ExplainClassification, UndeterminedNamesTheMissingRatio) {
  const std::string text = explained({3 * kPi / 4, 0.0, 0.5, std::nullopt});
  EXPECT_TRUE(contains(text, "(B3)")) << text;
  EXPECT_TRUE(contains(text, "(in B4)")) << text;
  EXPECT_TRUE(contains(text, "depends on t_g/t3 (Eq. 8), which was not given")) << text;
  EXPECT_TRUE(text.ends_with("outcome: break3or4\n"));
}

// With both contacts breakable, step 6 gives both liftoff forces, and step 7 the winner.
TEST(ExplainClassification, BothBreakableComparesTheLiftoffForces) {
  const std::string text = explained({5 * kPi / 8, -kPi / 8, 0.5, -0.2});
  EXPECT_TRUE(contains(text, "contact 3 at c2 = 0.4 mg, contact 4 at c2 = 0.5935779 mg")) << text;
  EXPECT_TRUE(contains(text, "7. Contact 3 (left) breaks")) << text;
  EXPECT_TRUE(text.ends_with("outcome: break3\n"));
}

}  // namespace
}  // namespace iglic::io
