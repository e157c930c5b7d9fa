#pragma once
// Where the grasp diagram's parts go in the object's plane (figure/object_diagram.h): the
// boxes that hold them, lines of action across a box, and the motion arrows beside the
// object. Length units, y up, angles counter-clockwise from +x.

#include <limits>

#include "iglic/core/object.h"
#include "iglic/figure/object_diagram.h"

namespace iglic::figure {

/// The point `length` from `from` in the direction `angle`.
PlanarPoint along(PlanarPoint from, double angle, double length);

/// The smallest box holding every point added; empty (x_min > x_max) until one is.
class BoundsOf {
 public:
  void add(PlanarPoint p);
  void add(const Arrow& arrow);
  /// Points along the arc, so that the box holds all of it.
  void add(const RotationArrow& rotation);
  const DiagramBounds& bounds() const { return bounds_; }

 private:
  static constexpr double kHuge = std::numeric_limits<double>::infinity();
  DiagramBounds bounds_{kHuge, kHuge, -kHuge, -kHuge};
};

/// How far `p` lies from the segment from `a` to `b`.
double distance_to_segment(PlanarPoint p, PlanarPoint a, PlanarPoint b);

/// How close the two arrows come: zero where they cross.
double distance_between(const Arrow& one, const Arrow& other);

/// True if `p` lies inside the polygon (even-odd rule; a point on the boundary may go
/// either way).
bool inside_polygon(const Polygon& polygon, PlanarPoint p);

/// The bounding box of the polygon's vertices.
DiagramBounds bounds_of(const Polygon& polygon);

/// The part of the line through `point` along `angle` inside `box`, which holds `point`.
Segment line_across(PlanarPoint point, double angle, const DiagramBounds& box);

/// The rotation about support contact `pivot` (3 or 4): counter-clockwise about contact 3,
/// clockwise about 4, with a radius of kRotationRadius times `size` (the object's size),
/// less where a finger is close to the pivot. The arc lies on the free side of the pivot,
/// between the object's edge there and the support, or over the top of the pivot where that
/// side is too narrow.
RotationArrow rotation_about(const PlacedObject& object, int pivot, double size);

/// Lifting clear: straight up above the object, over G.
Arrow lift_arrow(const PlacedObject& object, double size);

/// Sliding: along the support beside the object, at G's height, toward +x or -x.
Arrow slide_arrow(const PlacedObject& object, bool toward_plus_x, double size);

}  // namespace iglic::figure
