#include "json_stream.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "input_lines.h"
#include "iglic/io/number_text.h"
#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

using Json = nlohmann::json;

// `key` as a step of a JSON path: `.psi1` for a plain name, otherwise `["..."]` quoted for
// messages, so that a key holding a line break or invalid UTF-8 still prints on one line.
void append_key_step(std::string& path, std::string_view key) {
  const auto is_name_character = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_';
  };
  const bool plain = !key.empty() && key.size() <= 40 &&
                     !(key.front() >= '0' && key.front() <= '9') &&
                     std::all_of(key.begin(), key.end(), is_name_character);
  if (plain) {
    path.append(1, '.').append(key);
  } else {
    path.append(1, '[').append(quote_for_message(key)).append(1, ']');
  }
}

// A count in decimal, without a temporary string.
void append_decimal(std::string& text, std::size_t value) {
  char digits[24];
  const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
  text.append(digits, end);
}

std::string_view container_name(JsonContainer container) {
  return container == JsonContainer::object ? "an object" : "an array";
}

std::string_view scalar_name(const JsonScalar& scalar) {
  switch (scalar.kind) {
    case JsonScalar::Kind::string: return "a string";
    case JsonScalar::Kind::number: return "a number";
    case JsonScalar::Kind::null:
    case JsonScalar::Kind::boolean: return "a literal";
  }
  return "a literal";
}

// Walks JSON events for the record and settings readers. In a document the events are
// those of {"<records_key>": [...], <settings>}; in JSON Lines, of one line, itself a
// record. Each open object or array is a frame, with the step (key or index) of the value
// being read in it; frames and their key lists are kept and reused, so that reading a
// record allocates nothing once the first has been read. Positions are taken as numbers
// at each event and turned into text only for a message.
class StreamHandler : public nlohmann::json_sax<Json> {
 public:
  enum class Mode { document, lines };

  // `reader` is where a document's positions come from; JSON Lines number their lines
  // themselves (start_line), and may come from a block of lines without a reader.
  StreamHandler(Mode mode, LineReader* reader, std::string_view source_name,
                JsonRecordReader& records)
      : mode_(mode), reader_(reader), source_name_(source_name), records_(records),
        record_depth_(mode == Mode::document ? 2 : 0) {}

  // For a document: its records array and settings.
  void read_document(std::string_view records_key, JsonSettingsReader& settings,
                     UnknownKeyWarnings& warnings) {
    records_key_ = records_key;
    settings_ = &settings;
    warnings_ = &warnings;
    std::vector<std::string_view> keys{records_key};
    keys.insert(keys.end(), settings.keys().begin(), settings.keys().end());
    document_keys_ = join_for_message(keys);
  }

  // For a document that may also be one record itself: one whose first key is not the
  // records array's, nor a setting's.
  void allow_one_record() { one_record_allowed_ = true; }

  // For JSON Lines: prepares for the line numbered `line_number`.
  void start_line(std::size_t line_number) {
    line_number_ = line_number;
    depth_ = 0;
    skip_depth_ = 0;
    key_value_expected_ = false;
  }

  bool stopped_by_reader() const { return stopped_by_reader_; }
  bool saw_records() const { return saw_records_; }
  const std::string& invalid_message() const { return invalid_message_; }

  bool null() override { return on_scalar({JsonScalar::Kind::null}); }
  bool boolean(bool) override { return on_scalar({JsonScalar::Kind::boolean}); }
  // An integer's text, for readers that quote it, written on the stack: inputs are full
  // of small integers.
  bool number_integer(number_integer_t value) override { return on_integer(value); }
  bool number_unsigned(number_unsigned_t value) override { return on_integer(value); }
  bool number_float(number_float_t value, const string_t& text) override {
    return on_scalar({JsonScalar::Kind::number, value, text});
  }
  bool string(string_t& value) override {
    return on_scalar({JsonScalar::Kind::string, 0.0, value});
  }
  // Only binary formats such as CBOR hold binary values; JSON text never does.
  bool binary(binary_t&) override { return false; }

