#pragma once
// What the three reader fuzz targets share: the fuzz data becomes a file descriptor (an
// anonymous memory file) read by io::LineReader, exactly as classify reads a file, and a
// visitor classifies every grasp and writes it in all four output formats, so the writers
// are fuzzed on whatever the readers let through.
//
// Properties checked beyond "no crash, no sanitizer report":
// - every grasp handed over is one the model accepts (grasp_configuration_error is empty);
// - every message, warning and input-level error names its place: it starts with the
//   source name and a colon, and is one line;
// - the JSON Lines output of each accepted grasp is valid JSON.

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fcntl.h>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "iglic/core/liftability.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/io/result_writer.h"
#include "iglic/io/streams.h"

namespace iglic::fuzzing {

inline constexpr std::string_view kSourceName = "fuzz.in";

inline void require(bool condition) {
  if (!condition) std::abort();
}

inline void require_place(std::string_view message) {
  require(message.starts_with(std::string(kSourceName) + ":"));
  require(message.find('\n') == std::string_view::npos);
}

class ClassifyingVisitor : public io::GraspVisitor {
 public:
  explicit ClassifyingVisitor(int null_fd) {
    for (int k = 0; k < 4; ++k) {
      sinks_[k] = std::make_unique<io::OutputSink>(null_fd);
      writers_[k] = io::make_result_writer(static_cast<io::OutputFormat>(k), *sinks_[k],
                                           /*error_column=*/true);
      writers_[k]->begin();
    }
    check_sink_ = std::make_unique<io::OutputSink>(null_fd);
    check_writer_ = io::make_result_writer(io::OutputFormat::jsonl, *check_sink_, false);
  }

  bool on_grasp(const io::GraspInput& input) override {
    require(!grasp_configuration_error(input.grasp));
    const LiftabilityResult result = classify(input.grasp);
    for (auto& writer : writers_) writer->write(input, result);
    for (auto& sink : sinks_) sink->maybe_flush();
    check_writer_->write(input, result);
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
  std::unique_ptr<io::ResultWriter> writers_[4];
  std::unique_ptr<io::OutputSink> check_sink_;
  std::unique_ptr<io::ResultWriter> check_writer_;
};

inline int fuzz_reader(io::InputFormat format, const std::uint8_t* data, std::size_t size) {
  static const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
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
    ClassifyingVisitor visitor(null_fd);
    const io::ReadOutcome outcome = io::read_grasps(reader, format, kSourceName, visitor);
    visitor.finish();
    require(outcome.kind != io::ReadOutcome::Kind::stopped);
    if (outcome.kind != io::ReadOutcome::Kind::finished) require_place(outcome.message);
  }
  ::close(input_fd);
  return 0;
}

}  // namespace iglic::fuzzing
