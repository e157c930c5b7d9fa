// The grasp diagram drawn (render/object_diagram_renderer.h): the same bytes for the same
// diagram, the object at one scale in x and y where its coordinates put it, the arrows'
// tips where the forces point, everything on the page, no label over another, and the
// chart panel on the right unless it is turned off.

#include "iglic/render/object_diagram_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "canvas.h"
#include "object_diagram_painter.h"
#include "figure/diagram_fixtures.h"
#include "iglic/core/angles.h"
#include "render/image_probes.h"
#include "style.h"

namespace iglic::render {
namespace {

using test::diagram_of;

PageOptions page_of(double width, double height) {
  PageOptions page;
  page.width = width;
  page.height = height;
  return page;
}

// The diagrams of the paper's objects, a jam, a slide and three fingers.
std::vector<figure::ObjectDiagram> sample_diagrams() {
  const ObjectDescription sliding = test::sliding_block();
  ObjectDescription warned = test::paper_p2();
  warned.fingers[1].where = EdgePosition{5, 0.97};
  return {diagram_of(test::paper_p1()),      diagram_of(test::paper_p2()),
          diagram_of(test::trapezoid()),     diagram_of(sliding),
          diagram_of(test::undercut(false)), diagram_of(test::undercut(true)),
          diagram_of(warned)};
}

// P1 with nothing but its geometry, so that pixels are the object's and its arrows' only.
figure::ObjectDiagram bare_p1() {
  figure::ObjectDiagramOptions options;
  options.chart_panel = false;
  options.title = "";
  figure::ObjectDiagram diagram = diagram_of(test::paper_p1(), options);
  diagram.labels.clear();
  diagram.notes.clear();
  diagram.motion.caption.clear();
  return diagram;
}

// The same diagram and page give the same bytes, PNG and PDF, within one process (SVG ids
// count on per process, so its bytes repeat from run to run, as the golden outputs check).
TEST(RenderObjectDiagram, SameDiagramSameBytes) {
  const figure::ObjectDiagram diagram = diagram_of(test::undercut(true));
  for (const ImageFormat format : {ImageFormat::png, ImageFormat::pdf}) {
    const RenderResult first = render_object_diagram(diagram, {}, format);
    const RenderResult second = render_object_diagram(diagram, {}, format);
    ASSERT_EQ(first.error, "") << image_format_name(format);
    EXPECT_FALSE(first.bytes.empty());
    EXPECT_TRUE(first.bytes == second.bytes) << image_format_name(format);
  }
}

// x and y have one scale, so the object keeps its shape: P1's 4 by 5 block spans 4 and 5
// times that scale, its top above its base (y up), and its outline is dark exactly at the
// pixels its vertices map to.
TEST(RenderObjectDiagram, VerticesMapToTheirPixelsAtOneScale) {
  const figure::ObjectDiagram diagram = bare_p1();
  for (const PageOptions& page : {page_of(800, 600), page_of(400, 300), page_of(1000, 400)}) {
    const RenderedImage image = render_object_diagram_image(diagram, page);
    const PageLayout& layout = image.layout;
    const double across = (layout.frame.x1 - layout.frame.x0) / (layout.window.x1 - layout.window.x0);
    const double up = (layout.frame.y1 - layout.frame.y0) / (layout.window.y1 - layout.window.y0);
    EXPECT_NEAR(across, up, 1e-9 * across);
    EXPECT_NEAR(layout.x_of(4) - layout.x_of(0), 4 * across, 1e-9 * across);
    EXPECT_NEAR(layout.y_of(0) - layout.y_of(5), 5 * across, 1e-9 * across);
    for (const PlanarPoint& v : diagram.polygon.vertices) {
      if (v.y == diagram.support_height) continue;  // under the support contacts' discs
      EXPECT_LT(darkest_near(image, layout.x_of(v.x), layout.y_of(v.y), 1), 90)
          << page.width << ": " << v.x << ", " << v.y;
    }
    // The middle of the cut corner's edge is on the outline; a little inside is the fill.
    const double x = layout.x_of(1.0);
    const double y = layout.y_of(4.0);
    EXPECT_LT(darkest_near(image, x, y, 1), 90);
    EXPECT_EQ(pixel(image, static_cast<int>(x + 0.3 * across), static_cast<int>(y + 0.1 * across)),
              0xECECECU);
  }
}

// Each force's arrowhead ends where the force points: dark just short of the tip along the
// arrow, and no darker than the line of action beyond it.
TEST(RenderObjectDiagram, ArrowTipsAreWhereTheForcesPoint) {
  const figure::ObjectDiagram diagram = bare_p1();
  const RenderedImage image = render_object_diagram_image(diagram, {});
  const PageLayout& layout = image.layout;
  for (const figure::DiagramFinger& finger : diagram.fingers) {
    ASSERT_TRUE(finger.force);
    const double tip_x = layout.x_of(finger.force->tip.x);
    const double tip_y = layout.y_of(finger.force->tip.y);
    // Along the arrow on the page: y runs down.
    const double ux = std::cos(finger.normal_angle);
    const double uy = -std::sin(finger.normal_angle);
    EXPECT_LT(darkest_near(image, tip_x - 3 * ux, tip_y - 3 * uy, 0), 60);
    // Beside the head's base: the head is wider than the shaft.
    const double bx = tip_x - 10 * ux - 3 * uy;
    const double by = tip_y - 10 * uy + 3 * ux;
    EXPECT_LT(darkest_near(image, bx, by, 0), 100);
    // Beyond the tip, off the line of action: the object's fill or the page.
    EXPECT_GT(darkest_near(image, tip_x + 6 * ux - 4 * uy, tip_y + 6 * uy + 4 * ux, 1), 200);
  }
}

// Nothing is drawn outside the page: a border of white all round at every size, and every
// label, the frame and the window's corners on the page.
TEST(RenderObjectDiagram, NothingIsDrawnOutsideThePage) {
  for (const figure::ObjectDiagram& diagram : sample_diagrams()) {
    for (const PageOptions& page : {page_of(400, 300), page_of(800, 600), page_of(300, 600)}) {
      const RenderedImage image = render_object_diagram_image(diagram, page);
      int stray = 0;
      for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
          const bool border = x < 3 || y < 3 || x >= image.width - 3 || y >= image.height - 3;
          if (border && pixel(image, x, y) != 0xFFFFFFU) ++stray;
        }
      }
      EXPECT_EQ(stray, 0) << diagram.title << " at " << page.width;
      const Box whole{0, 0, page.width, page.height};
      EXPECT_TRUE(contains(whole, image.layout.frame));
      for (const Box& box : image.layout.labels) EXPECT_TRUE(contains(whole, box));
    }
  }
}

