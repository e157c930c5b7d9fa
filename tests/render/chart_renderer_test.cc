// The Cairo renderer (render/chart_renderer.h): the chart drawn where the mechanics says,
// and the same picture in PNG, SVG and PDF.

#include "iglic/render/chart_renderer.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>
#include <utility>

#include "canvas.h"
#include "iglic/core/angles.h"
#include "iglic/core/chart_geometry.h"
#include "iglic/core/liftability.h"
#include "render/chart_fixtures.h"
#include "render/image_probes.h"
#include "style.h"
#include "support/run_binary.h"

namespace iglic::render {
namespace {

using iglic::testing::run_shell;

// True if a pixel of a RenderedImage (0xRRGGBB) is `colour`, give or take the rounding of
// antialiasing at a shape's edge (8 levels a channel).
bool near_colour(std::uint32_t rgb, const Rgb& colour) {
  const auto close = [](std::uint32_t channel, double c) {
    return std::abs(static_cast<double>(channel) - c * 255) <= 8;
  };
  return close((rgb >> 16) & 0xffU, colour.red) && close((rgb >> 8) & 0xffU, colour.green) &&
         close(rgb & 0xffU, colour.blue);
}

// Eq. (15) written out again here, independently of the core.
double notes_curve(double psi2, double ratio) {
  return kPi + std::atan((std::sin(psi2) - ratio) / std::cos(psi2));
}

// A chart of the family `ratios` with no curve labels, so nothing hides a curve.
figure::Chart unlabelled_family(const std::vector<double>& ratios) {
  figure::ChartOptions options;
  options.ratios = ratios;
  figure::Chart chart = figure::ChartBuilder().finish(options);
  for (figure::ChartCurve& curve : chart.family) curve.labels.clear();
  return chart;
}

const std::vector<double> kProbes{-1.45, -1.0, -0.5, 0.0, 0.4, 0.9, 1.3, 1.5};

// The curve for r = -0.6 passes through the pixels that (15) puts it at, and the pixels a
// little above and below are background.
TEST(RenderImage, CurvePassesThroughTheComputedPixels) {
  const RenderedImage image = render_image(unlabelled_family({-0.6}), {});
  for (const double psi2 : kProbes) {
    const double x = image.layout.x_of(psi2);
    const double y = image.layout.y_of(notes_curve(psi2, -0.6));
    EXPECT_LT(darkest_near(image, x, y, 1), 140) << "psi2 = " << psi2;
    // Where the curve is not steep, 12 pixels off it is clear.
    if (std::abs(psi2) < 1.0) {
      EXPECT_GT(darkest_near(image, x, y - 12, 1), 200) << "psi2 = " << psi2;
      EXPECT_GT(darkest_near(image, x, y + 12, 1), 200) << "psi2 = " << psi2;
    }
  }
}

// The diagonal (r = 0) is where psi1 = pi + psi2, at a scale of 2 device pixels too.
TEST(RenderImage, DiagonalIsWherePsi1IsPiPlusPsi2) {
  for (const double scale : {1.0, 2.0}) {
    PageOptions page;
    page.scale = scale;
    const RenderedImage image = render_image(unlabelled_family({0.0}), page);
    ASSERT_EQ(image.width, static_cast<int>(800 * scale));
    for (const double psi2 : kProbes) {
      if (std::abs(psi2) > 1.4) continue;  // the corners, where the frame is
      const double x = image.layout.x_of(psi2) * scale;
      const double y = image.layout.y_of(kPi + psi2) * scale;
      EXPECT_LT(darkest_near(image, x, y, 1), 100) << "psi2 = " << psi2 << " scale " << scale;
      EXPECT_GT(darkest_near(image, x + 10 * scale, y, 1), 200) << "psi2 = " << psi2;
    }
  }
}

// P1's marker sits at its chart position: the vermillion of break4 fills the pixel there.
TEST(RenderImage, MarkerSitsAtItsChartPosition) {
  figure::ChartBuilder builder;
  builder.add_grasp("P1", {kPi, -0.25 * kPi, -0.75, -0.5});
  figure::ChartOptions options;
  options.ratios.clear();
  const RenderedImage image = render_image(std::move(builder).finish(options), {});
  const int x = static_cast<int>(std::floor(image.layout.x_of(-0.25 * kPi)));
  const int y = static_cast<int>(std::floor(image.layout.y_of(kPi)));
  EXPECT_EQ(pixel(image, x, y), 0xD55E00U);
  EXPECT_EQ(pixel(image, x + 1, y + 1), 0xD55E00U);
  // And not somewhere else: 40 pixels to the right is background.
  EXPECT_EQ(brightness(pixel(image, x + 40, y + 20)), 255);
}

// Nothing is drawn outside the plot frame but labels (text, the legend).
TEST(RenderImage, NothingOutsideTheFrameButLabels) {
  for (const figure::Chart& chart : {figure::ChartBuilder().finish({}), paper_grasps_chart()}) {
    const RenderedImage image = render_image(chart, {});
    const Box frame{image.layout.frame.x0 - 1.5, image.layout.frame.y0 - 1.5,
                    image.layout.frame.x1 + 1.5, image.layout.frame.y1 + 1.5};
    int stray = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        if (pixel(image, x, y) == 0xFFFFFFU) continue;
        const double px = x + 0.5;
        const double py = y + 0.5;
        if (px >= frame.x0 && px <= frame.x1 && py >= frame.y0 && py <= frame.y1) continue;
        const bool in_label = std::any_of(
            image.layout.labels.begin(), image.layout.labels.end(), [&](const Box& box) {
              return px >= box.x0 - 1 && px <= box.x1 + 1 && py >= box.y0 - 1 && py <= box.y1 + 1;
            });
        if (!in_label) ++stray;
      }
    }
    EXPECT_EQ(stray, 0);
  }
}

