// The painters' drawing primitives (render/canvas.h): labels that hide nothing, text that
// fits where it is put, markers where they are asked for, and a legend that stays on its
// column.

#include "canvas.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "iglic/core/angles.h"

namespace iglic::render {
namespace {

// An image surface with a canvas on it, white, for the tests that draw or measure text.
class CanvasTest : public ::testing::Test {
 protected:
  static constexpr int kWidth = 400;
  static constexpr int kHeight = 300;

  CanvasTest()
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight),
                 cairo_surface_destroy),
        cairo_(cairo_create(surface_.get()), cairo_destroy),
        canvas_(cairo_.get()) {
    canvas_.set_colour(kWhite);
    cairo_paint(cairo_.get());
  }

  std::uint32_t pixel(int x, int y) {
    cairo_surface_flush(surface_.get());
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    return reinterpret_cast<const std::uint32_t*>(data + y * stride)[x] & 0xffffffU;
  }

  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface_;
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cairo_;
  Canvas canvas_;
};

std::uint32_t packed(const Rgb& colour) {
  const auto channel = [](double value) {
    return static_cast<std::uint32_t>(std::lround(value * 255.0));
  };
  return channel(colour.red) << 16 | channel(colour.green) << 8 | channel(colour.blue);
}

Label label_in(const Box& box) { return Label{"label", {box.x0, box.y1}, box, kText, 11, false}; }

// Boxes that share only an edge do not overlap; boxes that share area do.
TEST(Boxes, OverlapMeansSharedArea) {
  EXPECT_FALSE(overlaps({0, 0, 10, 10}, {10, 0, 20, 10}));
  EXPECT_TRUE(overlaps({0, 0, 10, 10}, {9, 9, 20, 20}));
  EXPECT_TRUE(contains({0, 0, 10, 10}, {0, 0, 10, 10}));
  EXPECT_FALSE(contains({0, 0, 10, 10}, grown({0, 0, 10, 10}, 0.5)));
}

// However crowded the candidates, the labels placed where they are free never overlap
// each other or what was occupied from the start, and all lie within the bounds.
TEST(LabelPlacement, FreeLabelsNeverOverlap) {
  const Box bounds{0, 0, 300, 200};
  const std::vector<Box> occupied{{100, 80, 140, 120}, {20, 20, 40, 30}};
  LabelPlacement placement(bounds, occupied);
  std::mt19937 random(20240101);  // seeded: the same candidates every run
  std::uniform_real_distribution<double> x(-20, 300);
  std::uniform_real_distribution<double> y(-10, 200);
  for (int group = 0; group < 200; ++group) {
    std::vector<Label> candidates;
    for (int i = 0; i < 5; ++i) {
      const double x0 = x(random);
      const double y0 = y(random);
      candidates.push_back(label_in({x0, y0, x0 + 30, y0 + 12}));
    }
    placement.place_first_free(candidates);
  }
  const std::vector<Label>& placed = placement.labels();
  ASSERT_GT(placed.size(), 20U);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    EXPECT_TRUE(contains(bounds, placed[i].box)) << i;
    for (const Box& box : occupied) EXPECT_FALSE(overlaps(placed[i].box, box)) << i;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(overlaps(placed[i].box, placed[j].box)) << i << " and " << j;
    }
  }
}

// The first free candidate is the one placed, and only if `acceptable` agrees.
TEST(LabelPlacement, TakesTheFirstFreeAcceptableCandidate) {
  LabelPlacement placement({0, 0, 100, 100}, {{0, 0, 50, 50}});
  const std::vector<Label> candidates{label_in({10, 10, 20, 20}), label_in({60, 10, 70, 20}),
                                      label_in({60, 60, 70, 70})};
  ASSERT_TRUE(placement.place_first_free(candidates, [](const Label& label) {
    return label.box.y0 > 50;  // refuses the second, free as it is
  }));
  ASSERT_EQ(placement.labels().size(), 1U);
  EXPECT_EQ(placement.labels()[0].box.x0, 60);
  EXPECT_EQ(placement.labels()[0].box.y0, 60);
  // Now every candidate is taken or occupied: nothing more is placed.
  EXPECT_FALSE(placement.place_first_free(candidates, [](const Label& label) {
    return label.box.y0 > 50;
  }));
  EXPECT_EQ(placement.labels().size(), 1U);
}

