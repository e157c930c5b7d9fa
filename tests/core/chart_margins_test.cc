// Margins on the chart (core/chart_margins.h): the largest disc around P inside which the
// outcome holds, and the smallest change of t2/t3 that changes it, checked against the
// paper's worked examples, hand-derived regions and a brute-force search on random grasps.

#include "iglic/core/chart_margins.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "iglic/core/angles.h"

namespace iglic {
namespace {

Outcome outcome_at(const GraspConfiguration& grasp, double psi2, double psi1) {
  GraspConfiguration moved = grasp;
  moved.psi1 = psi1;
  moved.psi2 = psi2;
  return classify(moved).outcome;
}

// Eq. (16), Fig. 6: P1 lies just below C1 and breaks contact 4; the nearest change is C1
// itself (jam above it), nearer than the 0.0606 rad straight up, since C1 rises at slope
// about 0.94 there: the nearest point is where the line from P meets C at a right angle.
TEST(ChartMargins, PaperExample16LiesJustBelowC) {
  const GraspConfiguration p1{kPi, -kPi / 4, -0.75, -0.5};
  const LiftabilityResult result = classify(p1);
  ASSERT_EQ(result.outcome, Outcome::break4);
  const AngleMargin margin = *angle_margin(p1, result);
  EXPECT_EQ(margin.boundary, ChartBoundary::curve_c);
  EXPECT_FALSE(margin.above);
  EXPECT_EQ(margin.beyond, Outcome::jam);
  const double vertical = 3.202179 - kPi;
  EXPECT_LT(margin.radius, 0.75 * vertical);
  EXPECT_GT(margin.radius, 0.7 * vertical);
  EXPECT_NEAR(margin.nearest.psi1, curve_psi1(margin.nearest.psi2, -0.75), 1e-12);
  const double x = margin.nearest.psi2;
  const double slope = (curve_psi1(x + 1e-7, -0.75) - curve_psi1(x - 1e-7, -0.75)) / 2e-7;
  EXPECT_NEAR((margin.nearest.psi2 - kPi / -4) + (margin.nearest.psi1 - kPi) * slope, 0.0, 1e-8);
  EXPECT_NEAR(margin.radius,
              std::hypot(margin.nearest.psi2 + kPi / 4, margin.nearest.psi1 - kPi), 1e-15);
  // Ratio: breakpoints at 0 and -sin(psi1 - psi2)/cos psi1 = -0.707107; jam from there up.
  const RatioMargin ratio = *ratio_margin(p1, result);
  EXPECT_NEAR(ratio.ratio, -std::sin(kPi + kPi / 4) / std::cos(kPi), 1e-15);
  EXPECT_NEAR(ratio.change, 0.75 - 0.707107, 1e-6);
  EXPECT_EQ(ratio.beyond, Outcome::jam);
}

// Eq. (17), Fig. 8: P2 breaks contact 3. With t_g/t3 known and t2/t3 > 0, contact 4 takes
// over only below the trade curve, the curve C for -t2/t_g = 0.7/0.5 = 1.4, an arch whose
// top (psi1 = 2.37 at psi2 = asin(1/1.4)) lies far below P2: the right edge is nearer.
// Along t2/t3 the trade is at t2/t3 = rho_g sin(psi1 - psi2)/cos psi1 = 0.149429.
TEST(ChartMargins, PaperExample17TradesWithContact4BelowTheTradeCurve) {
  const GraspConfiguration p2{7 * kPi / 6, kPi / 4, 0.7, -0.5};
  const LiftabilityResult result = classify(p2);
  ASSERT_EQ(result.outcome, Outcome::break3);
  const AngleMargin margin = *angle_margin(p2, result);
  EXPECT_EQ(margin.boundary, ChartBoundary::right_edge);
  EXPECT_DOUBLE_EQ(margin.radius, kHalfPi - kPi / 4);
  EXPECT_EQ(margin.beyond, Outcome::slide);
  // Lower down, just above the arch, the trade curve is nearest.
  const GraspConfiguration above_arch{2.5, 0.8, 0.7, -0.5};
  const LiftabilityResult lower = classify(above_arch);
  ASSERT_EQ(lower.outcome, Outcome::break3);
  const AngleMargin trade = *angle_margin(above_arch, lower);
  EXPECT_EQ(trade.boundary, ChartBoundary::trade_curve);
  EXPECT_DOUBLE_EQ(trade.curve_ratio, 1.4);
  EXPECT_TRUE(trade.above);
  EXPECT_EQ(trade.beyond, Outcome::break4);
  EXPECT_LT(trade.radius, 2.5 - 2.366);
  const double f = std::sin(7 * kPi / 6 - kPi / 4) / std::cos(7 * kPi / 6);
  const RatioMargin ratio = *ratio_margin(p2, result);
  EXPECT_NEAR(ratio.ratio, -0.5 * f, 1e-15);
  EXPECT_NEAR(ratio.change, 0.7 - (-0.5 * f), 1e-15);
  EXPECT_EQ(ratio.beyond, Outcome::break4);
  // Without t_g/t3 the boundary is C for 0.7, below which both contacts can break.
  GraspConfiguration unknown_weight = p2;
  unknown_weight.tg_ratio.reset();
  const AngleMargin without = *angle_margin(unknown_weight, classify(unknown_weight));
  EXPECT_EQ(without.boundary, ChartBoundary::curve_c);
  EXPECT_EQ(without.beyond, Outcome::break3or4);
}

// Near the chart's corners the edges are nearest; beyond them the object slides. A grasp
// outside the chart has no margins, and one that breaks both contacts at once has none to
// spare.
TEST(ChartMargins, EdgesSlidesAndKnifeEdges) {
  const GraspConfiguration corner{kHalfPi + 0.01, 0.0, -5.0, -0.5};
  const AngleMargin margin = *angle_margin(corner, classify(corner));
  EXPECT_EQ(margin.boundary, ChartBoundary::bottom_edge);
  EXPECT_NEAR(margin.radius, 0.01, 1e-15);
  EXPECT_EQ(margin.beyond, Outcome::slide);
  const GraspConfiguration outside{0.0, 0.0, 0.5, -0.5};
  EXPECT_FALSE(angle_margin(outside, classify(outside)));
  EXPECT_FALSE(ratio_margin(outside, classify(outside)));
  // On the trade curve for rho_g = -0.5: r = rho_g sin(psi1 - psi2)/cos psi1.
  const double f = std::sin(7 * kPi / 6 - kPi / 4) / std::cos(7 * kPi / 6);
  const GraspConfiguration both{7 * kPi / 6, kPi / 4, -0.5 * f, -0.5};
  const LiftabilityResult result = classify(both);
  ASSERT_EQ(result.outcome, Outcome::break34);
  EXPECT_EQ(angle_margin(both, result)->radius, 0.0);
  EXPECT_EQ(ratio_margin(both, result)->change, 0.0);
}

// The least distance from p to points of C sampled along psi2 and, through C's inverse,
// along psi1 (sin(psi1 - psi2) = -r cos psi1, so psi2 = psi1 - asin(-r cos psi1) or
// psi1 - pi + asin(-r cos psi1)), so that where C is nearly vertical it is sampled too.
double sampled_distance(ChartPoint p, double r, int samples) {
  double nearest = 10.0;
  const auto consider = [&](double x, double y) {
    nearest = std::min(nearest, std::hypot(x - p.psi2, y - p.psi1));
  };
  for (int i = 0; i <= samples; ++i) {
    const double x = kChartPsi2Min + (kChartPsi2Max - kChartPsi2Min) * i / samples;
    consider(x, curve_psi1_on_chart(x, r));
    const double y = kChartPsi1Min + (kChartPsi1Max - kChartPsi1Min) * i / samples;
    const double k = -r * std::cos(y);
    if (std::abs(k) > 1.0) continue;
    for (const double x_of_y : {y - std::asin(k), y - kPi + std::asin(k)}) {
      const double reduced = normalize_to_minus_pi_pi(x_of_y);
      if (reduced > kChartPsi2Min && reduced < kChartPsi2Max &&
          std::abs(curve_psi1(reduced, r) - y) < 1e-9) {
        consider(reduced, y);
      }
    }
  }
  return nearest;
}

// distance_to_curve against sampled points of C, on curves of every shape: corner to
// corner (|r| < 1), arches (r > 1), sags (r < -1), and curves with |r| within 1e-5 of 1,
// which turn almost at right angles within microradians of the chart's edges.
TEST(ChartMargins, CurveDistanceIsTheMinimumOverTheCurve) {
  std::mt19937_64 random{77};
  std::uniform_real_distribution<double> psi2(-kHalfPi, kHalfPi);
  std::uniform_real_distribution<double> psi1(kHalfPi, kPi + kHalfPi);
  std::uniform_real_distribution<double> ratio(-3.0, 3.0);
  std::uniform_real_distribution<double> near_one(-1e-5, 1e-5);
  for (int trial = 0; trial < 40; ++trial) {
    const ChartPoint p{psi2(random), psi1(random)};
    const double r = trial < 20 ? ratio(random) : (trial % 2 ? 1.0 : -1.0) + near_one(random);
    const CurveDistance found = distance_to_curve(p, r, 10.0);
    const double sampled = sampled_distance(p, r, 200'000);
    EXPECT_LE(found.distance, sampled + 1e-15) << "trial " << trial << " r " << r;
    // Samples 1.6e-5 rad apart along either axis come within a few 1e-6 of the nearest point.
    EXPECT_NEAR(found.distance, sampled, 5e-6) << "trial " << trial << " r " << r;
    EXPECT_NEAR(found.nearest.psi1, curve_psi1_on_chart(found.nearest.psi2, r), 1e-12);
  }
}

// The first radius at which the outcome changes along a ray from P, to 1e-12 rad.
double first_change_along_ray(const GraspConfiguration& grasp, const LiftabilityResult& at_p,
                              double direction, double step, double limit) {
  const auto changed = [&](double radius) {
    return outcome_at(grasp, at_p.psi2 + radius * std::cos(direction),
                      at_p.psi1 + radius * std::sin(direction)) != at_p.outcome;
  };
  double inside = 0.0;
  for (double radius = step; radius <= limit; radius += step) {
    if (changed(radius)) {
      double outside = radius;
      while (outside - inside > 1e-12) {
        const double mid = 0.5 * (inside + outside);
        (changed(mid) ? outside : inside) = mid;
      }
      return outside;
    }
    inside = radius;
  }
  return limit;
}

// On random grasps, with and without t_g/t3: moving P by 0.99 of the margin in any
// direction keeps the outcome, and by 1.01 of it toward the nearest point changes it; a
// search along 720 rays finds no nearer change, and its nearest is within its resolution.
// The same for the ratio, by a scan of t2/t3.
TEST(ChartMargins, AgreeWithABruteForceSearch) {
  std::mt19937_64 random{2029};
  std::uniform_real_distribution<double> psi2(-kHalfPi, kHalfPi);
  std::uniform_real_distribution<double> psi1(kHalfPi, kPi + kHalfPi);
  std::uniform_real_distribution<double> ratio(-3.0, 3.0);
  std::uniform_real_distribution<double> tg(-0.95, -0.05);
  int checked = 0;
  for (int trial = 0; trial < 150; ++trial) {
    GraspConfiguration grasp{psi1(random), psi2(random), ratio(random), tg(random)};
    if (trial % 3 == 0) grasp.tg_ratio.reset();
    const LiftabilityResult result = classify(grasp);
    const AngleMargin margin = *angle_margin(grasp, result);
    if (margin.radius < 1e-6) continue;
    ++checked;
    const std::string context = "trial " + std::to_string(trial) + " psi1 " +
                                std::to_string(grasp.psi1) + " psi2 " + std::to_string(grasp.psi2) +
                                " ratio " + std::to_string(grasp.ratio) + " tg " +
                                (grasp.tg_ratio ? std::to_string(*grasp.tg_ratio) : "none");
    for (int k = 0; k < 64; ++k) {
      const double direction = kTwoPi * k / 64;
      EXPECT_EQ(outcome_at(grasp, result.psi2 + 0.99 * margin.radius * std::cos(direction),
                           result.psi1 + 0.99 * margin.radius * std::sin(direction)),
                result.outcome)
          << context;
    }
    // Just across the nearest point lies `beyond`; by 1.01 of the margin, something else.
    const auto across = [&](double factor) {
      return outcome_at(grasp, result.psi2 + factor * (margin.nearest.psi2 - result.psi2),
                        result.psi1 + factor * (margin.nearest.psi1 - result.psi1));
    };
    EXPECT_EQ(across(1 + 1e-7), margin.beyond) << context;
    EXPECT_NE(across(1.01), result.outcome) << context;
    double searched = 10.0;
    for (int k = 0; k < 720; ++k) {
      searched = std::min(searched, first_change_along_ray(grasp, result, kTwoPi * k / 720,
                                                           margin.radius / 50, 4.0));
    }
    EXPECT_GE(searched, margin.radius * (1 - 1e-9)) << context;
    EXPECT_LE(searched, margin.radius * 1.001 + 1e-9) << context;

    const RatioMargin along = *ratio_margin(grasp, result);
    GraspConfiguration moved = grasp;
    for (const double sign : {1.0, -1.0}) {
      moved.ratio = grasp.ratio + sign * 0.99 * along.change;
      EXPECT_EQ(classify(moved).outcome, result.outcome) << context;
    }
    // (Past the break34 band of kEqualLiftoffTolerance, relative 1e-9, where they trade.)
    moved.ratio = grasp.ratio + (1 + 1e-6) * (along.ratio - grasp.ratio);
    EXPECT_EQ(classify(moved).outcome, along.beyond) << context << " at " << along.ratio;
    moved.ratio = grasp.ratio + 1.01 * (along.ratio - grasp.ratio);
    EXPECT_NE(classify(moved).outcome, result.outcome) << context << " at " << along.ratio;
    // A scan twice as wide as the margin, in 40,000 steps.
    const double span = 2.0 * along.change + 1.0;
    double scanned = 2.0 * span;
    for (int i = -20000; i <= 20000; ++i) {
      moved.ratio = grasp.ratio + span * i / 20000;
      if (classify(moved).outcome != result.outcome) {
        scanned = std::min(scanned, std::abs(moved.ratio - grasp.ratio));
      }
    }
    EXPECT_GE(scanned, along.change * (1 - 1e-9)) << context;
    EXPECT_LE(scanned, along.change + span / 20000 + 1e-12) << context;
  }
  EXPECT_GT(checked, 120);
}

}  // namespace
}  // namespace iglic