// The same chart and options give the same bytes, PNG and PDF, within one process.
TEST(RenderChart, SameChartSameBytes) {
  const figure::Chart chart = paper_grasps_chart();
  for (const ImageFormat format : {ImageFormat::png, ImageFormat::pdf}) {
    const RenderResult first = render_chart(chart, {}, format);
    const RenderResult second = render_chart(chart, {}, format);
    ASSERT_EQ(first.error, "");
    EXPECT_FALSE(first.bytes.empty());
    EXPECT_TRUE(first.bytes == second.bytes) << image_format_name(format);
  }
}

// The PNG is the size asked for, times the scale.
TEST(RenderChart, PngHasThePageSizeTimesScale) {
  PageOptions page;
  page.width = 640;
  page.height = 480;
  page.scale = 1.5;
  const RenderResult result = render_chart(figure::ChartBuilder().finish({}), page, ImageFormat::png);
  ASSERT_EQ(result.error, "");
  ASSERT_GT(result.bytes.size(), 24U);
  EXPECT_EQ(result.bytes.substr(1, 3), "PNG");
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(result.bytes[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(result.bytes[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(result.bytes[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(result.bytes[at + 3]));
  };
  EXPECT_EQ(be32(16), 960U);
  EXPECT_EQ(be32(20), 720U);
}

// The PNG file holds exactly the pixels drawn: decoded, it equals the image in memory.
TEST(RenderChart, PngHoldsExactlyThePixelsDrawn) {
  const figure::Chart chart = paper_grasps_chart();
  const RenderResult png = render_chart(chart, {}, ImageFormat::png);
  ASSERT_EQ(png.error, "");
  struct Reader {
    const std::string* bytes;
    std::size_t at;
  } reader{&png.bytes, 0};
  cairo_surface_t* surface = cairo_image_surface_create_from_png_stream(
      [](void* closure, unsigned char* data, unsigned int length) {
        auto* r = static_cast<Reader*>(closure);
        if (r->at + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
        std::copy_n(r->bytes->data() + r->at, length, data);
        r->at += length;
        return CAIRO_STATUS_SUCCESS;
      },
      &reader);
  ASSERT_EQ(cairo_surface_status(surface), CAIRO_STATUS_SUCCESS);
  const RenderedImage image = render_image(chart, {});
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  int different = 0;
  for (int y = 0; y < image.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
    for (int x = 0; x < image.width; ++x) different += (row[x] & 0xffffffU) != pixel(image, x, y);
  }
  cairo_surface_destroy(surface);
  EXPECT_EQ(different, 0);
}

// The SVG is well-formed XML, draws text as glyph outlines rather than naming a font, and
// rendered by librsvg it matches the PNG within a small tolerance.
TEST(RenderChart, SvgIsXmlAndMatchesThePng) {
  const std::string directory = testing::make_scratch_directory("SvgIsXmlAndMatchesThePng");
  const figure::Chart chart = paper_grasps_chart();
  const RenderResult svg = render_chart(chart, {}, ImageFormat::svg);
  ASSERT_EQ(svg.error, "");
  const std::string svg_path = directory + "/chart.svg";
  testing::write_file(svg_path, svg.bytes);
  std::string output;
  EXPECT_EQ(run_shell("xmllint --noout " + svg_path + " 2>&1", output), 0) << output;
  EXPECT_EQ(svg.bytes.find("font-family"), std::string::npos);
  EXPECT_NE(svg.bytes.find("width=\"800pt\""), std::string::npos);

  const std::string converted = directory + "/from-svg.png";
  ASSERT_EQ(run_shell("rsvg-convert -w 800 -h 600 -o " + converted + " " + svg_path + " 2>&1",
                        output),
            0)
      << output;
  cairo_surface_t* surface = cairo_image_surface_create_from_png(converted.c_str());
  ASSERT_EQ(cairo_surface_status(surface), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_image_surface_get_width(surface), 800);
  ASSERT_EQ(cairo_image_surface_get_height(surface), 600);
  const RenderedImage image = render_image(chart, {});
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  double total_difference = 0;
  int far_off = 0;
  for (int y = 0; y < 600; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
    for (int x = 0; x < 800; ++x) {
      const int difference = std::abs(brightness(row[x] & 0xffffffU) - brightness(pixel(image, x, y)));
      total_difference += difference;
      if (difference > 96) ++far_off;
    }
  }
  cairo_surface_destroy(surface);
  // Antialiasing differs a little between the two rasterisers; the picture does not.
  EXPECT_LT(total_difference / (800.0 * 600.0), 1.5);
  EXPECT_LT(far_off, 800 * 600 / 500);
}

// The PDF is one page of the page size in points, dated by the options, not the clock.
TEST(RenderChart, PdfIsOnePageOfThePageSize) {
  const std::string directory = testing::make_scratch_directory("PdfIsOnePageOfThePageSize");
  PageOptions page;
  page.document_time = 1700000000;  // 2023-11-14T22:13:20Z
  const RenderResult pdf = render_chart(paper_grasps_chart(), page, ImageFormat::pdf);
  ASSERT_EQ(pdf.error, "");
  const std::string path = directory + "/chart.pdf";
  testing::write_file(path, pdf.bytes);
  std::string output;
  ASSERT_EQ(run_shell("pdfinfo -isodates " + path + " 2>&1", output), 0) << output;
  EXPECT_TRUE(std::regex_search(output, std::regex("Pages:\\s+1\n"))) << output;
  EXPECT_TRUE(std::regex_search(output, std::regex("Page size:\\s+800 x 600 pts"))) << output;
  EXPECT_TRUE(std::regex_search(output, std::regex("CreationDate:\\s+2023-11-14T22:13:20"))) << output;
  EXPECT_TRUE(std::regex_search(output, std::regex("Title:\\s+The paper's grasps"))) << output;
}

// Formats come from extensions, in any case, and from names.
TEST(ImageFormat, FromPathAndName) {
  EXPECT_EQ(image_format_from_path("out/chart.png"), ImageFormat::png);
  EXPECT_EQ(image_format_from_path("CHART.SVG"), ImageFormat::svg);
  EXPECT_EQ(image_format_from_path("a.b/chart.pdf"), ImageFormat::pdf);
  EXPECT_EQ(image_format_from_path("chart.jpg"), std::nullopt);
  EXPECT_EQ(image_format_from_path("a.png/chart"), std::nullopt);
  EXPECT_EQ(image_format_from_name("svg"), ImageFormat::svg);
  EXPECT_EQ(image_format_from_name("gif"), std::nullopt);
}

// ---- labels and markers that hide nothing --------------------------------------------

// Twenty grasps with long names like a lab's, spread over the chart without randomness.
figure::Chart long_names_chart() {
  figure::ChartBuilder builder;
  for (int i = 0; i < 20; ++i) {
    const double psi2 = -1.25 + 0.125 * i;
    const double psi1 = kPi - 0.95 + 1.9 * static_cast<double>((i * 7) % 20) / 19.0;
    const double ratios[] = {-0.6, 0.3, 1.0};
    char name[96];
    std::snprintf(name, sizeof name,
                  "grasp %02d: wooden block \"B\" 3 cm, trial %d of the long series", i + 1, i + 1);
    builder.add_grasp(name, {psi1, psi2, ratios[i % 3], -0.5});
  }
  figure::ChartOptions options;
  options.title = "Twenty long names";
  return std::move(builder).finish(options);
}

// The labels inside the frame (names, counts, curves' labels) never overlap one another or
// any marker, and stay inside the frame, however long the names.
TEST(ChartLabels, LongNamesNeverOverlapLabelsOrMarkers) {
  const RenderedImage image = render_image(long_names_chart(), {});
  const PageLayout& layout = image.layout;
  ASSERT_EQ(layout.markers.size(), 20U);
  std::size_t names = 0;
  for (std::size_t i = 0; i < layout.plot_labels.size(); ++i) {
    const PlacedText& label = layout.plot_labels[i];
    const bool numbered = label.text.find_first_not_of("0123456789") == std::string::npos;
    names += label.text.rfind("grasp ", 0) == 0 || numbered;
    EXPECT_TRUE(contains(layout.frame, label.box)) << label.text;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(overlaps(label.box, layout.plot_labels[j].box))
          << label.text << " and " << layout.plot_labels[j].text;
    }
    for (const Box& marker : layout.markers) {
      EXPECT_FALSE(overlaps(label.box, marker)) << label.text;
    }
  }
  EXPECT_EQ(names, 20U) << "every marker's name is shown, whole, cut short or as a number";
}

// Names that cross a curve do not erase it: along every curve of the family (light grey
// behind the data, 0x9c) no pixel is lighter than the halo leaves it (215), where an
// opaque backdrop left 243.
TEST(ChartLabels, NamesAcrossACurveLeaveItVisible) {
  const RenderedImage image = render_image(long_names_chart(), {});
  for (const double ratio : figure::kDefaultRatios) {
    int erased = 0;
    for (int i = 0; i <= 400; ++i) {
      const double psi2 = -1.45 + 2.9 * i / 400.0;
      const double psi1 = notes_curve(psi2, ratio);
      if (psi1 < kHalfPi + 0.05 || psi1 > 1.5 * kPi - 0.05) continue;  // off the chart
      if (darkest_near(image, image.layout.x_of(psi2), image.layout.y_of(psi1), 1) > 230) ++erased;
    }
    EXPECT_EQ(erased, 0) << "r = " << ratio;
  }
}

// Where a name is cut short or numbered, the chart says so in its legend, and lists a
// numbered marker's whole name.
TEST(ChartLabels, ShortenedOrNumberedNamesAreSaidSo) {
  const std::string directory =
      testing::make_scratch_directory("ShortenedOrNumberedNamesAreSaidSo");
  const figure::Chart chart = long_names_chart();
  const RenderedImage image = render_image(chart, {});
  bool shortened = false;
  std::vector<std::string> numbers;
  for (const PlacedText& label : image.layout.plot_labels) {
    shortened |= label.text.find("\u2026") != std::string::npos;
    if (label.text.find_first_not_of("0123456789") == std::string::npos) {
      numbers.push_back(label.text);
    }
  }
  ASSERT_TRUE(shortened || !numbers.empty()) << "twenty long names cannot all fit whole";
  const RenderResult pdf = render_chart(chart, {}, ImageFormat::pdf);
  ASSERT_EQ(pdf.error, "");
  testing::write_file(directory + "/chart.pdf", pdf.bytes);
  std::string text;
  ASSERT_EQ(run_shell("pdftotext -raw " + directory + "/chart.pdf - 2>&1", text), 0) << text;
  if (shortened) {
    EXPECT_NE(text.find("cut short"), std::string::npos) << text;
  }
  if (!numbers.empty()) {
    EXPECT_NE(text.find("Names by number"), std::string::npos) << text;
  }
}

// Names that differ only at their ends cannot be cut short and still be told apart: where
// a block of markers leaves them no room whole, the markers are numbered, each number by
// its marker, and the legend lists the whole names by number.
TEST(ChartLabels, NamesThatCannotBeShortenedAreNumbered) {
  figure::ChartBuilder builder;
  for (int i = 0; i < 12; ++i) {
    builder.add_grasp(
        "the long series of trials with the wooden block, number " + std::to_string(i + 1),
        {kPi + 0.1 * (i % 4), -0.2 + 0.1 * (i / 4), 0.0, -0.5});
  }
  figure::ChartOptions options;
  options.ratios.clear();
  const figure::Chart chart = std::move(builder).finish(options);
  const RenderedImage image = render_image(chart, {});
  std::vector<int> numbers;
  for (const PlacedText& label : image.layout.plot_labels) {
    EXPECT_EQ(label.text.find("…"), std::string::npos) << "cut short: " << label.text;
    if (label.text.find_first_not_of("0123456789") == std::string::npos) {
      numbers.push_back(std::stoi(label.text));
    }
    for (const PlacedText& other : image.layout.plot_labels) {
      if (&other != &label) {
        EXPECT_FALSE(overlaps(label.box, other.box)) << label.text;
      }
    }
    for (const Box& marker : image.layout.markers) {
      EXPECT_FALSE(overlaps(label.box, marker)) << label.text;
    }
  }
  ASSERT_FALSE(numbers.empty());
  std::sort(numbers.begin(), numbers.end());
  for (std::size_t i = 0; i < numbers.size(); ++i) EXPECT_EQ(numbers[i], static_cast<int>(i + 1));

  const std::string directory =
      testing::make_scratch_directory("NamesThatCannotBeShortenedAreNumbered");
  const RenderResult pdf = render_chart(chart, {}, ImageFormat::pdf);
  ASSERT_EQ(pdf.error, "");
  testing::write_file(directory + "/chart.pdf", pdf.bytes);
  std::string text;
  ASSERT_EQ(run_shell("pdftotext -raw " + directory + "/chart.pdf - 2>&1", text), 0) << text;
  EXPECT_NE(text.find("Names by number"), std::string::npos) << text;
  EXPECT_NE(text.find("numbered on the chart"), std::string::npos) << text;
}

// Names that cannot all fit whole are cut short only where what is kept tells them apart.
TEST(ChartLabels, ShortenedNamesStayDistinct) {
  const RenderedImage image = render_image(long_names_chart(), {});
  std::vector<std::string> kept;
  for (const PlacedText& label : image.layout.plot_labels) {
    const std::size_t cut = label.text.find("\u2026");
    if (cut != std::string::npos) kept.push_back(label.text.substr(0, cut));
  }
  for (std::size_t i = 0; i < kept.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_NE(kept[i].rfind(kept[j], 0), 0U) << kept[i] << " reads as " << kept[j];
      EXPECT_NE(kept[j].rfind(kept[i], 0), 0U) << kept[j] << " reads as " << kept[i];
    }
  }
}

// No label cuts a gap in a curve: along every curve of the default family, drawn with all
// its labels, every pixel (15) puts the curve at stays far darker than the background,
// under a label too (an opaque backdrop left a gap of white about 20 pixels long).
TEST(ChartLabels, CurvesHaveNoGapsUnderTheirLabels) {
  const RenderedImage image = render_image(figure::ChartBuilder().finish({}), {});
  ASSERT_EQ(image.layout.plot_labels.size(), figure::kDefaultRatios.size());
  for (const double ratio : figure::kDefaultRatios) {
    int light = 0;
    for (int i = 0; i <= 400; ++i) {
      const double psi2 = -1.45 + 2.9 * i / 400.0;
      const double psi1 = notes_curve(psi2, ratio);
      if (psi1 < kHalfPi + 0.05 || psi1 > 1.5 * kPi - 0.05) continue;  // off the chart
      if (darkest_near(image, image.layout.x_of(psi2), image.layout.y_of(psi1), 1) > 200) ++light;
    }
    EXPECT_EQ(light, 0) << "r = " << ratio;
  }
}

// A label's halo never reads as a region: on Fig. 3's shaded chart, no pixel of B4 is
// lighter than the shade except right beside a glyph.
TEST(ChartLabels, ShadingUnderALabelStaysShaded) {
  figure::ChartOptions options;
  options.ratios = {-0.6};
  options.shaded_ratio = -0.6;
  const RenderedImage image = render_image(figure::ChartBuilder().finish(options), {});
  const PageLayout& layout = image.layout;
  ASSERT_EQ(layout.plot_labels.size(), 1U);
  // Deep in B4, away from the grid: the shade's own brightness.
  const int shade = brightness(
      pixel(image, static_cast<int>(layout.x_of(1.0)) + 3, static_cast<int>(layout.y_of(1.9)) + 3));
  ASSERT_LT(shade, 240);
  int erased = 0;
  for (int py = static_cast<int>(layout.frame.y0) + 3; py < layout.frame.y1 - 3; ++py) {
    for (int px = static_cast<int>(layout.frame.x0) + 3; px < layout.frame.x1 - 3; ++px) {
      const double psi2 =
          kChartPsi2Min + (px + 0.5 - layout.frame.x0) / (layout.frame.x1 - layout.frame.x0) * kPi;
      if (std::abs(psi2) > 1.5) continue;
      if (layout.y_of(notes_curve(psi2, -0.6)) > py - 4) continue;  // not well inside B4
      if (brightness(pixel(image, px, py)) > shade + 8 && darkest_near(image, px, py, 2) > 150) {
        ++erased;
      }
    }
  }
  EXPECT_EQ(erased, 0);
}

// A jam square and a break3 triangle at the same point both show, spread out on a ring:
// each keeps most of its area in its own colour, a few grasps or many.
TEST(ChartMarkers, CoincidentMarkersBothShow) {
  for (const int others : {0, 60}) {
    figure::ChartBuilder builder;
    builder.add_grasp("jam", {4.0, 0.3, -0.5, -0.5});
    builder.add_grasp("break3", {4.0, 0.3, 1.0, -0.5});
    for (int i = 0; i < others; ++i) {  // far from them, to make the chart a crowded one
      builder.add_grasp("", {kPi - 1.0 + 0.03 * i, -1.2, 0.0, -0.5});
    }
    figure::ChartOptions options;
    options.ratios.clear();
    const figure::Chart chart = std::move(builder).finish(options);
    ASSERT_EQ(chart.markers[0].outcome, Outcome::jam);
    ASSERT_EQ(chart.markers[1].outcome, Outcome::break3);
    const RenderedImage image = render_image(chart, {});
    const double cx = image.layout.x_of(0.3);
    const double cy = image.layout.y_of(4.0);
    int jam = 0;
    int break3 = 0;
    for (int py = static_cast<int>(cy) - 25; py <= static_cast<int>(cy) + 25; ++py) {
      for (int px = static_cast<int>(cx) - 25; px <= static_cast<int>(cx) + 25; ++px) {
        jam += near_colour(pixel(image, px, py), outcome_colour(Outcome::jam));
        break3 += near_colour(pixel(image, px, py), outcome_colour(Outcome::break3));
      }
    }
    // The square is 1.7 sizes wide, 87 pixels at 5.5 and 26 at 3, the triangle a little
    // smaller; under the triangle only the square's corners would show.
    const double size = others == 0 ? 5.5 : 3.0;
    EXPECT_GT(jam, 0.25 * 1.7 * 1.7 * size * size) << others;
    EXPECT_GT(break3, 0.25 * 1.7 * 1.7 * size * size) << others;
  }
}

// Three grasps at one point are spread out and counted.
TEST(ChartMarkers, ThreeAtOnePointAreCounted) {
  figure::ChartBuilder builder;
  for (const char* name : {"a", "b", "c"}) builder.add_grasp(name, {3.0, -0.5, -0.5, -0.5});
  const RenderedImage image = render_image(std::move(builder).finish({}), {});
  ASSERT_EQ(image.layout.markers.size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const Box& a = image.layout.markers[i];
      const Box& b = image.layout.markers[j];
      EXPECT_GT(std::hypot(a.x0 - b.x0, a.y0 - b.y0), 8.0) << "spread out";
    }
  }
  const bool counted = std::any_of(image.layout.plot_labels.begin(), image.layout.plot_labels.end(),
                                   [](const PlacedText& label) { return label.text == "\u00d73"; });
  EXPECT_TRUE(counted);
}

// A crowd's dots are not spread out, so the legend counts the grasps that share a point
// with another and are shown by one dot.
TEST(ChartMarkers, CrowdSaysHowManyGraspsShareADot) {
  figure::ChartBuilder builder;
  for (int i = 0; i < 2500; ++i) {
    const double psi2 = -1.3 + 2.6 * (i % 50) / 49.0;
    const double psi1 = kPi - 1.2 + 2.4 * (i / 50) / 49.0;
    builder.add_grasp("", {psi1, psi2, 0.0, -0.5});
    if (i < 10) builder.add_grasp("", {psi1, psi2, 1.0, -0.5});  // the same point again
  }
  const figure::Chart chart = std::move(builder).finish({});
  ASSERT_EQ(chart.density, figure::MarkerDensity::crowd);
  const std::string directory = testing::make_scratch_directory("CrowdSaysHowManyGraspsShareADot");
  const RenderResult pdf = render_chart(chart, {}, ImageFormat::pdf);
  ASSERT_EQ(pdf.error, "");
  testing::write_file(directory + "/chart.pdf", pdf.bytes);
  std::string text;
  ASSERT_EQ(run_shell("pdftotext -raw " + directory + "/chart.pdf - 2>&1", text), 0) << text;
  EXPECT_NE(text.find("20 grasps lie at the same point"), std::string::npos) << text;
}

// A pixel as `colour` laid over white: how much of it (0 white to 1 the colour, the share
// of the pixel a dot covers), and how far, in 0..255 a channel, the pixel lies off that.
std::pair<double, double> over_white(std::uint32_t rgb, const Rgb& colour) {
  const std::array<double, 3> pixel_channels{static_cast<double>((rgb >> 16) & 0xffU),
                                             static_cast<double>((rgb >> 8) & 0xffU),
                                             static_cast<double>(rgb & 0xffU)};
  const std::array<double, 3> towards{255 * (colour.red - 1), 255 * (colour.green - 1),
                                      255 * (colour.blue - 1)};
  double along = 0;
  double length = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    along += (pixel_channels[i] - 255) * towards[i];
    length += towards[i] * towards[i];
  }
  const double cover = std::clamp(along / length, 0.0, 1.0);
  double miss = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double off = pixel_channels[i] - (255 + cover * towards[i]);
    miss += off * off;
  }
  return {cover, std::sqrt(miss)};
}

