#pragma once
// JSON input for record readers, streamed: nlohmann's SAX parser reads a document
// {"grasps": [...], ...} or JSON Lines (a record a line) as the bytes arrive, and each
// record's values go to a reader of that kind of record, one event at a time, with the
// value's path within the record and its position in the input. Neither a document nor
// a record is ever held whole, so memory stays constant however long the input.
//
// The stream owns what every kind of record shares: walking the records array or the
// lines, positions (line:column in a document, the line in JSON Lines), JSON paths for
// messages, skipping what a reader does not read, keys that appear twice, and syntax
// errors. A record reader owns what a record's values mean; the top-level keys beside the
// records array go to a settings reader.

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "iglic/io/grasp_reader.h"
#include "iglic/io/line_blocks.h"
#include "iglic/io/streams.h"
#include "iglic/io/unknown_key_warnings.h"

namespace iglic::io {

/// Where an event happened in the input: where the parser is when it reports the event,
/// just past the value (nlohmann reads a byte or two ahead), as messages have always named
/// it.
struct JsonPosition {
  std::string_view source_name{};
  std::size_t line{};    ///< From 1; 0 before the first byte.
  std::size_t column{};  ///< The byte's, from 1, where with_column.
  bool with_column{};    ///< False in JSON Lines, whose messages name the line only.
  /// As messages name it: `grasps.json:4:18`, or `grasps.jsonl:4` in JSON Lines.
  std::string text() const;
  /// Appends text() to `text`.
  void append_text(std::string& text) const;
};

/// One step of a JSON path: a key of an object, or an index into an array.
struct JsonStep {
  bool in_array{};
  std::string key{};    ///< In an object.
  std::size_t index{};  ///< In an array, from 0.
};

/// The path of an event's value. It runs from the root of the input; a reader's own part
/// starts below its root: the record for a record reader, the document for settings.
class JsonPath {
 public:
  JsonPath(std::span<const JsonStep> steps, std::size_t root_depth)
      : steps_(steps), root_depth_(root_depth) {}

  /// How many steps the value is below the reader's root: 0 for the root itself.
  std::size_t depth() const { return steps_.size() - root_depth_; }
  /// The `i`-th step below the reader's root, from 0. Precondition: i < depth().
  const JsonStep& step(std::size_t i) const { return steps_[root_depth_ + i]; }
  /// The step that names the value in its object or array. Precondition: depth() > 0.
  const JsonStep& last() const { return steps_.back(); }
  /// The path of the value `depth` steps below the reader's root that holds this one.
  /// Precondition: depth <= depth().
  JsonPath head(std::size_t depth) const {
    return JsonPath(steps_.first(root_depth_ + depth), root_depth_);
  }
  /// The whole path as messages write it: `$.grasps[2].psi1`, `$["two words"]`.
  std::string text() const;
  /// Appends text() to `text`.
  void append_text(std::string& text) const;

 private:
  std::span<const JsonStep> steps_;
  std::size_t root_depth_;
};

/// A value that is not an object or array.
struct JsonScalar {
  enum class Kind { null, boolean, number, string };
  Kind kind{Kind::null};
  double number{};          ///< For a number.
  std::string_view text{};  ///< A string, or a number's text; valid during the event only.
};

enum class JsonContainer { object, array };

/// What the stream does with an object or array that a reader was told begins.
enum class JsonNext {
  read,  ///< Hand over the events of what it holds, and its end.
  skip,  ///< Pass over it whole: no events for what it holds, nor for its end.
};

/// Reads one kind of record from JSON events. A record is an object: an element of a
/// document's records array, or the whole of a line of JSON Lines. For each, the stream
/// calls begin_record(), then the events of the values inside in input order, with their
/// paths below the record, then end_record(), and then hand_over() once it knows the
/// record is whole: at once in a document, at the end of the line in JSON Lines, so that
/// a line with text after its object is one bad record and not a result and an error.
class JsonRecordReader {
 public:
  virtual ~JsonRecordReader() = default;

  /// What the records are called in messages: `grasp object`.
  virtual std::string_view record_name() const = 0;
  /// The shape of a record, for messages: `{"psi1": ..., "psi2": ..., "ratio": ...}`.
  virtual std::string record_shape() const = 0;

