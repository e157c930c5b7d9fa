#pragma once
// Random simple polygons for the core's tests, from a seeded generator.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "iglic/core/angles.h"
#include "iglic/core/polygon.h"

namespace iglic::test {

// A random star-shaped polygon about the origin with `n` vertices, resting on an edge from
// (-0.8, -1.2) to (0.9, -1.2) (the last edge): every other vertex lies at distance 0.4 to
// 1 from the origin, so above that edge, at increasing angles outside the edge's sector.
// Vertices at increasing angles about a point make a simple polygon where every angular
// gap is below pi, as it is but for the fewest vertices; tests that need it check it.
inline Polygon random_resting_polygon(std::mt19937_64& random, std::size_t n) {
  const double left = std::atan2(-1.2, -0.8) + kTwoPi;   // about 236 degrees
  const double right = std::atan2(-1.2, 0.9) + kTwoPi;   // about 307 degrees
  std::uniform_real_distribution<double> angle(right - kTwoPi, left);
  std::uniform_real_distribution<double> radius(0.4, 1.0);
  std::vector<double> angles(n - 2);
  for (double& a : angles) a = angle(random);
  std::sort(angles.begin(), angles.end());
  Polygon polygon;
  polygon.vertices.push_back({0.9, -1.2});
  for (const double a : angles) {
    const double r = radius(random);
    polygon.vertices.push_back({r * std::cos(a), r * std::sin(a)});
  }
  polygon.vertices.push_back({-0.8, -1.2});
  return polygon;
}

}  // namespace iglic::test
