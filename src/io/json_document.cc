// A JSON document's records and settings, read by the stream's walk (json_stream_handler.h)
// from a LineReader's bytes as they arrive.

#include <cstddef>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "input_lines.h"
#include "json_stream.h"
#include "json_stream_handler.h"

namespace iglic::io {
namespace {

using Json = nlohmann::json;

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

}  // namespace iglic::io
