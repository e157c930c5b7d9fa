#pragma once
// Objects for the core's tests, designed so that their numbers can be checked by hand, and
// random fingers (seeded) for the properties. The paper's two worked examples are kept as
// objects here so that they can become samples.

#include <cmath>
#include <optional>
#include <random>
#include <variant>
#include <vector>

#include "core/random_polygons.h"
#include "iglic/core/angles.h"
#include "iglic/core/object.h"

namespace iglic::test {

// The block of the object format's example: 3 by 2, weight at its centre, fingers level
// with each other on the right side (edge 1, pushing toward -x) and on the left (edge 3).
inline ObjectDescription rectangle() {
  return {"block",
          {{{0, 0}, {3, 0}, {3, 2}, {0, 2}}},
          PlanarPoint{1.5, 1.0},
          std::nullopt,
          {{EdgePosition{1, 0.75}, "right", std::nullopt},
           {EdgePosition{3, 0.75}, "left", std::nullopt}}};
}

// The block with its second finger on the top, its normal given as 200 degrees: down and
// toward -x, into the object, so that both fingers push toward -x and nothing balances them
// along the support (slide).
inline ObjectDescription sliding_block() {
  ObjectDescription block = rectangle();
  block.fingers[1] = {EdgePosition{2, 0.5}, "top", 200.0 * kPi / 180.0};
  return block;
}

// A symmetric trapezoid, 4 wide at the base and 2 at the top, 2 high; the centre of gravity
// is its area centroid (2, 8/9); the fingers at the middles of the slanted sides.
inline ObjectDescription trapezoid() {
  return {"trapezoid",
          {{{0, 0}, {4, 0}, {3, 2}, {1, 2}}},
          std::nullopt,
          std::nullopt,
          {{EdgePosition{1, 0.5}, "right", std::nullopt},
           {EdgePosition{3, 0.5}, "left", std::nullopt}}};
}

// The paper's example (16), Fig. 6, P1: psi1 = pi, psi2 = -pi/4, t2/t3 = -0.75 and
// t_g/t3 = -0.5. A 4 by 5 block with its top-left corner cut at 45 degrees, from (2, 5) to
// (0, 3). Finger 1 on the right side at height 3 sqrt 2, so q = p1 = (4, 3 sqrt 2); finger
// 2 at (0.5, 3.5) on the cut, whose inward normal is -pi/4: t2 = -(dx + dy)/sqrt 2 = 3 with
// t3 = 0 - 4; the weight at x = 2, midway between the support contacts x = 0 and 4.
inline ObjectDescription paper_p1() {
  return {"paper-P1",
          {{{0, 0}, {4, 0}, {4, 5}, {2, 5}, {0, 3}}},
          PlanarPoint{2.0, 2.0},
          std::nullopt,
          {{PlanarPoint{4.0, 3.0 * std::sqrt(2.0)}, "finger 1", std::nullopt},
           {EdgePosition{3, 0.75}, "finger 2", std::nullopt}}};
}

// The paper's example (17), Fig. 8, P2: psi1 = 7pi/6, psi2 = pi/4, t2/t3 = 0.7 and
// t_g/t3 = -0.5. Support contacts at x = 1 and 5 (t3 = -4) with the bottom-left corner cut
// at 45 degrees, from (0, 1) to (1, 0), where finger 2 touches at (0.5, 0.5) with inward
// normal pi/4; the right side rises 0.5 and then leans in at 120 degrees, an edge of length
// 2 with inward normal 7pi/6, where finger 1 touches at a fraction u. Its line of action
// meets x = 5 at q = (5, 0.5 + 4u/sqrt 3), and t2 = (dx - dy)/sqrt 2 = -2.8 fixes
// 4u/sqrt 3 = 5 - 0.5 - 2.8 sqrt 2. The weight at x = 3, midway.
inline ObjectDescription paper_p2() {
  const double root3 = std::sqrt(3.0);
  const double u = (4.5 - 2.8 * std::sqrt(2.0)) * root3 / 4.0;
  return {"paper-P2",
          {{{1, 0}, {5, 0}, {5, 0.5}, {4, 0.5 + root3}, {0, 0.5 + root3}, {0, 1}}},
          PlanarPoint{3.0, 1.0},
          std::nullopt,
          {{EdgePosition{2, u}, "finger 1", std::nullopt},
           {EdgePosition{5, 0.5}, "finger 2", std::nullopt}}};
}

// The placed object, or nothing where place_object refuses it (random objects that
// would tip, say).
inline std::optional<PlacedObject> place(const ObjectDescription& object) {
  auto result = place_object(object);
  if (std::holds_alternative<ObjectError>(result)) return std::nullopt;
  return std::get<PlacedObject>(std::move(result));
}

// Fingers on random edges other than the resting one (the last edge of
// random_resting_polygon), away from their vertices.
inline std::vector<FingerDescription> random_fingers(std::mt19937_64& random, std::size_t n,
                                                     std::size_t count) {
  std::uniform_int_distribution<std::size_t> edge(0, n - 2);
  std::uniform_real_distribution<double> at(0.1, 0.9);
  std::vector<FingerDescription> fingers;
  for (std::size_t i = 0; i < count; ++i) fingers.push_back({EdgePosition{edge(random), at(random)}});
  return fingers;
}

}  // namespace iglic::test
