#include "iglic/core/chart_geometry.h"

#include <cassert>
#include <cmath>

#include "iglic/core/liftability.h"

namespace iglic {
namespace {

// Appends the points after `a` up to and including `b`, halving the interval until the
// chord's midpoint is within `tolerance` of the curve and the step is short enough.
void refine(ChartPoint a, ChartPoint b, double ratio, double tolerance, double longest_step,
            int depth, std::vector<ChartPoint>& out) {
  const double middle = 0.5 * (a.psi2 + b.psi2);
  const ChartPoint m{middle, curve_psi1_on_chart(middle, ratio)};
  const double chord_error = std::abs(m.psi1 - 0.5 * (a.psi1 + b.psi1));
  const double step = std::hypot(b.psi2 - a.psi2, b.psi1 - a.psi1);
  // 48 halvings of the 1/64 grid reach below 1e-16 radians: far past any resolution.
  if (depth < 48 && (chord_error > tolerance || step > longest_step)) {
    refine(a, m, ratio, tolerance, longest_step, depth + 1, out);
    refine(m, b, ratio, tolerance, longest_step, depth + 1, out);
    return;
  }
  out.push_back(b);
}

}  // namespace

double curve_psi1_on_chart(double psi2, double ratio) {
  if (psi2 <= kChartPsi2Min) return curve_psi1_at_edge(ratio, false);
  if (psi2 >= kChartPsi2Max) return curve_psi1_at_edge(ratio, true);
  return curve_psi1(psi2, ratio);
}

std::vector<ChartPoint> sample_curve(double ratio, double tolerance, double longest_step) {
  assert(tolerance > 0.0 && longest_step > 0.0);
  constexpr int kGrid = 64;  // a first grid fine enough that no feature of C falls between
  std::vector<ChartPoint> points;
  ChartPoint previous{kChartPsi2Min, curve_psi1_at_edge(ratio, false)};
  points.push_back(previous);
  for (int i = 1; i <= kGrid; ++i) {
    const double psi2 =
        i == kGrid ? kChartPsi2Max : kChartPsi2Min + (kChartPsi2Max - kChartPsi2Min) * i / kGrid;
    const ChartPoint next{psi2, curve_psi1_on_chart(psi2, ratio)};
    refine(previous, next, ratio, tolerance, longest_step, 0, points);
    previous = next;
  }
  return points;
}

std::vector<ChartPoint> b4_polygon(double ratio) {
  std::vector<ChartPoint> polygon = sample_curve(ratio);
  // B4 is below C (15); C is a function of psi2, so the region closes along the bottom.
  polygon.push_back({kChartPsi2Max, kChartPsi1Min});
  polygon.push_back({kChartPsi2Min, kChartPsi1Min});
  return polygon;
}

}  // namespace iglic