// `count` grasps inside the chart, spread over it by a fixed pseudo-random sequence, with
// more than kMaxGraspCurves ratios so that no grasp's own curve is drawn.
figure::Chart scattered_chart(std::size_t count, const std::vector<double>& ratios) {
  figure::ChartBuilder builder;
  std::uint64_t state = 12345;
  const auto next = [&state] {  // Knuth's MMIX LCG, its top 53 bits as a share of 1
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (std::size_t i = 0; i < count; ++i) {
    const double psi1 = kPi - 1.5 + 3.0 * next();
    const double psi2 = -1.5 + 3.0 * next();
    builder.add_grasp("", {psi1, psi2, -2.5 + 5.0 * next(), -0.001 - 0.998 * next()});
  }
  figure::ChartOptions options;
  options.ratios = ratios;
  return std::move(builder).finish(options);
}

// A crowd's dots lie where its grasps are, in their outcome's colour, and nothing is drawn
// between them: each grasp of a lattice far apart shows its dot at its point, and the
// middle between four grasps is no outcome's colour.
TEST(ChartMarkers, CrowdDotsShowEachGraspInItsOutcomesColour) {
  figure::ChartBuilder builder;
  std::vector<GraspConfiguration> grasps;
  constexpr int kSide = 50;  // about 10 px apart on the default page
  for (int i = 0; i < kSide * kSide; ++i) {
    const double psi2 = -1.45 + 2.9 * (i % kSide) / (kSide - 1.0);
    const double psi1 = kPi - 1.45 + 2.9 * (i / kSide) / (kSide - 1.0);
    grasps.push_back({psi1, psi2, -2.0 + 0.01 * (i % 400), -0.5});
    builder.add_grasp("", grasps.back());
  }
  figure::ChartOptions options;
  options.ratios = {};  // no curve over the dots
  const figure::Chart chart = std::move(builder).finish(options);
  ASSERT_EQ(chart.density, figure::MarkerDensity::crowd);
  ASSERT_TRUE(chart.grasp_curves.empty());
  const RenderedImage image = render_image(chart, {});
  PerOutcome<int> seen{};
  for (const GraspConfiguration& grasp : grasps) {
    const LiftabilityResult result = classify(grasp);
    const double x = image.layout.x_of(result.psi2);
    const double y = image.layout.y_of(result.psi1);
    // A dot this small covers no pixel wholly: its most covered pixel near its point is
    // its colour over white, more than half of it, and nearer that than any other's.
    double best_cover = 0;
    Outcome nearest = Outcome::slide;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const std::uint32_t rgb = pixel(image, static_cast<int>(x) + dx, static_cast<int>(y) + dy);
        // The outcome whose colour over white the pixel is nearest.
        double nearest_miss = 1e9;
        double its_cover = 0;
        Outcome its_outcome = Outcome::slide;
        for (const Outcome outcome : kAllOutcomes) {
          const auto [cover, miss] = over_white(rgb, outcome_colour(outcome));
          if (miss < nearest_miss) {
            nearest_miss = miss;
            its_cover = cover;
            its_outcome = outcome;
          }
        }
        if (its_cover > best_cover) {
          best_cover = its_cover;
          nearest = its_outcome;
        }
      }
    }
    EXPECT_GT(best_cover, 0.5) << outcome_name(result.outcome) << " at " << x << ", " << y;
    EXPECT_EQ(nearest, result.outcome) << x << ", " << y;
    ++seen[outcome_index(result.outcome)];
  }
  EXPECT_GT(std::count_if(seen.begin(), seen.end(), [](int n) { return n > 0; }), 2);
  const double half_step = 0.5 * 2.9 / (kSide - 1.0);
  for (int i = 0; i < (kSide - 1) * (kSide - 1); ++i) {
    const double psi2 = -1.45 + half_step * (2 * (i % (kSide - 1)) + 1);
    const double psi1 = kPi - 1.45 + half_step * (2 * (i / (kSide - 1)) + 1);
    const std::uint32_t rgb = pixel(image, static_cast<int>(image.layout.x_of(psi2)),
                                    static_cast<int>(image.layout.y_of(psi1)));
    EXPECT_TRUE(near_colour(rgb, kWhite) || near_colour(rgb, kGrid)) << psi2 << ", " << psi1;
  }
}