// A label placed regardless of overlap still keeps later labels off its box.
TEST(LabelPlacement, LabelPlacedRegardlessIsOccupied) {
  LabelPlacement placement({0, 0, 100, 100}, {});
  placement.place_regardless(label_in({10, 10, 40, 20}));
  EXPECT_FALSE(placement.is_free({30, 15, 50, 25}));
  EXPECT_TRUE(placement.is_free({40, 10, 60, 20}));
}

// Fitted text is never wider than asked, ends with an ellipsis when cut, and is cut at
// whole UTF-8 characters (ψ is two bytes); where not even the ellipsis fits it is empty.
TEST_F(CanvasTest, FittedTextFitsAndCutsWholeCharacters) {
  canvas_.use_font(kLabelFont);
  const std::string text = "\u03c8\u03c8\u03c8\u03c8\u03c8\u03c8\u03c8\u03c8 psi";
  EXPECT_EQ(canvas_.fitted(text, 1000), text);
  EXPECT_EQ(canvas_.fitted(text, 0.5 * canvas_.text_width("\u2026")), "");
  for (const double width : {15.0, 25.0, 40.0, 60.0}) {
    const std::string cut = canvas_.fitted(text, width);
    EXPECT_LE(canvas_.text_width(cut), width) << cut;
    EXPECT_EQ(cut.substr(cut.size() - 3), "\u2026") << cut;
    // Before the ellipsis: the text up to a character boundary.
    const std::string kept = cut.substr(0, cut.size() - 3);
    EXPECT_EQ(kept, text.substr(0, kept.size()));
    EXPECT_NE(static_cast<unsigned char>(text[kept.size()]) & 0xC0U, 0x80U) << cut;
  }
}

// Text cut in the middle keeps its end, which tells apart names that share a long
// beginning, and fits.
TEST_F(CanvasTest, FittedInTheMiddleKeepsTheEnd) {
  canvas_.use_font(kLegendFont);
  const std::string text = "Experiment 2026-12-17 UR5 arm with gripper, approach from above, trial 07";
  EXPECT_EQ(canvas_.fitted_in_middle(text, 1000), text);
  for (const double width : {120.0, 200.0, 300.0}) {
    const std::string cut = canvas_.fitted_in_middle(text, width);
    EXPECT_LE(canvas_.text_width(cut), width) << cut;
    EXPECT_NE(cut.find("\u2026"), std::string::npos) << cut;
    EXPECT_EQ(cut.substr(cut.size() - 8), "trial 07") << cut;
    EXPECT_EQ(cut.substr(0, 5), "Exper") << cut;
  }
}

// Aligned text sits with its left end, centre or right end at x, and its box holds the
// baseline between the font's ascent and descent.
TEST_F(CanvasTest, AlignedTextAndItsBox) {
  canvas_.use_font(kTickFont);
  const double width = canvas_.text_width("3\u03c0/2");
  const cairo_font_extents_t font = canvas_.font_extents();
  const Box left = canvas_.show_text("3\u03c0/2", 200, 100, 0.0, kText);
  const Box right = canvas_.show_text("3\u03c0/2", 200, 150, 1.0, kText);
  EXPECT_NEAR(left.x1, 200 + width, 1.0);
  EXPECT_NEAR(right.x1, 200, 1.0);
  EXPECT_NEAR(right.x0, 200 - width, 1.0);
  EXPECT_DOUBLE_EQ(left.y0, 100 - font.ascent);
  EXPECT_DOUBLE_EQ(left.y1, 100 + font.descent);
  // Centred baselines put the middle of the capitals on y.
  EXPECT_DOUBLE_EQ(canvas_.centred_baseline(50), 50 + 0.5 * (font.ascent - font.descent));
}