// No two labels overlap, at any page size: names on the object, the caption and notes,
// the title, the chart panel and the key.
TEST(RenderObjectDiagram, LabelsDoNotOverlap) {
  for (const figure::ObjectDiagram& diagram : sample_diagrams()) {
    for (const PageOptions& page : {page_of(400, 300), page_of(800, 600), page_of(1600, 1200)}) {
      const PageLayout layout = render_object_diagram_image(diagram, page).layout;
      for (std::size_t i = 0; i < layout.labels.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          EXPECT_FALSE(overlaps(layout.labels[i], layout.labels[j]))
              << diagram.title << " at " << page.width << ": labels " << i << " and " << j;
        }
      }
    }
  }
}

// At 800 by 600 every name finds a place near the point it names.
TEST(RenderObjectDiagram, EveryNameIsPlacedNearItsPoint) {
  for (const figure::ObjectDiagram& diagram : sample_diagrams()) {
    const PageLayout layout = render_object_diagram_image(diagram, {}).layout;
    for (const figure::DiagramLabel& label : diagram.labels) {
      const double x = layout.x_of(label.anchor.x);
      const double y = layout.y_of(label.anchor.y);
      const bool near = std::any_of(layout.labels.begin(), layout.labels.end(), [&](const Box& b) {
        const double dx = std::max({b.x0 - x, 0.0, x - b.x1});
        const double dy = std::max({b.y0 - y, 0.0, y - b.y1});
        return std::hypot(dx, dy) < 60;
      });
      EXPECT_TRUE(near) << diagram.title << ": " << label.text;
    }
  }
}

