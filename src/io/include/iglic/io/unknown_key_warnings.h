#pragma once
// Warnings about keys a reader does not know: once per key and twenty at the most, then
// once more to say so, so that an input with ever new keys neither floods standard error
// nor grows memory. Once per key means once per input, so a part of the input read apart
// from the rest (a block of JSON Lines on a worker thread) cannot decide them: its reader
// leaves them undecided, and the input's one deciding UnknownKeyWarnings takes them in
// input order, with the same outcome as reading the whole input in one pass.

#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <utility>

namespace iglic::io {

/// A warning about an unknown key, before it is decided whether to give it.
struct UnknownKeyWarning {
  std::string key{};      ///< The key as the input spells it (a document's keys as `$.key`).
  std::string place{};    ///< Where it is: `objects.jsonl:4`.
  std::string message{};  ///< What to say: `ignoring unknown key "colour" (known: ...)`.
};

class UnknownKeyWarnings {
 public:
  /// Decides: `warn` gets `<place>: <message>` for the warnings that are given.
  explicit UnknownKeyWarnings(std::function<void(std::string_view)> warn)
      : warn_(std::move(warn)) {}

  /// Leaves the decision to a deciding UnknownKeyWarnings that sees the whole input:
  /// `pass_on` gets the first warning about each key since the last forget().
  static UnknownKeyWarnings undecided(std::function<void(UnknownKeyWarning)> pass_on) {
    UnknownKeyWarnings warnings({});
    warnings.pass_on_ = std::move(pass_on);
    return warnings;
  }

  /// Warns `<place>: <message>`, unless `key` was warned about already or the limit has
  /// been reached; undecided, passes the warning on unless `key` has been passed on since
  /// the last forget().
  void warn(std::string_view key, std::string_view place, std::string_view message);

  /// Undecided: forgets the keys passed on, for a new part of the input.
  void forget() { warned_.clear(); }

 private:
  std::function<void(std::string_view)> warn_;
  std::function<void(UnknownKeyWarning)> pass_on_{};
  std::set<std::string, std::less<>> warned_{};
};

}  // namespace iglic::io
