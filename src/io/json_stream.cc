#include "json_stream.h"

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>

#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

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

std::optional<bool> JsonRecordReader::read_plain_line(std::string_view) { return std::nullopt; }

}  // namespace iglic::io
