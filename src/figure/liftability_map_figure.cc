#include "iglic/figure/liftability_map_figure.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <utility>

#include "iglic/core/boundary_path.h"
#include "iglic/core/number_format.h"

namespace iglic::figure {
namespace {

// Numbers along an axis: about this many over the reachable boundary, at round steps.
constexpr double kAboutTicks = 5;
// Digits of an axis number: enough for any round step, few enough to hide rounding noise.
constexpr int kTickDigits = 6;
// Digits of the best grasp's arc lengths in its diagram's title, as the diagram's labels.
constexpr int kGraspDigits = 3;
// Two vertex marks closer than this (cells) are one place of the axis: where one reachable
// stretch ends and the next begins.
constexpr double kSamePlace = 1e-9;
// The window around the object alone, as a fraction of its size, as the diagram's.
constexpr double kObjectMargin = kWindowMargin + kSupportOverhang;

// The total reachable arc length, the axis's length in length units.
double reachable_length(const BoundaryPath& path) {
  double total = 0.0;
  for (const ReachableStretch& stretch : path.reachable()) total += stretch.end - stretch.start;
  return total;
}

// The smallest of 1, 2 and 5 times a power of ten that is at least `x` (> 0).
double round_step(double x) {
  const double power = std::pow(10.0, std::floor(std::log10(x)));
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (factor * power >= x * (1 - 1e-12)) return factor * power;
  }
  return 10.0 * power;
}

// The boundary from unwrapped arc length s0 to s1 (s0 < s1, within one stretch), corners
// included.
std::vector<PlanarPoint> boundary_between(const BoundaryPath& path, double s0, double s1) {
  std::vector<PlanarPoint> points{path.locate(s0).point};
  double s = s0;
  while (true) {
    const BoundaryLocation here = path.locate(s);
    const double corner = s + (1.0 - here.at) * path.edge_length(here.edge);
    // Rounding can leave s at the very end of an edge: step onto the next.
    if (!(corner > s)) {
      s += 1e-12 * path.perimeter();
      continue;
    }
    // A corner within rounding of the end is the end.
    if (!(corner < s1 - 1e-12 * path.perimeter())) break;
    points.push_back(path.locate_on_edge(here.edge, 1.0).point);
    s = corner;
  }
  points.push_back(path.locate(s1).point);
  return points;
}

// The sweep positions [first, last) as boundary: one piece per stretch they touch.
void add_boundary_run(const BoundaryPath& path, std::size_t cells, std::size_t first,
                      std::size_t last, Outcome outcome, std::vector<BoundarySegment>& boundary) {
  const double total = reachable_length(path);
  const double cell = total / static_cast<double>(cells);
  const double u0 = static_cast<double>(first) * cell;
  const double u1 = static_cast<double>(last) * cell;
  const std::vector<ReachableStretch>& stretches = path.reachable();
  double before = 0.0;
  for (const ReachableStretch& stretch : stretches) {
    const double length = stretch.end - stretch.start;
    const double from = std::max(u0, before);
    const double to = std::min(u1, before + length);
    if (to > from) {
      BoundarySegment segment;
      segment.outcome = outcome;
      segment.points = boundary_between(path, stretch.start + (from - before),
                                        stretch.start + (to - before));
      segment.first = first;
      segment.last = last;
      boundary.push_back(std::move(segment));
    }
    before += length;
  }
}

std::vector<MapAxisTick> axis_ticks(const BoundaryPath& path, std::size_t cells) {
  const double total = reachable_length(path);
  const double step = round_step(total / kAboutTicks);
  const double per_length = static_cast<double>(cells) / total;
  std::vector<MapAxisTick> ticks;
  double before = 0.0;
  for (const ReachableStretch& stretch : path.reachable()) {
    // A stretch that runs on past vertex 0 is numbered from 0 again there.
    const double perimeter = path.perimeter();
    std::vector<std::pair<double, double>> pieces;  // unwrapped [a, b], and what to take off
    if (stretch.end > perimeter && stretch.start < perimeter) {
      pieces = {{stretch.start, 0.0}, {perimeter, perimeter}};
    } else {
      pieces = {{stretch.start, stretch.start >= perimeter ? perimeter : 0.0}};
    }
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const double a = pieces[p].first;
      const double b = p + 1 < pieces.size() ? pieces[p + 1].first : stretch.end;
      const double shift = pieces[p].second;
      for (double m = std::ceil((a - shift) / step - 1e-9); m * step <= b - shift + 1e-9 * step;
           m += 1.0) {
        // + 0.0 turns the -0 that ceil gives just below 0 into 0, written "0" not "-0".
        const double value = m * step + 0.0;
        MapAxisTick tick;
        tick.at = std::clamp((before + (value + shift - stretch.start)) * per_length, 0.0,
                             static_cast<double>(cells));
        tick.arc_length = value >= perimeter ? value - perimeter : value;
        tick.text = rounded_number(tick.arc_length, kTickDigits);
        ticks.push_back(std::move(tick));
      }
    }
    before += stretch.end - stretch.start;
  }
  return ticks;
}