  /// A record begins: its `{` is at `position`.
  virtual void begin_record(const JsonPosition& position) = 0;
  /// A scalar at `path`, one step or more below the record.
  virtual void scalar(const JsonScalar& scalar, const JsonPath& path,
                      const JsonPosition& position) = 0;
  /// An object or array at `path`, one step or more below the record, begins; the reader
  /// says whether to read what it holds or to skip it.
  virtual JsonNext begin_container(JsonContainer container, const JsonPath& path,
                                   const JsonPosition& position) = 0;
  /// The end of an object or array the reader chose to read. A reader that skips every
  /// container needs no override.
  virtual void end_container(JsonContainer container, const JsonPath& path,
                             const JsonPosition& position);
  /// What the stream found wrong in the record being read: a key that appears twice.
  /// `place` is where (`grasps.json:3:12`), `problem` what (`$.grasps[2].psi1 appears
  /// twice`); the reader words the message, so that it may name its record between them.
  virtual void fault(std::string place, std::string problem) = 0;
  /// The record's `}` is at `position`; `path` is the record's own.
  virtual void end_record(const JsonPath& path, const JsonPosition& position) = 0;

  /// Hands over the record last ended. Returns false to stop reading.
  virtual bool hand_over() = 0;
  /// A whole line of JSON Lines, not blank, before the stream parses it: a reader that
  /// reads the common shape of its records faster than the stream's walk reads and hands
  /// over the record here, and returns what hand_over() would have; it returns nothing,
  /// having changed nothing, where the line is not of that shape or is bad in any way,
  /// and the stream reads the line as usual. By default, nothing.
  virtual std::optional<bool> read_plain_line(std::string_view line);
  /// Hands over, as a bad record, what was read where a record belongs but is none: not
  /// an object, or a line of broken JSON: at `place`, `problem`, as for fault(). Returns
  /// false to stop reading.
  virtual bool hand_over_unreadable(std::string place, std::string problem) = 0;
};

/// Reads a document's settings: the top-level keys it knows, other than the records
/// array. Each event returns what makes the document invalid, without the place (the
/// stream puts it in front), or nothing.
class JsonSettingsReader {
 public:
  virtual ~JsonSettingsReader() = default;

  /// The keys it reads, in the order messages list them.
  virtual std::span<const std::string_view> keys() const = 0;
  /// A scalar at `path`: a key's value (depth 1) or inside one.
  virtual std::optional<std::string> scalar(const JsonScalar& scalar, const JsonPath& path) = 0;
  /// An object or array at `path` begins; what it holds is read.
  virtual std::optional<std::string> begin_container(JsonContainer container,
                                                     const JsonPath& path) = 0;
};

/// Reads a JSON document `{"<records_key>": [...], ...}`: each element of the records
/// array goes to `records`, the keys that `settings` reads to it, and any other key is
/// passed over with a warning. `source_name` names the input in messages.
ReadOutcome read_json_document(LineReader& reader, std::string_view source_name,
                               std::string_view records_key, JsonRecordReader& records,
                               JsonSettingsReader& settings, UnknownKeyWarnings& warnings);

/// Reads a JSON document that is either `{"<records_key>": [...]}`, each element of the
/// array a record, or one record itself. Which, the first key tells: the document is one
/// record unless that key is `records_key`. Other keys beside the records array are passed
/// over with a warning.
ReadOutcome read_json_records_or_record(LineReader& reader, std::string_view source_name,
                                        std::string_view records_key, JsonRecordReader& records,
                                        UnknownKeyWarnings& warnings);

/// Reads JSON Lines, a record a line (blank lines are passed over). A line that is not one
/// well-formed record is a bad record, and the next line starts afresh.
ReadOutcome read_json_lines(LineReader& reader, std::string_view source_name,
                            JsonRecordReader& records);

/// Reads JSON Lines a block at a time (iglic/io/line_blocks.h), as read_json_lines reads
/// them, each block apart from the rest, so that blocks can be read on several threads
/// (one reader each). Its parser state is kept from block to block.
class JsonLineBlockReader {
 public:
  JsonLineBlockReader(std::string_view source_name, JsonRecordReader& records);
  ~JsonLineBlockReader();
  JsonLineBlockReader(const JsonLineBlockReader&) = delete;
  JsonLineBlockReader& operator=(const JsonLineBlockReader&) = delete;

  /// Hands over the block's records in order; false where the record reader stopped.
  bool read(const LineBlock& block);

 private:
  class Handler;
  JsonRecordReader& records_;
  std::unique_ptr<Handler> handler_;
};

}  // namespace iglic::io
