#pragma once
// Where a writer's text goes: a sink's buffer, flushed as it fills, or, for a row writer
// (rows formatted on a worker thread, written later in input order), a string that holds
// bare rows: no header, nothing between or around them.

#include <string>

#include "iglic/io/streams.h"

namespace iglic::io {

class WriterOutput {
 public:
  explicit WriterOutput(OutputSink& sink) : out_(sink.buffer()), sink_(&sink) {}
  explicit WriterOutput(std::string& rows) : out_(rows) {}
  std::string& text() { return out_; }
  bool rows_only() const { return sink_ == nullptr; }
  void maybe_flush() {
    if (sink_ != nullptr) sink_->maybe_flush();
  }

 private:
  std::string& out_;
  OutputSink* sink_{nullptr};
};

}  // namespace iglic::io