// In SVG and PDF a crowd's dots are one embedded image, so that the file stays small
// however many grasps it shows (a hundred thousand dots traced as paths took 7 MB of SVG),
// while up to kMaxSmallMarkers grasps are markers traced as paths, with no image.
TEST(ChartMarkers, AVectorCrowdIsOneEmbeddedImage) {
  const auto count = [](const std::string& text, const std::string& what) {
    std::size_t found = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
      ++found;
    }
    return found;
  };
  const figure::Chart crowd = scattered_chart(100000, {-1, 0, 1});
  ASSERT_EQ(crowd.density, figure::MarkerDensity::crowd);
  const RenderResult svg = render_chart(crowd, {}, ImageFormat::svg);
  ASSERT_EQ(svg.error, "");
  EXPECT_EQ(count(svg.bytes, "<image"), 1U);
  EXPECT_EQ(count(svg.bytes, "data:image/png;base64,"), 1U);
  EXPECT_LT(svg.bytes.size(), 2'500'000U);
  const RenderResult pdf = render_chart(crowd, {}, ImageFormat::pdf);
  ASSERT_EQ(pdf.error, "");
  EXPECT_GE(count(pdf.bytes, "/Subtype /Image"), 1U);
  EXPECT_LT(pdf.bytes.size(), 1'500'000U);

  const figure::Chart many = scattered_chart(figure::kMaxSmallMarkers, {-1, 0, 1});
  ASSERT_EQ(many.density, figure::MarkerDensity::many);
  EXPECT_EQ(count(render_chart(many, {}, ImageFormat::svg).bytes, "<image"), 0U);
  EXPECT_EQ(count(render_chart(many, {}, ImageFormat::pdf).bytes, "/Subtype /Image"), 0U);
}

