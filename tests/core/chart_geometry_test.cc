// The chart's geometry (core/chart_geometry.h): the curves C (15) sampled for drawing, and
// region B4 below them.

#include "iglic/core/chart_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "iglic/core/angles.h"
#include "iglic/core/liftability.h"

namespace iglic {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// Eq. (15) written out again here, independently of the core.
double notes_curve(double psi2, double ratio) {
  return kPi + std::atan((std::sin(psi2) - ratio) / std::cos(psi2));
}

// True where (psi2, psi1) is inside the polygon (even-odd rule).
bool inside_polygon(const std::vector<ChartPoint>& polygon, double psi2, double psi1) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const ChartPoint& a = polygon[i];
    const ChartPoint& b = polygon[j];
    if ((a.psi1 > psi1) != (b.psi1 > psi1) &&
        psi2 < (b.psi2 - a.psi2) * (psi1 - a.psi1) / (b.psi1 - a.psi1) + a.psi2) {
      inside = !inside;
    }
  }
  return inside;
}

const std::vector<double> kRatios{-3, -2, -1.01, -1, -0.99, -0.6, -0.3, 0, 0.3, 0.6, 0.99, 1,
                                  1.01, 2, 3};

// Every sampled point lies on C (15), and the points run from the left edge to the right.
TEST(SampleCurve, PointsLieOnTheCurveLeftToRight) {
  for (const double ratio : kRatios) {
    const std::vector<ChartPoint> points = sample_curve(ratio);
    ASSERT_GE(points.size(), 65U) << ratio;
    EXPECT_EQ(points.front().psi2, -kHalfPi);
    EXPECT_EQ(points.back().psi2, kHalfPi);
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      EXPECT_LT(points[i - 1].psi2, points[i].psi2) << ratio;
      EXPECT_NEAR(points[i].psi1, notes_curve(points[i].psi2, ratio), 16 * kEpsilon) << ratio;
      EXPECT_GT(points[i].psi1, kHalfPi) << ratio;
      EXPECT_LT(points[i].psi1, kPi + kHalfPi) << ratio;
    }
  }
}

// The ends are the exact limits of (15) at psi2 = +-pi/2: |r| > 1 turns back to the edge
// it started from (r > 1 the bottom, r < -1 the top), r = +-1 ends at mid-edge.
TEST(SampleCurve, EndsAtTheExactEdgeLimits) {
  const double top = kPi + kHalfPi;
  const double bottom = kHalfPi;
  struct Case {
    double ratio;
    double left;
    double right;
  };
  for (const Case& c : {Case{-2, top, top}, Case{-1, kPi, top}, Case{-0.6, bottom, top},
                        Case{0, bottom, top}, Case{0.6, bottom, top}, Case{1, bottom, kPi},
                        Case{2, bottom, bottom}}) {
    const std::vector<ChartPoint> points = sample_curve(c.ratio);
    EXPECT_EQ(points.front().psi1, c.left) << c.ratio;
    EXPECT_EQ(points.back().psi1, c.right) << c.ratio;
  }
}

// Between samples the straight segments stay within the tolerance of the curve, even where
// it is steep near psi2 = +-pi/2, and no segment is longer than the longest step.
TEST(SampleCurve, SegmentsFollowTheCurveEverywhere) {
  constexpr double kTolerance = 1e-4;
  constexpr double kLongestStep = 0.02;
  for (const double ratio : kRatios) {
    const std::vector<ChartPoint> points = sample_curve(ratio, kTolerance, kLongestStep);
    for (std::size_t i = 1; i < points.size(); ++i) {
      const ChartPoint& a = points[i - 1];
      const ChartPoint& b = points[i];
      EXPECT_LE(std::hypot(b.psi2 - a.psi2, b.psi1 - a.psi1), kLongestStep + 1e-12) << ratio;
      for (const double t : {0.25, 0.5, 0.75}) {
        const double psi2 = a.psi2 + t * (b.psi2 - a.psi2);
        if (std::cos(psi2) <= 0.0) continue;
        const double chord = a.psi1 + t * (b.psi1 - a.psi1);
        // The midpoint test bounds the error at the quarter points by a little more.
        EXPECT_NEAR(chord, notes_curve(psi2, ratio), 2 * kTolerance) << ratio << " at " << psi2;
      }
    }
  }
}

// r = 0 is the diagonal psi1 = pi + psi2 (antipodal fingers).
TEST(SampleCurve, ZeroRatioIsTheDiagonal) {
  for (const ChartPoint& point : sample_curve(0.0)) {
    EXPECT_NEAR(point.psi1, kPi + point.psi2, 8 * kEpsilon);
  }
}

// Region B4 is the part of the chart below C: its polygon agrees with the core's classify
// (n24 < 0, Eq. (14)-(15)) on a grid of grasps, and B3 holds exactly when r > 0 (12).
TEST(B4Polygon, AgreesWithClassify) {
  for (const double ratio : {-2.0, -0.6, 0.0, 0.7, 1.0, 2.0}) {
    EXPECT_EQ(contact_3_can_break(ratio), ratio > 0.0) << ratio;
    const std::vector<ChartPoint> polygon = b4_polygon(ratio);
    for (int i = 1; i < 40; ++i) {
      for (int j = 1; j < 40; ++j) {
        const double psi2 = -kHalfPi + kPi * (i + 0.37) / 40.0;
        const double psi1 = kHalfPi + kPi * (j + 0.41) / 40.0;
        const LiftabilityResult result = classify({psi1, psi2, ratio, std::nullopt});
        // Far enough from C that the polygon's chords cannot decide differently.
        if (std::abs(psi1 - notes_curve(psi2, ratio)) < 1e-3) continue;
        EXPECT_EQ(inside_polygon(polygon, psi2, psi1), result.in_b4)
            << "r = " << ratio << " at (" << psi2 << ", " << psi1 << ")";
      }
    }
  }
}

}  // namespace
}  // namespace iglic
