// Cost of choosing grasps: the margins of one grasp (target: under 10 microseconds), the
// arc margin of an object's grasp, and whole plans of 1,000 x 1,000 finger pairs on a
// 100-vertex object (target, whole process and map included: under 0.5 s on two cores;
// scripts/time-plan.sh times the process). Build with -DIGLIC_BUILD_BENCHMARKS=ON; run
// build/.../bench/iglic_planning_benchmarks.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <variant>
#include <vector>

#include "iglic/core/angles.h"
#include "iglic/core/arc_margin.h"
#include "iglic/core/chart_margins.h"
#include "iglic/core/grasp_plan.h"
#include "iglic/core/object.h"

namespace {

// Grasps inside the chart, with t_g/t3 known (the harder margins: the trade curve).
std::vector<std::pair<iglic::GraspConfiguration, iglic::LiftabilityResult>> chart_grasps() {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> psi1(iglic::kHalfPi, 3 * iglic::kHalfPi);
  std::uniform_real_distribution<double> psi2(-iglic::kHalfPi, iglic::kHalfPi);
  std::uniform_real_distribution<double> ratio(-2.5, 2.5);
  std::uniform_real_distribution<double> tg_ratio(-0.95, -0.05);
  std::vector<std::pair<iglic::GraspConfiguration, iglic::LiftabilityResult>> grasps;
  for (int i = 0; i < 4096; ++i) {
    const iglic::GraspConfiguration grasp{psi1(random), psi2(random), ratio(random), tg_ratio(random)};
    grasps.emplace_back(grasp, iglic::classify(grasp));
  }
  return grasps;
}

void BM_AngleMargin(benchmark::State& state) {
  const auto grasps = chart_grasps();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [grasp, result] = grasps[i++ & 4095];
    benchmark::DoNotOptimize(iglic::angle_margin(grasp, result));
  }
}
BENCHMARK(BM_AngleMargin)->Unit(benchmark::kMicrosecond);

void BM_RatioMargin(benchmark::State& state) {
  const auto grasps = chart_grasps();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [grasp, result] = grasps[i++ & 4095];
    benchmark::DoNotOptimize(iglic::ratio_margin(grasp, result));
  }
}
BENCHMARK(BM_RatioMargin)->Unit(benchmark::kMicrosecond);

// A lobed object of `n` vertices resting on its first edge.
iglic::ObjectDescription lobed_object(std::size_t n) {
  iglic::ObjectDescription object;
  object.name = "lobed";
  object.polygon.vertices = {{-0.8, -1.0}, {0.8, -1.0}};
  for (std::size_t k = 0; k + 2 < n; ++k) {
    const double a = -0.25 * iglic::kPi + 1.5 * iglic::kPi * static_cast<double>(k) / static_cast<double>(n - 2);
    const double r = 1 + 0.12 * std::sin(6 * a);
    object.polygon.vertices.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return object;
}

// The arc margin of a grasp with fingers on opposite sides of a 100-vertex object.
void BM_ArcMargin(benchmark::State& state) {
  iglic::ObjectDescription description = lobed_object(100);
  description.fingers = {{iglic::EdgePosition{20, 0.4}, "", std::nullopt},
                         {iglic::EdgePosition{80, 0.6}, "", std::nullopt}};
  const auto object = std::get<iglic::PlacedObject>(iglic::place_object(description));
  const iglic::BoundaryPath path(object);
  const iglic::Outcome outcome = iglic::Outcome::break4;
  for (auto _ : state) benchmark::DoNotOptimize(iglic::arc_margin(object, path, outcome));
}
BENCHMARK(BM_ArcMargin)->Unit(benchmark::kMicrosecond);

// The plan of 1,000 positions per finger (499,500 pairs), on 1 and 2 threads.
void BM_Plan1000(benchmark::State& state) {
  const iglic::ObjectDescription description = lobed_object(100);
  iglic::PlanRequest request;
  request.resolution = 1000;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        iglic::plan_grasps(description, request, static_cast<std::size_t>(state.range(0))));
  }
}
BENCHMARK(BM_Plan1000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