// A finger's name too long for any place near its contact is shortened to its role, so
// that every finger is named even on a small page.
TEST(RenderObjectDiagram, LongFingerNamesShortenRatherThanVanish) {
  ObjectDescription object = test::rectangle();
  object.fingers[0].name = "the right-hand thumb of the gripper on the second arm";
  object.fingers[1].name = "the left-hand index finger of the gripper on the first arm";
  const figure::ObjectDiagram diagram = diagram_of(object);
  for (const PageOptions& page : {page_of(400, 300), page_of(300, 600)}) {
    const PageLayout layout = render_object_diagram_image(diagram, page).layout;
    for (const figure::DiagramFinger& finger : diagram.fingers) {
      const double x = layout.x_of(finger.contact.x);
      const double y = layout.y_of(finger.contact.y);
      const bool named = std::any_of(layout.labels.begin(), layout.labels.end(), [&](const Box& b) {
        const double dx = std::max({b.x0 - x, 0.0, x - b.x1});
        const double dy = std::max({b.y0 - y, 0.0, y - b.y1});
        return std::hypot(dx, dy) < 40;
      });
      EXPECT_TRUE(named) << "finger " << finger.index << " at " << page.width;
    }
  }
}

// An octagon held by eight fingers, seven of them with names too long for a place beside
// their contacts.
ObjectDescription eight_long_names() {
  ObjectDescription object{"eight-long-names",
                           {{{1, 0}, {3, 0}, {4, 1}, {4, 2}, {3, 3}, {1, 3}, {0, 2}, {0, 1}}},
                           std::nullopt,
                           std::nullopt,
                           {}};
  for (std::size_t edge = 1; edge <= 7; ++edge) {
    object.fingers.push_back(
        {EdgePosition{edge, 0.5}, "finger number " + std::to_string(edge) + " with a long name",
         std::nullopt});
  }
  object.fingers.push_back({EdgePosition{3, 0.2}, "extra", std::nullopt});
  return object;
}

// The diagram's labels as the painter placed them.
std::vector<PlacedDiagramLabel> placed_labels(const figure::ObjectDiagram& diagram,
                                              const PageOptions& page, PageLayout& layout) {
  std::vector<PlacedDiagramLabel> placed;
  layout = render_page_image(page, [&](Canvas& canvas) {
             return paint_object_diagram(canvas, diagram, page, &placed);
           }).layout;
  return placed;
}

// A short name that fits beside its contact is shown in full, "finger 1 (top)", not cut
// to "finger 1": on a tilted block whose fingers push across its slanting sides, and in a
// U whose fingers sit in and beside its slot.
TEST(RenderObjectDiagram, ShortFingerNamesAreShownInFull) {
  const ObjectDescription tilt{"tilt",
                               {{{0, 0}, {4, 1}, {3, 4}, {-1, 3}}},
                               std::nullopt,
                               std::size_t{1},
                               {{EdgePosition{2, 0.5}, "top", std::nullopt},
                                {EdgePosition{0, 0.5}, "bottom", std::nullopt}}};
  const ObjectDescription slot{"U",
                               {{{0, 0}, {5, 0}, {5, 4}, {4, 4}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}},
                               std::nullopt,
                               std::nullopt,
                               {{EdgePosition{3, 0.5}, "in", std::nullopt},
                                {EdgePosition{7, 0.3}, "out", std::nullopt},
                                {EdgePosition{5, 0.7}, "", std::nullopt}}};
  for (const ObjectDescription& object : {tilt, slot}) {
    const figure::ObjectDiagram diagram = diagram_of(object);
    PageLayout layout;
    const std::vector<PlacedDiagramLabel> placed = placed_labels(diagram, page_of(800, 600), layout);
    for (const std::string& expected :
         object.name == "tilt"
             ? std::vector<std::string>{"finger 1 (top)", "finger 2 (bottom)"}
             : std::vector<std::string>{"finger 0 (in)", "finger 1 (out)", "finger 2"}) {
      const bool shown = std::any_of(placed.begin(), placed.end(),
                                     [&](const auto& label) { return label.text == expected; });
      EXPECT_TRUE(shown) << object.name << ": " << expected;
    }
  }
}