// Every place offered beside a point leaves the gap around the point clear: the text
// (its box without the padding) never covers the square of half-width `gap`.
TEST_F(CanvasTest, LabelsBesideAPointKeepTheGapClear) {
  canvas_.use_font(kLabelFont);
  const double gap = 9.5;
  const Box square{200 - gap, 150 - gap, 200 + gap, 150 + gap};
  const std::vector<Label> places = canvas_.labels_beside("P1 (16)", 200, 150, gap, kText);
  ASSERT_EQ(places.size(), 28U);
  for (const Label& label : places) {
    EXPECT_FALSE(overlaps(grown(label.box, -2.0), square))
        << label.baseline.x << ", " << label.baseline.y;
    EXPECT_EQ(label.size, kLabelFont);
  }
  // The first is to the right, on the point's line.
  EXPECT_GT(places[0].box.x0, 200);
  EXPECT_LT(places[0].box.y0, 150);
  EXPECT_GT(places[0].box.y1, 150);
}

// A filled marker covers its centre in its colour, outlined or not.
TEST_F(CanvasTest, MarkersFillTheirCentre) {
  for (const Outcome outcome : kAllOutcomes) {
    if (outcome_shape(outcome) == Shape::cross) continue;
    canvas_.draw_marker(outcome_shape(outcome), 100.5, 100.5, 5.5, outcome_colour(outcome),
                        kMarkerOutlineWidth);
    EXPECT_EQ(pixel(100, 100), packed(outcome_colour(outcome))) << outcome_name(outcome);
    canvas_.draw_marker(outcome_shape(outcome), 300.5, 100.5, 3.0, outcome_colour(outcome), 0);
    EXPECT_EQ(pixel(300, 100), packed(outcome_colour(outcome))) << outcome_name(outcome);
  }
  // A cross is stroked through its centre.
  canvas_.draw_marker(Shape::cross, 200.5, 200.5, 5.0, kBlack, kMarkerOutlineWidth);
  EXPECT_EQ(pixel(200, 200), 0U);
}

// Clipped to a box, nothing is drawn outside it.
TEST_F(CanvasTest, ClipKeepsDrawingInsideTheBox) {
  cairo_save(cairo_.get());
  canvas_.clip_to({100, 100, 200, 200});
  canvas_.set_colour(kBlack);
  canvas_.trace_polygon(std::vector<PagePoint>{{50, 50}, {250, 50}, {250, 250}, {50, 250}});
  cairo_fill(cairo_.get());
  cairo_restore(cairo_.get());
  EXPECT_EQ(pixel(150, 150), 0U);
  EXPECT_EQ(pixel(99, 150), 0xffffffU);
  EXPECT_EQ(pixel(150, 200), 0xffffffU);
}

// A legend keeps all its text on its column and above its bottom, however many entries it
// is given; when it had to leave entries out it ends with a note, and last comes the box
// of the whole panel.
TEST_F(CanvasTest, LegendStaysOnItsColumn) {
  const Box column{250, 20, 390, 280};
  for (const int entries : {2, 40}) {
    std::vector<Box> labels;
    LegendPanel legend(canvas_, column, 250, labels);
    ASSERT_TRUE(legend.heading("Outcome"));
    for (int i = 0; i < entries; ++i) {
      legend.entry("grasp " + std::to_string(i), "a description long enough to be cut short");
    }
    legend.finish();
    ASSERT_GE(labels.size(), 2U);
    for (std::size_t i = 0; i + 1 < labels.size(); ++i) {
      EXPECT_GE(labels[i].x0, column.x0 - 1) << i;
      EXPECT_LE(labels[i].x1, column.x1 + 1) << i;
      EXPECT_LE(labels[i].y1, 250) << i;
    }
    const Box& panel = labels.back();
    EXPECT_EQ(panel.x0, column.x0);
    EXPECT_EQ(panel.y0, column.y0);
    EXPECT_EQ(panel.x1, column.x1);
    // A heading, two lines an entry, the note if any, and the panel.
    const std::size_t texts = labels.size() - 1;
    if (entries == 2) {
      EXPECT_EQ(texts, 1U + 2 * 2);
    } else {
      EXPECT_EQ(texts % 2, 0U) << "the note follows the entries that fitted";
    }
  }
}

