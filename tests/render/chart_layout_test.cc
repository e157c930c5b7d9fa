// The chart's page layout (render/chart_painter.h) at any size: text that grows with the
// page and never collides or runs off it, a legend that moves below the plot where that
// leaves the plot larger, a title that wraps between words, every curve named somewhere,
// and outcomes that read apart in greyscale.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "canvas.h"
#include "chart_painter.h"
#include "iglic/core/angles.h"
#include "iglic/figure/chart_figure.h"
#include "iglic/render/chart_renderer.h"
#include "render/chart_fixtures.h"
#include "render/image_probes.h"
#include "style.h"

namespace iglic::render {
namespace {

struct Drawn {
  RenderedImage image{};
  ChartReport report{};
};

Drawn draw(const figure::Chart& chart, const PageOptions& page) {
  Drawn drawn;
  drawn.image = render_page_image(
      page, [&](Canvas& canvas) { return paint_chart(canvas, chart, page, &drawn.report); });
  return drawn;
}

figure::Chart bare_chart(figure::ChartOptions options = {}) {
  return figure::ChartBuilder().finish(options);
}

bool inside(const Box& outer, const Box& inner) {
  return inner.x0 >= outer.x0 - 1e-9 && inner.x1 <= outer.x1 + 1e-9 &&
         inner.y0 >= outer.y0 - 1e-9 && inner.y1 <= outer.y1 + 1e-9;
}
bool overlap(const Box& a, const Box& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// The text outside the legend: tick labels, axis titles, the title. Each legend panel's
// box comes after the boxes of its own texts, which lie within it.
std::vector<Box> texts_outside_legend(const PageLayout& layout) {
  const auto holds_another = [&](const Box& box) {
    return std::any_of(layout.labels.begin(), layout.labels.end(), [&](const Box& other) {
      return &other != &box && inside(box, other);
    });
  };
  const auto held = [&](const Box& box) {
    return std::any_of(layout.labels.begin(), layout.labels.end(), [&](const Box& other) {
      return &other != &box && inside(other, box);
    });
  };
  std::vector<Box> texts;
  for (const Box& box : layout.labels) {
    if (!holds_another(box) && !held(box)) texts.push_back(box);
  }
  return texts;
}

const std::vector<PageOptions> kPageSizes{
    {300, 200}, {320, 240}, {400, 300}, {300, 450}, {500, 800}, {640, 480},
    {800, 600}, {1000, 300}, {1200, 1200}, {1920, 1080}, {3000, 2000}};

// On every page from the smallest legible one up, nothing drawn outside the frame runs
// off the page, no two texts collide, and neither the texts nor the legend cover the plot.
TEST(ChartLayout, NothingCollidesOrRunsOffThePageAtAnySize) {
  for (const figure::Chart& chart : {bare_chart(), paper_grasps_chart()}) {
    for (const PageOptions& page : kPageSizes) {
      const Drawn drawn = draw(chart, page);
      const PageLayout& layout = drawn.image.layout;
      const Box whole{0, 0, page.width, page.height};
      std::ostringstream where;
      where << page.width << " x " << page.height << ", " << chart.grasp_count << " grasps";
      EXPECT_TRUE(inside(whole, layout.frame)) << where.str();
      for (const Box& box : layout.labels) {
        EXPECT_TRUE(inside(whole, box)) << where.str() << ": a box at " << box.x0 << ", "
                                        << box.y0 << " runs off the page";
        EXPECT_FALSE(overlap(box, grown(layout.frame, -0.5))) << where.str();
      }
      const std::vector<Box> texts = texts_outside_legend(layout);
      for (std::size_t i = 0; i < texts.size(); ++i) {
        for (std::size_t j = i + 1; j < texts.size(); ++j) {
          EXPECT_FALSE(overlap(texts[i], texts[j])) << where.str() << ": texts " << i << ", " << j;
        }
      }
      // The smallest pages may leave some of a full legend out, and say so.
      if (page.width >= 640 || chart.grasp_count == 0) {
        EXPECT_TRUE(drawn.report.left_out.empty())
            << where.str() << ": " << drawn.report.left_out.front() << " left out";
      }
    }
  }
}

// A larger page draws the same chart larger, text and all: at three times the nominal
// page, the frame is three times as large and sits three times as far in.
TEST(ChartLayout, ALargerPageDrawsEverythingLarger) {
  const figure::Chart chart = paper_grasps_chart();
  const PageLayout nominal = draw(chart, {800, 600}).image.layout;
  const PageLayout large = draw(chart, {2400, 1800}).image.layout;
  EXPECT_NEAR(large.frame.x0, 3 * nominal.frame.x0, 1e-6);
  EXPECT_NEAR(large.frame.x1, 3 * nominal.frame.x1, 1e-6);
  EXPECT_NEAR(large.frame.y1, 3 * nominal.frame.y1, 1e-6);
  ASSERT_EQ(large.labels.size(), nominal.labels.size());
  for (std::size_t i = 0; i < large.labels.size(); ++i) {
    EXPECT_NEAR(large.labels[i].y1 - large.labels[i].y0,
                3 * (nominal.labels[i].y1 - nominal.labels[i].y0), 1e-6);
  }
}

// A smaller page shrinks text more slowly than the page, and never below
// kSmallestChartTextScale.
TEST(ChartLayout, ASmallPageKeepsTextLegible) {
  EXPECT_DOUBLE_EQ(chart_drawing_scale({800, 600}), 1.0);
  EXPECT_DOUBLE_EQ(chart_drawing_scale({1600, 1200}), 2.0);
  EXPECT_DOUBLE_EQ(chart_drawing_scale({640, 600}), std::sqrt(0.8));
  EXPECT_DOUBLE_EQ(chart_drawing_scale({kSmallestChartWidth, kSmallestChartHeight}),
                   kSmallestChartTextScale);
}

// On a portrait page the legend goes below the plot, which is then larger than beside it.
TEST(ChartLayout, LegendGoesBelowThePlotOnAPortraitPage) {
  const Drawn portrait = draw(paper_grasps_chart(), {500, 800});
  EXPECT_TRUE(portrait.report.legend_below);
  const Box& panel = portrait.image.layout.labels.back();
  EXPECT_GT(panel.y0, portrait.image.layout.frame.y1);
  EXPECT_GT(portrait.image.layout.frame.x1 - portrait.image.layout.frame.x0, 380);
  EXPECT_FALSE(draw(paper_grasps_chart(), {800, 600}).report.legend_below);
}

// The bare chart has the legend of plot's curves, saying which side of C is B4, under a
// heading that does not read as a count.
TEST(ChartLayout, BareChartHasTheCurvesLegend) {
  const Drawn drawn = draw(bare_chart(), {800, 600});
  ASSERT_EQ(drawn.report.headings, std::vector<std::string>{"Curves C (eq. 15)"});
  ASSERT_FALSE(drawn.report.shown.empty());
  EXPECT_EQ(drawn.report.shown.front(), "C for ratio r");
  // The legend's panel is to the right of the plot and has ink in it.
  const Box& panel = drawn.image.layout.labels.back();
  EXPECT_GT(panel.x0, drawn.image.layout.frame.x1);
  int darkest = 255;
  for (int y = static_cast<int>(panel.y0); y < static_cast<int>(panel.y1); ++y) {
    for (int x = static_cast<int>(panel.x0); x < static_cast<int>(panel.x1); ++x) {
      darkest = std::min(darkest, brightness(pixel(drawn.image, x, y)));
    }
  }
  EXPECT_LT(darkest, 100);
}

// Every legend heading that names the curves says "(eq. 15)", in plot as in chart.
TEST(ChartLayout, CurvesHeadingCitesTheEquation) {
  for (const std::string& heading : draw(paper_grasps_chart(), {800, 600}).report.headings) {
    if (heading.rfind("Curves", 0) == 0) {
      EXPECT_EQ(heading, "Curves C (eq. 15)");
    }
  }
}

// A title too long for one line takes two, broken between words, before it gets smaller;
// one too long for that ends in an ellipsis after a whole word.
TEST(ChartLayout, LongTitleWrapsBetweenWordsBeforeItShrinks) {
  const std::string title =
      "Grasps of the wooden block B, 3 cm wide, trials 1 to 20 of the long series";
  const Drawn two_lines = draw(paper_grasps_chart(title), {400, 300});
  ASSERT_EQ(two_lines.report.title_lines.size(), 2U);
  EXPECT_EQ(two_lines.report.title_size, kTitleFont);
  EXPECT_EQ(two_lines.report.title_lines[0] + " " + two_lines.report.title_lines[1], title);

  std::string endless;
  for (int i = 1; i <= 40; ++i) endless += "word" + std::to_string(i) + " ";
  endless.pop_back();
  const Drawn cut = draw(paper_grasps_chart(endless), {400, 300});
  ASSERT_EQ(cut.report.title_lines.size(), 2U);
  EXPECT_LT(cut.report.title_size, kTitleFont);
  const std::string shown = cut.report.title_lines[0] + " " + cut.report.title_lines[1];
  const std::string ellipsis = " \u2026";
  ASSERT_GE(shown.size(), ellipsis.size());
  EXPECT_EQ(shown.substr(shown.size() - ellipsis.size()), ellipsis);
  const std::string kept = shown.substr(0, shown.size() - ellipsis.size());
  // Whole words: what is kept is the title up to a space.
  EXPECT_EQ(endless.substr(0, kept.size()), kept);
  EXPECT_EQ(endless[kept.size()], ' ');
}

// Tick labels thin out where they would collide: at the smallest page in degrees every
// label drawn is clear of the next, and the ends are always labelled.
TEST(ChartLayout, TickLabelsThinOutRatherThanCollide) {
  figure::ChartOptions options;
  options.degrees = true;
  const Drawn drawn = draw(bare_chart(options), {kSmallestChartWidth, kSmallestChartHeight});
  const Box frame = drawn.image.layout.frame;
  std::vector<Box> across;
  for (const Box& box : texts_outside_legend(drawn.image.layout)) {
    if (box.y0 > frame.y1 && box.y1 < frame.y1 + 20) across.push_back(box);
  }
  ASSERT_GE(across.size(), 2U);
  std::sort(across.begin(), across.end(), [](const Box& a, const Box& b) { return a.x0 < b.x0; });
  for (std::size_t i = 0; i + 1 < across.size(); ++i) {
    EXPECT_GE(across[i + 1].x0 - across[i].x1, kTickLabelSpacing * kSmallestChartTextScale - 1);
  }
  EXPECT_NEAR(0.5 * (across.front().x0 + across.front().x1), frame.x0, 1);
  EXPECT_NEAR(0.5 * (across.back().x0 + across.back().x1), frame.x1, 1);
}

// True if the legend names the curve of `ratio`: on its own ("r = 0.1, unlabelled") or
// among the unlabelled ("Unlabelled, from the top: r = -0.6, 0.1, 0.25 (...)").
bool legend_names_curve(const ChartReport& report, double ratio) {
  const std::string label = figure::curve_label(ratio);
  const std::string number = label.substr(std::string("r = ").size());
  const std::string combined = "Unlabelled, from the top: r = ";
  return std::any_of(report.shown.begin(), report.shown.end(), [&](const std::string& entry) {
    if (entry.rfind(label + ",", 0) == 0) return true;
    if (entry.rfind(combined, 0) != 0) return false;
    std::string list = ", " + entry.substr(combined.size());
    list = list.substr(0, list.find(" (")) + ",";
    return list.find(", " + number + ",") != std::string::npos;
  });
}

// Every curve of the family is labelled on the chart or named in the legend by the curves
// it lies between (C falls as r grows).
TEST(ChartLayout, EveryCurveIsLabelledOrNamedInTheLegend) {
  figure::ChartOptions options;
  options.ratios = {-1.5, -0.25, 0.1, 0.25, 0.5, 3};
  const Drawn drawn = draw(bare_chart(options), {800, 600});
  for (const double ratio : drawn.report.unlabelled_ratios) {
    EXPECT_TRUE(legend_names_curve(drawn.report, ratio)) << ratio;
  }
  // The two crowded between r = -0.25 and r = 0.5 are the ones without room.
  for (const double ratio : drawn.report.unlabelled_ratios) {
    EXPECT_TRUE(ratio == 0.1 || ratio == 0.25) << ratio;
  }
}

// Twenty named grasps that share one ratio still say it somewhere on every page (where
// the legend cannot hold everything, numbered names and all, it says that it left
// something out), and a grasps' curve on top of the family's curve of its ratio does not
// keep that curve from its label.
TEST(ChartLayout, EveryGraspsCurveIsLabelledOrNamedInTheLegend) {
  for (const double ratio : {0.4, 0.0}) {
    figure::ChartBuilder builder;
    for (int i = 0; i < 20; ++i) {
      builder.add_grasp("grasp " + std::to_string(i) + " of wooden block B, the long series",
                        {kPi + 0.02 * i, -0.3 + 0.03 * i, ratio, -0.5});
    }
    const figure::Chart chart = std::move(builder).finish({});
    for (const PageOptions& page : kPageSizes) {
      const Drawn drawn = draw(chart, page);
      for (const double unlabelled : drawn.report.unlabelled_ratios) {
        const bool said_left_out = !drawn.report.left_out.empty();
        EXPECT_TRUE(legend_names_curve(drawn.report, unlabelled) || said_left_out)
            << unlabelled << " at " << page.width << " x " << page.height;
      }
    }
    if (ratio == 0.0) {
      const std::vector<double> unlabelled = draw(chart, {800, 600}).report.unlabelled_ratios;
      EXPECT_EQ(std::count(unlabelled.begin(), unlabelled.end(), 0.0), 0);
    }
  }
}

// Twelve scattered grasps whose long names share a long beginning: none can be cut short
// and stay distinct, so they are numbered and listed, none left off, each listed name
// keeping the end that tells it apart.
TEST(ChartLayout, NamesSharingALongBeginningAreNumberedNotLeftOff) {
  figure::ChartBuilder builder;
  const std::string prefix =
      "Experiment 2026-12-17 UR5 arm with Robotiq gripper, object 7, approach from above, ";
  for (int i = 1; i <= 12; ++i) {
    builder.add_grasp(prefix + "trial " + std::to_string(i),
                      {kPi - 1.2 + 0.2 * i, -1.3 + 0.21 * i, -0.4, -0.5});
  }
  const Drawn drawn = draw(std::move(builder).finish({}), {800, 600});
  const std::vector<std::string>& headings = drawn.report.headings;
  EXPECT_NE(std::find(headings.begin(), headings.end(), "Names by number"), headings.end());
  std::size_t listed = 0;
  for (const std::string& entry : drawn.report.shown) {
    EXPECT_EQ(entry.find("left off"), std::string::npos) << entry;
    listed += entry.rfind(prefix, 0) == 0;
  }
  EXPECT_EQ(listed, 12U);
}

// A curve that lies along an edge, unseen, gets a note saying so.
TEST(ChartLayout, CurveAlongAnEdgeGetsANote) {
  figure::ChartOptions options;
  options.ratios = {0, 1e6, -1e6};
  const figure::Chart chart = bare_chart(options);
  EXPECT_EQ(chart.family[0].along_edge, figure::ChartEdge::none);
  EXPECT_EQ(chart.family[1].along_edge, figure::ChartEdge::bottom);
  EXPECT_EQ(chart.family[2].along_edge, figure::ChartEdge::top);
  const Drawn drawn = draw(chart, {800, 600});
  const auto shown = [&](const std::string& entry) {
    return std::find(drawn.report.shown.begin(), drawn.report.shown.end(), entry) !=
           drawn.report.shown.end();
  };
  EXPECT_TRUE(shown("r = 1e+06, at the bottom edge"));
  EXPECT_TRUE(shown("r = \u22121e+06, at the top edge"));
}

// jam, break4 and break3 differ in lightness by kLightnessStep, and the lightest of them
// from the white page: a greyscale print tells them apart even as dots.
TEST(ChartLayout, OutcomesDifferInLightness) {
  const double jam = lightness(outcome_colour(Outcome::jam));
  const double break4 = lightness(outcome_colour(Outcome::break4));
  const double break3 = lightness(outcome_colour(Outcome::break3));
  EXPECT_GE(lightness(kWhite) - jam, kLightnessStep);
  EXPECT_GE(jam - break4, kLightnessStep);
  EXPECT_GE(break4 - break3, kLightnessStep);
  EXPECT_NEAR(lightness(kWhite), 100, 1e-9);
  EXPECT_NEAR(lightness(kBlack), 0, 1e-9);
}

// In a crowd drawn as dots, a jam dot and a break3 dot still differ in grey.
TEST(ChartLayout, CrowdDotsDifferInGrey) {
  figure::ChartBuilder builder;
  const GraspConfiguration jam{kPi + 0.3, -0.4, -0.5, -0.5};
  const GraspConfiguration break3{kPi + 0.3, 0.6, 0.5, -0.5};
  for (int i = 0; i < 1500; ++i) {
    builder.add_grasp("", jam);
    builder.add_grasp("", break3);
  }
  figure::ChartOptions options;
  options.ratios = {};
  const figure::Chart chart = std::move(builder).finish(options);
  ASSERT_EQ(chart.density, figure::MarkerDensity::crowd);
  ASSERT_EQ(chart.outcome_counts[outcome_index(Outcome::jam)], 1500U);
  ASSERT_EQ(chart.outcome_counts[outcome_index(Outcome::break3)], 1500U);
  const RenderedImage image = draw(chart, {800, 600}).image;
  const auto grey_at = [&](const GraspConfiguration& grasp) {
    const std::uint32_t rgb = pixel(image, static_cast<int>(image.layout.x_of(grasp.psi2)),
                                    static_cast<int>(image.layout.y_of(grasp.psi1)));
    return lightness({((rgb >> 16) & 0xffU) / 255.0, ((rgb >> 8) & 0xffU) / 255.0,
                      (rgb & 0xffU) / 255.0});
  };
  EXPECT_GE(grey_at(jam) - grey_at(break3), kLightnessStep);
}

}  // namespace
}  // namespace iglic::render