// On tall, short, small and nominal pages, with two, three and eight fingers, the key
// explains every symbol drawn (no entry left out for want of room, and P's entries wherever
// the chart is drawn), and no text runs past the page's edge: the key goes beside the chart
// on a short page, under it where the column beside it is too narrow, and the chart's note
// gives way to it.
TEST(RenderObjectDiagram, KeyExplainsEverySymbolAndNothingIsClipped) {
  ObjectDescription octagon{"oct8",
                            {{{1, 0}, {2, 0}, {3, 1}, {3, 2}, {2, 3}, {1, 3}, {0, 2}, {0, 1}}},
                            std::nullopt,
                            std::nullopt,
                            {}};
  for (std::size_t edge = 1; edge <= 7; ++edge) {
    octagon.fingers.push_back({EdgePosition{edge, 0.5}, "", std::nullopt});
  }
  octagon.fingers.push_back({EdgePosition{2, 0.2}, "", std::nullopt});
  const ObjectDescription slot{"U",
                               {{{0, 0}, {5, 0}, {5, 4}, {4, 4}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}},
                               std::nullopt,
                               std::nullopt,
                               {{EdgePosition{3, 0.5}, "in", std::nullopt},
                                {EdgePosition{7, 0.3}, "out", std::nullopt},
                                {EdgePosition{5, 0.7}, "", std::nullopt}}};
  for (const ObjectDescription& object : {test::paper_p1(), slot, octagon}) {
    const figure::ObjectDiagram diagram = diagram_of(object);
    for (const PageOptions& page :
         {page_of(300, 900), page_of(1000, 250), page_of(400, 300), page_of(800, 600),
          page_of(200, 650)}) {
      const std::string where = object.name + " at " + std::to_string(int(page.width)) + "x" +
                                std::to_string(int(page.height));
      DiagramKeyReport key;
      const PageLayout layout = render_page_image(page, [&](Canvas& canvas) {
                                  return paint_object_diagram(canvas, diagram, page, nullptr, &key);
                                }).layout;
      EXPECT_FALSE(key.shown.empty()) << where;
      EXPECT_TRUE(key.left_out.empty()) << where << ": " << key.left_out.front();
      if (key.chart_shown && diagram.chart && !diagram.chart->markers.empty()) {
        const bool explains_p = std::any_of(key.shown.begin(), key.shown.end(), [](const auto& s) {
          return s.rfind("P", 0) == 0;
        });
        EXPECT_TRUE(explains_p) << where;
      }
      for (const Box& box : layout.labels) {
        EXPECT_GE(box.x0, -0.5) << where;
        EXPECT_GE(box.y0, -0.5) << where;
        EXPECT_LE(box.x1, page.width + 0.5) << where;
        EXPECT_LE(box.y1, page.height + 0.5) << where;
      }
    }
  }
}

// Boxes of half-width `half` along the page segment from a to b, every 2 units.
void sample_segment(std::vector<Box>& boxes, double ax, double ay, double bx, double by,
                    double half) {
  const int steps = std::max(1, static_cast<int>(std::hypot(bx - ax, by - ay) / 2));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const double x = ax + t * (bx - ax);
    const double y = ay + t * (by - ay);
    boxes.push_back({x - half, y - half, x + half, y + half});
  }
}

