// Fuzz target: the object reader, through io::read_objects (the first byte picks the
// format: JSON Lines when it is odd, a JSON document when even; the rest is the input), the core's place_object and analyze_object, and all four
// analysis writers: what the reader lets through must be placed or refused as a value,
// and every refusal must name its place.
//
// Properties checked beyond "no crash, no sanitizer report":
// - every message, warning and input-level error names its place (reader_fuzzing.h);
// - every refusal of place_object worded with its place does too;
// - the JSON Lines output of each analysed object is valid JSON.

#include <sys/mman.h>
#include <unistd.h>

#include <fcntl.h>
#include <memory>
#include <variant>

#include <nlohmann/json.hpp>

#include "iglic/core/object_analysis.h"
#include "iglic/io/analysis_writer.h"
#include "iglic/io/object_reader.h"
#include "reader_fuzzing.h"

namespace iglic::fuzzing {
namespace {

class AnalyzingVisitor : public io::ObjectVisitor {
 public:
  explicit AnalyzingVisitor(int null_fd) {
    for (int k = 0; k < 4; ++k) {
      sinks_[k] = std::make_unique<io::OutputSink>(null_fd);
      writers_[k] = io::make_analysis_writer(static_cast<io::OutputFormat>(k), *sinks_[k],
                                             /*error_column=*/true);
      writers_[k]->begin();
    }
    check_sink_ = std::make_unique<io::OutputSink>(null_fd);
    check_writer_ = io::make_analysis_writer(io::OutputFormat::jsonl, *check_sink_, false);
  }

  bool on_object(const ObjectDescription& object, std::string_view place) override {
    require_place(place);
    auto placed = place_object(object);
    if (const auto* error = std::get_if<ObjectError>(&placed)) {
      io::RecordError record_error;
      record_error.message = io::describe_object_error(place, object, *error);
      return on_record_error(record_error);
    }
    const ObjectAnalysis analysis = analyze_object(std::get<PlacedObject>(std::move(placed)));
    for (auto& writer : writers_) writer->write(analysis);
    for (auto& sink : sinks_) sink->maybe_flush();
    check_writer_->write(analysis);
    require(nlohmann::json::accept(check_sink_->buffer()));
    check_sink_->buffer().clear();
    return true;
  }
  bool on_record_error(const io::RecordError& error) override {
    require_place(error.message);
    for (auto& writer : writers_) writer->write_error(error);
    return true;  // as with --keep-going: read everything
  }
  void on_warning(std::string_view message) override { require_place(message); }

  void finish() {
    for (auto& writer : writers_) writer->end();
    for (auto& sink : sinks_) sink->flush();
  }

 private:
  std::unique_ptr<io::OutputSink> sinks_[4];
  std::unique_ptr<io::AnalysisWriter> writers_[4];
  std::unique_ptr<io::OutputSink> check_sink_;
  std::unique_ptr<io::AnalysisWriter> check_writer_;
};

}  // namespace
}  // namespace iglic::fuzzing

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace iglic;
  using fuzzing::require;
  static const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  // The first byte picks the format, so one corpus covers both.
  if (size == 0) return 0;
  const io::ObjectInputFormat format =
      data[0] % 2 == 1 ? io::ObjectInputFormat::jsonl : io::ObjectInputFormat::json;
  ++data;
  --size;
  const int input_fd = ::memfd_create("fuzz-input", MFD_CLOEXEC);
  require(input_fd >= 0 && null_fd >= 0);
  std::size_t written = 0;
  while (written < size) {
    const ssize_t count = ::write(input_fd, data + written, size - written);
    require(count > 0);
    written += static_cast<std::size_t>(count);
  }
  require(::lseek(input_fd, 0, SEEK_SET) == 0);
  {
    io::LineReader reader(input_fd);
    fuzzing::AnalyzingVisitor visitor(null_fd);
    const io::ReadOutcome outcome = io::read_objects(reader, format, fuzzing::kSourceName, visitor);
    visitor.finish();
    require(outcome.kind != io::ReadOutcome::Kind::stopped);
    if (outcome.kind != io::ReadOutcome::Kind::finished) fuzzing::require_place(outcome.message);
  }
  ::close(input_fd);
  return 0;
}
