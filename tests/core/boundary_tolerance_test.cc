// The boundary tolerance policy of core/tolerance.h and docs/tolerance.md, as properties:
// a grasp within rounding of a boundary of the chart (a chart edge, n23 = 0, n24 = 0, equal
// liftoff forces) gets the boundary's outcome however it is perturbed inside the band, and
// the interior outcome once it is moved clearly outside the band. So rounding never flips
// an outcome, and the band is no wider than documented.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "iglic/core/angles.h"
#include "iglic/core/liftability.h"
#include "iglic/core/tolerance.h"

namespace iglic {
namespace {

// Perturbations well inside the band (a tenth of it) and clearly outside it (a hundred
// times it), relative to the size of the terms the tested quantity is made of.
constexpr double kInsideBand = kBoundaryTolerance / 10;
constexpr double kOutsideBand = kBoundaryTolerance * 100;

// `value` moved by `ulps` units in the last place (negative: downwards).
double ulps_away(double value, int ulps) {
  for (int k = 0; k < std::abs(ulps); ++k) {
    value = std::nextafter(value, ulps > 0 ? INFINITY : -INFINITY);
  }
  return value;
}

// The inside-band perturbations of `value` whose terms have size `scale`: a few ulps either
// way, 1e-15 and a tenth of the band.
std::vector<double> within_rounding_of(double value, double scale) {
  std::vector<double> values;
  for (const int ulps : {0, 1, -1, 2, -2, 4, -4, 16, -16}) values.push_back(ulps_away(value, ulps));
  for (const double relative : {1e-15, kInsideBand}) {
    values.push_back(value + relative * scale);
    values.push_back(value - relative * scale);
  }
  return values;
}

Outcome outcome_of(double psi1, double psi2, double ratio,
                   std::optional<double> tg_ratio = std::nullopt) {
  return classify(GraspConfiguration{psi1, psi2, ratio, tg_ratio}).outcome;
}

// A finger normal within rounding of vertical, on any of the chart's four edges, lies on
// the edge and so outside the chart: slide. A hundred band-widths inwards it is inside.
TEST(BoundaryTolerance, ChartEdgesAreOutsideWithinRoundingAndInsideBeyondTheBand) {
  // psi1 on the edges of S (psi2 = 0 well inside S'), psi2 on the edges of S' (psi1 = pi).
  struct Edge {
    double psi1;
    double psi2;
    bool moving_psi1;
    double inward;  // the direction of increasing psi that enters the chart
  };
  const Edge edges[] = {
      {kHalfPi, 0.0, true, +1.0},
      {kPi + kHalfPi, 0.0, true, -1.0},
      {kPi, kHalfPi, false, -1.0},
      {kPi, -kHalfPi, false, +1.0},
      // The same edges written one turn away, as users and reductions produce them.
      {kHalfPi + kTwoPi, 0.0, true, +1.0},
      {kPi, -kHalfPi - kTwoPi, false, +1.0},
  };
  for (const Edge& edge : edges) {
    const double on_edge = edge.moving_psi1 ? edge.psi1 : edge.psi2;
    SCOPED_TRACE(on_edge);
    for (const double angle : within_rounding_of(on_edge, 1.0)) {
      const double psi1 = edge.moving_psi1 ? angle : edge.psi1;
      const double psi2 = edge.moving_psi1 ? edge.psi2 : angle;
      EXPECT_FALSE(inside_chart(psi1, psi2)) << angle;
      EXPECT_EQ(outcome_of(psi1, psi2, 0.5, -0.5), Outcome::slide) << angle;
    }
    const double inside = on_edge + edge.inward * kOutsideBand;
    EXPECT_TRUE(edge.moving_psi1 ? inside_chart(inside, edge.psi2) : inside_chart(edge.psi1, inside));
  }
}

// A ratio within rounding of 0 makes n23 zero: the squeezed level rectangle (antipodal
// horizontal normals, n24 exactly 0 in the mathematics) jams for every such ratio, and
// breaks contact 3 (ratio > 0) or contact 4 (ratio < 0) only beyond the band.
TEST(BoundaryTolerance, RatioWithinRoundingOfZeroJams) {
  std::vector<double> ratios = within_rounding_of(0.0, 1.0);
  ratios.push_back(-0.0);
  ratios.push_back(5e-324);
  ratios.push_back(-5e-324);
  for (const double ratio : ratios) {
    EXPECT_EQ(outcome_of(kPi, 0.0, ratio), Outcome::jam) << ratio;
    EXPECT_EQ(outcome_of(kPi, 0.0, ratio, -0.5), Outcome::jam) << ratio;
  }
  EXPECT_EQ(outcome_of(kPi, 0.0, kOutsideBand), Outcome::break3);
  EXPECT_EQ(outcome_of(kPi, 0.0, -kOutsideBand), Outcome::break4);
}

// psi1 within rounding of the curve C (15), where n24 = 0, gets the outcome of the curve
// itself: jam where contact 3 cannot break (ratio < 0), break3 where it can (ratio > 0).
// Below C (into B4) by a hundred band-widths of n24, contact 4 can break as well.
TEST(BoundaryTolerance, PsiOneWithinRoundingOfTheCurveIsOnIt) {
  for (const double psi2 : {-1.3, -0.7, -kPi / 4, -0.2, 0.0, 0.3, kPi / 4, 0.9, 1.4}) {
    for (const double ratio : {-3.0, -1.5, -0.75, -0.2, 0.2, 0.7, 1.5, 3.0}) {
      SCOPED_TRACE(::testing::Message() << "psi2 " << psi2 << " ratio " << ratio);
      const double on_curve = curve_psi1(psi2, ratio);
      const double cos_psi1 = std::cos(on_curve);
      // n24's terms have size |ratio| + 1/|cos psi1|; d n24 / d psi1 = cos psi2 / cos^2 psi1.
      const double scale = std::abs(ratio) + 1.0 / std::abs(cos_psi1);
      const double slope = std::cos(psi2) / (cos_psi1 * cos_psi1);
      const Outcome on_c = ratio < 0 ? Outcome::jam : Outcome::break3;
      const Outcome below_c = ratio < 0 ? Outcome::break4 : Outcome::break3or4;
      for (const double psi1 : within_rounding_of(on_curve, scale / slope)) {
        EXPECT_EQ(outcome_of(psi1, psi2, ratio), on_c) << psi1 - on_curve;
      }
      EXPECT_EQ(outcome_of(on_curve - kOutsideBand * scale / slope, psi2, ratio), below_c);
      EXPECT_EQ(outcome_of(on_curve + kOutsideBand * scale / slope, psi2, ratio), on_c);
    }
  }
}

// Equal liftoff forces (both support contacts break at once) stay `break34` under any
// perturbation of tg_ratio within rounding, and become break3 or break4 once the two
// forces differ by a hundred times kEqualLiftoffTolerance.
TEST(BoundaryTolerance, EqualLiftoffForcesWithinRoundingBreakBoth) {
  // psi1 = 3pi/4, psi2 = 0, ratio 0.5: n23 = n24 = -0.5, so c2 = -rho_g/0.5 against
  // (1 + rho_g)/0.5, equal at rho_g = -0.5 (docs/model.md, Eq. (8)).
  for (const double tg_ratio : within_rounding_of(-0.5, 1.0)) {
    EXPECT_EQ(outcome_of(3 * kPi / 4, 0.0, 0.5, tg_ratio), Outcome::break34) << tg_ratio + 0.5;
  }
  for (const double psi1 : within_rounding_of(3 * kPi / 4, 1.0)) {
    EXPECT_EQ(outcome_of(psi1, 0.0, 0.5, -0.5), Outcome::break34) << psi1 - 3 * kPi / 4;
  }
  // c2_3 / c2_4 = -rho_g / (1 + rho_g): a change of rho_g by d changes it by about 4 d.
  const double apart = kEqualLiftoffTolerance * 100 / 4;
  EXPECT_EQ(outcome_of(3 * kPi / 4, 0.0, 0.5, -0.5 + apart), Outcome::break3);
  EXPECT_EQ(outcome_of(3 * kPi / 4, 0.0, 0.5, -0.5 - apart), Outcome::break4);
}

// A general equal-force grasp: for each psi2 and ratio > 0 with n24 < 0, the tg_ratio
// that makes the forces equal in the mathematics gives break34 within rounding.
TEST(BoundaryTolerance, ComputedEqualForceGraspsBreakBoth) {
  for (const double psi2 : {-1.0, -0.4, 0.0, 0.5, 1.1}) {
    for (const double ratio : {0.3, 0.8, 2.0}) {
      // Midway between the chart's lower edge and the curve C: inside B4, n24 < 0 clearly.
      const double psi1 = (kHalfPi + curve_psi1(psi2, ratio)) / 2;
      const LiftabilityResult result = classify(GraspConfiguration{psi1, psi2, ratio, -0.5});
      ASSERT_TRUE(result.in_b3 && result.in_b4);
      // Equal forces, -rho / ratio = -(1 + rho) / n24, solved for rho.
      const double n24 = *result.n24;
      const double rho = ratio / (n24 - ratio);
      ASSERT_GT(rho, -1.0);
      ASSERT_LT(rho, 0.0);
      for (const double tg_ratio : within_rounding_of(rho, 1.0)) {
        EXPECT_EQ(outcome_of(psi1, psi2, ratio, tg_ratio), Outcome::break34)
            << "psi2 " << psi2 << " ratio " << ratio << " tg_ratio " << tg_ratio;
      }
    }
  }
}

}  // namespace
}  // namespace iglic
