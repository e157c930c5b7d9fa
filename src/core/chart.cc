#include "core/chart.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace iglic {
namespace {

constexpr std::string_view kMinus = "\u2212";  // U+2212 MINUS SIGN

// `text` with each ASCII hyphen-minus replaced by a real minus sign.
std::string with_minus_signs(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '-') {
      out += kMinus;
    } else {
      out += c;
    }
  }
  return out;
}

// The shortest decimal that reads back as `value`, or `significant` digits if given.
std::string number_text(double value, int significant = 0) {
  char buffer[64];
  const auto result = significant > 0
                          ? std::to_chars(buffer, buffer + sizeof buffer, value,
                                          std::chars_format::general, significant)
                          : std::to_chars(buffer, buffer + sizeof buffer, value);
  assert(result.ec == std::errc());
  if (value == 0.0) return "0";  // also for -0
  return with_minus_signs(std::string_view(buffer, static_cast<std::size_t>(result.ptr - buffer)));
}

// Where curve C (15) is at psi2, with the exact limits on the edges.
double curve_at(double psi2, double ratio) {
  if (psi2 <= kChartPsi2Min) return curve_psi1_at_edge(ratio, false);
  if (psi2 >= kChartPsi2Max) return curve_psi1_at_edge(ratio, true);
  return curve_psi1(psi2, ratio);
}

// Appends the points after `a` up to and including `b`, halving the interval until the
// chord's midpoint is within `tolerance` of the curve and the step is short enough.
void refine(ChartPoint a, ChartPoint b, double ratio, double tolerance, double longest_step,
            int depth, std::vector<ChartPoint>& out) {
  const double middle = 0.5 * (a.psi2 + b.psi2);
  const ChartPoint m{middle, curve_at(middle, ratio)};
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

// Label anchors for curve r, best first. The family fans out from the middle of the chart,
// so curves above the diagonal (r < 0) are furthest apart on the left and those below it
// (r > 0) on the right; the diagonal is labelled just right of the centre.
std::vector<ChartPoint> label_anchors(double ratio) {
  static constexpr std::array<double, 13> kOffsets{0.95, 0.75, 1.15, 0.55, 1.3,  0.35, 0.15,
                                                   -0.15, -0.35, -0.55, -0.75, -0.95, -1.15};
  const double side = ratio < 0.0 ? -1.0 : 1.0;
  std::vector<ChartPoint> anchors;
  for (const double offset : kOffsets) {
    const double psi2 = ratio == 0.0 ? 0.5 * offset : side * offset;
    anchors.push_back({psi2, curve_psi1(psi2, ratio)});
  }
  return anchors;
}

ChartCurve make_curve(double ratio) {
  std::vector<std::string> labels;
  if (ratio == 0.0) labels.push_back("r = 0 (diagonal)");
  labels.push_back(curve_label(ratio));
  return ChartCurve{ratio, sample_curve(ratio), std::move(labels), label_anchors(ratio)};
}

std::string angle_text(double radians, bool degrees) {
  return degrees ? number_text(radians * 180.0 / kPi, 4) + "\u00b0" : number_text(radians, 4);
}

}  // namespace

std::vector<ChartPoint> sample_curve(double ratio, double tolerance, double longest_step) {
  assert(tolerance > 0.0 && longest_step > 0.0);
  constexpr int kGrid = 64;  // a first grid fine enough that no feature of C falls between
  std::vector<ChartPoint> points;
  ChartPoint previous{kChartPsi2Min, curve_psi1_at_edge(ratio, false)};
  points.push_back(previous);
  for (int i = 1; i <= kGrid; ++i) {
    const double psi2 =
        i == kGrid ? kChartPsi2Max : kChartPsi2Min + (kChartPsi2Max - kChartPsi2Min) * i / kGrid;
    const ChartPoint next{psi2, curve_at(psi2, ratio)};
    refine(previous, next, ratio, tolerance, longest_step, 0, points);
    previous = next;
  }
  return points;
}

std::string curve_label(double ratio) {
  return "r = " + number_text(ratio);
}

std::string tick_label(double radians, bool degrees) {
  const long quarters = std::lround(radians / (0.25 * kPi));
  if (degrees) return number_text(static_cast<double>(quarters) * 45.0) + "\u00b0";
  if (quarters == 0) return "0";
  long numerator = std::labs(quarters);
  long denominator = 4;
  while (numerator % 2 == 0 && denominator > 1) {
    numerator /= 2;
    denominator /= 2;
  }
  std::string text(quarters < 0 ? kMinus : "");
  if (numerator != 1) text += std::to_string(numerator);
  text += "\u03c0";  // GREEK SMALL LETTER PI
  if (denominator != 1) {
    text += '/';
    text += std::to_string(denominator);
  }
  return text;
}