// An arrow 2.4 wide with a head 12 long and 9 wide, haloed.
constexpr ArrowStyle kArrow{2.4, 12.0, 9.0, 2.0};

// An arrow's head ends at its tip: dark just short of it, white beyond, and the shaft runs
// back to the tail.
TEST_F(CanvasTest, ArrowEndsAtItsTip) {
  canvas_.draw_arrow({100, 100.5}, {200, 100.5}, kArrow, kBlack);
  EXPECT_EQ(pixel(197, 100), 0U);
  EXPECT_EQ(pixel(203, 100), 0xffffffU);
  EXPECT_EQ(pixel(120, 100), 0U);
  EXPECT_EQ(pixel(96, 100), 0xffffffU);
  // The head is wider than the shaft.
  EXPECT_EQ(pixel(190, 102), 0U);
  EXPECT_EQ(pixel(150, 102), 0xffffffU);
}

// An arc arrow runs along its circle counter-clockwise as seen from `from` to `to`, its
// head at `to`: for a quarter from the right to the top, the circle's point at 45 degrees
// is drawn, its point at -45 degrees is not.
TEST_F(CanvasTest, ArcArrowRunsAlongItsCircle) {
  canvas_.draw_arc_arrow({200.5, 150.5}, 60, 0, kHalfPi, kArrow, kBlack);
  const double r = 60 / std::sqrt(2.0);
  EXPECT_LT(pixel(static_cast<int>(200.5 + r), static_cast<int>(150.5 - r)) & 0xffU, 0x20U);
  EXPECT_EQ(pixel(static_cast<int>(200.5 + r), static_cast<int>(150.5 + r)), 0xffffffU);
  EXPECT_EQ(pixel(200, 150), 0xffffffU);
  // The head's point at the top of the circle, pointing left.
  EXPECT_LT(pixel(202, 90) & 0xffU, 0x20U);
  EXPECT_EQ(pixel(195, 90), 0xffffffU);
}

// A hollow arrow is white inside and outlined, so that it reads apart from a solid one.
TEST_F(CanvasTest, HollowArrowIsWhiteInside) {
  const ArrowStyle hollow{8.0, 16.0, 16.0, 0.0, true};
  canvas_.draw_arrow({100, 100.5}, {200, 100.5}, hollow, kBlack);
  EXPECT_EQ(pixel(140, 100), 0xffffffU);
  EXPECT_LT(pixel(140, 97) & 0xffU, 0x80U);
  EXPECT_EQ(pixel(192, 100), 0xffffffU);
}

// Wrapped text breaks at spaces into lines that fit, and the lines joined give it back; a
// word wider than the lines is fitted on a line of its own.
TEST_F(CanvasTest, WrappedTextFitsAndKeepsEveryWord) {
  canvas_.use_font(kLegendFont);
  const std::string text = "contact 4 breaks: rolls counter-clockwise about contact 3";
  const std::vector<std::string> narrow = canvas_.wrapped(text, 60);
  ASSERT_EQ(narrow.size(), 6U);
  EXPECT_EQ(narrow[3], canvas_.fitted("counter-clockwise", 60));
  for (const double width : {120.0, 150.0, 1000.0}) {
    const std::vector<std::string> lines = canvas_.wrapped(text, width);
    std::string joined;
    for (const std::string& line : lines) {
      EXPECT_LE(canvas_.text_width(line), width) << line;
      joined += (joined.empty() ? "" : " ") + line;
    }
    EXPECT_EQ(joined, text);
  }
  EXPECT_EQ(canvas_.wrapped(text, 1000).size(), 1U);
}

