#pragma once
// The one place where iglic decides what lies "on" a boundary.
//
// Every sign test of the liftability model compares a sum of terms with zero. Evaluated in
// double precision, a quantity that is exactly zero in the mathematics comes out as a few
// units of rounding of its largest term: cos(3pi/2) is -1.8e-16, sin(pi) is 1.2e-16, so a
// rectangle squeezed at equal heights (n24 exactly 0) would read as "breaks contact 4 at
// c2* = 4e15" (docs/tolerance.md). iglic therefore treats a quantity as zero when
// its magnitude is at most kBoundaryTolerance times the magnitude of the terms it is made
// of. The value leaves about four decimal digits of headroom above the rounding that angles
// computed from object geometry carry (a few 1e-16 relative), and is far below any position
// error a real grasp has: a grasp that close to a boundary is on it.

namespace iglic {

/// Relative size below which a sum of terms counts as zero (see the file comment).
inline constexpr double kBoundaryTolerance = 1e-12;

/// Relative difference below which the two liftoff forces of Eq. (8) count as equal, so
/// that both support contacts break at once (`break34`). Fixed by the project's contract.
inline constexpr double kEqualLiftoffTolerance = 1e-9;

/// Fraction of an object's size (the diagonal of its bounding box) within which a point
/// counts as on its boundary, and two parts of the boundary as touching. One reach serves
/// every such question (a finger point snapped to the boundary, a vertex on another edge,
/// an edge too short to have a direction, a vertex resting on the support, the weight's
/// line of action through a support contact) so that "on the boundary" means one thing:
/// were two edges that do not share a vertex closer than the snapping reach, a finger
/// snapped there could land on either, with different normals. Coordinates written as
/// decimals are off by a few 1e-16 of the object's size, so points meant to coincide do
/// within the reach with six digits to spare, and it is far below any physical feature
/// (a nanometre on a metre-long object). docs/tolerance.md states what follows from it.
inline constexpr double kOnBoundaryTolerance = 1e-9;

/// Sign of `value` with a dead band: -1 if value < -band, +1 if value > band, else 0.
/// `scale` is the magnitude of the terms that make up `value` (at least 0).
constexpr int sign_with_tolerance(double value, double scale) {
  const double band = kBoundaryTolerance * scale;
  if (value < -band) return -1;
  if (value > band) return 1;
  return 0;
}

}  // namespace iglic
