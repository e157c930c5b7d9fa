#pragma once
// How far a grasp is from changing its outcome, on the chart (docs/model.md, "Margins";
// the paper's Section III on position errors). With the moment-arm ratio r = t2/t3 and
// rho_g = t_g/t3 held, the outcome is constant on regions of the chart bounded by its
// edges (beyond them the object slides) and by curves of the family C (15):
//   - with r <= 0, or rho_g unknown, the curve C for r itself: jam above it and break4
//     below (r <= 0), or break3 above and break3or4 below (r > 0, rho_g unknown);
//   - with r > 0 and rho_g known, contact 3 can break everywhere and the outcome is the
//     contact that breaks first, Eq. (8): c2 = -c30/n23 = -rho_g/r and c2 = -c40/n24
//     are equal where n24 = r (1 + rho_g)/rho_g, that is where
//     sin(psi1 - psi2)/cos psi1 = r/rho_g, which is the curve C for the ratio -r/rho_g.
//     break3 lies above it and break4 below; the curve C for r is no boundary there,
//     since just below it contact 4 would break only at a c2 far beyond contact 3's.
// With the angles held, the outcome is a function of r alone, with breakpoints where
// n23 = -r, n24 = r + sin(psi1 - psi2)/cos psi1, or the difference of the two liftoff
// forces of (8) change sign: r = 0, r = -sin(psi1 - psi2)/cos psi1 and, with rho_g known,
// r = rho_g sin(psi1 - psi2)/cos psi1. Which of them changes the outcome is decided by
// classify itself, with its tolerances, so that margins and outcomes cannot disagree.

#include <optional>

#include "iglic/core/chart_geometry.h"
#include "iglic/core/liftability.h"

namespace iglic {

/// The part of the chart's boundary of outcomes that lies nearest to a grasp.
enum class ChartBoundary {
  left_edge,    ///< psi2 = -pi/2: beyond it finger 2 no longer pushes toward +x.
  right_edge,   ///< psi2 = +pi/2.
  bottom_edge,  ///< psi1 = pi/2: beyond it finger 1 no longer pushes toward -x.
  top_edge,     ///< psi1 = 3pi/2.
  curve_c,      ///< The curve C (15) for the grasp's ratio, n24 = 0.
  trade_curve,  ///< The curve C for -t2/t_g, where break3 and break4 trade places.
};

/// The largest disc around P = (psi2, psi1) inside which the outcome does not change.
struct AngleMargin {
  double radius{};           ///< Radians; 0 where P lies on a boundary (break34).
  ChartBoundary boundary{};  ///< The boundary at that distance.
  ChartPoint nearest{};      ///< Its point nearest to P.
  /// For the curves, the ratio of the member of C (15) they are: t2/t3, or -t2/t_g.
  double curve_ratio{};
  /// For the curves, whether P lies above the curve (at a larger psi1 than C at P's psi2).
  bool above{};
  Outcome beyond{Outcome::slide};  ///< The outcome across the boundary.
};

/// The smallest change of t2/t3 that changes the outcome, the angles and t_g/t3 held.
struct RatioMargin {
  double change{};  ///< |new ratio - ratio|, dimensionless; 0 for break34.
  double ratio{};   ///< The ratio at which the outcome changes.
  Outcome beyond{Outcome::slide};  ///< The outcome there, or just past it.
};

/// The angle margin of a grasp and its classification; empty for slide.
/// Preconditions: grasp_configuration_error(grasp) is empty, result = classify(grasp).
std::optional<AngleMargin> angle_margin(const GraspConfiguration& grasp,
                                        const LiftabilityResult& result);

/// The ratio margin of a grasp and its classification; empty for slide.
/// Preconditions as for angle_margin.
std::optional<RatioMargin> ratio_margin(const GraspConfiguration& grasp,
                                        const LiftabilityResult& result);

/// Where, going from ratio `from` to ratio `to` with the angles and t_g/t3 of `grasp`
/// held, the outcome first differs from `reference`: the fraction of the way (0 where it
/// differs at `from` or just past it, 1 at `to`) and the outcome found there. Empty where
/// it stays `reference` all the way. The outcome is constant between the breakpoints of
/// the file comment, so this is exact: classify at the breakpoints and between them.
struct RatioChange {
  double fraction{};
  Outcome outcome{Outcome::slide};
};
std::optional<RatioChange> first_outcome_change(const GraspConfiguration& grasp, double from,
                                                double to, Outcome reference);

/// The distance in the chart plane from P = (psi2, psi1) to the curve C (15) for ratio r
/// within the chart, at most `bound` (the answer where no point of C lies nearer), with
/// the nearest point. A global minimisation: branch and bound on the pieces where C is
/// monotonic (bounding boxes give rigorous lower bounds), then Newton's method on the
/// derivative of the squared distance, to the precision of the arithmetic.
struct CurveDistance {
  double distance{};
  ChartPoint nearest{};
};
CurveDistance distance_to_curve(ChartPoint p, double ratio, double bound);

}  // namespace iglic