// The places around a point come in rings, the first in the direction asked, each ring
// farther out than the one before.
TEST_F(CanvasTest, LabelsAroundAPointComeInRings) {
  canvas_.use_font(kLabelFont);
  const std::vector<Label> places = canvas_.labels_around("G", 200, 150, 0.0, 7, kText);
  ASSERT_EQ(places.size(), kLabelsPerRing * kLabelRings);
  EXPECT_GT(places[0].box.x0, 200 + 7 - 3);  // right of the point, but for the padding
  EXPECT_LT(places[0].box.y0, 150);
  EXPECT_GT(places[0].box.y1, 150);
  const auto distance = [](const Label& label) {
    return std::hypot(0.5 * (label.box.x0 + label.box.x1) - 200,
                      0.5 * (label.box.y0 + label.box.y1) - 150);
  };
  for (std::size_t ring = 1; ring < kLabelRings; ++ring) {
    EXPECT_GT(distance(places[ring * kLabelsPerRing]), distance(places[(ring - 1) * kLabelsPerRing]));
  }
}

// A label's halo lightens only what is right beside its glyphs: a curve through the label
// stays dark along its whole length, and everywhere else in the label's box a region's
// shading keeps its colour exactly.
TEST_F(CanvasTest, LabelHaloNeverErasesALineOrAShade) {
  canvas_.use_font(kLabelFont);
  // A region's shading over the left half, a curve's line across the whole canvas.
  canvas_.set_colour(outcome_colour(Outcome::break4), kShadeAlpha);
  canvas_.add_rectangle({0, 0, 200, kHeight});
  cairo_fill(cairo_.get());
  const std::uint32_t shade = pixel(100, 50);
  canvas_.set_colour(kCurve);
  cairo_set_line_width(cairo_.get(), kCurveLineWidth);
  cairo_move_to(cairo_.get(), 0, 150.5);
  cairo_line_to(cairo_.get(), kWidth, 150.5);
  cairo_stroke(cairo_.get());
  const std::vector<Label> labels{canvas_.label_centred_on("r = \u22120.6", 100, 150.5, kText),
                                  canvas_.label_centred_on("r = 0.3 (shaded)", 100, 60, kText)};
  canvas_.show_labels(labels);

  for (int x = static_cast<int>(labels[0].box.x0); x <= static_cast<int>(labels[0].box.x1); ++x) {
    const std::uint32_t rgb = pixel(x, 150);
    const int mean =
        static_cast<int>(((rgb >> 16) & 0xffU) + ((rgb >> 8) & 0xffU) + (rgb & 0xffU)) / 3;
    // The line is 0x4a (74) grey: under the halo it stays far darker than a backdrop's
    // white (233 under the old one) would leave it.
    EXPECT_LT(mean, 200) << "the line is erased at x = " << x;
  }
  const Box& box = labels[1].box;
  int kept = 0;
  int all = 0;
  for (int y = static_cast<int>(box.y0); y < static_cast<int>(box.y1); ++y) {
    for (int x = static_cast<int>(box.x0); x < static_cast<int>(box.x1); ++x) {
      kept += pixel(x, y) == shade;
      ++all;
    }
  }
  EXPECT_GT(kept, all / 2) << "most of a label's box keeps the shade";
  // Its corners, clear of the glyphs, keep it exactly.
  EXPECT_EQ(pixel(static_cast<int>(box.x0) + 1, static_cast<int>(box.y0) + 1), shade);
  EXPECT_EQ(pixel(static_cast<int>(box.x1) - 1, static_cast<int>(box.y1) - 1), shade);
}