  bool start_object(std::size_t) override { return on_container(JsonContainer::object); }
  bool start_array(std::size_t) override { return on_container(JsonContainer::array); }
  bool end_object() override { return on_end(); }
  bool end_array() override { return on_end(); }

  bool key(string_t& key) override {
    if (skip_depth_ > 0) return true;
    Frame& frame = frames_[depth_ - 1];
    steps_[depth_ - 1].key = key;
    const JsonPosition position = current_position();
    if (frame.owner == Owner::document) return on_document_key(frame, position);
    const bool repeated = !frame.keys.insert(key);
    if (frame.owner == Owner::setting) {
      return !repeated || invalid(position, path().text() + " appears twice");
    }
    if (repeated) records_.fault(position.text() + ": " + path().text() + " appears twice");
    key_value_expected_ = true;
    return true;
  }

  bool parse_error(std::size_t byte_position, const std::string& last_token,
                   const nlohmann::detail::exception& exception) override {
    invalid_message_ = current_position().text();
    // In a line of JSON Lines the parser's byte position is the column.
    if (mode_ == Mode::lines) invalid_message_.append(":").append(std::to_string(byte_position));
    invalid_message_.append(": ");
    // A number too large for a double (id 406, "[json.exception.out_of_range.406] number
    // overflow parsing '1e400'") is a bad value, worded as the CSV reader words it.
    if (exception.id == 406) {
      // The number is a key's value, or the next element of the array being read.
      const bool in_array = depth_ > 0 && skip_depth_ == 0 &&
                            frames_[depth_ - 1].container == JsonContainer::array;
      if (!key_value_expected_ && in_array) begin_value();
      if (key_value_expected_ || in_array) invalid_message_.append(path().text()).append(": ");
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
  template <class Integer>
  bool on_integer(Integer value) {
    char digits[24];
    const char* end = std::to_chars(digits, digits + sizeof digits, value).ptr;
    const std::string_view text(digits, static_cast<std::size_t>(end - digits));
    return on_scalar({JsonScalar::Kind::number, static_cast<double>(value), text});
  }

  // Whose values a frame holds.
  enum class Owner { document, setting, records, record };

  // The keys met so far in an object, their text kept end to end in one string whose
  // memory is reused from object to object.
  class KeysMet {
   public:
    void clear() {
      text_.clear();
      ends_.clear();
    }
    // Returns false if `key` was met before.
    bool insert(std::string_view key) {
      std::size_t start = 0;
      for (const std::size_t end : ends_) {
        if (std::string_view(text_).substr(start, end - start) == key) return false;
        start = end;
      }
      text_.append(key);
      ends_.push_back(text_.size());
      return true;
    }

   private:
    std::string text_{};
    std::vector<std::size_t> ends_{};
  };

  // Frames are reused from record to record, with their memory.
  struct Frame {
    JsonContainer container{};
    Owner owner{};
    std::size_t elements{};  // values begun so far in an array; keys met in the document
    KeysMet keys{};          // in an object
  };

  JsonPosition current_position() const {
    if (mode_ == Mode::lines) return {source_name_, line_number_, 0, false};
    return {source_name_, reader_->line_number(), reader_->column(), true};
  }

  // The path of the value being read, whole or, for a reader, from `root_depth` on.
  JsonPath path(std::size_t root_depth = 0) const {
    return JsonPath(std::span<const JsonStep>(steps_.data(), depth_), root_depth);
  }

  bool invalid(const JsonPosition& position, std::string_view message) {
    invalid_message_ = position.text();
    invalid_message_.append(": ").append(message);
    return false;
  }

  // A value begins in the innermost frame: count it if that is an array.
  void begin_value() {
    key_value_expected_ = false;
    if (depth_ == 0) return;
    Frame& frame = frames_[depth_ - 1];
    if (frame.container == JsonContainer::array) steps_[depth_ - 1].index = frame.elements++;
  }

  void push(JsonContainer container, Owner owner) {
    if (depth_ == frames_.size()) {
      frames_.emplace_back();
      steps_.emplace_back();
    }
    Frame& frame = frames_[depth_];
    frame.container = container;
    frame.owner = owner;
    frame.elements = 0;
    frame.keys.clear();
    steps_[depth_].in_array = container == JsonContainer::array;
    ++depth_;
  }

  // The document's keys: the records array, a setting, or an unknown key to pass over.
  bool on_document_key(Frame& frame, const JsonPosition& position) {
    const std::string_view key = steps_[depth_ - 1].key;
    const std::span<const std::string_view> setting_keys = settings_->keys();
    const bool known = key == records_key_ || std::find(setting_keys.begin(), setting_keys.end(),
                                                        key) != setting_keys.end();
    if (!known && one_record_allowed_ && depth_ == 1 && frame.elements == 0) {
      return become_record(frame);
    }
    if (!known) {
      warnings_->warn("$." + std::string(key), position.text(),
                      "ignoring unknown key " + path().text() + " (known: " + document_keys_ +
                          ")");
      skip_next_value_ = true;
      return true;
    }
    if (!frame.keys.insert(key)) return invalid(position, path().text() + " appears twice");
    ++frame.elements;
    return true;
  }

  // The document turns out to be one record: the document's frame becomes the record's,
  // which began at the document's `{`, and the key just read is the record's first.
  bool become_record(Frame& frame) {
    frame.owner = Owner::record;
    record_depth_ = 0;
    saw_records_ = true;
    records_.begin_record(document_start_);
    frame.keys.insert(steps_[depth_ - 1].key);
    key_value_expected_ = true;
    return true;
  }

  bool on_container(JsonContainer container) {
    if (skip_depth_ > 0) return ++skip_depth_, true;
    const JsonPosition position = current_position();
    begin_value();
    if (depth_ == 0) {
      if (container == JsonContainer::array) {
        return invalid(position, expected_root() + ", found an array");
      }
      push(container, mode_ == Mode::document ? Owner::document : Owner::record);
      if (mode_ == Mode::lines) records_.begin_record(position);
      document_start_ = position;
      return true;
    }
    switch (frames_[depth_ - 1].owner) {
      case Owner::document:
        if (std::exchange(skip_next_value_, false)) return skip_depth_ = 1, true;
        if (steps_[depth_ - 1].key == records_key_) {
          if (container == JsonContainer::object) return invalid(position, records_not_an_array());
          saw_records_ = true;
          push(container, Owner::records);
          return true;
        }
        [[fallthrough]];
      case Owner::setting:
        if (const auto error = settings_->begin_container(container, path())) {
          return invalid(position, *error);
        }
        push(container, Owner::setting);
        return true;
      case Owner::records:
        if (container == JsonContainer::array) {
          skip_depth_ = 1;
          return hand_over_unreadable(position, container_name(container));
        }
        push(container, Owner::record);
        records_.begin_record(position);
        return true;
      case Owner::record:
        if (records_.begin_container(container, path(record_depth_), position) ==
            JsonNext::skip) {
          skip_depth_ = 1;
        } else {
          push(container, Owner::record);
        }
        return true;
    }
    return true;
  }

  bool on_scalar(const JsonScalar& scalar) {
    if (skip_depth_ > 0) return true;
    const JsonPosition position = current_position();
    begin_value();
    if (depth_ == 0) return invalid(position, expected_root());
    switch (frames_[depth_ - 1].owner) {
      case Owner::document:
        if (std::exchange(skip_next_value_, false)) return true;
        if (steps_[depth_ - 1].key == records_key_) {
          return invalid(position, records_not_an_array());
        }
        [[fallthrough]];
      case Owner::setting:
        if (const auto error = settings_->scalar(scalar, path())) return invalid(position, *error);
        return true;
      case Owner::records:
        return hand_over_unreadable(position, scalar_name(scalar));
      case Owner::record:
        records_.scalar(scalar, path(record_depth_), position);
        return true;
    }
    return true;
  }

  bool on_end() {
    if (skip_depth_ > 0) return --skip_depth_, true;
    const JsonPosition position = current_position();
    const Frame& frame = frames_[--depth_];
    if (frame.owner != Owner::record) return true;
    if (depth_ > record_depth_) {
      records_.end_container(frame.container, path(record_depth_), position);
      return true;
    }
    records_.end_record(path(record_depth_), position);
    // In JSON Lines the record is handed over once its whole line has parsed.
    if (mode_ == Mode::lines) return true;
    if (!records_.hand_over()) stopped_by_reader_ = true;
    return !stopped_by_reader_;
  }

  // An element of the records array that is no record: one bad record, read past.
  bool hand_over_unreadable(const JsonPosition& position, std::string_view found) {
    if (!records_.hand_over_unreadable(position.text() + ": " + path().text() + " must be a " +
                                       std::string(records_.record_name()) + ", not " +
                                       std::string(found))) {
      stopped_by_reader_ = true;
    }
    return !stopped_by_reader_;
  }

  // What the input must start with: `expected a JSON object {"grasps": [...]}`, or in
  // JSON Lines `expected a grasp object {"psi1": ..., ...}`.
  std::string expected_root() const {
    if (mode_ == Mode::lines) {
      return "expected a " + std::string(records_.record_name()) + " " + records_.record_shape();
    }
    if (one_record_allowed_) {
      return "expected a " + std::string(records_.record_name()) + " " + records_.record_shape() +
             " or {\"" + std::string(records_key_) + "\": [...]}";
    }
    return "expected a JSON object {\"" + std::string(records_key_) + "\": [...]}";
  }

  std::string records_not_an_array() const {
    return path().text() + " must be an array of " + std::string(records_.record_name()) + "s";
  }

  Mode mode_;
  LineReader* reader_;
  std::size_t line_number_{0};  // in JSON Lines
  std::string_view source_name_;
  JsonRecordReader& records_;
  std::string_view records_key_{};
  JsonSettingsReader* settings_{nullptr};
  UnknownKeyWarnings* warnings_{nullptr};
  std::string document_keys_{};  // for warnings: `grasps, title, ratios, units`
  // How many frames lie outside a record: the document and its records array, or none.
  std::size_t record_depth_;
  std::vector<Frame> frames_{};
  std::vector<JsonStep> steps_{};
  std::size_t depth_{0};
  int skip_depth_{0};
  bool skip_next_value_{false};
  // A key of a record has been read and its value has not begun.
  bool key_value_expected_{false};
  bool stopped_by_reader_{false};
  bool saw_records_{false};
  bool one_record_allowed_{false};
  JsonPosition document_start_{};
  std::string invalid_message_{};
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

}  // namespace

std::string JsonPosition::text() const {
  std::string text;
  append_text(text);
  return text;
}

void JsonPosition::append_text(std::string& text) const {
  // Before the first byte (an empty input) the place is line 1, column 1.
  text.append(source_name).append(":");
  append_decimal(text, std::max<std::size_t>(line, 1));
  if (with_column) append_decimal(text.append(":"), std::max<std::size_t>(column, 1));
}

std::string JsonPath::text() const {
  std::string text;
  append_text(text);
  return text;
}

void JsonPath::append_text(std::string& text) const {
  text.append("$");
  for (const JsonStep& step : steps_) {
    if (step.in_array) {
      append_decimal(text.append("["), step.index);
      text.append("]");
    } else {
      append_key_step(text, step.key);
    }
  }
}

void UnknownKeyWarnings::warn(std::string_view key, std::string_view place,
                              std::string_view message) {
  constexpr std::size_t kMostWarnings = 20;
  if (pass_on_) {
    // Undecided: only a key's first warning can be given, so only that one is passed on.
    if (warned_.contains(key)) return;
    warned_.emplace(key);
    pass_on_({std::string(key), std::string(place), std::string(message)});
    return;
  }
  if (warned_.size() > kMostWarnings || warned_.contains(key)) return;
  warned_.emplace(key);
  if (warned_.size() > kMostWarnings) {
    warn_(std::string(place) + ": further unknown keys are ignored without a warning");
    return;
  }
  warn_(std::string(place).append(": ").append(message));
}

void JsonRecordReader::end_container(JsonContainer, const JsonPath&, const JsonPosition&) {}

namespace {

// The document outcome once parsing has ended.
ReadOutcome document_outcome(const StreamHandler& handler, bool complete, LineReader& reader,
                             std::string_view source_name, std::string_view records_key) {
  if (reader.read_errno() != 0) return read_failure(reader, source_name);
  if (handler.stopped_by_reader()) return {ReadOutcome::Kind::stopped, {}};
  if (!complete) return {ReadOutcome::Kind::invalid, handler.invalid_message()};
  if (!handler.saw_records()) {
    const std::string key(records_key);
    return {ReadOutcome::Kind::invalid, std::string(source_name) + ": $ has no \"" + key +
                                            "\" array (write {\"" + key + "\": []} for none)"};
  }
  return {};
}

// Settings for a document that carries none.
class NoSettings final : public JsonSettingsReader {
 public:
  std::span<const std::string_view> keys() const override { return {}; }
  std::optional<std::string> scalar(const JsonScalar&, const JsonPath&) override {
    return std::nullopt;
  }
  std::optional<std::string> begin_container(JsonContainer, const JsonPath&) override {
    return std::nullopt;
  }
};

}  // namespace

ReadOutcome read_json_document(LineReader& reader, std::string_view source_name,
                               std::string_view records_key, JsonRecordReader& records,
                               JsonSettingsReader& settings, UnknownKeyWarnings& warnings) {
  StreamHandler handler(StreamHandler::Mode::document, &reader, source_name, records);
  handler.read_document(records_key, settings, warnings);
  const bool complete = Json::sax_parse(ByteIterator(reader), ByteIterator(), &handler);
  return document_outcome(handler, complete, reader, source_name, records_key);
}

ReadOutcome read_json_records_or_record(LineReader& reader, std::string_view source_name,
                                        std::string_view records_key, JsonRecordReader& records,
                                        UnknownKeyWarnings& warnings) {
  StreamHandler handler(StreamHandler::Mode::document, &reader, source_name, records);
  NoSettings settings;
  handler.read_document(records_key, settings, warnings);
  handler.allow_one_record();
  const bool complete = Json::sax_parse(ByteIterator(reader), ByteIterator(), &handler);
  return document_outcome(handler, complete, reader, source_name, records_key);
}

namespace {

// One line of JSON Lines, not blank. A line that is not a JSON object is one bad record;
// the next line starts afresh. Returns false where the reader stops.
bool read_json_line(StreamHandler& handler, JsonRecordReader& records, std::string_view line,
                    std::size_t line_number) {
  handler.start_line(line_number);
  return Json::sax_parse(line.begin(), line.end(), &handler)
             ? records.hand_over()
             : records.hand_over_unreadable(handler.invalid_message());
}

}  // namespace

ReadOutcome read_json_lines(LineReader& reader, std::string_view source_name,
                            JsonRecordReader& records) {
  StreamHandler handler(StreamHandler::Mode::lines, nullptr, source_name, records);
  std::string_view line;
  LineReader::Status status;
  while ((status = reader.next_line(line)) == LineReader::Status::line) {
    if (is_blank(line)) continue;
    if (!read_json_line(handler, records, line, reader.line_number())) {
      return {ReadOutcome::Kind::stopped, {}};
    }
  }
  if (status != LineReader::Status::end) return line_failure(reader, status, source_name);
  return {};
}

class JsonLineBlockReader::Handler : public StreamHandler {
 public:
  using StreamHandler::StreamHandler;
};

JsonLineBlockReader::JsonLineBlockReader(std::string_view source_name, JsonRecordReader& records)
    : records_(records),
      handler_(std::make_unique<Handler>(StreamHandler::Mode::lines, nullptr, source_name,
                                         records)) {}

JsonLineBlockReader::~JsonLineBlockReader() = default;

bool JsonLineBlockReader::read(const LineBlock& block) {
  std::string_view rest = block.text;
  std::size_t line_number = block.first_line;
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    const std::string_view line = rest.substr(0, end);
    rest.remove_prefix(end == std::string_view::npos ? rest.size() : end + 1);
    if (!is_blank(line) && !read_json_line(*handler_, records_, line, line_number)) return false;
    ++line_number;
  }
  return true;
}

}  // namespace iglic::io