namespace {

ShadedRegion b4_region(double ratio) {
  ShadedRegion region{ratio, sample_curve(ratio), false};
  // B4 is below C (15); C is a function of psi2, so the region closes along the bottom.
  region.polygon.push_back({kChartPsi2Max, kChartPsi1Min});
  region.polygon.push_back({kChartPsi2Min, kChartPsi1Min});
  // B3 does not depend on the angles (12)-(13): ask the core at any point of the chart.
  region.b3_holds = classify({kPi, 0.0, ratio, std::nullopt}).in_b3;
  return region;
}

}  // namespace

void ChartBuilder::add_grasp(const std::string& name, const GraspConfiguration& grasp) {
  ++chart_.grasp_count;
  const LiftabilityResult result = classify(grasp);
  ++chart_.outcome_counts[static_cast<std::size_t>(result.outcome)];
  const std::string shown_name =
      name.empty() ? "grasp " + std::to_string(chart_.grasp_count) : name;
  if (result.outcome == Outcome::slide) {
    if (slides_.size() < kMaxListedSlides) slides_.push_back({shown_name, result.psi1, result.psi2});
    ++chart_.slide_count;
    return;
  }
  // Inside the chart, psi1 is in (pi/2, 3pi/2) and psi2 in (-pi/2, pi/2) as classify
  // reduced them (10)-(11).
  ChartMarker marker{{result.psi2, result.psi1}, result.outcome, {}};
  if (chart_.markers.size() < kMaxLabelledMarkers) marker.name = shown_name;
  chart_.markers.push_back(std::move(marker));

  // Past kMaxGraspCurves + 1 distinct ratios no curve is drawn: stop looking.
  if (ratios_seen_.size() > kMaxGraspCurves) return;
  const auto seen = std::find(ratios_seen_.begin(), ratios_seen_.end(), grasp.ratio);
  if (seen == ratios_seen_.end()) {
    ratios_seen_.push_back(grasp.ratio);
    ratio_outcomes_.push_back(result.outcome);
    ratio_names_.push_back(shown_name);
  } else {
    const auto index = static_cast<std::size_t>(seen - ratios_seen_.begin());
    auto& outcome = ratio_outcomes_[index];
    if (outcome != result.outcome) outcome.reset();
    ratio_names_[index].clear();  // shared by several grasps: the curve is the ratio's
  }
}

Chart ChartBuilder::finish(const ChartOptions& options) && {
  chart_.title = options.title;
  chart_.degrees = options.degrees;
  for (int quarter = -2; quarter <= 2; ++quarter) {
    const double psi2 = quarter * 0.25 * kPi;
    chart_.psi2_ticks.push_back({psi2, tick_label(psi2, options.degrees)});
    const double psi1 = kPi + psi2;
    chart_.psi1_ticks.push_back({psi1, tick_label(psi1, options.degrees)});
  }
  chart_.psi2_title = "\u03c8\u2082  (finger 2, region S\u2032)";
  chart_.psi1_title = "\u03c8\u2081  (finger 1, region S)";
  for (const double ratio : options.ratios) chart_.family.push_back(make_curve(ratio));
  if (options.shaded_ratio) chart_.shaded = b4_region(*options.shaded_ratio);
  for (const Slide& slide : slides_) {
    chart_.slides.push_back(
        {slide.name, "\u03c8\u2081 = " + angle_text(slide.psi1, options.degrees) +
                         ", \u03c8\u2082 = " + angle_text(slide.psi2, options.degrees)});
  }

  const std::size_t inside = chart_.markers.size();
  chart_.density = inside <= kMaxLabelledMarkers ? MarkerDensity::few
                   : inside <= kMaxSmallMarkers   ? MarkerDensity::many
                                                 : MarkerDensity::crowd;
  chart_.labelled_markers = inside <= kMaxLabelledMarkers;
  if (!chart_.labelled_markers) {
    for (ChartMarker& marker : chart_.markers) marker.name.clear();
  }
  if (ratios_seen_.size() <= kMaxGraspCurves) {
    for (std::size_t i = 0; i < ratios_seen_.size(); ++i) {
      ChartCurve curve = make_curve(ratios_seen_[i]);
      // The paper names a grasp's curve after it (C1 for P1, Fig. 7): where one named grasp
      // has this ratio, say so, falling back to the ratio alone where that does not fit.
      if (chart_.labelled_markers && !ratio_names_[i].empty()) {
        curve.labels.insert(curve.labels.begin(),
                            "C of " + ratio_names_[i] + ", " + curve_label(ratios_seen_[i]));
      }
      chart_.grasp_curves.push_back({std::move(curve), ratio_outcomes_[i]});
    }
  } else {
    chart_.grasp_curves_omitted = true;
  }
  return std::move(chart_);
}

}  // namespace iglic