std::vector<MapVertexMark> vertex_marks(const BoundaryPath& path, std::size_t cells) {
  const double total = reachable_length(path);
  const double per_length = static_cast<double>(cells) / total;
  const double slack = 1e-12 * path.perimeter();
  std::vector<MapVertexMark> marks;
  double before = 0.0;
  for (const ReachableStretch& stretch : path.reachable()) {
    std::vector<std::pair<double, std::size_t>> found;  // unwrapped arc length, vertex
    for (std::size_t v = 0; v < path.edge_count(); ++v) {
      for (const double s : {path.edge_start(v), path.edge_start(v) + path.perimeter()}) {
        if (s >= stretch.start - slack && s <= stretch.end + slack) found.emplace_back(s, v);
      }
    }
    std::sort(found.begin(), found.end());
    for (const auto& [s, v] : found) {
      const double at =
          std::clamp((before + (s - stretch.start)) * per_length, 0.0, static_cast<double>(cells));
      if (!marks.empty() && std::abs(marks.back().at - at) < kSamePlace) {
        if (marks.back().vertices.back() != v) marks.back().vertices.push_back(v);
        marks.back().on_support = marks.back().on_support || path.vertex_on_support(v);
        continue;
      }
      marks.push_back({at, {v}, path.vertex_on_support(v), ""});
    }
    before += stretch.end - stretch.start;
  }
  for (MapVertexMark& mark : marks) {
    for (std::size_t k = 0; k < mark.vertices.size(); ++k) {
      if (k > 0) mark.text.append(" | ");
      mark.text.append("v").append(std::to_string(mark.vertices[k]));
    }
  }
  return marks;
}

// What the wanted outcome does, as a verb phrase: "412 of 1770 pairs lift".
std::string_view wanted_words(WantedOutcome want) {
  switch (want) {
    case WantedOutcome::break3: return "break contact 3";
    case WantedOutcome::break4: return "break contact 4";
    case WantedOutcome::lift: return "lift";
    case WantedOutcome::lift_clear: return "lift clear";
  }
  return "lift";
}

// The grasp's sweep positions as finger 1 and finger 2 in the chart's roles (region S, then
// S'), as the grasp diagram and analyze name them; in the plan's order where the fingers
// do not oppose.
std::pair<std::size_t, std::size_t> in_chart_roles(const PlannedGrasp& grasp) {
  const TwoFingerGrasp* chart = chart_grasp(grasp.analysis);
  if (chart != nullptr && chart->finger_1 == 1) return {grasp.positions[1], grasp.positions[0]};
  return {grasp.positions[0], grasp.positions[1]};
}

DiagramBounds window_around(const PlacedObject& object) {
  DiagramBounds bounds{object.polygon.vertices.front().x, object.polygon.vertices.front().y,
                       object.polygon.vertices.front().x, object.polygon.vertices.front().y};
  for (const PlanarPoint& v : object.polygon.vertices) {
    bounds.x_min = std::min(bounds.x_min, v.x);
    bounds.y_min = std::min(bounds.y_min, v.y);
    bounds.x_max = std::max(bounds.x_max, v.x);
    bounds.y_max = std::max(bounds.y_max, v.y);
  }
  const double size = std::hypot(bounds.x_max - bounds.x_min, bounds.y_max - bounds.y_min);
  const double margin = kObjectMargin * size;
  return {bounds.x_min - margin, bounds.y_min - margin, bounds.x_max + margin,
          bounds.y_max + margin};
}

}  // namespace

