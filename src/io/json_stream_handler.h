#pragma once
// The walk of JSON events behind the stream's readers (json_stream.h): nlohmann's SAX
// events, for a document or one line of JSON Lines, turned into the record reader's and the
// settings reader's calls, with paths, positions and the stream's own messages.

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "json_stream.h"

namespace iglic::io {

// Walks JSON events for the record and settings readers. In a document the events are
// those of {"<records_key>": [...], <settings>}; in JSON Lines, of one line, itself a
// record. Each open object or array is a frame, with the step (key or index) of the value
// being read in it; frames and their key lists are kept and reused, so that reading a
// record allocates nothing once the first has been read. Positions are taken as numbers
// at each event and turned into text only for a message.
class StreamHandler : public nlohmann::json_sax<nlohmann::json> {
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
                     UnknownKeyWarnings& warnings);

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
  /// invalid_message() in its two parts: where, and what is wrong there.
  std::string invalid_place() const { return invalid_message_.substr(0, invalid_place_size_); }
  std::string invalid_problem() const {
    return invalid_message_.substr(std::min(invalid_message_.size(), invalid_place_size_ + 2));
  }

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

  bool key(string_t& key) override;

  bool parse_error(std::size_t byte_position, const std::string& last_token,
                   const nlohmann::detail::exception& exception) override;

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

  JsonPosition current_position() const;

  // The path of the value being read, whole or, for a reader, from `root_depth` on.
  JsonPath path(std::size_t root_depth = 0) const;

  bool invalid(const JsonPosition& position, std::string_view message);

  // A value begins in the innermost frame: count it if that is an array.
  void begin_value();

  void push(JsonContainer container, Owner owner);

  // The document's keys: the records array, a setting, or an unknown key to pass over.
  bool on_document_key(Frame& frame, const JsonPosition& position);

  // The document turns out to be one record: the document's frame becomes the record's,
  // which began at the document's `{`, and the key just read is the record's first.
  bool become_record(Frame& frame);

  bool on_container(JsonContainer container);

  bool on_scalar(const JsonScalar& scalar);

  bool on_end();

  // An element of the records array that is no record: one bad record, read past.
  bool hand_over_unreadable(const JsonPosition& position, std::string_view found);

  // What the input must start with: `expected a JSON object {"grasps": [...]}`, or in
  // JSON Lines `expected a grasp object {"psi1": ..., ...}`.
  std::string expected_root() const;

  std::string records_not_an_array() const;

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
  std::size_t invalid_place_size_{0};
};

}  // namespace iglic::io
