// The figures' looks (render/style.h): every outcome told apart by colour and by shape, and
// listed once by a legend.

#include "style.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

namespace iglic::render {
namespace {

// Each outcome has a colour of its own, so that the chart reads in colour.
TEST(Style, EveryOutcomeHasADistinctColour) {
  std::set<std::tuple<double, double, double>> colours;
  for (const Outcome outcome : kAllOutcomes) {
    const Rgb colour = outcome_colour(outcome);
    colours.insert({colour.red, colour.green, colour.blue});
  }
  EXPECT_EQ(colours.size(), kOutcomeCount);
}

// Each outcome has a shape of its own, so that the chart also reads in greyscale.
TEST(Style, EveryOutcomeHasADistinctShape) {
  std::set<Shape> shapes;
  for (const Outcome outcome : kAllOutcomes) shapes.insert(outcome_shape(outcome));
  EXPECT_EQ(shapes.size(), kOutcomeCount);
}

// A legend can explain every outcome in words.
TEST(Style, EveryOutcomeHasADescription) {
  for (const Outcome outcome : kAllOutcomes) {
    EXPECT_FALSE(outcome_description(outcome).empty()) << outcome_name(outcome);
  }
}

// The legend order lists each outcome exactly once.
TEST(Style, LegendOrderListsEachOutcomeOnce) {
  for (const Outcome outcome : kAllOutcomes) {
    EXPECT_EQ(std::count(kLegendOrder.begin(), kLegendOrder.end(), outcome), 1)
        << outcome_name(outcome);
  }
}

// The triangles of the support contacts' breaks point to the side that lifts: contact 3
// is the left one.
TEST(Style, BreakTrianglesPointToTheLiftingSide) {
  EXPECT_EQ(outcome_shape(Outcome::break3), Shape::triangle_left);
  EXPECT_EQ(outcome_shape(Outcome::break4), Shape::triangle_right);
}

// Colours written 0xRRGGBB come apart into channels in [0, 1].
TEST(Style, HexColoursSplitIntoChannels) {
  const Rgb vermillion = hex(0xD55E00);
  EXPECT_EQ(vermillion.red, 0xD5 / 255.0);
  EXPECT_EQ(vermillion.green, 0x5E / 255.0);
  EXPECT_EQ(vermillion.blue, 0.0);
}

}  // namespace
}  // namespace iglic::render

namespace iglic::render {
namespace {

// Lines and text in an outcome's colour are no paler than the palette's orange (L* 71),
// the palest the figures draw lines in, even where the marker's fill is paler: jam's,
// lightened for greyscale, keeps the palette's own green (L* 58) for lines.
TEST(Style, LineColoursReadOnWhite) {
  for (const Outcome outcome : kAllOutcomes) {
    EXPECT_LE(lightness(outcome_line_colour(outcome)), 71) << outcome_name(outcome);
  }
  EXPECT_GT(lightness(outcome_colour(Outcome::jam)), 75);
  EXPECT_LT(lightness(outcome_line_colour(Outcome::jam)), 60);
}

}  // namespace
}  // namespace iglic::render
