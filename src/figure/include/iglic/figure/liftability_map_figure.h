#pragma once
// What the liftability map of a grasp plan shows (core/grasp_plan.h; the paper's
// liftability regions made visible), as plain data for a drawing layer to draw: the outcome
// of every pair of sweep positions as a square grid, finger 1's position across and finger
// 2's up, with the arc length from vertex 0 numbered along both axes and the vertices the
// reachable boundary passes marked where they lie; the plan's best grasps marked on the
// grid by rank; and beside it the object with the best grasp, as the grasp diagram draws
// it, its reachable boundary coloured by the best outcome any grasp through each point
// gives.
//
// The axes run over the reachable boundary only (core/boundary_path.h): position k of the
// sweep is cell k, and cell k spans [k, k + 1) of `cells`, which is the reachable arc
// length scaled so that the sweep's equal cells of arc length are equal cells of the grid.
// Where the reachable boundary is in several stretches (an object resting on vertices
// apart), they follow each other along the axis, and the vertex mark between them names
// both ends. Positions along an axis are in cells, from 0 at the axis's start to `cells`
// at its end; points of the object in its length units in the support's frame.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "iglic/core/grasp_plan.h"
#include "iglic/core/object.h"
#include "iglic/core/outcome.h"
#include "iglic/core/polygon.h"
#include "iglic/figure/object_diagram.h"

namespace iglic::figure {

/// A number along an axis: the arc length from vertex 0 at that place of the axis.
struct MapAxisTick {
  double at{};         ///< Cells from the axis's start, in [0, cells].
  double arc_length{}; ///< Length units from vertex 0, in [0, perimeter).
  std::string text{};  ///< The arc length as written on the axis.
};

/// A vertex of the boundary where it lies along an axis: the boundary's normal turns there,
/// so the map's regions often change there too.
struct MapVertexMark {
  double at{};  ///< Cells from the axis's start, in [0, cells].
  /// The vertices there, in the order the axis meets them: one, or two where one reachable
  /// stretch ends and the next begins.
  std::vector<std::size_t> vertices{};
  /// It ends a reachable stretch: the boundary beyond lies on the support.
  bool on_support{};
  std::string text{};  ///< "v3", or "v0 | v2" for two.
};

/// One of the plan's best grasps, marked on the grid at the centre of its cell.
struct MapGraspMarker {
  std::size_t rank{};    ///< 1 for the best.
  std::size_t column{};  ///< Finger 1's position in the sweep (its chart role): the cell across.
  std::size_t row{};     ///< Finger 2's: the cell up.
  bool warned{};         ///< A finger is in a concavity or near a vertex.
};

/// A piece of the reachable boundary through which the best outcome is the same.
struct BoundarySegment {
  Outcome outcome{Outcome::slide};
  /// Along the boundary in the order the vertices run, corners included; length units.
  std::vector<PlanarPoint> points{};
  /// The sweep positions it covers, [first, last).
  std::size_t first{};
  std::size_t last{};
};

/// How many pairs of the map have an outcome, each pair counted once (i < j).
struct MapOutcomeCount {
  Outcome outcome{Outcome::slide};
  std::size_t pairs{};
};

/// Everything a drawing layer needs to draw the liftability map of one plan.
struct LiftabilityMapFigure {
  std::string title{};
  /// One line under the title: the sweep and how many pairs give the wanted outcome.
  std::string subtitle{};
  std::size_t cells{};  ///< The sweep's positions per finger, n.
  /// outcomes[row * cells + column]: finger 1 at position `column`, finger 2 at `row`,
  /// row 0 at the bottom. Symmetric; the diagonal is slide.
  std::vector<Outcome> outcomes{};
  std::string column_title{"finger 1: arc length"};
  std::string row_title{"finger 2: arc length"};
  /// The arc length numbered along both axes, and the vertices marked on both.
  std::vector<MapAxisTick> ticks{};
  std::vector<MapVertexMark> vertices{};
  /// The plan's best grasps, best first, each with the finger the chart calls finger 1
  /// (region S, as the grasp diagram and analyze name it) across and finger 2 up, so that
  /// a marker may lie on either side of the diagonal. The mirror cell has the same
  /// outcome with the fingers' roles swapped.
  std::vector<MapGraspMarker> grasps{};
  /// The outcomes on the map, in kAllOutcomes order; an outcome no pair has is not listed.
  std::vector<MapOutcomeCount> present{};

  /// The object panel: the best grasp drawn as the grasp diagram draws it (without its
  /// chart panel), where the plan found one, titled with its fingers' arc lengths as a
  /// point of the map, finger 1's first ("Grasp 1 at (5.98, 16)").
  std::optional<ObjectDiagram> best_grasp{};
  /// The object alone, for a drawing layer to draw where there is no best grasp: its
  /// polygon as it rests, the support's height, and a window around both (length units).
  Polygon polygon{};
  double support_height{};
  DiagramBounds object_window{};
  /// The reachable boundary in pieces, each coloured by the best outcome through it
  /// (LiftabilityMap::best_from), in the order of the sweep.
  std::vector<BoundarySegment> boundary{};
  /// Why the object panel has no grasp: "No pair of positions can lift."
  std::string object_note{};

  Outcome at(std::size_t column, std::size_t row) const { return outcomes[row * cells + column]; }
};

/// What is drawn besides the map.
struct LiftabilityMapOptions {
  /// The title; "Liftability map: " and the object's name where not given ("" for none).
  std::optional<std::string> title{};
  /// What the plan asked for, for the subtitle and the object panel's note.
  WantedOutcome want{WantedOutcome::lift};
};

/// The figure of `plan`, made for `object` (place_object of the plan's description with
/// its fingers ignored). Precondition: plan.map holds the two-finger map.
LiftabilityMapFigure liftability_map_figure(const PlacedObject& object, const GraspPlan& plan,
                                            const LiftabilityMapOptions& options = {});

/// The place along an axis of the map, in cells, of arc length `s` from vertex 0 on the
/// reachable boundary of `path` for a sweep of `cells` positions; empty where `s` is not
/// on the reachable boundary (its ends included).
std::optional<double> map_axis_position(const BoundaryPath& path, std::size_t cells, double s);

}  // namespace iglic::figure
