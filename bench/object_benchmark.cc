// Cost of analysing one object: validating and placing it, its two-finger grasp on the
// chart and its contact warnings, for a 1,000-vertex object (target: under 1 ms) and an
// 8-vertex one; and the exact feasibility of three fingers. Then the stream that
// `iglic analyze --format jsonl` runs, in-process, split into its parts: 8-vertex objects
// read only, read and analysed, and read, analysed and written. Build with
// -DIGLIC_BUILD_BENCHMARKS=ON; run build/.../bench/iglic_object_benchmarks.

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <variant>

#include "iglic/core/angles.h"
#include "iglic/core/contact_warnings.h"
#include "iglic/core/finger_feasibility.h"
#include "iglic/core/object.h"
#include "iglic/core/object_analysis.h"
#include "iglic/core/two_finger_grasp.h"
#include "iglic/io/analysis_writer.h"
#include "iglic/io/object_reader.h"
#include "iglic/io/streams.h"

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

// JSON Lines of `count` 8-vertex objects as scripts/random-objects.sh writes them, in an
// anonymous memory file: a base on the support and six vertices around (0, 1).
int object_lines_file(std::size_t count) {
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::string text;
  char number[64];
  for (std::size_t i = 0; i < count; ++i) {
    text += "{\"name\":\"o" + std::to_string(i) + "\",\"polygon\":[[-1,0],[1,0]";
    for (int k = 0; k < 6; ++k) {
      const double angle = (-15.0 + 42.0 * k) * iglic::kPi / 180.0;
      const double r = 0.9 + 0.4 * unit(random);
      std::snprintf(number, sizeof number, ",[%.6f,%.6f]", r * std::cos(angle),
                    1 + r * std::sin(angle));
      text += number;
    }
    std::snprintf(number, sizeof number, "%.6f},{\"edge\":6,\"at\":%.6f}]}\n",
                  0.1 + 0.8 * unit(random), 0.1 + 0.8 * unit(random));
    text += "],\"fingers\":[{\"edge\":2,\"at\":";
    text += number;
  }
  const int fd = ::memfd_create("objects", MFD_CLOEXEC);
  if (::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) std::abort();
  return fd;
}

// How far down the pipeline each object goes.
enum class Stage { read, analyse, write };

class StreamVisitor : public iglic::io::ObjectVisitor {
 public:
  StreamVisitor(Stage stage, iglic::io::AnalysisWriter& writer, iglic::io::OutputSink& sink)
      : stage_(stage), writer_(writer), sink_(sink) {}
  bool on_object(const iglic::ObjectDescription& object, std::string_view) override {
    if (stage_ == Stage::read) return true;
    auto placed = iglic::place_object(object);
    if (std::holds_alternative<iglic::ObjectError>(placed)) return true;
    const iglic::ObjectAnalysis analysis =
        iglic::analyze_object(std::get<iglic::PlacedObject>(std::move(placed)));
    if (stage_ == Stage::write) writer_.write(analysis);
    benchmark::DoNotOptimize(analysis);
    return true;
  }
  bool on_record_error(const iglic::io::RecordError&) override { return true; }
  void on_warning(std::string_view) override {}

 private:
  Stage stage_;
  iglic::io::AnalysisWriter& writer_;
  iglic::io::OutputSink& sink_;
};

void BM_AnalyzeObjectStream(benchmark::State& state) {
  constexpr std::size_t kObjects = 10000;
  const Stage stage = static_cast<Stage>(state.range(0));
  const int input = object_lines_file(kObjects);
  const int output = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  for (auto _ : state) {
    ::lseek(input, 0, SEEK_SET);
    iglic::io::LineReader reader(input);
    iglic::io::OutputSink sink(output);
    const auto writer = iglic::io::make_analysis_writer(iglic::io::OutputFormat::jsonl, sink, false);
    StreamVisitor visitor(stage, *writer, sink);
    iglic::io::read_objects(reader, iglic::io::ObjectInputFormat::jsonl, "objects", visitor);
    sink.flush();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(kObjects));
  ::close(input);
  ::close(output);
}
// 0: read only; 1: read and analysed; 2: read, analysed and written as JSON Lines.
BENCHMARK(BM_AnalyzeObjectStream)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
