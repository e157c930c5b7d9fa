#include "iglic/core/boundary_path.h"

#include <cassert>
#include <cmath>

namespace iglic {

BoundaryPath::BoundaryPath(const PlacedObject& object)
    : vertices_(object.polygon.vertices),
      support_height_(object.support_height),
      reach_(object.reach) {
  const std::size_t n = vertices_.size();
  edge_start_.reserve(n);
  edge_length_.reserve(n);
  edge_normal_.reserve(n);
  vertex_on_support_.reserve(n);
  const Orientation turn = orientation(object.polygon);
  for (std::size_t i = 0; i < n; ++i) {
    const Segment edge = polygon_edge(object.polygon, i);
    edge_start_.push_back(perimeter_);
    edge_length_.push_back(std::hypot(edge.end.x - edge.start.x, edge.end.y - edge.start.y));
    perimeter_ += edge_length_.back();
    edge_normal_.push_back(inward_normal_angle(object.polygon, i, turn));
    vertex_on_support_.push_back(vertices_[i].y <= support_height_ + reach_);
  }
  // The stretches run from one vertex on the support to the next, over edges that leave it.
  std::optional<std::size_t> first;
  for (std::size_t i = 0; i < n; ++i) {
    if (vertex_on_support_[i]) {
      first = i;
      break;
    }
  }
  assert(first && "a placed object rests on at least two vertices");
  std::size_t from = *first;
  std::size_t from_step = 0;
  for (std::size_t step = 1; step <= n; ++step) {
    const std::size_t vertex = (*first + step) % n;
    if (!vertex_on_support_[vertex]) continue;
    // One edge between two vertices on the support lies on it; more leave it.
    if (step - from_step > 1) {
      const double start = edge_start_[from];
      double end = vertex == 0 ? perimeter_ : edge_start_[vertex];
      if (end <= start) end += perimeter_;
      reachable_.push_back({start, end});
    }
    from = vertex;
    from_step = step;
  }
}

bool BoundaryPath::edge_on_support(std::size_t edge) const {
  return vertex_on_support_[edge] && vertex_on_support_[(edge + 1) % edge_count()];
}

double BoundaryPath::arc_length(std::size_t edge, double at) const {
  const double s = edge_start_[edge] + at * edge_length_[edge];
  return s >= perimeter_ ? s - perimeter_ : s;
}

BoundaryLocation BoundaryPath::locate(double s) const {
  double wrapped = std::fmod(s, perimeter_);
  if (wrapped < 0.0) wrapped += perimeter_;
  // The last edge whose start is at or before `wrapped`.
  std::size_t lo = 0;
  std::size_t hi = edge_count();
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (edge_start_[mid] <= wrapped) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double at = std::min(1.0, (wrapped - edge_start_[lo]) / edge_length_[lo]);
  return locate_on_edge(lo, at);
}

BoundaryLocation BoundaryPath::locate_on_edge(std::size_t edge, double at) const {
  const PlanarPoint a = vertices_[edge];
  const PlanarPoint b = vertices_[(edge + 1) % edge_count()];
  return {edge, at, {a.x + at * (b.x - a.x), a.y + at * (b.y - a.y)}, edge_normal_[edge]};
}

BoundaryLocation BoundaryPath::slide(const PlacedFinger& finger, double distance) const {
  if (distance == 0.0) return {finger.edge, finger.at, finger.point, finger.normal_angle};
  BoundaryLocation landed = locate(arc_length(finger) + distance);
  if (!finger.vertex && landed.edge == finger.edge) landed.normal_angle = finger.normal_angle;
  return landed;
}

bool BoundaryPath::slide_stays_reachable(double from, double distance) const {
  double wrapped = std::fmod(from, perimeter_);
  if (wrapped < 0.0) wrapped += perimeter_;
  for (const ReachableStretch& stretch : reachable_) {
    double offset = wrapped - stretch.start;
    if (offset < 0.0) offset += perimeter_;
    if (!(offset > 0.0 && offset < stretch.end - stretch.start)) continue;
    const double landed = offset + distance;
    if (!(landed > 0.0 && landed < stretch.end - stretch.start)) return false;
    return locate(from + distance).point.y > support_height_ + reach_;
  }
  return false;
}

}  // namespace iglic
