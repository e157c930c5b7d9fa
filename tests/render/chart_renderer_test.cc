// The Cairo renderer (render/chart_renderer.h): the chart drawn where the mechanics says,
// and the same picture in PNG, SVG and PDF.

#include "iglic/render/chart_renderer.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <cstdlib>
#include <string>

#include "iglic/core/angles.h"
#include "render/image_probes.h"
#include "support/run_binary.h"

namespace iglic::render {
namespace {

using iglic::testing::run_shell;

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

figure::Chart paper_grasps_chart() {
  figure::ChartBuilder builder;
  builder.add_grasp("P1 (16)", {kPi, -0.25 * kPi, -0.75, -0.5});
  builder.add_grasp("P2 (17)", {7 * kPi / 6, 0.25 * kPi, 0.7, -0.5});
  builder.add_grasp("level", {kPi, 0.0, 0.0, -0.5});
  builder.add_grasp("outside", {kPi / 3, 0.0, 0.5, -0.5});
  builder.add_grasp("both", {0.75 * kPi, 0.0, 0.5, std::nullopt});
  figure::ChartOptions options;
  options.title = "The paper's grasps";
  return std::move(builder).finish(options);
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
