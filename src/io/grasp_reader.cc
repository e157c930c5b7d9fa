#include "iglic/io/grasp_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <iterator>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "grasp_record_reader.h"
#include "input_lines.h"
#include "iglic/io/number_text.h"
#include "iglic/io/record_fields.h"
#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

// The field named `name` if the readers take it, else null.
const RecordField* input_field_named(std::string_view name) {
  const RecordField* field = record_field_named(name);
  return field != nullptr && field->input != FieldInput::none ? field : nullptr;
}

// `key` as a step of a JSON path: `.psi1` for a plain name, otherwise `["..."]` quoted for
// messages, so that a key holding a line break or invalid UTF-8 still prints on one line.
std::string path_step(std::string_view key) {
  const auto is_name_character = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_';
  };
  bool plain = !key.empty() && key.size() <= 40 && !(key.front() >= '0' && key.front() <= '9');
  for (const char c : key) plain = plain && is_name_character(c);
  std::string step(1, plain ? '.' : '[');
  if (plain) return step.append(key);
  return step.append(quote_for_message(key)).append(1, ']');
}

// ---- JSON ------------------------------------------------------------------------------

using Json = nlohmann::json;

// The keys of a JSON document: its grasps and the chart settings beside them.
constexpr std::array<std::string_view, 4> kDocumentKeys = {"grasps", "title", "ratios", "units"};

// Where a JSON event happened: line and column (0: the column is not known).
struct SourcePosition {
  std::size_t line{};
  std::size_t column{};
};

// Reads grasp records from JSON events. In document mode the events are those of one
// {"grasps": [...], "title": ..., "ratios": [...], "units": ...} document; in line mode, of
// one JSON Lines record, itself a grasp object. Positions are taken as numbers at each event
// and turned into text only for a message.
class GraspSaxHandler : public nlohmann::json_sax<Json> {
 public:
  enum class Mode { document, line };

  GraspSaxHandler(Mode mode, GraspVisitor& visitor, std::string_view source_name,
                  std::function<SourcePosition()> position)
      : mode_(mode), visitor_(visitor), source_name_(source_name),
        position_(std::move(position)) {}

  // For line mode: prepares for the next line.
  void start_line() {
    state_ = State::expect_record;
    depth_to_skip_ = 0;
    pending_.reset();
  }

  // For line mode: hands the line's record to the visitor once the whole line has parsed,
  // so a line with text after its object is one bad record, not a result and an error.
  bool emit_pending_record() {
    if (!pending_) return true;
    const bool keep_reading = pending_->good ? visitor_.on_grasp(pending_->input)
                                             : visitor_.on_record_error(pending_->error);
    pending_.reset();
    return keep_reading;
  }

  bool stopped_by_visitor() const { return stopped_by_visitor_; }
  const std::string& invalid_message() const { return invalid_message_; }
  bool saw_grasps() const { return saw_grasps_; }
  ChartSettings& settings() { return settings_; }

  bool null() override { return on_scalar(Scalar{Scalar::Kind::null}); }
  bool boolean(bool) override { return on_scalar(Scalar{Scalar::Kind::boolean}); }
  bool number_integer(number_integer_t value) override {
    const std::string text = std::to_string(value);
    return on_scalar(Scalar{Scalar::Kind::number, static_cast<double>(value), text});
  }
  bool number_unsigned(number_unsigned_t value) override {
    const std::string text = std::to_string(value);
    return on_scalar(Scalar{Scalar::Kind::number, static_cast<double>(value), text});
  }
  bool number_float(number_float_t value, const string_t& text) override {
    return on_scalar(Scalar{Scalar::Kind::number, value, text});
  }
  bool string(string_t& value) override {
    return on_scalar(Scalar{Scalar::Kind::string, 0.0, value});
  }
  bool binary(binary_t&) override { return on_scalar(Scalar{Scalar::Kind::other}); }

  bool start_object(std::size_t) override {
    if (skipping()) return ++depth_to_skip_, true;
    switch (state_) {
      case State::expect_document:
        state_ = State::in_document;
        return true;
      case State::skip_value:
        state_ = State::in_document;
        depth_to_skip_ = 1;
        return true;
      case State::in_grasps:
      case State::expect_record:
        record_.clear();
        seen_fields_ = {};
        seen_unknown_keys_.clear();
        record_position_ = position_();
        state_ = State::in_record;
        return true;
      case State::record_value:
        skip_record_value("an object");
        return true;
      case State::document_value:
        if (key_ == "grasps") return invalid("$.grasps must be an array of grasp objects");
        return invalid_setting("an object");
      case State::in_ratios:
        return invalid("$.ratios must be an array of numbers");
      default:
        return invalid("unexpected object");
    }
  }

