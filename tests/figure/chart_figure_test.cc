// The chart as a figure (figure/chart_figure.h): curve labels, region B4, ticks, markers
// and the note of grasps outside the chart.

#include "iglic/figure/chart_figure.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "iglic/core/angles.h"
#include "iglic/core/liftability.h"

namespace iglic::figure {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// Eq. (15) written out again here, independently of the core.
double notes_curve(double psi2, double ratio) {
  return kPi + std::atan((std::sin(psi2) - ratio) / std::cos(psi2));
}

// Tick labels are fractions of pi with real Greek letters and minus signs, or degrees.
TEST(TickLabel, FractionsOfPiOrDegrees) {
  EXPECT_EQ(tick_label(-kHalfPi, false), "\u2212\u03c0/2");
  EXPECT_EQ(tick_label(-0.25 * kPi, false), "\u2212\u03c0/4");
  EXPECT_EQ(tick_label(0.0, false), "0");
  EXPECT_EQ(tick_label(0.75 * kPi, false), "3\u03c0/4");
  EXPECT_EQ(tick_label(kPi, false), "\u03c0");
  EXPECT_EQ(tick_label(1.25 * kPi, false), "5\u03c0/4");
  EXPECT_EQ(tick_label(1.5 * kPi, false), "3\u03c0/2");
  EXPECT_EQ(tick_label(-0.25 * kPi, true), "\u221245\u00b0");
  EXPECT_EQ(tick_label(1.5 * kPi, true), "270\u00b0");
}

// The axes carry the ticks of the brief: psi2 from -pi/2 to pi/2, psi1 from pi/2 to 3pi/2.
TEST(ChartBuilder, TicksAtMultiplesOfQuarterPi) {
  const Chart chart = ChartBuilder().finish({});
  ASSERT_EQ(chart.psi2_ticks.size(), 5U);
  ASSERT_EQ(chart.psi1_ticks.size(), 5U);
  const char* psi2_labels[] = {"\u2212\u03c0/2", "\u2212\u03c0/4", "0", "\u03c0/4", "\u03c0/2"};
  const char* psi1_labels[] = {"\u03c0/2", "3\u03c0/4", "\u03c0", "5\u03c0/4", "3\u03c0/2"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(chart.psi2_ticks[i].position, -kHalfPi + 0.25 * kPi * static_cast<double>(i),
                4 * kEpsilon);
    EXPECT_EQ(chart.psi2_ticks[i].label, psi2_labels[i]);
    EXPECT_NEAR(chart.psi1_ticks[i].position, kHalfPi + 0.25 * kPi * static_cast<double>(i),
                8 * kEpsilon);
    EXPECT_EQ(chart.psi1_ticks[i].label, psi1_labels[i]);
  }
}

// The default family is the brief's nine ratios, each labelled with its r.
TEST(ChartBuilder, DefaultFamilyIsLabelled) {
  const Chart chart = ChartBuilder().finish({});
  ASSERT_EQ(chart.family.size(), kDefaultRatios.size());
  EXPECT_EQ(chart.family[2].labels.back(), "r = \u22120.6");
  EXPECT_EQ(chart.family[4].labels.front(), "r = 0 (diagonal)");
  for (const ChartCurve& curve : chart.family) {
    for (const ChartPoint& anchor : curve.label_anchors) {
      EXPECT_NEAR(anchor.psi1, notes_curve(anchor.psi2, curve.ratio), 16 * kEpsilon);
    }
  }
}

// Example (16), P1: a break4 marker at (psi2, psi1) = (-pi/4, pi), with its own curve C1.
TEST(ChartBuilder, PaperExample16IsAMarkerWithItsCurve) {
  ChartBuilder builder;
  builder.add_grasp("P1", {kPi, -0.25 * kPi, -0.75, -0.5});
  const Chart chart = std::move(builder).finish({});
  ASSERT_EQ(chart.markers.size(), 1U);
  EXPECT_EQ(chart.markers[0].outcome, Outcome::break4);
  EXPECT_DOUBLE_EQ(chart.markers[0].at.psi2, -0.25 * kPi);
  EXPECT_DOUBLE_EQ(chart.markers[0].at.psi1, kPi);
  EXPECT_EQ(chart.markers[0].name, "P1");
  ASSERT_EQ(chart.grasp_curves.size(), 1U);
  EXPECT_EQ(chart.grasp_curves[0].curve.ratio, -0.75);
  EXPECT_EQ(chart.grasp_curves[0].outcome, Outcome::break4);
  // P1 is just below C1 (docs/model.md, worked examples: C1 at psi2 = -pi/4 is psi1 = 3.202179).
  EXPECT_NEAR(notes_curve(-0.25 * kPi, -0.75), 3.202179, 1e-6);
}

// Grasps outside the chart are not dropped: they are counted and the first ones listed.
TEST(ChartBuilder, GraspsOutsideTheChartAreListed) {
  ChartBuilder builder;
  for (int i = 0; i < 10; ++i) builder.add_grasp("", {kPi / 3, 0.0, 0.5, std::nullopt});
  builder.add_grasp("inside", {kPi, 0.0, 0.0, std::nullopt});
  const Chart chart = std::move(builder).finish({});
  EXPECT_EQ(chart.slide_count, 10U);
  ASSERT_EQ(chart.slides.size(), kMaxListedSlides);
  EXPECT_EQ(chart.slides[0].name, "grasp 1");
  EXPECT_EQ(chart.slides[0].position, "\u03c8\u2081 = 1.047, \u03c8\u2082 = 0");
  EXPECT_EQ(chart.markers.size(), 1U);
  EXPECT_EQ(chart.grasp_count, 11U);
  EXPECT_EQ(chart.outcome_counts[static_cast<std::size_t>(Outcome::slide)], 10U);
  EXPECT_EQ(chart.outcome_counts[static_cast<std::size_t>(Outcome::jam)], 1U);
}

// A crowded chart drops the names beyond kMaxLabelledMarkers and the grasps' own curves
// beyond kMaxGraspCurves distinct ratios.
TEST(ChartBuilder, CrowdedChartsDropNamesAndCurves) {
  ChartBuilder few;
  for (std::size_t i = 0; i < kMaxLabelledMarkers; ++i) {
    few.add_grasp("g", {kPi, 0.1, static_cast<double>(i % kMaxGraspCurves), std::nullopt});
  }
  const Chart few_chart = std::move(few).finish({});
  EXPECT_TRUE(few_chart.labelled_markers);
  EXPECT_EQ(few_chart.density, MarkerDensity::few);
  EXPECT_EQ(few_chart.grasp_curves.size(), kMaxGraspCurves);
  EXPECT_FALSE(few_chart.grasp_curves_omitted);

  ChartBuilder many;
  for (std::size_t i = 0; i <= kMaxLabelledMarkers; ++i) {
    many.add_grasp("g", {kPi, 0.1, static_cast<double>(i), std::nullopt});
  }
  const Chart many_chart = std::move(many).finish({});
  EXPECT_FALSE(many_chart.labelled_markers);
  EXPECT_EQ(many_chart.density, MarkerDensity::many);
  for (const ChartMarker& marker : many_chart.markers) EXPECT_EQ(marker.name, "");
  EXPECT_TRUE(many_chart.grasp_curves.empty());
  EXPECT_TRUE(many_chart.grasp_curves_omitted);
}

// A grasp at (psi1, psi2) inside the chart, its outcome whatever the mechanics says: each
// call a distinct point on a lattice of 200 by 200 over most of the chart.
GraspConfiguration lattice_grasp(std::size_t i, double ratio = 0.5) {
  const double psi2 = -1.4 + 2.8 * static_cast<double>(i % 200) / 199.0;
  const double psi1 = kPi - 1.4 + 2.8 * static_cast<double>((i / 200) % 200) / 199.0;
  return {psi1, psi2, ratio, -0.5};
}

// Up to kMaxSmallMarkers grasps inside the chart are markers, each kept; one more and the
// chart is a crowd, which keeps none of them one by one, but a grid of the outcomes where
// they lie, whose size is the one asked for, however many grasps there are.
TEST(ChartBuilder, ACrowdKeepsAGridNotMarkers) {
  ChartBuilder many;
  for (std::size_t i = 0; i < kMaxSmallMarkers; ++i) many.add_grasp("", lattice_grasp(i));
  const Chart many_chart = std::move(many).finish({});
  EXPECT_EQ(many_chart.density, MarkerDensity::many);
  EXPECT_EQ(many_chart.markers.size(), kMaxSmallMarkers);
  EXPECT_FALSE(many_chart.crowd);

  for (const std::size_t count : {kMaxSmallMarkers + 1, std::size_t{40000}}) {
    ChartBuilder builder(300);
    for (std::size_t i = 0; i < count; ++i) builder.add_grasp("", lattice_grasp(i));
    const Chart chart = std::move(builder).finish({});
    EXPECT_EQ(chart.density, MarkerDensity::crowd) << count;
    EXPECT_EQ(chart.inside_count, count);
    EXPECT_EQ(chart.grasp_count, count);
    EXPECT_TRUE(chart.markers.empty());
    EXPECT_EQ(chart.markers.capacity(), 0U) << "the markers' memory is given back";
    ASSERT_TRUE(chart.crowd);
    EXPECT_EQ(chart.crowd->cells(), 300U) << count;
  }
}

// Every grasp of a crowd, those kept as markers before the chart became one too, is in
// the grid's cell that holds its point, with its outcome; a cell's centre lies within half
// a cell of each grasp in it; cells without grasps hold no outcome.
TEST(ChartBuilder, ACrowdsGridHoldsEachOutcomeWhereItsGraspsLie) {
  constexpr std::size_t kCells = 400;
  ChartBuilder builder(kCells);
  std::vector<std::pair<GraspConfiguration, Outcome>> grasps;
  for (std::size_t i = 0; i < 3 * kMaxSmallMarkers; ++i) {
    const GraspConfiguration grasp = lattice_grasp(7 * i, i % 2 == 0 ? -2.0 : 2.0);
    builder.add_grasp("", grasp);
    grasps.emplace_back(grasp, classify(grasp).outcome);
  }
  const Chart chart = std::move(builder).finish({});
  ASSERT_TRUE(chart.crowd);
  const CrowdGrid& grid = *chart.crowd;
  // As the grid divides the chart's square.
  const auto cell_of = [&](double value, double low, double high) {
    return static_cast<std::size_t>((value - low) / (high - low) * static_cast<double>(kCells));
  };
  const double cell_width = kPi / static_cast<double>(kCells);
  std::vector<bool> used(kCells * kCells, false);
  std::uint8_t all = 0;
  for (const auto& [grasp, outcome] : grasps) {
    const LiftabilityResult result = classify(grasp);
    ASSERT_NE(outcome, Outcome::slide);
    const std::size_t column = cell_of(result.psi2, kChartPsi2Min, kChartPsi2Max);
    const std::size_t row = cell_of(result.psi1, kChartPsi1Min, kChartPsi1Max);
    used[row * kCells + column] = true;
    const auto bit = static_cast<std::uint8_t>(1U << outcome_index(outcome));
    all |= bit;
    EXPECT_NE(grid.outcomes_in(column, row) & bit, 0) << column << ", " << row;
    const ChartPoint centre = grid.centre(column, row);
    EXPECT_LE(std::abs(centre.psi2 - result.psi2), 0.5 * cell_width + 1e-12);
    EXPECT_LE(std::abs(centre.psi1 - result.psi1), 0.5 * cell_width + 1e-12);
  }
  EXPECT_EQ(grid.outcomes(), all);
  EXPECT_GT(std::popcount(all), 1) << "the lattice spans several outcomes";
  for (std::size_t row = 0; row < kCells; ++row) {
    for (std::size_t column = 0; column < kCells; ++column) {
      if (!used[row * kCells + column]) {
        EXPECT_EQ(grid.outcomes_in(column, row), 0);
      }
    }
  }
}

// A crowd counts the grasps at exactly the same point as another, all of them, for the
// legend's note: -0 is the same point as 0, and a point a rounding apart is another.
TEST(CoincidentPoints, CountsEveryGraspThatSharesAPoint) {
  CoincidentPoints points;
  for (std::size_t i = 0; i < 5000; ++i) points.add({0.001 * static_cast<double>(i), kPi});
  EXPECT_EQ(points.count(), 0U);
  points.add({0.0, kPi});
  points.add({-0.0, kPi});
  EXPECT_EQ(points.count(), 3U) << "three grasps at one point";
  points.add({0.5, kPi});
  EXPECT_EQ(points.count(), 5U) << "and two at another";
  points.add({-0.25, kPi});
  points.add({std::nextafter(-0.25, 0.0), kPi});
  EXPECT_EQ(points.count(), 5U);
  EXPECT_TRUE(points.exact());
}

// Past kMostPoints distinct points a new point is not remembered, so a later grasp at it
// is not counted: the count says it may be short.
TEST(CoincidentPoints, PastItsLimitTheCountIsALowerBound) {
  CoincidentPoints points;
  for (std::size_t i = 0; i < CoincidentPoints::kMostPoints; ++i) {
    points.add({1e-6 * static_cast<double>(i), kPi});
  }
  points.add({0.0, kPi});
  EXPECT_EQ(points.count(), 2U);
  EXPECT_TRUE(points.exact());
  points.add({-1.0, kPi});
  points.add({-1.0, kPi});
  EXPECT_EQ(points.count(), 2U);
  EXPECT_FALSE(points.exact());
}

// As in the paper's Fig. 7 (C1 for P1), a grasp's own curve is labelled with its grasp's
// name when one grasp has that ratio, and with the ratio alone when several share it.
TEST(ChartBuilder, GraspCurveIsNamedAfterItsGrasp) {
  ChartBuilder builder;
  builder.add_grasp("P1", {kPi, -0.25 * kPi, -0.75, -0.5});
  builder.add_grasp("left", {0.75 * kPi, 0.0, 0.5, -0.2});
  builder.add_grasp("right", {0.75 * kPi, 0.0, 0.5, -0.8});
  const Chart chart = std::move(builder).finish({});
  ASSERT_EQ(chart.grasp_curves.size(), 2U);
  EXPECT_EQ(chart.grasp_curves[0].curve.labels,
            (std::vector<std::string>{"C of P1, r = \u22120.75", "r = \u22120.75"}));
  EXPECT_EQ(chart.grasp_curves[1].curve.labels, (std::vector<std::string>{"r = 0.5"}));
}

// A grasp curve takes its grasps' outcome, or none when they differ.
TEST(ChartBuilder, GraspCurveOutcomeIsSharedOrNone) {
  ChartBuilder builder;
  builder.add_grasp("jam", {kPi, 0.0, 0.0, std::nullopt});
  builder.add_grasp("left", {0.75 * kPi, 0.0, 0.5, -0.2});
  builder.add_grasp("right", {0.75 * kPi, 0.0, 0.5, -0.8});
  const Chart chart = std::move(builder).finish({});
  ASSERT_EQ(chart.grasp_curves.size(), 2U);
  EXPECT_EQ(chart.grasp_curves[0].outcome, Outcome::jam);
  EXPECT_EQ(chart.grasp_curves[1].outcome, std::nullopt);
}

// The shaded region is core's region B4 for the ratio asked for, with whether B3 holds (12).
TEST(ChartBuilder, ShadesRegionB4OfTheRatioAskedFor) {
  for (const double ratio : {-0.6, 0.7}) {
    ChartOptions options;
    options.shaded_ratio = ratio;
    const Chart chart = ChartBuilder().finish(options);
    ASSERT_TRUE(chart.shaded);
    EXPECT_EQ(chart.shaded->ratio, ratio);
    EXPECT_EQ(chart.shaded->b3_holds, ratio > 0.0);
    EXPECT_EQ(chart.shaded->polygon.size(), b4_polygon(ratio).size());
  }
}

// Curve labels give the ratio in its shortest exact form, or rounded to the digits asked
// for, so that a ratio computed from an object's geometry reads as the number it stands for.
TEST(ChartBuilder, CurveLabelsRoundTheRatioOnRequest) {
  EXPECT_EQ(curve_label(-0.7499999999999999), "r = \u22120.7499999999999999");
  EXPECT_EQ(curve_label(-0.7499999999999999, 3), "r = \u22120.75");
  ChartBuilder builder;
  builder.add_grasp("P", {kPi, -0.25 * kPi, -0.7499999999999999, -0.5});
  ChartOptions options;
  options.ratios = {0.1234567};
  options.label_digits = 3;
  const Chart chart = std::move(builder).finish(options);
  EXPECT_EQ(chart.family[0].labels.back(), "r = 0.123");
  ASSERT_EQ(chart.grasp_curves.size(), 1U);
  EXPECT_EQ(chart.grasp_curves[0].curve.labels.front(), "C of P, r = \u22120.75");
  EXPECT_EQ(chart.grasp_curves[0].curve.ratio, -0.7499999999999999);
}

// Control characters have no glyph: a name shows line breaks and tabs as one space, any
// other control character as an escape, and a byte that is not UTF-8 as U+FFFD, while
// every printable character, ASCII or not, stays as it is.
TEST(PrintableText, EveryCharacterVisible) {
  EXPECT_EQ(printable_text("grasp \u03c8\u2081 \"B\" 3 cm"), "grasp \u03c8\u2081 \"B\" 3 cm");
  EXPECT_EQ(printable_text("two\nlines"), "two lines");
  EXPECT_EQ(printable_text("a\r\n\tb"), "a b");
  EXPECT_EQ(printable_text("bell\a and escape\x1b"), "bell\\x07 and escape\\x1b");
  EXPECT_EQ(printable_text("delete\x7f"), "delete\\x7f");
  EXPECT_EQ(printable_text("c1 \u009b control, next line\u0085end"),
            "c1 \\u009b control, next line end");
  EXPECT_EQ(printable_text("cut \xce short"), "cut \uFFFD short");
  EXPECT_EQ(printable_text("overlong \xc0\xaf"), "overlong \uFFFD\uFFFD");
  EXPECT_EQ(printable_text("surrogate \xed\xa0\x80"), "surrogate \uFFFD\uFFFD\uFFFD");
  EXPECT_EQ(printable_text(""), "");
}

// The chart holds names and its title as printable_text gives them, never a raw line break.
TEST(ChartBuilder, NamesAndTitleArePrintable) {
  ChartBuilder builder;
  builder.add_grasp("first\nsecond", {kPi, 0.0, 0.0, std::nullopt});
  builder.add_grasp("tab\there", {kPi / 3, 0.0, 0.5, std::nullopt});  // outside: a slide
  ChartOptions options;
  options.title = "Title\non two lines";
  const Chart chart = std::move(builder).finish(options);
  ASSERT_EQ(chart.markers.size(), 1U);
  EXPECT_EQ(chart.markers[0].name, "first second");
  ASSERT_EQ(chart.slides.size(), 1U);
  EXPECT_EQ(chart.slides[0].name, "tab here");
  EXPECT_EQ(chart.title, "Title on two lines");
  ASSERT_EQ(chart.grasp_curves.size(), 1U);
  EXPECT_EQ(chart.grasp_curves[0].curve.labels.front(), "C of first second, r = 0");
}

}  // namespace
}  // namespace iglic::figure