// A segment crosses a box when any part of it lies inside, even with both ends outside.
TEST(Segments, CrossBoxesThroughAnyPart) {
  const Box box{10, 10, 20, 20};
  EXPECT_TRUE(crosses({{0, 0}, {30, 30}}, box));    // through, both ends outside
  EXPECT_TRUE(crosses({{15, 15}, {16, 16}}, box));  // wholly inside
  EXPECT_TRUE(crosses({{0, 15}, {12, 15}}, box));   // one end inside
  EXPECT_FALSE(crosses({{0, 25}, {30, 25}}, box));  // passes below
  EXPECT_FALSE(crosses({{0, 10}, {9, 0}}, box));    // passes the corner by
  EXPECT_FALSE(crosses({{25, 0}, {25, 30}}, box));  // vertical, to the right
}

// Two segments cross where each one's ends lie on opposite sides of the other (or on it);
// on one line, only where they overlap. Two leader lines that cross would seem to swap
// their labels.
TEST(Segments, CrossOtherSegments) {
  const PageSegment a{{0, 0}, {10, 10}};
  EXPECT_TRUE(crosses(a, PageSegment{{0, 10}, {10, 0}}));    // an X
  EXPECT_TRUE(crosses(a, PageSegment{{5, 5}, {10, 0}}));     // touching at a point of a
  EXPECT_FALSE(crosses(a, PageSegment{{0, 2}, {8, 10}}));    // parallel
  EXPECT_FALSE(crosses(a, PageSegment{{6, 0}, {10, 3}}));    // would cross a if extended
  EXPECT_TRUE(crosses(a, PageSegment{{5, 5}, {20, 20}}));    // overlapping, on one line
  EXPECT_FALSE(crosses(a, PageSegment{{11, 11}, {20, 20}}));  // on one line, apart
}

// The index finds the polylines crossing a box, leaves out the owner asked to, and tells
// how far a point is from one owner's lines and from the others'.
TEST(Segments, IndexFindsWhatCrossesABox) {
  SegmentIndex index({0, 0, 300, 200}, 24);
  const std::vector<PagePoint> low{{0, 150}, {150, 150}, {300, 150}};
  const std::vector<PagePoint> slanted{{0, 0}, {300, 200}};
  index.add_polyline(low, 0);
  index.add_polyline(slanted, 1);
  EXPECT_TRUE(index.crosses_any({140, 140, 160, 160}));
  EXPECT_FALSE(index.crosses_any({140, 140, 160, 160}, 0)) << "only owner 0 crosses it";
  EXPECT_TRUE(index.crosses_any({145, 95, 155, 105}, 0)) << "the slanted line crosses it";
  EXPECT_FALSE(index.crosses_any({20, 60, 60, 100}));
  EXPECT_DOUBLE_EQ(index.distance_to({100, 160}, 0), 10.0);
  EXPECT_GT(index.distance_to_others({100, 160}, 0), 10.0);
}

// A keyed entry wraps its text on the column, on at most kKeyedEntryLines lines, and a note
// wraps across the whole column.
TEST_F(CanvasTest, KeyedEntriesAndNotesWrapOnTheColumn) {
  const Box column{250, 20, 390, 280};
  std::vector<Box> labels;
  LegendPanel legend(canvas_, column, 280, labels);
  ASSERT_TRUE(legend.heading("Names by number"));
  legend.note("numbered on the chart where a name found no room");
  legend.keyed_entry("1", "grasp 04: wooden block \"B\" 3 cm, trial 4 of the long series");
  legend.keyed_entry("2", std::string(400, 'x') + " and more");
  legend.finish();
  ASSERT_EQ(legend.shown().size(), 3U);
  EXPECT_TRUE(legend.left_out().empty());
  for (std::size_t i = 0; i + 1 < labels.size(); ++i) {
    EXPECT_GE(labels[i].x0, column.x0 - 1) << i;
    EXPECT_LE(labels[i].x1, column.x1 + 1) << i;
  }
  // The heading, the note on more than one line, each key with up to three lines.
  EXPECT_GE(labels.size(), 1U + 2U + 2U + 2U + 1U);
  EXPECT_LE(labels.size(), 1U + 4U + 4U + 4U + 1U);
}

}  // namespace
}  // namespace iglic::render
