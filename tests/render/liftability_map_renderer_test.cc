// The liftability map drawn (render/liftability_map_renderer.h): the grid's cells in their
// outcomes' colours where the layout puts them, the best grasps' markers and ranks on the
// grid, the same bytes for the same figure, and PNG, SVG and PDF each well formed, the SVG
// and PDF holding the grid as one image.

#include "iglic/render/liftability_map_renderer.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <variant>

#include "canvas.h"
#include "iglic/core/grasp_plan.h"
#include "render/image_probes.h"
#include "style.h"
#include "support/run_binary.h"

namespace iglic::render {
namespace {

using iglic::testing::run_shell;

ObjectDescription u_shape() {
  return {"U", {{{0, 0}, {4, 0}, {4, 3}, {3, 3}, {3, 1.5}, {1, 1.5}, {1, 3}, {0, 3}}},
          std::nullopt, std::nullopt, {}};
}

struct PlannedFigure {
  GraspPlan plan{};
  figure::LiftabilityMapFigure figure{};
};

PlannedFigure u_shape_map(WantedOutcome want = WantedOutcome::lift) {
  PlanRequest request;
  request.resolution = 60;
  request.want = want;
  PlannedFigure planned;
  planned.plan = plan_grasps(u_shape(), request);
  figure::LiftabilityMapOptions options;
  options.want = want;
  planned.figure = figure::liftability_map_figure(
      std::get<PlacedObject>(place_object(u_shape(), FingerPlacement::ignore)), planned.plan,
      options);
  return planned;
}

PageOptions map_page(double width = kMapPageWidth, double height = kMapPageHeight) {
  PageOptions page;
  page.width = width;
  page.height = height;
  return page;
}

std::uint32_t rgb_of(const Rgb& colour) {
  const auto channel = [](double c) { return static_cast<std::uint32_t>(std::lround(c * 255)); };
  return (channel(colour.red) << 16) | (channel(colour.green) << 8) | channel(colour.blue);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t found = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++found;
  }
  return found;
}

// Decodes PNG bytes with Cairo; null where they are not a PNG.
cairo_surface_t* decode_png(const std::string& bytes) {
  struct Reader {
    const std::string* bytes;
    std::size_t at;
  } reader{&bytes, 0};
  cairo_surface_t* surface = cairo_image_surface_create_from_png_stream(
      [](void* closure, unsigned char* data, unsigned int length) {
        auto* r = static_cast<Reader*>(closure);
        if (r->at + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
        std::copy_n(r->bytes->data() + r->at, length, data);
        r->at += length;
        return CAIRO_STATUS_SUCCESS;
      },
      &reader);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    return nullptr;
  }
  return surface;
}

// The PNG decodes to the page's size in device pixels, at the default page and at scale 2.
TEST(RenderLiftabilityMap, PngDecodesToThePageSize) {
  const PlannedFigure map = u_shape_map();
  for (const double scale : {1.0, 2.0}) {
    PageOptions page = map_page();
    page.scale = scale;
    const RenderResult png = render_liftability_map(map.figure, page, ImageFormat::png);
    ASSERT_EQ(png.error, "");
    cairo_surface_t* surface = decode_png(png.bytes);
    ASSERT_NE(surface, nullptr);
    EXPECT_EQ(cairo_image_surface_get_width(surface), device_pixels(kMapPageWidth, scale));
    EXPECT_EQ(cairo_image_surface_get_height(surface), device_pixels(kMapPageHeight, scale));
    cairo_surface_destroy(surface);
  }
}

// Every cell of the grid is drawn in its outcome's colour (slide's pale grey on the map)
// where the layout's frame and window put it: sampled at each cell's centre, away from the
// vertex lines across the grid and from the markers and their ranks.
TEST(RenderLiftabilityMap, GridCellsHaveTheirOutcomesColours) {
  const PlannedFigure map = u_shape_map();
  const RenderedImage image = render_liftability_map_image(map.figure, map_page());
  const PageLayout& layout = image.layout;
  ASSERT_EQ(layout.window.x1, 60);
  ASSERT_EQ(layout.window.y1, 60);
  // The sixty cells take a whole number of pixels each.
  const double side = layout.frame.x1 - layout.frame.x0;
  EXPECT_EQ(std::fmod(side, 60.0), 0.0);
  const auto near_vertex_line = [&](double cells) {
    for (const figure::MapVertexMark& mark : map.figure.vertices) {
      if (std::abs(mark.at - cells) * side / 60 < 3) return true;
    }
    return false;
  };
  const auto under_marks = [&](double x, double y) {
    const Box point{x - 1, y - 1, x + 1, y + 1};
    for (const Box& box : layout.markers) {
      if (overlaps(grown(box, 1), point)) return true;
    }
    for (const PlacedText& text : layout.plot_labels) {
      if (overlaps(grown(text.box, 1), point)) return true;
    }
    return false;
  };
  std::size_t sampled = 0;
  PerOutcome<std::size_t> seen{};
  for (std::size_t row = 0; row < 60; ++row) {
    for (std::size_t column = 0; column < 60; ++column) {
      const double across = static_cast<double>(column) + 0.5;
      const double up = static_cast<double>(row) + 0.5;
      const double x = layout.x_of(across);
      const double y = layout.y_of(up);
      if (near_vertex_line(across) || near_vertex_line(up) || under_marks(x, y)) continue;
      const Outcome outcome = map.plan.map->at(column, row);
      EXPECT_EQ(pixel(image, static_cast<int>(x), static_cast<int>(y)),
                rgb_of(map_cell_colour(outcome)))
          << "cell " << column << ", " << row << " " << outcome_name(outcome);
      ++sampled;
      ++seen[outcome_index(outcome)];
    }
  }
  EXPECT_GT(sampled, 60U * 60U / 2);
  // Lifting, jamming and sliding cells were all among them.
  for (const Outcome outcome : {Outcome::slide, Outcome::break3, Outcome::break4}) {
    EXPECT_GT(seen[outcome_index(outcome)], 0U) << outcome_name(outcome);
  }
}

// Each best grasp is marked on the grid at its cell's centre and numbered by its rank, the
// ranks' boxes on the grid and apart from each other.
TEST(RenderLiftabilityMap, BestGraspsAreMarkedAndNumbered) {
  const PlannedFigure map = u_shape_map();
  const RenderedImage image = render_liftability_map_image(map.figure, map_page());
  const PageLayout& layout = image.layout;
  ASSERT_EQ(layout.markers.size(), map.figure.grasps.size());
  ASSERT_EQ(layout.plot_labels.size(), map.figure.grasps.size());
  for (std::size_t k = 0; k < map.figure.grasps.size(); ++k) {
    EXPECT_EQ(layout.plot_labels[k].text, std::to_string(k + 1));
    EXPECT_TRUE(contains(layout.frame, layout.plot_labels[k].box)) << k + 1;
    for (std::size_t other = 0; other < k; ++other) {
      EXPECT_FALSE(overlaps(layout.plot_labels[k].box, layout.plot_labels[other].box))
          << k + 1 << " and " << other + 1;
    }
  }
  // The best grasp's ring: white inside a dark outline at its cell's centre.
  const figure::MapGraspMarker& best = map.figure.grasps.front();
  const double x = layout.x_of(static_cast<double>(best.column) + 0.5);
  const double y = layout.y_of(static_cast<double>(best.row) + 0.5);
  EXPECT_LT(darkest_near(image, x, y, 6), 60);
  const Box& ring = layout.markers.back();  // drawn last, the best on top
  EXPECT_NEAR(0.5 * (ring.x0 + ring.x1), x, 1e-9);
  EXPECT_NEAR(0.5 * (ring.y0 + ring.y1), y, 1e-9);
}

// Fifteen best grasps crowded into neighbouring cells of a coarse grid all get their ranks,
// none over another, each on the grid.
TEST(RenderLiftabilityMap, CrowdedGraspsAllGetTheirRanks) {
  PlanRequest request;
  request.resolution = 24;
  request.top = 15;
  const GraspPlan plan = plan_grasps(u_shape(), request);
  ASSERT_EQ(plan.best.size(), 15U);
  const figure::LiftabilityMapFigure figure = figure::liftability_map_figure(
      std::get<PlacedObject>(place_object(u_shape(), FingerPlacement::ignore)), plan);
  const RenderedImage image = render_liftability_map_image(figure, map_page());
  const std::vector<PlacedText>& ranks = image.layout.plot_labels;
  ASSERT_EQ(ranks.size(), 15U);
  for (std::size_t k = 0; k < ranks.size(); ++k) {
    EXPECT_TRUE(contains(image.layout.frame, ranks[k].box)) << ranks[k].text;
    for (std::size_t other = 0; other < k; ++other) {
      EXPECT_FALSE(overlaps(ranks[k].box, ranks[other].box))
          << ranks[k].text << " and " << ranks[other].text;
    }
  }
}

// The same figure and page give the same bytes, PNG and PDF.
TEST(RenderLiftabilityMap, SameFigureSameBytes) {
  const PlannedFigure map = u_shape_map();
  for (const ImageFormat format : {ImageFormat::png, ImageFormat::pdf}) {
    const RenderResult one = render_liftability_map(map.figure, map_page(), format);
    const RenderResult two = render_liftability_map(map.figure, map_page(), format);
    ASSERT_EQ(one.error, "");
    EXPECT_EQ(one.bytes, two.bytes) << image_format_name(format);
  }
}

// The SVG is well-formed XML holding the grid as one embedded image; the PDF is a PDF with
// one image too.
TEST(RenderLiftabilityMap, SvgAndPdfHoldTheGridAsOneImage) {
  const PlannedFigure map = u_shape_map();
  const RenderResult svg = render_liftability_map(map.figure, map_page(), ImageFormat::svg);
  ASSERT_EQ(svg.error, "");
  EXPECT_EQ(count(svg.bytes, "<image"), 1U);
  EXPECT_NE(svg.bytes.find("width=\"1000pt\""), std::string::npos);
  const std::string directory =
      testing::make_scratch_directory("LiftabilityMapSvgAndPdfHoldTheGridAsOneImage");
  const std::string path = directory + "/map.svg";
  testing::write_file(path, svg.bytes);
  std::string output;
  EXPECT_EQ(run_shell("xmllint --noout " + path + " 2>&1", output), 0) << output;

  const RenderResult pdf = render_liftability_map(map.figure, map_page(), ImageFormat::pdf);
  ASSERT_EQ(pdf.error, "");
  EXPECT_EQ(pdf.bytes.rfind("%PDF", 0), 0U);
  EXPECT_EQ(count(pdf.bytes, "/Subtype /Image"), 1U);
}

// A plan with no grasp of the wanted outcome still draws: the grid, no markers, and the
// object alone with its boundary.
TEST(RenderLiftabilityMap, DrawsAPlanWithNoBestGrasp) {
  const PlannedFigure map = u_shape_map(WantedOutcome::lift_clear);
  ASSERT_FALSE(map.figure.best_grasp.has_value());
  const RenderedImage image = render_liftability_map_image(map.figure, map_page());
  EXPECT_TRUE(image.layout.markers.empty());
  EXPECT_EQ(image.width, 1000);
  const RenderResult png = render_liftability_map(map.figure, map_page(), ImageFormat::png);
  EXPECT_EQ(png.error, "");
}

// On the smallest page the grid still fits the page with its axes, the object left out
// for want of room; on a large page all of it grows and stays on the page.
TEST(RenderLiftabilityMap, SmallAndLargePagesKeepTheGridOnThePage) {
  const PlannedFigure map = u_shape_map();
  for (const PageOptions& page : {map_page(kSmallestPage, kSmallestPage), map_page(3000, 1600)}) {
    const RenderedImage image = render_liftability_map_image(map.figure, page);
    const Box whole{0, 0, page.width, page.height};
    EXPECT_TRUE(contains(whole, image.layout.frame)) << page.width;
    for (const Box& box : image.layout.labels) EXPECT_TRUE(contains(whole, box)) << page.width;
  }
}

// The object panel bands the reachable boundary in the best outcome from each point: the
// U's boundary is break3 from most of it, and drawn with its pieces it has far more of
// break3's colour in the panel than drawn without them.
TEST(RenderLiftabilityMap, ObjectPanelBandsTheBoundary) {
  const PlannedFigure map = u_shape_map();
  ASSERT_TRUE(map.figure.best_grasp.has_value());
  std::size_t break3_positions = 0;
  for (const Outcome outcome : map.plan.map->best_from) break3_positions += outcome == Outcome::break3;
  ASSERT_GT(break3_positions, 30U);
  const std::uint32_t blue = rgb_of(outcome_colour(Outcome::break3));
  const auto blue_in_panel = [&](const figure::LiftabilityMapFigure& figure) {
    const RenderedImage image = render_liftability_map_image(figure, map_page());
    const Box& panel = image.layout.labels.back();  // the object panel, drawn last
    EXPECT_GT(panel.x0, image.layout.frame.x1);
    std::size_t count = 0;
    for (int y = static_cast<int>(panel.y0); y < static_cast<int>(panel.y1); ++y) {
      for (int x = static_cast<int>(panel.x0); x < static_cast<int>(panel.x1); ++x) {
        count += pixel(image, x, y) == blue;
      }
    }
    return count;
  };
  figure::LiftabilityMapFigure unbanded = map.figure;
  unbanded.boundary.clear();
  // Three edges of height 1.5 to 3 banded 5 pixels wide, at some 60 pixels a length unit.
  EXPECT_GT(blue_in_panel(map.figure), blue_in_panel(unbanded) + 1000);
}

// The object is drawn beside the grid on the default page of every figure, 800 by 600, as
// on the map's own; on the smallest page the grid keeps the room and the object is left out.
TEST(RenderLiftabilityMap, ObjectIsBesideTheGridWhereItHasRoom) {
  const PlannedFigure map = u_shape_map();
  const std::uint32_t fill = rgb_of(kObjectFill);
  const auto object_pixels = [&](const PageOptions& page) {
    const RenderedImage image = render_liftability_map_image(map.figure, page);
    std::size_t count = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = static_cast<int>(image.layout.frame.x1) + 1; x < image.width; ++x) {
        count += pixel(image, x, y) == fill;
      }
    }
    return count;
  };
  // The U's fill takes some 15,000 pixels on the map's page and 5,000 on 800 by 600; on the
  // smallest page a few of the grid's antialiased edges may have the fill's grey.
  EXPECT_GT(object_pixels(map_page()), 10000U);
  EXPECT_GT(object_pixels(map_page(800, 600)), 3000U);
  EXPECT_LT(object_pixels(map_page(kSmallestPage, kSmallestPage)), 50U);
}

// The map's slide stays apart from jam, the lightest outcome, and from the page in
// greyscale, so that the grid reads in print.
TEST(RenderLiftabilityMap, SlideIsLighterThanEveryOutcomeInGreyscale) {
  for (const Outcome outcome : kAllOutcomes) {
    if (outcome == Outcome::slide) continue;
    EXPECT_GE(lightness(kMapSlide) - lightness(map_cell_colour(outcome)), kMapSlideLightnessStep)
        << outcome_name(outcome);
  }
  EXPECT_LT(lightness(kMapSlide), lightness(kWhite));
}

}  // namespace
}  // namespace iglic::render