  bool end_object() override {
    if (skipping()) return --depth_to_skip_, true;
    if (state_ == State::in_document) {
      state_ = State::finished;
      return true;
    }
    // The end of a grasp record.
    const GraspInput* input = record_.finish(
        [this] { return format(record_position_) + ": " + record_path_without_dot(); },
        [this](const RecordField& field) {
          return format(field_positions_[field_index(field)]) + ": " +
                 record_path_without_dot() + "." + std::string(field.name);
        });
    ++record_index_;
    if (mode_ == Mode::line) {
      state_ = State::finished;
      pending_.emplace(PendingRecord{input != nullptr, input ? *input : GraspInput{},
                                     input ? RecordError{} : record_.error()});
      return true;
    }
    state_ = State::in_grasps;
    const bool keep_reading =
        input ? visitor_.on_grasp(*input) : visitor_.on_record_error(record_.error());
    if (!keep_reading) stopped_by_visitor_ = true;
    return keep_reading;
  }

  bool start_array(std::size_t) override {
    if (skipping()) return ++depth_to_skip_, true;
    switch (state_) {
      case State::skip_value:
        state_ = State::in_document;
        depth_to_skip_ = 1;
        return true;
      case State::document_value:
        if (key_ == "grasps") {
          saw_grasps_ = true;
          state_ = State::in_grasps;
          return true;
        }
        if (key_ == "ratios") {
          settings_.ratios.emplace();
          state_ = State::in_ratios;
          return true;
        }
        return invalid_setting("an array");
      case State::record_value:
        skip_record_value("an array");
        return true;
      case State::expect_document:
        return invalid("expected a JSON object {\"grasps\": [...]}, found an array");
      case State::expect_record:
        return invalid("expected a grasp object " + grasp_shape() + ", found an array");
      case State::in_grasps:
        return skip_bad_grasp("an array");
      case State::in_ratios:
        return invalid("$.ratios must be an array of numbers");
      default:
        return invalid("unexpected array");
    }
  }

  bool end_array() override {
    if (skipping()) return --depth_to_skip_, true;
    state_ = State::in_document;
    return true;
  }

  bool key(string_t& key) override {
    if (skipping()) return true;
    if (state_ == State::in_document) {
      key_ = key;
      if (std::find(kDocumentKeys.begin(), kDocumentKeys.end(), key_) == kDocumentKeys.end()) {
        warn_once("$." + key_, "ignoring unknown key $" + path_step(key_) +
                                   " (known: " + join_for_message(kDocumentKeys) + ")");
        depth_to_skip_ = 0;
        state_ = State::skip_value;
        return true;
      }
      if (!seen_document_keys_.insert(key_).second) return invalid("$." + key_ + " appears twice");
      state_ = State::document_value;
      return true;
    }
    // A key of a grasp record.
    key_ = key;
    state_ = State::record_value;
    bool repeated = false;
    if (const RecordField* field = input_field_named(key_)) {
      repeated = std::exchange(seen_fields_[field_index(*field)], true);
    } else {
      repeated = std::find(seen_unknown_keys_.begin(), seen_unknown_keys_.end(), key_) !=
                 seen_unknown_keys_.end();
      if (!repeated) seen_unknown_keys_.push_back(key_);
    }
    if (repeated) record_.fail(current_place() + ": " + key_path() + " appears twice");
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& exception) override {
    // In a JSON Lines record the parser's byte position is the column.
    invalid_message_ = current_place();
    if (mode_ == Mode::line) invalid_message_.append(":").append(std::to_string(position));
    invalid_message_.append(": ");
    // A number too large for a double (id 406, "[json.exception.out_of_range.406] number
    // overflow parsing '1e400'") is a bad value, worded as the CSV reader words it.
    if (exception.id == 406) {
      if (state_ == State::record_value) invalid_message_.append(key_path()).append(": ");
      invalid_message_.append(
          describe_number_error(last_token, NumberTextError::out_of_range, false));
      return false;
    }
    // nlohmann's text reads "[json.exception.parse_error.101] parse error at line 3,
    // column 7: syntax error ..."; keep the part after the position, ours comes first.
    std::string_view text = exception.what();
    if (const std::size_t colon = text.find(": "); colon != std::string_view::npos) {
      text.remove_prefix(colon + 2);
    } else if (const std::size_t bracket = text.find("] "); bracket != std::string_view::npos) {
      text.remove_prefix(bracket + 2);
    }
    invalid_message_.append("invalid JSON: ");
    // The text quotes the input it stopped at, which need not be valid UTF-8.
    const bool valid = is_valid_utf8(text);
    for (const char c : text) {
      const auto byte = static_cast<unsigned char>(c);
      if (valid || byte < 0x80) {
        invalid_message_ += c;
      } else {
        invalid_message_.append("\\x");
        append_hex_digits(invalid_message_, byte);
      }
    }
    return false;
  }

