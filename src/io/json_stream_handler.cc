#include "json_stream_handler.h"

#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "iglic/io/number_text.h"
#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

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

}  // namespace

void StreamHandler::read_document(std::string_view records_key, JsonSettingsReader& settings,
                                  UnknownKeyWarnings& warnings) {
  records_key_ = records_key;
  settings_ = &settings;
  warnings_ = &warnings;
  std::vector<std::string_view> keys{records_key};
  keys.insert(keys.end(), settings.keys().begin(), settings.keys().end());
  document_keys_ = join_for_message(keys);
}

bool StreamHandler::key(string_t& key) {
  if (skip_depth_ > 0) return true;
  Frame& frame = frames_[depth_ - 1];
  steps_[depth_ - 1].key = key;
  const JsonPosition position = current_position();
  if (frame.owner == Owner::document) return on_document_key(frame, position);
  const bool repeated = !frame.keys.insert(key);
  if (frame.owner == Owner::setting) {
    return !repeated || invalid(position, path().text() + " appears twice");
  }
  if (repeated) records_.fault(position.text(), path().text() + " appears twice");
  key_value_expected_ = true;
  return true;
}

bool StreamHandler::parse_error(std::size_t byte_position, const std::string& last_token,
                                const nlohmann::detail::exception& exception) {
  invalid_message_ = current_position().text();
  // In a line of JSON Lines the parser's byte position is the column.
  if (mode_ == Mode::lines) invalid_message_.append(":").append(std::to_string(byte_position));
  invalid_place_size_ = invalid_message_.size();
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

JsonPosition StreamHandler::current_position() const {
  if (mode_ == Mode::lines) return {source_name_, line_number_, 0, false};
  return {source_name_, reader_->line_number(), reader_->column(), true};
}

JsonPath StreamHandler::path(std::size_t root_depth) const {
  return JsonPath(std::span<const JsonStep>(steps_.data(), depth_), root_depth);
}

bool StreamHandler::invalid(const JsonPosition& position, std::string_view message) {
  invalid_message_ = position.text();
  invalid_place_size_ = invalid_message_.size();
  invalid_message_.append(": ").append(message);
  return false;
}

void StreamHandler::begin_value() {
  key_value_expected_ = false;
  if (depth_ == 0) return;
  Frame& frame = frames_[depth_ - 1];
  if (frame.container == JsonContainer::array) steps_[depth_ - 1].index = frame.elements++;
}

void StreamHandler::push(JsonContainer container, Owner owner) {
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

bool StreamHandler::on_document_key(Frame& frame, const JsonPosition& position) {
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

bool StreamHandler::become_record(Frame& frame) {
  frame.owner = Owner::record;
  record_depth_ = 0;
  saw_records_ = true;
  records_.begin_record(document_start_);
  frame.keys.insert(steps_[depth_ - 1].key);
  key_value_expected_ = true;
  return true;
}

bool StreamHandler::on_container(JsonContainer container) {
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

bool StreamHandler::on_scalar(const JsonScalar& scalar) {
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

bool StreamHandler::on_end() {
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

bool StreamHandler::hand_over_unreadable(const JsonPosition& position,
                                         std::string_view found) {
  if (!records_.hand_over_unreadable(position.text(), path().text() + " must be a " +
                                     std::string(records_.record_name()) + ", not " +
                                     std::string(found))) {
    stopped_by_reader_ = true;
  }
  return !stopped_by_reader_;
}

std::string StreamHandler::expected_root() const {
  if (mode_ == Mode::lines) {
    return "expected a " + std::string(records_.record_name()) + " " + records_.record_shape();
  }
  if (one_record_allowed_) {
    return "expected a " + std::string(records_.record_name()) + " " + records_.record_shape() +
           " or {\"" + std::string(records_key_) + "\": [...]}";
  }
  return "expected a JSON object {\"" + std::string(records_key_) + "\": [...]}";
}

std::string StreamHandler::records_not_an_array() const {
  return path().text() + " must be an array of " + std::string(records_.record_name()) + "s";
}

}  // namespace iglic::io
