#include "object_diagram_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "iglic/core/angles.h"

namespace iglic::figure {
namespace {

// The rotation arrow sweeps this much about its pivot, kept this far from the support
// and from the object's edge at the pivot, and goes over the top of the pivot where the
// free side is narrower than kNarrowestFreeSide.
constexpr double kRotationSweep = kPi / 3;
constexpr double kRotationClearance = kPi / 15;
constexpr double kNarrowestFreeSide = kPi / 6;
// How far out the arc may reach towards a finger near the pivot, as a share of the
// finger's distance, and the least radius that leaves it.
constexpr double kArcInsideFinger = 0.7;
constexpr double kSmallestRotationRadius = 0.5 * kRotationRadius;
// The straight motion arrows (lifting clear, sliding), their length and their gap from
// the object, fractions of its size.
constexpr double kMotionArrow = 0.18;
constexpr double kMotionGap = 0.06;
// How far the rotation arrow's arc keeps from the fingers' lines of action and contacts,
// a fraction of the object's size (about half the drawn arrow's width on the page); the
// radii it tries, as fractions of kRotationRadius, in order, where the first choice runs
// into one; the sweep that takes a radius at once, and the least sweep worth drawing.
constexpr double kArcClearance = 0.025;
constexpr std::array<double, 7> kArcRadii{1.0, 1.25, 1.5, 0.85, 0.7, 0.6, 0.5};
constexpr double kGoodClearSweep = kPi / 4;
constexpr double kShortestClearSweep = kPi / 8;

// The directions, in [0, pi], of the two edges that leave the vertex at `point` (a
// support contact, so both run upward or along the support), smaller first.
std::pair<double, double> edge_directions_at(const Polygon& polygon, PlanarPoint point) {
  const std::size_t n = polygon.vertices.size();
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::hypot(polygon.vertices[i].x - point.x, polygon.vertices[i].y - point.y);
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  const auto direction = [&](std::size_t other) {
    const PlanarPoint v = polygon.vertices[other];
    return std::clamp(std::atan2(v.y - point.y, v.x - point.x), 0.0, kPi);
  };
  const double a = direction((nearest + 1) % n);
  const double b = direction((nearest + n - 1) % n);
  return {std::min(a, b), std::max(a, b)};
}

}  // namespace

PlanarPoint along(PlanarPoint from, double angle, double length) {
  return {from.x + length * std::cos(angle), from.y + length * std::sin(angle)};
}

void BoundsOf::add(PlanarPoint p) {
  bounds_.x_min = std::min(bounds_.x_min, p.x);
  bounds_.y_min = std::min(bounds_.y_min, p.y);
  bounds_.x_max = std::max(bounds_.x_max, p.x);
  bounds_.y_max = std::max(bounds_.y_max, p.y);
}

void BoundsOf::add(const Arrow& arrow) {
  add(arrow.tail);
  add(arrow.tip);
}

void BoundsOf::add(const RotationArrow& rotation) {
  constexpr int kSamples = 16;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = static_cast<double>(i) / kSamples;
    add(along(rotation.pivot, rotation.from_angle + t * (rotation.to_angle - rotation.from_angle),
              rotation.radius));
  }
}

double distance_to_segment(PlanarPoint p, PlanarPoint a, PlanarPoint b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  const double t =
      length2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double distance_between(const Arrow& one, const Arrow& other) {
  const auto side = [](PlanarPoint a, PlanarPoint b, PlanarPoint p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  };
  const double s1 = side(one.tail, one.tip, other.tail);
  const double s2 = side(one.tail, one.tip, other.tip);
  const double s3 = side(other.tail, other.tip, one.tail);
  const double s4 = side(other.tail, other.tip, one.tip);
  if (((s1 < 0 && s2 > 0) || (s1 > 0 && s2 < 0)) && ((s3 < 0 && s4 > 0) || (s3 > 0 && s4 < 0))) {
    return 0.0;
  }
  return std::min({distance_to_segment(one.tail, other.tail, other.tip),
                   distance_to_segment(one.tip, other.tail, other.tip),
                   distance_to_segment(other.tail, one.tail, one.tip),
                   distance_to_segment(other.tip, one.tail, one.tip)});
}

bool inside_polygon(const Polygon& polygon, PlanarPoint p) {
  const std::vector<PlanarPoint>& v = polygon.vertices;
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y) &&
        p.x < v[i].x + (p.y - v[i].y) * (v[j].x - v[i].x) / (v[j].y - v[i].y)) {
      inside = !inside;
    }
  }
  return inside;
}

DiagramBounds bounds_of(const Polygon& polygon) {
  BoundsOf bounds;
  for (const PlanarPoint& v : polygon.vertices) bounds.add(v);
  return bounds.bounds();
}

