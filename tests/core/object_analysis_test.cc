// One object analysed as analyze reports it: two fingers go on the chart, three or more
// are answered exactly, and the warnings follow the margin asked for.

#include "iglic/core/object_analysis.h"

#include <gtest/gtest.h>

#include "core/object_fixtures.h"

namespace iglic {
namespace {

// Example (16): the paper's object P1 analysed whole gives the chart's grasp, with
// t3 = x3 - x4 and t_g = x4 - x_g exactly (the support and the weight are vertical).
TEST(ObjectAnalysis, TwoFingersGoOnTheChart) {
  const ObjectAnalysis analysis = analyze_object(*test::place(test::paper_p1()));
  ASSERT_TRUE(analysis.two_fingers.has_value());
  EXPECT_FALSE(analysis.fingers.has_value());
  const TwoFingerGrasp* grasp = chart_grasp(analysis);
  ASSERT_NE(grasp, nullptr);
  EXPECT_EQ(grasp->result.outcome, Outcome::break4);
  EXPECT_EQ(grasp->t3, -4.0);
  EXPECT_EQ(grasp->t_g, 2.0);
  EXPECT_EQ(*grasp->configuration.tg_ratio, -0.5);
  EXPECT_TRUE(analysis.warnings.empty());
}

// Two fingers that push the same way slide, and have no grasp on the chart.
TEST(ObjectAnalysis, FingersThatDoNotOpposeHaveNoChartGrasp) {
  ObjectDescription block = test::rectangle();
  block.fingers[1].where = EdgePosition{1, 0.25};
  const ObjectAnalysis analysis = analyze_object(*test::place(block));
  ASSERT_TRUE(analysis.two_fingers.has_value());
  EXPECT_EQ(chart_grasp(analysis), nullptr);
  EXPECT_EQ(outcome_of(*analysis.two_fingers), Outcome::slide);
}

// Three fingers are answered exactly and by the paper's rule, not on the chart.
TEST(ObjectAnalysis, ThreeFingersAreAnsweredExactly) {
  ObjectDescription block = test::rectangle();
  block.fingers.push_back({EdgePosition{2, 0.5}, "top", std::nullopt});
  const ObjectAnalysis analysis = analyze_object(*test::place(block));
  EXPECT_FALSE(analysis.two_fingers.has_value());
  ASSERT_TRUE(analysis.fingers.has_value());
  EXPECT_EQ(analysis.fingers->rule.pairs.size(), 3u);
  EXPECT_EQ(chart_grasp(analysis), nullptr);
}

// The near-vertex warning follows the fraction asked for (Fig. 11).
TEST(ObjectAnalysis, WarningsFollowTheMargin) {
  ObjectDescription block = test::rectangle();
  block.fingers[0].where = EdgePosition{1, 0.97};
  EXPECT_EQ(analyze_object(*test::place(block)).warnings.size(), 1u);
  EXPECT_TRUE(analyze_object(*test::place(block), 0.01).warnings.empty());
}

}  // namespace
}  // namespace iglic
