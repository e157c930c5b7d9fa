#pragma once
// The geometry of the Initial Grasp Liftability Chart (docs/model.md): the square psi2 in
// [-pi/2, pi/2] (region S', horizontal) by psi1 in [pi/2, 3pi/2] (region S, vertical), and
// the curves C (15) on it. A grasp is the point P = (psi2, psi1). For a moment-arm ratio
// r = t2/t3 the curve C: psi1 = pi + atan((sin psi2 - r) / cos psi2) (15) bounds region B4
// (contact 4 can break, n24 < 0) from above; region B3 (contact 3 can break, n23 = -r < 0
// (12)-(13)) is the whole chart when r > 0 and empty otherwise. Everything here is in
// chart coordinates (radians): what a figure shows of it is the figure layer's business.

#include <vector>

#include "iglic/core/angles.h"

namespace iglic {

/// A point of the chart: finger 2's angle across, finger 1's angle up, radians.
struct ChartPoint {
  double psi2{};  ///< Horizontal, in [-pi/2, pi/2].
  double psi1{};  ///< Vertical, in [pi/2, 3pi/2].
};

/// The chart's edges, radians.
inline constexpr double kChartPsi2Min = -kHalfPi;
inline constexpr double kChartPsi2Max = kHalfPi;
inline constexpr double kChartPsi1Min = kHalfPi;
inline constexpr double kChartPsi1Max = kPi + kHalfPi;

/// psi1 of the curve C (15) for ratio r at any psi2 of the chart, with the exact limits of
/// curve_psi1_at_edge on the left and right edges.
double curve_psi1_on_chart(double psi2, double ratio);

/// The curve C (15) for ratio r, sampled adaptively so that straight segments between the
/// points stay within `tolerance` radians of the curve, and no segment is longer than
/// `longest_step` radians. The first and last points lie on the left and right edges at the
/// exact limits of curve_psi1_at_edge; the points run left to right.
std::vector<ChartPoint> sample_curve(double ratio, double tolerance = 1e-4,
                                     double longest_step = 0.02);

/// Region B4 for ratio r (14)-(15): the part of the chart below C, as a polygon: C left to
/// right (sample_curve), then the bottom-right and bottom-left corners.
std::vector<ChartPoint> b4_polygon(double ratio);

}  // namespace iglic
