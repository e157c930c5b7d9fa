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

// The margins say how far the grasp is from changing, and into what, before the outcome.
// Example (16): P1 lies 0.0606 rad below C1 straight down, 0.0439 rad from it at a right
// angle; t2/t3 may rise by 0.0429 to -sqrt(2)/2, where n24 = 0 and the grasp jams.
TEST(ExplainClassification, MarginsSayWhatChangesTheOutcome) {
  const std::string text = explained({kPi, -kPi / 4, -0.75, -0.5});
  EXPECT_TRUE(contains(text, "margin: P lies 0.06058593 rad below C at its psi2, 0.04391684 rad "
                             "from its nearest point (margin_angle); across C the grasp would "
                             "jam.\n"))
      << text;
  EXPECT_TRUE(contains(text, "margin: t2/t3 may change by 0.04289322 with the angles held "
                             "(margin_ratio); at t2/t3 = -0.7071068 the grasp would jam.\n"))
      << text;
  EXPECT_TRUE(text.ends_with("outcome: break4\n"));
  // Near the bottom edge, beyond which the object slides.
  EXPECT_TRUE(contains(explained({kPi / 2 + 0.01, 0.0, -5.0, -0.5}),
                       "margin: P lies 0.01 rad from the chart's bottom edge (psi1 = pi/2), its "
                       "nearest change (margin_angle); across it the grasp would slide away.\n"));
  // Outside the chart there are no margins.
  EXPECT_FALSE(contains(explained({kPi / 3, 0.0, 0.5, std::nullopt}), "margin"));
}

}  // namespace
}  // namespace iglic::io