 private:
  enum class State {
    expect_document, in_document, document_value, skip_value, in_grasps, in_ratios,
    expect_record, in_record, record_value, finished,
  };
  struct Scalar {
    enum class Kind { null, boolean, number, string, other };
    Kind kind;
    double number{};
    std::string_view text{};  // valid during the event only
  };
  struct PendingRecord {
    bool good{};
    GraspInput input{};
    RecordError error{};
  };

  bool skipping() const { return depth_to_skip_ > 0; }

  std::string format(SourcePosition position) const {
    std::string text(source_name_);
    // Before the first byte (an empty input) the place is line 1, column 1.
    text.append(":").append(std::to_string(std::max<std::size_t>(position.line, 1)));
    if (mode_ == Mode::document) {
      text.append(":").append(std::to_string(std::max<std::size_t>(position.column, 1)));
    }
    return text;
  }
  std::string current_place() const { return format(position_()); }

  // An object or array as the value of a record's key: an error for one of the grasp's own
  // fields, skipped (with a warning, once) for any other key.
  void skip_record_value(std::string_view found) {
    if (input_field_named(key_) != nullptr) {
      record_.fail(current_place() + ": " + key_path() + " must be a number or a string, not " +
                   std::string(found));
    } else {
      warn_about_unknown_record_key();
    }
    state_ = State::in_record;
    depth_to_skip_ = 1;
  }

  void warn_about_unknown_record_key() {
    if (is_output_field(key_)) return;
    warn_once(key_, "ignoring unknown key " + quote_for_message(key_) +
                        " in grasp records (known: " + join_for_message(input_field_names()) +
                        ")");
  }

  bool invalid(const std::string& message) {
    invalid_message_ = current_place() + ": " + message;
    return false;
  }

  bool invalid_setting(std::string_view found) {
    if (key_ == "title") return invalid("$.title must be a string, not " + std::string(found));
    if (key_ == "units") {
      return invalid("$.units must be \"rad\" or \"deg\", not " + std::string(found));
    }
    return invalid("$.ratios must be an array of numbers, not " + std::string(found));
  }

  // One warning per unknown key, and at most kMostWarnings of them, so that an input with
  // ever new keys neither floods standard error nor grows memory.
  void warn_once(const std::string& what, const std::string& message) {
    constexpr std::size_t kMostWarnings = 20;
    if (warned_.size() > kMostWarnings || warned_.contains(what)) return;
    warned_.insert(what);
    if (warned_.size() > kMostWarnings) {
      visitor_.on_warning(current_place() + ": further unknown keys are ignored without a warning");
      return;
    }
    visitor_.on_warning(current_place() + ": " + message);
  }

  // "$.grasps[3]." in a document, "$." in a JSON Lines record.
  std::string record_path() const {
    if (mode_ == Mode::line) return "$.";
    return "$.grasps[" + std::to_string(record_index_) + "].";
  }
  std::string record_path_without_dot() const {
    std::string path = record_path();
    path.pop_back();
    return path;
  }
  // The path of the current key of a grasp record: "$.grasps[3].psi1".
  std::string key_path() const { return record_path_without_dot() + path_step(key_); }

  bool skip_bad_grasp(std::string_view found) {
    RecordError error;
    error.message = current_place() + ": " + record_path_without_dot() + " must be a grasp object, not " +
                    std::string(found);
    ++record_index_;
    if (found == "an array") depth_to_skip_ = 1;
    const bool keep_reading = visitor_.on_record_error(error);
    if (!keep_reading) stopped_by_visitor_ = true;
    return keep_reading;
  }

