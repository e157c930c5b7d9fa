// The liftability map's figure (figure/liftability_map_figure.h): the grid is the plan's
// map, the axes mark the vertices and number the arc length where the reachable boundary
// puts them, the best grasps are marked in rank order where the plan puts them, and the
// reachable boundary is cut into pieces coloured by the best outcome through each point.

#include "iglic/figure/liftability_map_figure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "iglic/core/boundary_path.h"
#include "iglic/core/grasp_plan.h"
#include "iglic/core/number_format.h"

namespace iglic::figure {
namespace {

// A U standing on its base (edge 0), its slot 2 wide and 1.5 deep: one reachable stretch,
// from vertex 1 round to vertex 0, 13 long of a perimeter of 17.
ObjectDescription u_shape() {
  return {"U", {{{0, 0}, {4, 0}, {4, 3}, {3, 3}, {3, 1.5}, {1, 1.5}, {1, 3}, {0, 3}}},
          std::nullopt, std::nullopt, {}};
}

// An arch standing on its two feet: two reachable stretches, under the arch from vertex 1
// to vertex 4 (5 long) and round the outside from vertex 5 to vertex 0 (10 long).
ObjectDescription arch() {
  return {"arch", {{{0, 0}, {1, 0}, {1, 1.5}, {3, 1.5}, {3, 0}, {4, 0}, {4, 3}, {0, 3}}},
          std::nullopt, std::nullopt, {}};
}

PlacedObject placed(const ObjectDescription& description) {
  return std::get<PlacedObject>(place_object(description, FingerPlacement::ignore));
}

GraspPlan plan_of(const ObjectDescription& description, WantedOutcome want = WantedOutcome::lift,
                  std::size_t resolution = 60) {
  PlanRequest request;
  request.want = want;
  request.resolution = resolution;
  return plan_grasps(description, request);
}

LiftabilityMapFigure figure_of(const ObjectDescription& description,
                               WantedOutcome want = WantedOutcome::lift) {
  LiftabilityMapOptions options;
  options.want = want;
  return liftability_map_figure(placed(description), plan_of(description, want), options);
}

// Positions along an axis are compared to within rounding of a few operations on lengths
// of order 10 scaled to 60 cells.
constexpr double kAxisTolerance = 1e-9;

// The grid is the plan's map, cell for cell: n by n, finger 1 across and finger 2 up.
TEST(LiftabilityMapFigure, GridIsThePlansMap) {
  const GraspPlan plan = plan_of(u_shape());
  const LiftabilityMapFigure figure =
      liftability_map_figure(placed(u_shape()), plan, LiftabilityMapOptions{});
  ASSERT_EQ(figure.cells, 60U);
  ASSERT_EQ(figure.outcomes.size(), 60U * 60U);
  for (std::size_t row = 0; row < 60; ++row) {
    for (std::size_t column = 0; column < 60; ++column) {
      EXPECT_EQ(figure.at(column, row), plan.map->at(column, row)) << column << ", " << row;
    }
  }
}

// Every vertex of the U's reachable boundary is marked where its arc length from vertex 1
// (where the stretch begins) puts it, as a share of the stretch's 13: the edges are 3, 1,
// 1.5, 2, 1.5, 1 and 3 long. Only the ends, vertices 1 and 0, rest on the support.
TEST(LiftabilityMapFigure, VerticesAreMarkedWhereTheyLieAlongTheAxis) {
  const LiftabilityMapFigure figure = figure_of(u_shape());
  const std::vector<std::size_t> vertices{1, 2, 3, 4, 5, 6, 7, 0};
  const std::vector<double> from_start{0, 3, 4, 5.5, 7.5, 9, 10, 13};
  ASSERT_EQ(figure.vertices.size(), vertices.size());
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const MapVertexMark& mark = figure.vertices[k];
    ASSERT_EQ(mark.vertices, std::vector<std::size_t>{vertices[k]});
    EXPECT_NEAR(mark.at, from_start[k] / 13 * 60, kAxisTolerance) << mark.text;
    EXPECT_EQ(mark.text, std::string("v").append(std::to_string(vertices[k])));
    EXPECT_EQ(mark.on_support, k == 0 || k + 1 == vertices.size()) << mark.text;
  }
}

// Where one reachable stretch ends and the next begins, the arch's feet, the one mark
// names both vertices; the stretches follow each other along the axis.
TEST(LiftabilityMapFigure, StretchesMeetAtAMarkNamingBothEnds) {
  const LiftabilityMapFigure figure = figure_of(arch());
  bool found = false;
  for (const MapVertexMark& mark : figure.vertices) {
    if (mark.vertices.size() != 2) continue;
    found = true;
    EXPECT_EQ(mark.vertices, (std::vector<std::size_t>{4, 5}));
    EXPECT_EQ(mark.text, "v4 | v5");
    EXPECT_TRUE(mark.on_support);
    EXPECT_NEAR(mark.at, 5.0 / 15 * 60, kAxisTolerance);
  }
  EXPECT_TRUE(found);
}

// The numbers along the axis are the arc length from vertex 0 at their places, at round
// steps, and agree with map_axis_position.
TEST(LiftabilityMapFigure, TicksNumberTheArcLengthFromVertexZero) {
  const PlacedObject object = placed(u_shape());
  const LiftabilityMapFigure figure = figure_of(u_shape());
  const BoundaryPath path(object);
  const std::vector<std::string> texts{"5", "10", "15"};
  ASSERT_EQ(figure.ticks.size(), texts.size());
  for (std::size_t k = 0; k < texts.size(); ++k) {
    const MapAxisTick& tick = figure.ticks[k];
    EXPECT_EQ(tick.text, texts[k]);
    EXPECT_NEAR(tick.at, (tick.arc_length - 4) / 13 * 60, kAxisTolerance);
    EXPECT_NEAR(*map_axis_position(path, 60, tick.arc_length), tick.at, kAxisTolerance);
  }
}

// A reachable stretch that runs on past vertex 0 is numbered from 0 again there, the 0 at
// vertex 0's mark: the U turned onto its right side (edge 1) reaches from vertex 2 (arc
// length 7) round to vertex 1 (arc length 4), 14 of its 17.
TEST(LiftabilityMapFigure, TicksStartAgainAtVertexZero) {
  ObjectDescription turned = u_shape();
  turned.rest_on_edge = 1;
  const LiftabilityMapFigure figure = figure_of(turned);
  const std::vector<std::string> texts{"10", "15", "0"};
  const std::vector<double> from_start{3, 8, 10};
  ASSERT_EQ(figure.ticks.size(), texts.size());
  for (std::size_t k = 0; k < texts.size(); ++k) {
    EXPECT_EQ(figure.ticks[k].text, texts[k]);
    EXPECT_NEAR(figure.ticks[k].at, from_start[k] / 14 * 60, kAxisTolerance) << texts[k];
  }
  const auto vertex_0 = std::find_if(figure.vertices.begin(), figure.vertices.end(),
                                     [](const MapVertexMark& mark) { return mark.text == "v0"; });
  ASSERT_NE(vertex_0, figure.vertices.end());
  EXPECT_NEAR(vertex_0->at, figure.ticks.back().at, kAxisTolerance);
  EXPECT_FALSE(vertex_0->on_support);
}

// A point on the support is on no axis; each sweep position lies within its own cell.
TEST(LiftabilityMapFigure, AxisPositionsAreTheSweepsCells) {
  const PlacedObject object = placed(u_shape());
  const BoundaryPath path(object);
  EXPECT_FALSE(map_axis_position(path, 60, 2.0).has_value());  // the base, on the support
  const GraspPlan plan = plan_of(u_shape());
  for (std::size_t k = 0; k < plan.positions.size(); ++k) {
    const std::optional<double> at = map_axis_position(path, 60, plan.positions[k].arc_length);
    ASSERT_TRUE(at.has_value()) << k;
    EXPECT_GE(*at, static_cast<double>(k)) << k;
    EXPECT_LE(*at, static_cast<double>(k + 1)) << k;
  }
}

// The best grasps are marked 1, 2, ... in the plan's order, at the positions it gives its
// fingers: the one the chart calls finger 1 (as the grasp diagram names it) across,
// finger 2 up.
TEST(LiftabilityMapFigure, GraspsAreMarkedInRankOrder) {
  const GraspPlan plan = plan_of(u_shape());
  const LiftabilityMapFigure figure =
      liftability_map_figure(placed(u_shape()), plan, LiftabilityMapOptions{});
  ASSERT_EQ(plan.best.size(), 5U);
  ASSERT_EQ(figure.grasps.size(), plan.best.size());
  for (std::size_t k = 0; k < plan.best.size(); ++k) {
    const MapGraspMarker& marker = figure.grasps[k];
    EXPECT_EQ(marker.rank, k + 1);
    const TwoFingerGrasp* chart = chart_grasp(plan.best[k].analysis);
    ASSERT_NE(chart, nullptr);
    EXPECT_EQ(marker.column, plan.best[k].positions[chart->finger_1]);
    EXPECT_EQ(marker.row, plan.best[k].positions[chart->finger_2]);
    EXPECT_EQ(marker.warned, plan.best[k].warned);
    EXPECT_TRUE(is_wanted(figure.at(marker.column, marker.row), WantedOutcome::lift));
  }
}

// The reachable boundary is cut where the best outcome through it changes, and only there
// or where a stretch ends: the pieces cover every sweep position once, in order, each
// coloured by best_from of every position it covers; each runs along the boundary.
TEST(LiftabilityMapFigure, BoundaryPiecesAreColouredByTheBestOutcome) {
  // Each object with where its reachable boundary starts: at vertex 1, on the support.
  const std::vector<std::pair<ObjectDescription, PlanarPoint>> objects{{u_shape(), {4, 0}},
                                                                       {arch(), {1, 0}}};
  for (const auto& [description, start] : objects) {
    const PlacedObject object = placed(description);
    const GraspPlan plan = plan_of(description);
    const LiftabilityMapFigure figure =
        liftability_map_figure(object, plan, LiftabilityMapOptions{});
    const std::vector<Outcome>& best = plan.map->best_from;
    ASSERT_FALSE(figure.boundary.empty());
    std::size_t next = 0;
    for (const BoundarySegment& segment : figure.boundary) {
      // A run cut by a stretch's end is two pieces with the same positions.
      if (segment.first < next) {
        EXPECT_EQ(segment.last, next) << description.name;
      } else {
        EXPECT_EQ(segment.first, next) << description.name;
      }
      ASSERT_LT(segment.first, segment.last);
      for (std::size_t k = segment.first; k < segment.last; ++k) {
        EXPECT_EQ(segment.outcome, best[k]) << description.name << " position " << k;
      }
      if (segment.last < best.size()) {
        EXPECT_NE(best[segment.last], segment.outcome) << description.name;
      }
      next = segment.last;
      ASSERT_GE(segment.points.size(), 2U);
      for (const PlanarPoint& point : segment.points) {
        EXPECT_GT(point.y, object.support_height - 1e-12) << description.name;
      }
    }
    EXPECT_EQ(next, best.size()) << description.name;
    EXPECT_NEAR(figure.boundary.front().points.front().x, start.x, 1e-12) << description.name;
    EXPECT_NEAR(figure.boundary.front().points.front().y, start.y, 1e-12) << description.name;
  }
}

// The object panel shows the best grasp as the grasp diagram draws it, without the chart;
// a plan with no grasp of the wanted outcome leaves it out and says why.
TEST(LiftabilityMapFigure, ObjectPanelShowsTheBestGraspOrSaysThereIsNone) {
  const LiftabilityMapFigure lifting = figure_of(u_shape());
  ASSERT_TRUE(lifting.best_grasp.has_value());
  EXPECT_FALSE(lifting.best_grasp->chart.has_value());
  EXPECT_EQ(lifting.best_grasp->fingers.size(), 2U);
  EXPECT_TRUE(lifting.object_note.empty());
  // Titled with where its fingers are along the map's axes: marker 1's column and row.
  const GraspPlan lifting_plan = plan_of(u_shape());
  const MapGraspMarker& first = lifting.grasps.front();
  EXPECT_EQ(lifting.best_grasp->title,
            std::string("Grasp 1 at (")
                .append(rounded_number(lifting_plan.positions[first.column].arc_length, 3))
                .append(", ")
                .append(rounded_number(lifting_plan.positions[first.row].arc_length, 3))
                .append(")"));

  // Both support contacts at once is not in the U's map at this resolution.
  const GraspPlan plan = plan_of(u_shape(), WantedOutcome::lift_clear);
  ASSERT_EQ(plan.candidates, 0U);
  LiftabilityMapOptions options;
  options.want = WantedOutcome::lift_clear;
  const LiftabilityMapFigure none = liftability_map_figure(placed(u_shape()), plan, options);
  EXPECT_FALSE(none.best_grasp.has_value());
  EXPECT_TRUE(none.grasps.empty());
  EXPECT_EQ(none.object_note, "No pair of positions can lift clear.");
  EXPECT_EQ(none.polygon.vertices.size(), 8U);
}

// The title names the object, the subtitle the sweep and the pairs that do what is wanted;
// the outcomes present are counted once a pair.
TEST(LiftabilityMapFigure, TitleAndCounts) {
  const GraspPlan plan = plan_of(u_shape());
  const LiftabilityMapFigure figure =
      liftability_map_figure(placed(u_shape()), plan, LiftabilityMapOptions{});
  EXPECT_EQ(figure.title, "Liftability map: U");
  EXPECT_EQ(figure.subtitle, std::string("60 positions per finger; ")
                                 .append(std::to_string(plan.candidates))
                                 .append(" of 1770 pairs lift"));
  std::size_t pairs = 0;
  std::size_t lifting = 0;
  for (const MapOutcomeCount& count : figure.present) {
    EXPECT_GT(count.pairs, 0U);
    pairs += count.pairs;
    if (lifts(count.outcome)) lifting += count.pairs;
  }
  EXPECT_EQ(pairs, 1770U);
  EXPECT_EQ(lifting, plan.candidates);
}

}  // namespace
}  // namespace iglic::figure
