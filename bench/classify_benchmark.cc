// Throughput of the liftability core and of the CSV batch path, without process start-up.
// Build with -DIGLIC_BUILD_BENCHMARKS=ON; run build/.../bench/iglic_benchmarks.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "iglic/core/angles.h"
#include "iglic/core/liftability.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/core/number_format.h"
#include "iglic/io/number_text.h"
#include "iglic/io/result_writer.h"
#include "iglic/io/streams.h"

namespace {

std::vector<iglic::GraspConfiguration> random_grasps(std::size_t count) {
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> psi1(iglic::kHalfPi, 3 * iglic::kHalfPi);
  std::uniform_real_distribution<double> psi2(-iglic::kHalfPi, iglic::kHalfPi);
  std::uniform_real_distribution<double> ratio(-2.5, 2.5);
  std::uniform_real_distribution<double> tg_ratio(-1.0, 0.0);
  std::vector<iglic::GraspConfiguration> grasps(count);
  for (auto& grasp : grasps) {
    grasp = {psi1(random), psi2(random), ratio(random), tg_ratio(random)};
  }
  return grasps;
}

// The closed forms alone: one classify() per grasp.
void BM_Classify(benchmark::State& state) {
  const auto grasps = random_grasps(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(iglic::classify(grasps[i++ & 4095]));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Classify);

// Shortest round-trip formatting, the largest cost of CSV output.
void BM_AppendNumber(benchmark::State& state) {
  const auto grasps = random_grasps(4096);
  std::string out;
  std::size_t i = 0;
  for (auto _ : state) {
    out.clear();
    iglic::append_number(out, grasps[i++ & 4095].psi1);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_AppendNumber);

// The whole batch path on an in-memory CSV file: read, classify, write to /dev/null.
void BM_CsvBatch(benchmark::State& state) {
  const auto grasps = random_grasps(static_cast<std::size_t>(state.range(0)));
  std::string csv = "psi1,psi2,ratio,tg_ratio\n";
  for (const auto& grasp : grasps) {
    for (const double value : {grasp.psi1, grasp.psi2, grasp.ratio, *grasp.tg_ratio}) {
      iglic::append_number(csv, value);
      csv += ',';
    }
    csv.back() = '\n';
  }
  std::FILE* input = std::tmpfile();
  std::fwrite(csv.data(), 1, csv.size(), input);
  std::fflush(input);
  std::FILE* output = std::fopen("/dev/null", "w");

  struct Visitor : iglic::io::GraspVisitor {
    iglic::io::ResultWriter* writer{};
    bool on_grasp(const iglic::io::GraspInput& in) override {
      writer->write(in, iglic::classify(in.grasp));
      return true;
    }
    bool on_record_error(const iglic::io::RecordError&) override { return false; }
    void on_warning(std::string_view) override {}
  };
  for (auto _ : state) {
    std::rewind(input);
    iglic::io::OutputSink sink(fileno(output));
    iglic::io::LineReader reader(fileno(input), [&sink] { sink.flush(); });
    const auto writer = iglic::io::make_result_writer(iglic::io::OutputFormat::csv, sink, false);
    Visitor visitor;
    visitor.writer = writer.get();
    writer->begin();
    iglic::io::read_grasps(reader, iglic::io::InputFormat::csv, "bench", visitor);
    writer->end();
    sink.flush();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
  std::fclose(input);
  std::fclose(output);
}
BENCHMARK(BM_CsvBatch)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
