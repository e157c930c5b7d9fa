#pragma once
// Readers for batches of grasp configurations: CSV with a header row, JSON Lines, and a
// JSON document {"grasps": [...]}. Every reader streams: it hands each grasp to a visitor
// as soon as it has been read and keeps nothing, so memory stays constant however long the
// input. Errors name their place: `grasps.csv:17: column psi2: "abc" is not an angle`,
// `grasps.json:4:18: $.grasps[2].psi1: ...`.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "iglic/core/liftability.h"
#include "iglic/io/streams.h"

namespace iglic::io {

enum class InputFormat { csv, jsonl, json };

/// The format named by a file's extension (.csv, .jsonl or .ndjson, .json), if any.
std::optional<InputFormat> input_format_from_path(std::string_view path);
/// The format named by `csv`, `jsonl` or `json`, if any.
std::optional<InputFormat> input_format_from_name(std::string_view name);
std::string_view input_format_name(InputFormat format);
/// The format to read `path` in ("-" is standard input): the one `named` names (csv, jsonl,
/// json) if given, else the one the extension names. Empty when neither tells, with `why`
/// saying what to give.
std::optional<InputFormat> choose_input_format(std::string_view path,
                                               const std::optional<std::string>& named,
                                               std::string& why);

/// One grasp as read: its configuration and an optional name.
struct GraspInput {
  std::optional<std::string> name{};
  GraspConfiguration grasp{};
};

/// A record that could not be read. The run may go on past it (`--keep-going`).
struct RecordError {
  std::string message{};            ///< With its place: `grasps.csv:17: column psi2: ...`.
  std::optional<std::string> name{};  ///< The record's name, when it could be read.
};

/// Chart settings that a JSON document may carry beside its grasps.
struct ChartSettings {
  std::optional<std::string> title{};
  std::optional<std::vector<double>> ratios{};  ///< The curve family, moment-arm ratios.
  std::optional<bool> degrees{};                ///< "units": "deg" (true) or "rad" (false).
};

/// What a reader hands its records to. Each on_ function returns false to stop reading.
class GraspVisitor {
 public:
  virtual ~GraspVisitor() = default;
  virtual bool on_grasp(const GraspInput& input) = 0;
  virtual bool on_record_error(const RecordError& error) = 0;
  /// Something suspicious but harmless, such as an unknown column; once per kind.
  virtual void on_warning(std::string_view message) = 0;
};

/// How reading ended.
struct ReadOutcome {
  enum class Kind {
    finished,      ///< The whole input was read.
    stopped,       ///< The visitor asked to stop.
    invalid,       ///< The input as a whole is malformed (bad header, bad JSON syntax).
    unreadable,    ///< The input could not be read (an I/O error).
  };
  Kind kind{Kind::finished};
  std::string message{};  ///< For invalid and unreadable, with the place.
  ChartSettings settings{};  ///< For JSON documents: what the document carried.
};

/// Reads every record from `reader` in `format`, handing them to `visitor` in input order.
/// `source_name` names the input in messages (a path, or `<stdin>`).
ReadOutcome read_grasps(LineReader& reader, InputFormat format, std::string_view source_name,
                        GraspVisitor& visitor);

}  // namespace iglic::io