// Markers lie over the curves at every count: grasps on a curve, few, many or a crowd, keep
// their colour at their centres, which no curve or curve's halo covers.
TEST(ChartMarkers, MarkersOnACurveStayVisible) {
  for (const int count : {20, 60, 2500}) {
    figure::ChartBuilder builder;
    for (int i = 0; i < count; ++i) {
      const double psi2 = -1.3 + 2.6 * i / (count - 1);
      // On C for -0.6, below their own C for -2: break4.
      builder.add_grasp("", {notes_curve(psi2, -0.6), psi2, -2.0, -0.5});
    }
    figure::ChartOptions options;
    options.ratios = {-0.6};
    options.shaded_ratio = -0.6;
    const figure::Chart chart = std::move(builder).finish(options);
    const RenderedImage image = render_image(chart, {});
    int hidden = 0;
    for (int k = 0; k < 20; ++k) {
      // From the grasps themselves: a crowd keeps no markers.
      const int i = k * (count - 1) / 19;
      const double psi2 = -1.3 + 2.6 * i / (count - 1);
      const double x = image.layout.x_of(psi2);
      const double y = image.layout.y_of(notes_curve(psi2, -0.6));
      // Vermillion: much more red than blue, which neither grey nor white is.
      bool seen = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const std::uint32_t rgb =
              pixel(image, static_cast<int>(x) + dx, static_cast<int>(y) + dy);
          seen |= static_cast<int>((rgb >> 16) & 0xffU) - static_cast<int>(rgb & 0xffU) > 120;
        }
      }
      hidden += !seen;
    }
    EXPECT_EQ(hidden, 0) << count << " grasps";
  }
}

// Releases Cairo's and fontconfig's caches after the last test, so that a leak checker
// sees only what the renderer itself might leak.
class ReleaseCaches : public ::testing::Environment {
 public:
  void TearDown() override { release_process_caches(); }
};
const ::testing::Environment* const kReleaseCaches =
    ::testing::AddGlobalTestEnvironment(new ReleaseCaches);

}  // namespace
}  // namespace iglic::render
