#include "iglic/core/chart_margins.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

#include "iglic/core/angles.h"

namespace iglic {
namespace {

// sin(psi1 - psi2) / cos psi1, the part of n24 (6) that the angles give; with the angles
// reduced as classify reduces them, so that r = -f gives n24 = 0 exactly.
double angle_term(const GraspConfiguration& grasp) {
  const double psi1 = normalize_to_zero_two_pi(grasp.psi1);
  const double psi2 = normalize_to_minus_pi_pi(grasp.psi2);
  return std::sin(psi1 - psi2) / std::cos(psi1);
}

Outcome outcome_at_ratio(const GraspConfiguration& grasp, double ratio) {
  GraspConfiguration moved = grasp;
  moved.ratio = ratio;
  return classify(moved).outcome;
}

// The curve C (15) for ratio s and its first two derivatives in psi2 (interior points):
//   C'(x)  = (1 - s sin x) / (1 + s^2 - 2 s sin x)
//   C''(x) = cos x * s (1 - s^2) / (1 + s^2 - 2 s sin x)^2
// C'' keeps one sign over the chart, so C is convex or concave there, and C' changes sign
// only where sin x = 1/s, for |s| > 1: the top (s > 1) or bottom (s < -1) of its arch.
struct CurveAt {
  double y{};
  double slope{};
  double bend{};
};

CurveAt curve_at(double x, double s) {
  const double w = std::sin(x);
  const double den = 1.0 + s * s - 2.0 * s * w;
  return {curve_psi1_on_chart(x, s), (1.0 - s * w) / den,
          std::cos(x) * s * (1.0 - s * s) / (den * den)};
}

struct Interval {
  double x0, y0, x1, y1;
};

}  // namespace

CurveDistance distance_to_curve(ChartPoint p, double ratio, double bound) {
  const double a = p.psi2;
  const double b = p.psi1;
  // Squared distances throughout; one square root at the end.
  double best_squared = bound * bound;
  ChartPoint nearest = p;
  const auto consider = [&](double x, double y) {
    const double d = (x - a) * (x - a) + (y - b) * (y - b);
    if (d < best_squared) {
      best_squared = d;
      nearest = {x, y};
    }
  };
  const auto answer = [&] { return CurveDistance{std::sqrt(best_squared), nearest}; };
  const double lo = std::max(kChartPsi2Min, a - bound);
  const double hi = std::min(kChartPsi2Max, a + bound);
  if (!(lo < hi)) return answer();

  // The pieces on which C is monotonic, so that a piece lies in the box its ends span.
  std::array<double, 3> cuts{lo, hi, hi};
  std::size_t cut_count = 2;
  if (std::abs(ratio) > 1.0) {
    const double top = std::asin(1.0 / ratio);
    if (top > lo && top < hi) {
      cuts = {lo, top, hi};
      cut_count = 3;
    }
  }
  std::array<double, 3> heights{};
  for (std::size_t i = 0; i < cut_count; ++i) {
    heights[i] = curve_psi1_on_chart(cuts[i], ratio);
    consider(cuts[i], heights[i]);
  }
  // Straight above or below P, C is at most |C(a) - b| away.
  consider(a, curve_psi1_on_chart(a, ratio));
  std::vector<Interval> stack;
  for (std::size_t i = 0; i + 1 < cut_count; ++i) {
    stack.push_back({cuts[i], heights[i], cuts[i + 1], heights[i + 1]});
  }

  // Branch and bound down to leaves whose boxes measure a hundredth of the window across
  // and up (so that where C is steep, near the edges for |r| near 1, leaves are narrower);
  // the distance to a piece's box is a rigorous lower bound for the curve's points over it.
  const auto lower_bound = [a, b](const Interval& piece) {
    const double dx = std::max({piece.x0 - a, 0.0, a - piece.x1});
    const double dy = std::max({std::min(piece.y0, piece.y1) - b, 0.0,
                                b - std::max(piece.y0, piece.y1)});
    return dx * dx + dy * dy;
  };
  const double leaf_size = 1e-2 * (hi - lo);
  std::vector<Interval> leaves;
  while (!stack.empty()) {
    const Interval piece = stack.back();
    stack.pop_back();
    if (lower_bound(piece) >= best_squared) continue;
    if ((piece.x1 - piece.x0) + std::abs(piece.y1 - piece.y0) <= leaf_size) {
      leaves.push_back(piece);
      continue;
    }
    const double mid = 0.5 * (piece.x0 + piece.x1);
    const double y = curve_psi1_on_chart(mid, ratio);
    consider(mid, y);
    // The half nearer P first, so that its points tighten the bound for the other.
    const Interval left{piece.x0, piece.y0, mid, y};
    const Interval right{mid, y, piece.x1, piece.y1};
    if (lower_bound(left) < lower_bound(right)) {
      stack.push_back(right);
      stack.push_back(left);
    } else {
      stack.push_back(left);
      stack.push_back(right);
    }
  }

  // In a leaf that may still hold a nearer point, the squared distance's derivative
  // h(x) = (x - a) + (C(x) - b) C'(x) runs from negative to positive around a minimum:
  // Newton's method on h, kept inside the bracket by bisection.
  const auto h = [&](double x) {
    const CurveAt c = curve_at(x, ratio);
    return (x - a) + (c.y - b) * c.slope;
  };
  for (const Interval& leaf : leaves) {
    if (lower_bound(leaf) >= best_squared) continue;
    // The chart's edges are limits of C, where its slope may be 0/0: stay a hair inside.
    double left = std::max(leaf.x0, std::nextafter(kChartPsi2Min, 0.0));
    double right = std::min(leaf.x1, std::nextafter(kChartPsi2Max, 0.0));
    if (!(h(left) < 0.0 && h(right) > 0.0)) continue;
    double x = 0.5 * (left + right);
    for (int iteration = 0; iteration < 100 && right - left > 4e-16 * (1.0 + std::abs(x));
         ++iteration) {
      const CurveAt c = curve_at(x, ratio);
      const double hx = (x - a) + (c.y - b) * c.slope;
      if (hx == 0.0) break;
      (hx < 0.0 ? left : right) = x;
      const double slope = 1.0 + c.slope * c.slope + (c.y - b) * c.bend;
      const double newton = x - hx / slope;
      if (std::abs(newton - x) <= 1e-16 * (1.0 + std::abs(x))) break;
      x = slope > 0.0 && newton > left && newton < right ? newton : 0.5 * (left + right);
    }
    consider(x, curve_psi1_on_chart(x, ratio));
  }
  return answer();
}

std::optional<RatioChange> first_outcome_change(const GraspConfiguration& grasp, double from,
                                                double to, Outcome reference) {
  const auto fraction = [from, to](double r) { return to == from ? 0.0 : (r - from) / (to - from); };
  const Outcome start = outcome_at_ratio(grasp, from);
  if (start != reference) return RatioChange{0.0, start};
  // The breakpoints of the file comment that lie past `from`, up to `to`, nearest first.
  const double f = angle_term(grasp);
  std::array<double, 3> candidates{0.0, -f, grasp.tg_ratio ? *grasp.tg_ratio * f : 0.0};
  std::vector<double> ahead;
  for (const double r : candidates) {
    const double t = fraction(r);
    if (std::isfinite(t) && t > 0.0 && t <= 1.0) ahead.push_back(r);
  }
  std::sort(ahead.begin(), ahead.end(),
            [&](double p, double q) { return fraction(p) < fraction(q); });
  if (ahead.empty() || ahead.back() != to) ahead.push_back(to);
  // Between two breakpoints the outcome is that of any point between them. Where the
  // outcome changes at a breakpoint, the outcome past it is the one to report, unless
  // that is `reference` again (a knife edge such as break34 at the breakpoint itself).
  double previous = from;
  for (std::size_t i = 0; i < ahead.size(); ++i) {
    const double r = ahead[i];
    const Outcome between = outcome_at_ratio(grasp, 0.5 * (previous + r));
    if (between != reference) return RatioChange{fraction(previous), between};
    const Outcome at = outcome_at_ratio(grasp, r);
    if (at != reference) {
      if (i + 1 < ahead.size()) {
        const Outcome past = outcome_at_ratio(grasp, 0.5 * (r + ahead[i + 1]));
        if (past != reference) return RatioChange{fraction(r), past};
      }
      return RatioChange{fraction(r), at};
    }
    previous = r;
  }
  return std::nullopt;
}

std::optional<RatioMargin> ratio_margin(const GraspConfiguration& grasp,
                                        const LiftabilityResult& result) {
  if (result.outcome == Outcome::slide) return std::nullopt;
  const double r = grasp.ratio;
  const double f = angle_term(grasp);
  // Past every breakpoint the outcome is constant, so twice the farthest one is far enough.
  double reach = 1.0 + std::abs(r) + std::abs(f);
  std::optional<RatioMargin> best;
  for (const double sign : {1.0, -1.0}) {
    const double to = r + sign * 2.0 * reach;
    const std::optional<RatioChange> change = first_outcome_change(grasp, r, to, result.outcome);
    if (!change) continue;
    const double at = change->fraction == 0.0 ? r : r + change->fraction * (to - r);
    const double distance = std::abs(at - r);
    if (!best || distance < best->change) best = RatioMargin{distance, at, change->outcome};
  }
  return best;
}

std::optional<AngleMargin> angle_margin(const GraspConfiguration& grasp,
                                        const LiftabilityResult& result) {
  if (result.outcome == Outcome::slide) return std::nullopt;
  const ChartPoint p{result.psi2, result.psi1};
  const bool trade = result.in_b3 && grasp.tg_ratio.has_value();
  const double curve_ratio = trade ? -grasp.ratio / *grasp.tg_ratio : grasp.ratio;
  const ChartBoundary curve = trade ? ChartBoundary::trade_curve : ChartBoundary::curve_c;
  if (result.outcome == Outcome::break34) {
    // Both contacts break at once only on the trade curve itself.
    return AngleMargin{0.0, curve, p, curve_ratio, false, Outcome::break3};
  }

  // The nearest edge; beyond every edge the object slides.
  const std::array<std::pair<double, ChartBoundary>, 4> edges{{
      {p.psi2 - kChartPsi2Min, ChartBoundary::left_edge},
      {kChartPsi2Max - p.psi2, ChartBoundary::right_edge},
      {p.psi1 - kChartPsi1Min, ChartBoundary::bottom_edge},
      {kChartPsi1Max - p.psi1, ChartBoundary::top_edge},
  }};
  const auto nearest_edge = std::min_element(
      edges.begin(), edges.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
  AngleMargin margin{nearest_edge->first, nearest_edge->second, p, 0.0, false, Outcome::slide};
  switch (margin.boundary) {
    case ChartBoundary::left_edge: margin.nearest.psi2 = kChartPsi2Min; break;
    case ChartBoundary::right_edge: margin.nearest.psi2 = kChartPsi2Max; break;
    case ChartBoundary::bottom_edge: margin.nearest.psi1 = kChartPsi1Min; break;
    default: margin.nearest.psi1 = kChartPsi1Max; break;
  }

  const CurveDistance to_curve = distance_to_curve(p, curve_ratio, margin.radius);
  if (to_curve.distance < margin.radius) {
    margin.radius = to_curve.distance;
    margin.boundary = curve;
    margin.nearest = to_curve.nearest;
    margin.curve_ratio = curve_ratio;
    margin.above = p.psi1 > curve_psi1_on_chart(p.psi2, curve_ratio);
    // What lies across, from the file comment's regions.
    switch (result.outcome) {
      case Outcome::jam: margin.beyond = Outcome::break4; break;
      case Outcome::break3: margin.beyond = trade ? Outcome::break4 : Outcome::break3or4; break;
      case Outcome::break4: margin.beyond = trade ? Outcome::break3 : Outcome::jam; break;
      case Outcome::break3or4: margin.beyond = Outcome::break3; break;
      default: assert(false && "slide and break34 are answered above"); break;
    }
  }
  return margin;
}

}  // namespace iglic
