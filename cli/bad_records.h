#pragma once
// What a batch does with a bad record, the same in classify and analyze, on one thread or
// on many (README, "Exit status"): the rows before it come out before its message; without
// --keep-going the run stops there; and any bad record makes the exit status 2.

#include <string_view>

#include "iglic/io/streams.h"

namespace iglic::cli {

class BadRecordPolicy {
 public:
  BadRecordPolicy(io::OutputSink& sink, bool keep_going) : sink_(sink), keep_going_(keep_going) {}

  /// Says a bad record's `message` after the rows before it; true where the run goes on.
  bool report(std::string_view message);
  /// Says a warning after the rows before it.
  void warn(std::string_view message);
  bool seen() const { return seen_; }

 private:
  io::OutputSink& sink_;
  bool keep_going_;
  bool seen_{false};
};

}  // namespace iglic::cli