namespace iglic::figure {
namespace {

// A ratio given twice in the family is one curve, in the order first given.
TEST(ChartBuilder, ARatioGivenTwiceIsOneCurve) {
  ChartOptions options;
  options.ratios = {0.5, 0.5, -1, 0.5, -1};
  const Chart chart = ChartBuilder().finish(options);
  ASSERT_EQ(chart.family.size(), 2U);
  EXPECT_EQ(chart.family[0].ratio, 0.5);
  EXPECT_EQ(chart.family[1].ratio, -1);
}

// A name of only white space reads as "grasp N", as an empty one does; a very long name
// is cut to kLongestShownName characters and ends in an ellipsis.
TEST(ChartBuilder, BlankNamesAreNumberedAndLongNamesCut) {
  ChartBuilder builder;
  builder.add_grasp(" \t ", {kPi, 0.0, 0.0, -0.5});
  builder.add_grasp("  padded  ", {kPi, 0.1, 0.0, -0.5});
  builder.add_grasp(std::string(1000, 'x'), {kPi, 0.2, 0.0, -0.5});
  const Chart chart = std::move(builder).finish({});
  ASSERT_EQ(chart.markers.size(), 3U);
  EXPECT_EQ(chart.markers[0].name, "grasp 1");
  EXPECT_EQ(chart.markers[1].name, "padded");
  EXPECT_EQ(chart.markers[2].name, std::string(kLongestShownName, 'x') + "\u2026");
}

}  // namespace
}  // namespace iglic::figure
