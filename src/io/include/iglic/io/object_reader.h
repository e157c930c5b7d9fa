#pragma once
// Readers for objects with their fingers: a JSON document holding one object or
// {"objects": [...]}, or JSON Lines, an object a line. Like the grasp readers they stream:
// each object goes to a visitor as soon as it has been read, and memory per object is its
// own vertices and fingers. Errors name their place and JSON path:
// `objects.json:3:18: $.objects[1].polygon[2][0]: must be a finite number`.
//
// The reader checks the input's shape and types only; whether the geometry makes an
// object that rests and can be grasped is the core's place_object to say, worded with the
// object's place (ObjectVisitor::on_object).

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "iglic/core/object.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/io/line_blocks.h"
#include "iglic/io/streams.h"
#include "iglic/io/unknown_key_warnings.h"

namespace iglic::io {

enum class ObjectInputFormat { json, jsonl };

/// The format to read `path` in ("-" is standard input): the one `named` names (json,
/// jsonl) if given, else the one the extension names (.json; .jsonl or .ndjson). Empty when
/// neither tells, with `why` saying what to give.
std::optional<ObjectInputFormat> choose_object_input_format(
    std::string_view path, const std::optional<std::string>& named, std::string& why);

std::string_view object_input_format_name(ObjectInputFormat format);

/// What a reader hands its objects to. Each on_ function returns false to stop reading.
class ObjectVisitor {
 public:
  virtual ~ObjectVisitor() = default;
  /// An object whose input is well formed. `place` names it in messages, position and
  /// path: `objects.json:2:1: $.objects[0]`, `objects.jsonl:3: $`.
  virtual bool on_object(const ObjectDescription& object, std::string_view place) = 0;
  virtual bool on_record_error(const RecordError& error) = 0;
  /// Something suspicious but harmless, such as an unknown key; once per key.
  virtual void on_warning(std::string_view message) = 0;
  /// From an ObjectLineBlockReader, which reads a block apart from the rest of the input:
  /// a warning about an unknown key that the input's one deciding UnknownKeyWarnings
  /// gives or not, in input order (iglic/io/unknown_key_warnings.h). By default it is
  /// given as it is.
  virtual void on_undecided_warning(const UnknownKeyWarning& warning) {
    on_warning(warning.place + ": " + warning.message);
  }
};

/// Whether an object must list its fingers (analyze, draw) or may leave them out (plan,
/// which places its own).
enum class FingersInInput { required, optional };

/// Reads every object from `reader` in `format`, handing them to `visitor` in input order.
/// `source_name` names the input in messages (a path, or `<stdin>`).
ReadOutcome read_objects(LineReader& reader, ObjectInputFormat format,
                         std::string_view source_name, ObjectVisitor& visitor,
                         FingersInInput fingers = FingersInInput::required);

/// Reads the objects of JSON Lines a block at a time (iglic/io/line_blocks.h), each block
/// apart from the rest of the input, so that blocks can be read on several threads, one
/// reader each: the same objects and errors, with the same places, as read_objects, in
/// input order within the block. Warnings about unknown keys go to the visitor's
/// on_undecided_warning. Its parser's memory is kept from block to block.
class ObjectLineBlockReader {
 public:
  /// `source_name` names the input in messages; `visitor` must outlive the reader.
  ObjectLineBlockReader(std::string_view source_name, ObjectVisitor& visitor);
  ~ObjectLineBlockReader();
  ObjectLineBlockReader(const ObjectLineBlockReader&) = delete;
  ObjectLineBlockReader& operator=(const ObjectLineBlockReader&) = delete;

  /// Hands the block's objects to the visitor; false where the visitor stopped.
  bool read(const LineBlock& block);

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

/// True when the JSON or JSON Lines input at `fd`, a file that can be read from any offset,
/// holds objects rather than grasps: the first object's first key that only one of the two
/// has is an object's (`objects`, `polygon`, `fingers`, `cg`, `rest_on_edge`). Looks at
/// the first 64 KiB without moving the file's offset; false for a pipe, or when nothing
/// there tells.
bool input_holds_objects(int fd);

/// How messages name a refused object: `<place> (<name>): <the core's sentence>`, the name
/// left out where the object has none.
std::string describe_object_error(std::string_view place, const ObjectDescription& object,
                                  const ObjectError& error);

}  // namespace iglic::io