  bool on_scalar(const Scalar& scalar) {
    if (skipping()) return true;
    switch (state_) {
      case State::skip_value:
        state_ = State::in_document;
        return true;
      case State::document_value:
        return on_setting(scalar);
      case State::in_ratios:
        if (scalar.kind != Scalar::Kind::number || !std::isfinite(scalar.number)) {
          return invalid("$.ratios[" + std::to_string(settings_.ratios->size()) +
                         "] must be a finite number");
        }
        settings_.ratios->push_back(scalar.number);
        return true;
      case State::in_grasps:
        return skip_bad_grasp(scalar.kind == Scalar::Kind::string ? "a string"
                              : scalar.kind == Scalar::Kind::number ? "a number"
                                                                    : "a literal");
      case State::record_value:
        state_ = State::in_record;
        on_record_value(scalar);
        return true;
      case State::expect_document:
        return invalid("expected a JSON object {\"grasps\": [...]}");
      case State::expect_record:
        return invalid("expected a grasp object " + grasp_shape());
      default:
        return invalid("unexpected value");
    }
  }

  bool on_setting(const Scalar& scalar) {
    state_ = State::in_document;
    if (key_ == "grasps") return invalid("$.grasps must be an array of grasp objects");
    if (key_ == "ratios") return invalid_setting("a single value");
    if (scalar.kind != Scalar::Kind::string) {
      if (key_ == "title" && scalar.kind == Scalar::Kind::null) return true;
      return invalid_setting("a number or literal");
    }
    if (key_ == "title") {
      settings_.title = scalar.text;
      return true;
    }
    if (scalar.text == "rad" || scalar.text == "deg") {
      settings_.degrees = scalar.text == "deg";
      return true;
    }
    return invalid("$.units must be \"rad\" or \"deg\", not " + quote_for_message(scalar.text));
  }

  void on_record_value(const Scalar& scalar) {
    const SourcePosition position = position_();
    const auto where = [this, position] { return format(position) + ": " + key_path(); };
    const RecordField* field = input_field_named(key_);
    if (field == nullptr) {
      warn_about_unknown_record_key();
      return;
    }
    if (scalar.kind == Scalar::Kind::null && field->input == FieldInput::optional) {
      return;  // optional, and not known
    }
    if (field->type == FieldType::text) {
      if (scalar.kind == Scalar::Kind::string) {
        record_.store_text(*field, scalar.text);
      } else {
        record_.fail(where() + " must be a string");
      }
      return;
    }
    field_positions_[field_index(*field)] = position;
    const bool angle = field->type == FieldType::angle;
    if (scalar.kind == Scalar::Kind::number) {
      record_.store_number(*field, scalar.number, scalar.text, where);
    } else if (scalar.kind == Scalar::Kind::string && angle) {
      record_.parse_and_store(*field, scalar.text, where);
    } else {
      record_.fail(where() + (angle ? " must be a number (radians) or an angle string"
                                    : " must be a number"));
    }
  }

  // `{"psi1": ..., "psi2": ..., "ratio": ...}`: the required fields, for messages.
  static std::string grasp_shape() {
    std::string shape = "{";
    for (const std::string_view name : required_field_names()) {
      if (shape.size() > 1) shape.append(", ");
      shape.append("\"").append(name).append("\": ...");
    }
    return shape.append("}");
  }

  Mode mode_;
  GraspVisitor& visitor_;
  std::string_view source_name_;
  std::function<SourcePosition()> position_;
  State state_{State::expect_document};
  int depth_to_skip_{0};
  std::string key_{};
  GraspRecord record_{};
  // The keys of the record being read: its own fields, and any others.
  std::array<bool, kRecordFields.size()> seen_fields_{};
  std::vector<std::string> seen_unknown_keys_{};
  std::set<std::string> seen_document_keys_{};
  std::set<std::string> warned_{};
  SourcePosition record_position_{};
  std::array<SourcePosition, kRecordFields.size()> field_positions_{};
  std::optional<PendingRecord> pending_{};
  std::size_t record_index_{0};
  bool stopped_by_visitor_{false};
  bool saw_grasps_{false};
  std::string invalid_message_{};
  ChartSettings settings_{};
};

// A single-pass iterator over a LineReader's bytes, so that nlohmann's parser reads the
// input as it goes instead of from a string holding all of it.
class ByteIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  ByteIterator() = default;
  explicit ByteIterator(LineReader& reader) : reader_(&reader) { ++*this; }
  reference operator*() const { return current_; }
  ByteIterator& operator++() {
    const int byte = reader_->next_byte();
    if (byte < 0) {
      reader_ = nullptr;
    } else {
      current_ = static_cast<char>(byte);
    }
    return *this;
  }
  ByteIterator operator++(int) {
    ByteIterator before = *this;
    ++*this;
    return before;
  }
  // Only "at the end or not" is ever compared.
  bool operator==(const ByteIterator& other) const {
    return (reader_ == nullptr) == (other.reader_ == nullptr);
  }

 private:
  LineReader* reader_{nullptr};
  char current_{};
};