std::optional<double> map_axis_position(const BoundaryPath& path, std::size_t cells, double s) {
  const double total = reachable_length(path);
  const double slack = 1e-12 * path.perimeter();
  double wrapped = std::fmod(s, path.perimeter());
  if (wrapped < 0.0) wrapped += path.perimeter();
  double before = 0.0;
  for (const ReachableStretch& stretch : path.reachable()) {
    for (const double unwrapped : {wrapped, wrapped + path.perimeter()}) {
      if (unwrapped >= stretch.start - slack && unwrapped <= stretch.end + slack) {
        return std::clamp((before + (unwrapped - stretch.start)) * static_cast<double>(cells) / total,
                          0.0, static_cast<double>(cells));
      }
    }
    before += stretch.end - stretch.start;
  }
  return std::nullopt;
}

LiftabilityMapFigure liftability_map_figure(const PlacedObject& object, const GraspPlan& plan,
                                            const LiftabilityMapOptions& options) {
  assert(plan.map && "the liftability map is drawn from a two-finger plan");
  const LiftabilityMap& map = *plan.map;
  const BoundaryPath path(object);
  const std::size_t n = map.size();

  LiftabilityMapFigure figure;
  figure.title = options.title.value_or(std::string("Liftability map: ").append(object.name));
  if (object.name.empty() && !options.title) figure.title = "Liftability map";
  figure.cells = n;
  figure.outcomes = map.outcomes;
  figure.ticks = axis_ticks(path, n);
  figure.vertices = vertex_marks(path, n);

  PerOutcome<std::size_t> pairs{};
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < j; ++i) ++pairs[outcome_index(map.at(i, j))];
  }
  for (const Outcome outcome : kAllOutcomes) {
    if (pairs[outcome_index(outcome)] > 0) figure.present.push_back({outcome, pairs[outcome_index(outcome)]});
  }
  figure.subtitle = std::to_string(n)
                        .append(" positions per finger; ")
                        .append(std::to_string(plan.candidates))
                        .append(" of ")
                        .append(std::to_string(plan.combinations))
                        .append(" pairs ")
                        .append(wanted_words(options.want));

  for (std::size_t rank = 0; rank < plan.best.size(); ++rank) {
    const PlannedGrasp& grasp = plan.best[rank];
    if (grasp.positions.size() != 2) continue;
    const auto [first, second] = in_chart_roles(grasp);
    figure.grasps.push_back({rank + 1, first, second, grasp.warned});
  }

  figure.polygon = object.polygon;
  figure.support_height = object.support_height;
  figure.object_window = window_around(object);
  // Runs of positions with one best outcome, each drawn as one piece per stretch.
  for (std::size_t first = 0; first < n;) {
    std::size_t last = first + 1;
    while (last < n && map.best_from[last] == map.best_from[first]) ++last;
    add_boundary_run(path, n, first, last, map.best_from[first], figure.boundary);
    first = last;
  }

  if (!plan.best.empty() && plan.best.front().analysis.two_fingers) {
    const ObjectAnalysis& analysis = plan.best.front().analysis;
    ObjectDiagramOptions diagram_options;
    // Where the fingers are as a point of the map, finger 1 across and finger 2 up: the
    // panel's grasp is marker 1.
    const PlannedGrasp& best = plan.best.front();
    const auto [first, second] = in_chart_roles(best);
    diagram_options.title =
        std::string("Grasp 1 at (")
            .append(rounded_number(plan.positions[first].arc_length, kGraspDigits))
            .append(", ")
            .append(rounded_number(plan.positions[second].arc_length, kGraspDigits))
            .append(")");
    diagram_options.chart_panel = false;
    figure.best_grasp = object_diagram(analysis.object, GraspAnalysis{*analysis.two_fingers},
                                       analysis.warnings, diagram_options);
  } else {
    figure.object_note =
        std::string("No pair of positions can ").append(wanted_words(options.want)).append(".");
  }
  return figure;
}

}  // namespace iglic::figure
