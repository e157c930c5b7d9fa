#pragma once
// The boundary of a placed object as a finger slides along it (the paper's Section III,
// Fig. 11): positions by arc length from vertex 0 in the direction the vertices run, each
// edge with its own inward normal, so that crossing a vertex turns the finger's normal at
// once. The part of the boundary resting on the support (every point within the boundary
// reach of the support line) is not reachable: a finger that would slide onto it, or
// across it, leaves the reachable boundary. Margins along the boundary, Monte Carlo
// position errors and the planner's sweeps all walk the boundary through this one class.

#include <cstddef>
#include <optional>
#include <vector>

#include "iglic/core/object.h"

namespace iglic {

/// A point of the boundary as a finger touches it.
struct BoundaryLocation {
  std::size_t edge{};     ///< The edge it lies on.
  double at{};            ///< 0 at vertex `edge`, 1 at the next vertex.
  PlanarPoint point{};    ///< Length units.
  double normal_angle{};  ///< The edge's inward normal, radians in (-pi, pi].
};

/// One stretch of the boundary a finger can reach: arc lengths from `start` to `end`
/// (end > start; end may pass the perimeter, where the stretch runs on past vertex 0).
struct ReachableStretch {
  double start{};
  double end{};
};

/// The boundary of one placed object, walked by arc length.
class BoundaryPath {
 public:
  /// Precondition: `object` came from place_object.
  explicit BoundaryPath(const PlacedObject& object);

  std::size_t edge_count() const { return edge_start_.size(); }
  /// The boundary's length, length units.
  double perimeter() const { return perimeter_; }
  /// Arc length from vertex 0 to vertex `edge` (the start of that edge).
  double edge_start(std::size_t edge) const { return edge_start_[edge]; }
  double edge_length(std::size_t edge) const { return edge_length_[edge]; }
  /// The edge's inward normal, radians in (-pi, pi].
  double edge_normal(std::size_t edge) const { return edge_normal_[edge]; }
  /// True where the vertex lies on the support (within the boundary reach of it).
  bool vertex_on_support(std::size_t vertex) const { return vertex_on_support_[vertex]; }
  /// True where the whole edge rests on the support.
  bool edge_on_support(std::size_t edge) const;

  /// The arc length of the point `at` of edge `edge`, in [0, perimeter).
  double arc_length(std::size_t edge, double at) const;
  /// The arc length of a placed finger.
  double arc_length(const PlacedFinger& finger) const { return arc_length(finger.edge, finger.at); }

  /// The point at arc length `s`, any real (taken modulo the perimeter). At a vertex
  /// exactly, the edge that starts there.
  BoundaryLocation locate(double s) const;
  /// The point `at` of edge `edge`.
  BoundaryLocation locate_on_edge(std::size_t edge, double at) const;

  /// Where `finger` touches after sliding `distance` (either sign) along the boundary,
  /// with the normal it then pushes along: for a distance of zero the finger as placed; on
  /// its own edge its normal as placed (the input's, where it gave one); anywhere else,
  /// and off a vertex, the inward normal of the edge it lands on. Reachability is
  /// slide_stays_reachable's question.
  BoundaryLocation slide(const PlacedFinger& finger, double distance) const;

  /// True where the straight slide from arc length `from` by `distance` (either sign)
  /// stays on the reachable boundary: it neither ends on the part resting on the support
  /// nor passes a vertex that lies on it.
  bool slide_stays_reachable(double from, double distance) const;

  /// The stretches of the boundary a finger can reach, in the order the vertices run,
  /// each beginning just after a vertex on the support and ending just before one.
  const std::vector<ReachableStretch>& reachable() const { return reachable_; }

 private:
  std::vector<PlanarPoint> vertices_{};
  double support_height_{};
  double reach_{};
  std::vector<double> edge_start_{};
  std::vector<double> edge_length_{};
  std::vector<double> edge_normal_{};
  std::vector<bool> vertex_on_support_{};
  std::vector<ReachableStretch> reachable_{};
  double perimeter_{};
};

}  // namespace iglic