ReadOutcome read_json_document(LineReader& reader, std::string_view source_name,
                               GraspVisitor& visitor) {
  GraspSaxHandler handler(GraspSaxHandler::Mode::document, visitor, source_name, [&reader] {
    return SourcePosition{reader.line_number(), reader.column()};
  });
  const bool complete = Json::sax_parse(ByteIterator(reader), ByteIterator(), &handler);
  ReadOutcome outcome;
  if (reader.read_errno() != 0) return read_failure(reader, source_name);
  if (handler.stopped_by_visitor()) return {ReadOutcome::Kind::stopped, {}};
  if (!complete) return {ReadOutcome::Kind::invalid, handler.invalid_message()};
  if (!handler.saw_grasps()) {
    return {ReadOutcome::Kind::invalid,
            std::string(source_name) + ": $ has no \"grasps\" array (write {\"grasps\": []} "
                                       "for none)"};
  }
  outcome.settings = std::move(handler.settings());
  return outcome;
}

ReadOutcome read_json_lines(LineReader& reader, std::string_view source_name,
                            GraspVisitor& visitor) {
  std::string_view line;
  GraspSaxHandler handler(GraspSaxHandler::Mode::line, visitor, source_name, [&reader] {
    return SourcePosition{reader.line_number(), 0};
  });
  LineReader::Status status;
  while ((status = reader.next_line(line)) == LineReader::Status::line) {
    if (is_blank(line)) continue;
    handler.start_line();
    if (Json::sax_parse(line.begin(), line.end(), &handler)) {
      if (!handler.emit_pending_record()) return {ReadOutcome::Kind::stopped, {}};
    } else {
      if (handler.stopped_by_visitor()) return {ReadOutcome::Kind::stopped, {}};
      // A line that is not a JSON object is one bad record; the next line starts afresh.
      RecordError error;
      error.message = handler.invalid_message();
      if (!visitor.on_record_error(error)) return {ReadOutcome::Kind::stopped, {}};
    }
  }
  if (status != LineReader::Status::end) return line_failure(reader, status, source_name);
  return {};
}

}  // namespace

std::optional<InputFormat> input_format_from_path(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) {
    return std::nullopt;
  }
  const std::string_view extension = path.substr(dot + 1);
  if (extension == "csv") return InputFormat::csv;
  if (extension == "jsonl" || extension == "ndjson") return InputFormat::jsonl;
  if (extension == "json") return InputFormat::json;
  return std::nullopt;
}

std::optional<InputFormat> input_format_from_name(std::string_view name) {
  if (name == "csv") return InputFormat::csv;
  if (name == "jsonl") return InputFormat::jsonl;
  if (name == "json") return InputFormat::json;
  return std::nullopt;
}

std::optional<InputFormat> choose_input_format(std::string_view path,
                                               const std::optional<std::string>& named,
                                               std::string& why) {
  const std::optional<InputFormat> format =
      named ? input_format_from_name(*named) : input_format_from_path(path);
  if (format) return format;
  if (named) {
    why = "unknown input format " + quote_for_message(*named) + " (csv, jsonl or json)";
  } else if (path == "-") {
    why = "cannot tell the format of standard input: give --input-format csv, jsonl or json";
  } else {
    why = "cannot tell the format of " + std::string(path) +
          " from its extension (.csv, .jsonl, .json): give --input-format";
  }
  return std::nullopt;
}

std::string_view input_format_name(InputFormat format) {
  switch (format) {
    case InputFormat::csv: return "csv";
    case InputFormat::jsonl: return "jsonl";
    case InputFormat::json: return "json";
  }
  return "";
}

ReadOutcome read_grasps(LineReader& reader, InputFormat format, std::string_view source_name,
                        GraspVisitor& visitor) {
  switch (format) {
    case InputFormat::csv: return read_grasp_table(reader, source_name, visitor);
    case InputFormat::jsonl: return read_json_lines(reader, source_name, visitor);
    case InputFormat::json: return read_json_document(reader, source_name, visitor);
  }
  return {};
}

}  // namespace iglic::io