// Liang and Barsky's clipping: the line's parameter range inside each pair of sides.
Segment line_across(PlanarPoint point, double angle, const DiagramBounds& box) {
  double lowest = -std::numeric_limits<double>::infinity();
  double highest = std::numeric_limits<double>::infinity();
  const auto clip = [&](double start, double step, double low, double high) {
    if (step == 0.0) return;
    const double a = (low - start) / step;
    const double b = (high - start) / step;
    lowest = std::max(lowest, std::min(a, b));
    highest = std::min(highest, std::max(a, b));
  };
  const double dx = std::cos(angle);
  const double dy = std::sin(angle);
  clip(point.x, dx, box.x_min, box.x_max);
  clip(point.y, dy, box.y_min, box.y_max);
  return {{point.x + lowest * dx, point.y + lowest * dy},
          {point.x + highest * dx, point.y + highest * dy}};
}

RotationArrow rotation_about(const PlacedObject& object, int pivot, double size) {
  const bool about_3 = pivot == 3;
  const PlanarPoint centre = about_3 ? object.contact_3 : object.contact_4;
  const auto [low, high] = edge_directions_at(object.polygon, centre);
  const double free_from = about_3 ? high + kRotationClearance : kRotationClearance;
  const double free_to = about_3 ? kPi - kRotationClearance : low - kRotationClearance;
  const bool wide = free_to - free_from >= kNarrowestFreeSide;
  double middle = kHalfPi;
  double sweep = kRotationSweep;
  if (wide) {
    middle = 0.5 * (free_from + free_to);
    sweep = std::min(sweep, free_to - free_from);
  }
  double radius = kRotationRadius * size;
  for (const PlacedFinger& finger : object.fingers) {
    const double distance = std::hypot(finger.point.x - centre.x, finger.point.y - centre.y);
    radius = std::min(radius, std::max(kArcInsideFinger * distance, kSmallestRotationRadius * size));
  }
  // Whether the arc's point at `angle` on the circle of radius `r` keeps clear of every
  // finger's line of action and contact.
  const double clearance = kArcClearance * size;
  const auto clear = [&](double r, double angle) {
    const PlanarPoint p = along(centre, angle, r);
    for (const PlacedFinger& finger : object.fingers) {
      const double across = std::abs(std::cos(finger.normal_angle) * (p.y - finger.point.y) -
                                     std::sin(finger.normal_angle) * (p.x - finger.point.x));
      if (across < clearance) return false;
      if (std::hypot(p.x - finger.point.x, p.y - finger.point.y) < clearance) return false;
    }
    return true;
  };
  constexpr int kSamples = 48;
  const auto clear_between = [&](double r, double from, double to) {
    for (int i = 0; i <= kSamples; ++i) {
      if (!clear(r, from + (to - from) * i / kSamples)) return false;
    }
    return true;
  };
  // Where the first choice runs into a line of action (a finger just above the pivot), the
  // first of kArcRadii with a clear stretch of the free side kGoodClearSweep long, else the
  // longest clear arc: a small arc hugging the pivot is hard to see.
  if (wide && !clear_between(radius, middle - 0.5 * sweep, middle + 0.5 * sweep)) {
    double best_sweep = 0;
    double best_middle = middle;
    double best_radius = 0;
    for (const double share : kArcRadii) {
      const double r = share * kRotationRadius * size;
      double run_start = free_from;
      bool in_run = false;
      double longest = 0;
      double longest_middle = middle;
      for (int i = 0; i <= kSamples; ++i) {
        const double angle = free_from + (free_to - free_from) * i / kSamples;
        const bool ok = clear(r, angle);
        if (ok && !in_run) run_start = angle;
        in_run = ok;
        const double run = std::min(angle - run_start, kRotationSweep);
        if (ok && run > longest) {
          longest = run;
          longest_middle = run_start + 0.5 * run;
        }
      }
      if (longest * r > best_sweep * best_radius) {
        best_sweep = longest;
        best_middle = longest_middle;
        best_radius = r;
      }
      if (longest >= std::min(kGoodClearSweep, free_to - free_from)) {
        best_sweep = longest;
        best_middle = longest_middle;
        best_radius = r;
        break;
      }
    }
    if (best_sweep >= kShortestClearSweep) {
      sweep = best_sweep;
      middle = best_middle;
      radius = best_radius;
    }
  }
  RotationArrow rotation{centre, radius, middle - 0.5 * sweep, middle + 0.5 * sweep, !about_3};
  if (rotation.clockwise) std::swap(rotation.from_angle, rotation.to_angle);
  return rotation;
}

Arrow lift_arrow(const PlacedObject& object, double size) {
  const double x = object.centre_of_gravity.x;
  const double y = bounds_of(object.polygon).y_max + kMotionGap * size;
  return {{x, y}, {x, y + kMotionArrow * size}};
}

Arrow slide_arrow(const PlacedObject& object, bool toward_plus_x, double size) {
  const DiagramBounds box = bounds_of(object.polygon);
  const double side = toward_plus_x ? 1.0 : -1.0;
  const double x = toward_plus_x ? box.x_max + kMotionGap * size : box.x_min - kMotionGap * size;
  const double y = object.centre_of_gravity.y;
  return {{x, y}, {x + side * kMotionArrow * size, y}};
}

}  // namespace iglic::figure
