// Cost of analysing one object: validating and placing it, its two-finger grasp on the
// chart and its contact warnings, for a 1,000-vertex object (target: under 1 ms) and an
// 8-vertex one; and the exact feasibility of three fingers. Build with
// -DIGLIC_BUILD_BENCHMARKS=ON; run build/.../bench/iglic_object_benchmarks.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <variant>

#include "iglic/core/angles.h"
#include "iglic/core/contact_warnings.h"
#include "iglic/core/finger_feasibility.h"
#include "iglic/core/object.h"
#include "iglic/core/two_finger_grasp.h"

namespace {

// A star-shaped object of `n` vertices resting on its last edge, from (-0.8, -1.2) to
// (0.9, -1.2), with fingers on the first quarter (its right) and third quarter (its left)
// of the boundary.
iglic::ObjectDescription star_object(std::size_t n, std::size_t fingers) {
  std::mt19937_64 random(n);
  std::uniform_real_distribution<double> radius(0.6, 1.0);
  const double first = std::atan2(-1.2, 0.9);
  const double last = std::atan2(-1.2, -0.8) + iglic::kTwoPi;
  iglic::ObjectDescription object;
  object.name = "star";
  object.polygon.vertices.push_back({0.9, -1.2});
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double angle = first + (last - first) * double(i) / double(n - 1);
    const double r = radius(random);
    object.polygon.vertices.push_back({r * std::cos(angle), r * std::sin(angle)});
  }
  object.polygon.vertices.push_back({-0.8, -1.2});
  for (std::size_t f = 0; f < fingers; ++f) {
    object.fingers.push_back({iglic::EdgePosition{(n / 4) * (2 * f + 1) % (n - 1), 0.5}});
  }
  return object;
}

void BM_AnalyzeTwoFingerObject(benchmark::State& state) {
  const iglic::ObjectDescription object = star_object(static_cast<std::size_t>(state.range(0)), 2);
  for (auto _ : state) {
    auto placed = iglic::place_object(object);
    const auto& o = std::get<iglic::PlacedObject>(placed);
    benchmark::DoNotOptimize(iglic::analyze_two_fingers(o, 0, 1));
    benchmark::DoNotOptimize(iglic::contact_warnings(o));
  }
}
BENCHMARK(BM_AnalyzeTwoFingerObject)->Arg(8)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_ThreeFingerFeasibility(benchmark::State& state) {
  const auto placed = iglic::place_object(star_object(8, 3));
  const auto& o = std::get<iglic::PlacedObject>(placed);
  for (auto _ : state) benchmark::DoNotOptimize(iglic::analyze_fingers(o));
}
BENCHMARK(BM_ThreeFingerFeasibility)->Unit(benchmark::kMicrosecond);

void BM_ValidatePolygon(benchmark::State& state) {
  const iglic::ObjectDescription object = star_object(static_cast<std::size_t>(state.range(0)), 2);
  for (auto _ : state) benchmark::DoNotOptimize(iglic::polygon_error(object.polygon));
}
BENCHMARK(BM_ValidatePolygon)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