// Each finger's name sits next to its contact, or is joined to it by a leader line from
// the contact's marker to the name's box, and covers neither the object's outline nor an
// arrow: long names shorten to "finger i" rather than run across the drawing.
TEST(RenderObjectDiagram, FingerNamesSitByTheirContactsOffTheOutlineAndArrows) {
  ObjectDescription two = test::paper_p1();
  two.fingers[0].name = "the extremely long thumb finger name here";
  two.fingers[1].name = "index finger with a long name too";
  for (const ObjectDescription& object : {eight_long_names(), two}) {
    const figure::ObjectDiagram diagram = diagram_of(object);
    for (const PageOptions& page : {page_of(800, 600), page_of(300, 900), page_of(400, 300)}) {
      PageLayout layout;
      const std::vector<PlacedDiagramLabel> placed = placed_labels(diagram, page, layout);
      const auto x_of = [&](PlanarPoint p) { return layout.x_of(p.x); };
      const auto y_of = [&](PlanarPoint p) { return layout.y_of(p.y); };
      std::vector<Box> outline;
      const auto& v = diagram.polygon.vertices;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const PlanarPoint a = v[i];
        const PlanarPoint b = v[(i + 1) % v.size()];
        sample_segment(outline, x_of(a), y_of(a), x_of(b), y_of(b), 0.5);
      }
      std::vector<Box> arrows;
      std::vector<figure::Arrow> drawn{diagram.weight};
      for (const figure::DiagramFinger& finger : diagram.fingers) {
        if (finger.force) drawn.push_back(*finger.force);
      }
      if (diagram.motion.translation) drawn.push_back(*diagram.motion.translation);
      for (const figure::Arrow& arrow : drawn) {
        sample_segment(arrows, x_of(arrow.tail), y_of(arrow.tail), x_of(arrow.tip),
                       y_of(arrow.tip), 0.5);
      }
      for (const figure::DiagramFinger& finger : diagram.fingers) {
        const std::string where = object.name + " finger " + std::to_string(finger.index) +
                                  " at " + std::to_string(page.width);
        const auto name = std::find_if(placed.begin(), placed.end(), [&](const auto& label) {
          return label.label == finger.index;
        });
        ASSERT_NE(name, placed.end()) << where;
        const Box& box = name->box;
        for (const Box& line : outline) EXPECT_FALSE(overlaps(box, line)) << where << " outline";
        for (const Box& line : arrows) EXPECT_FALSE(overlaps(box, line)) << where << " arrow";
        const double x = x_of(finger.contact);
        const double y = y_of(finger.contact);
        const double gap = std::hypot(x - std::clamp(x, box.x0, box.x1),
                                      y - std::clamp(y, box.y0, box.y1));
        if (gap <= 16) continue;
        // A leader from the marker's rim to the box.
        EXPECT_LT(std::hypot(name->leader_from.x - x, name->leader_from.y - y), 6) << where;
        EXPECT_NEAR(std::clamp(name->leader_to.x, box.x0, box.x1), name->leader_to.x, 1e-9);
        EXPECT_NEAR(std::clamp(name->leader_to.y, box.y0, box.y1), name->leader_to.y, 1e-9);
        EXPECT_GT(std::hypot(name->leader_to.x - x, name->leader_to.y - y), 10) << where;
      }
    }
  }
}

// The support contacts differ by fill, not colour alone: P1's contact 3 stays (filled,
// dark at its centre) and contact 4 breaks (hollow, white at its centre).
TEST(RenderObjectDiagram, ContactsThatStayAreFilledAndThoseThatBreakHollow) {
  const figure::ObjectDiagram diagram = bare_p1();
  const RenderedImage image = render_object_diagram_image(diagram, {});
  const PlanarPoint three = diagram.contacts[0].point;
  const PlanarPoint four = diagram.contacts[1].point;
  EXPECT_LT(brightness(pixel(image, static_cast<int>(image.layout.x_of(three.x)),
                             static_cast<int>(image.layout.y_of(three.y)))),
            60);
  EXPECT_EQ(pixel(image, static_cast<int>(image.layout.x_of(four.x)),
                  static_cast<int>(image.layout.y_of(four.y)) - 1),
            0xFFFFFFU);
}

// A contact that breaks stays hollow where a finger's dot lies on it (a plate 100 wide and
// 0.5 high, its fingers at its ends), and contacts 3 and 4 of a rod 0.5 wide and 100 high,
// closer on the page than a disc is wide, are drawn side by side: 3, which breaks, hollow
// on the left, 4 filled on the right.
TEST(RenderObjectDiagram, SupportContactsStayVisibleUnderFingersAndEachOther) {
  const auto rectangle_of = [](const char* name, double width, double height) {
    return ObjectDescription{name,
                             {{{0, 0}, {width, 0}, {width, height}, {0, height}}},
                             std::nullopt,
                             std::nullopt,
                             {{EdgePosition{1, 0.3}, "", std::nullopt},
                              {EdgePosition{3, 0.5}, "", std::nullopt}}};
  };
  const figure::ObjectDiagram plate = diagram_of(rectangle_of("flat", 100, 0.5));
  ASSERT_EQ(plate.contacts[0].fate, figure::ContactFate::breaks);
  const RenderedImage flat = render_object_diagram_image(plate, {});
  EXPECT_GT(darkest_near(flat, flat.layout.x_of(0), flat.layout.y_of(0), 1), 200);

  const figure::ObjectDiagram rod = diagram_of(rectangle_of("tall", 0.5, 100));
  ASSERT_EQ(rod.contacts[0].fate, figure::ContactFate::breaks);
  ASSERT_EQ(rod.contacts[1].fate, figure::ContactFate::stays);
  const RenderedImage tall = render_object_diagram_image(rod, {});
  const double middle = 0.5 * (tall.layout.x_of(0) + tall.layout.x_of(0.5));
  const double y = tall.layout.y_of(0);
  const double apart = kSupportContactRadius + 0.5 * kDiagramMarkerOutlineWidth;
  EXPECT_GT(darkest_near(tall, middle - apart, y, 1), 200);
  EXPECT_LT(darkest_near(tall, middle + apart, y, 1), 90);
}

// On the smallest page (200 by 200) the chart panel is left out, so that the object stays
// large enough to read: its frame spans most of the page's width or a third of its
// height, and the outline is drawn at its vertices (where no name lies over it); every
// label stays on the page.
TEST(RenderObjectDiagram, SmallestPageDrawsTheObjectWithoutThePanel) {
  for (const ObjectDescription& object : {test::paper_p1(), test::paper_p2()}) {
    const figure::ObjectDiagram diagram = diagram_of(object);
    figure::ObjectDiagram unnamed = diagram;
    unnamed.labels.clear();
    const RenderedImage image = render_object_diagram_image(unnamed, page_of(200, 200));
    const PageLayout layout = render_object_diagram_image(diagram, page_of(200, 200)).layout;
    const double width = layout.frame.x1 - layout.frame.x0;
    const double height = layout.frame.y1 - layout.frame.y0;
    EXPECT_TRUE(width >= 100 || height >= 60) << object.name << ": " << width << " by " << height;
    for (const PlanarPoint& v : diagram.polygon.vertices) {
      if (v.y == diagram.support_height) continue;
      EXPECT_LT(darkest_near(image, image.layout.x_of(v.x), image.layout.y_of(v.y), 1), 120)
          << object.name;
    }
    for (const Box& box : layout.labels) {
      EXPECT_TRUE(contains(Box{0, 0, 200, 200}, box)) << object.name;
      EXPECT_LT(box.x1, 195) << object.name;  // no panel's text at the right edge
    }
  }
}

// The chart panel takes the right third of the page; without it the object has the whole
// width.
TEST(RenderObjectDiagram, ChartPanelTakesTheRightThird) {
  const PageLayout with = render_object_diagram_image(diagram_of(test::paper_p1()), {}).layout;
  EXPECT_LT(with.frame.x1, 800 * 0.7);
  const bool panel = std::any_of(with.labels.begin(), with.labels.end(), [](const Box& box) {
    return box.x0 > 800 * 0.6 && box.y1 - box.y0 > 150;  // the chart's square with its ticks
  });
  EXPECT_TRUE(panel);
  figure::ObjectDiagramOptions off;
  off.chart_panel = false;
  const PageLayout without = render_object_diagram_image(diagram_of(test::paper_p1(), off), {}).layout;
  EXPECT_GT(without.frame.x1, 800 * 0.9);
}

// On a page much taller than wide the panel goes under the caption, the chart at its left
// and the key beside it, so that the object has the page's width; nothing overlaps.
TEST(RenderObjectDiagram, PortraitPagePutsThePanelUnderTheCaption) {
  const figure::ObjectDiagram diagram = diagram_of(test::undercut(true));
  const PageLayout layout = render_object_diagram_image(diagram, page_of(400, 900)).layout;
  EXPECT_GT(layout.frame.x1, 400 * 0.8);
  const auto chart = std::find_if(layout.labels.begin(), layout.labels.end(), [&](const Box& box) {
    return box.y0 > layout.frame.y1 && box.x1 < 400 * 0.6 && box.y1 - box.y0 > 150;
  });
  ASSERT_NE(chart, layout.labels.end());
  const auto beside_the_chart = [&](const Box& b) {
    return b.x0 > chart->x1 && b.y0 < chart->y1 && b.y1 > chart->y0;
  };
  const bool key_beside = std::any_of(layout.labels.begin(), layout.labels.end(), beside_the_chart);
  EXPECT_TRUE(key_beside);
  for (std::size_t i = 0; i < layout.labels.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(overlaps(layout.labels[i], layout.labels[j]));
  }
}

// The caption is on the page, under the drawing, at every page size, with its outcome's words.
TEST(RenderObjectDiagram, CaptionLiesOnThePageUnderTheDrawing) {
  for (const figure::ObjectDiagram& diagram : sample_diagrams()) {
    for (const PageOptions& page : {page_of(400, 300), page_of(800, 600), page_of(400, 900)}) {
      const PageLayout layout = render_object_diagram_image(diagram, page).layout;
      const Box whole{0, 0, page.width, page.height};
      // The caption is the first text drawn under the drawing at the page's left margin.
      const auto under_the_drawing = [&](const Box& b) {
        return b.y0 >= layout.frame.y1 && b.x0 < 20;
      };
      const auto caption =
          std::find_if(layout.labels.begin(), layout.labels.end(), under_the_drawing);
      ASSERT_NE(caption, layout.labels.end()) << diagram.title << " at " << page.width;
      EXPECT_TRUE(contains(whole, *caption)) << diagram.title << " at " << page.width;
    }
  }
}

// Every coloured pixel has the hue of a colour of Okabe and Ito's palette (the outcomes'
// and the warning's), blended with white or grey by antialiasing at most: no colour outside
// the colour-blind-safe palette is drawn. Where two curves of different colours cross (the
// pairs' curves C of three fingers), a few antialiased pixels blend the two.
TEST(RenderObjectDiagram, ColoursComeFromTheColourBlindSafePalette) {
  const auto hue_of = [](std::uint32_t rgb, double& saturation) {
    const double r = ((rgb >> 16) & 0xffU) / 255.0;
    const double g = ((rgb >> 8) & 0xffU) / 255.0;
    const double b = (rgb & 0xffU) / 255.0;
    const double high = std::max({r, g, b});
    const double low = std::min({r, g, b});
    saturation = high - low;
    if (saturation == 0) return 0.0;
    double hue = high == r ? std::fmod((g - b) / saturation, 6.0)
                 : high == g ? (b - r) / saturation + 2
                             : (r - g) / saturation + 4;
    hue *= 60;
    return hue < 0 ? hue + 360 : hue;
  };
  const auto as_hex = [](const Rgb& c) {
    return (static_cast<std::uint32_t>(std::lround(c.red * 255)) << 16) |
           (static_cast<std::uint32_t>(std::lround(c.green * 255)) << 8) |
           static_cast<std::uint32_t>(std::lround(c.blue * 255));
  };
  std::vector<double> palette_hues;
  std::vector<Rgb> palette{kWarning};
  for (const Outcome outcome : kAllOutcomes) palette.push_back(outcome_colour(outcome));
  for (const Rgb& colour : palette) {
    double saturation = 0;
    const double hue = hue_of(as_hex(colour), saturation);
    if (saturation > 0.1) palette_hues.push_back(hue);
  }
  constexpr double kHueReach = 14;       // degrees: antialiasing's rounding on pale blends
  constexpr double kGreyish = 24 / 255.0;  // saturations below this read as grey
  constexpr int kCrossingPixels = 16;
  for (const figure::ObjectDiagram& diagram : sample_diagrams()) {
    const RenderedImage image = render_object_diagram_image(diagram, {});
    int strays = 0;
    for (const std::uint32_t rgb : image.rgb) {
      double saturation = 0;
      const double hue = hue_of(rgb, saturation);
      if (saturation < kGreyish) continue;
      const bool known = std::any_of(palette_hues.begin(), palette_hues.end(), [&](double h) {
        const double apart = std::abs(hue - h);
        return std::min(apart, 360 - apart) <= kHueReach;
      });
      if (!known) ++strays;
    }
    EXPECT_LE(strays, diagram.multi_finger ? kCrossingPixels : 0) << diagram.title;
  }
}

// A page larger than 800 by 600 draws the same picture larger, text and all: at twice the
// size every box is twice as large.
TEST(RenderObjectDiagram, LargerPageDrawsTheSamePictureLarger) {
  const figure::ObjectDiagram diagram = diagram_of(test::paper_p2());
  const PageLayout nominal = render_object_diagram_image(diagram, {}).layout;
  const PageLayout large = render_object_diagram_image(diagram, page_of(1600, 1200)).layout;
  EXPECT_NEAR(large.frame.x0, 2 * nominal.frame.x0, 1e-9);
  EXPECT_NEAR(large.frame.y1, 2 * nominal.frame.y1, 1e-9);
  ASSERT_EQ(large.labels.size(), nominal.labels.size());
  for (std::size_t i = 0; i < large.labels.size(); ++i) {
    EXPECT_NEAR(large.labels[i].x1, 2 * nominal.labels[i].x1, 1e-9) << i;
  }
  EXPECT_DOUBLE_EQ(large.window.x0, nominal.window.x0);
}

}  // namespace
}  // namespace iglic::render
