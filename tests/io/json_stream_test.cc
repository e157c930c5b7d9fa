#include "json_stream.h"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "support/run_binary.h"

namespace iglic::io {
namespace {

// A path below the reader's root as the tests write it: `fingers/0/edge`.
std::string relative(const JsonPath& path) {
  std::string text;
  for (std::size_t i = 0; i < path.depth(); ++i) {
    if (!text.empty()) text += '/';
    const JsonStep& step = path.step(i);
    text += step.in_array ? std::to_string(step.index) : step.key;
  }
  return text;
}

std::string describe(const JsonScalar& scalar) {
  switch (scalar.kind) {
    case JsonScalar::Kind::null: return "null";
    case JsonScalar::Kind::boolean: return "literal";
    case JsonScalar::Kind::number: return std::string(scalar.text);
    case JsonScalar::Kind::string: return std::string(1, '"').append(scalar.text).append(1, '"');
  }
  return "";
}

// A record reader that writes down every event, reads every container but those under a
// key `skipped`, and hands over each record as a line of its events.
class RecordingReader final : public JsonRecordReader {
 public:
  std::vector<std::string> events;
  std::vector<std::string> handed_over;

  std::string_view record_name() const override { return "thing"; }
  std::string record_shape() const override { return "{\"a\": ...}"; }
  void begin_record(const JsonPosition& position) override {
    events = {"begin at " + position.text()};
  }
  void scalar(const JsonScalar& scalar, const JsonPath& path,
              const JsonPosition& position) override {
    events.push_back(relative(path) + " = " + describe(scalar) + " at " + position.text());
  }
  JsonNext begin_container(JsonContainer container, const JsonPath& path,
                           const JsonPosition&) override {
    events.push_back(relative(path) + (container == JsonContainer::object ? " {" : " ["));
    return path.last().key == "skipped" ? JsonNext::skip : JsonNext::read;
  }
  void end_container(JsonContainer container, const JsonPath& path,
                     const JsonPosition&) override {
    events.push_back(relative(path) + (container == JsonContainer::object ? " }" : " ]"));
  }
  void fault(std::string place, std::string problem) override {
    events.push_back("fault " + place + ": " + problem);
  }
  void end_record(const JsonPath& path, const JsonPosition&) override {
    events.push_back("end " + path.text());
  }
  bool hand_over() override {
    std::string record;
    for (const std::string& event : events) {
      if (!record.empty()) record += "; ";
      record += event;
    }
    handed_over.push_back(record);
    return true;
  }
  bool hand_over_unreadable(std::string place, std::string problem) override {
    handed_over.push_back("unreadable " + place + ": " + problem);
    return true;
  }
};

// Settings `title` and `tags`: a title must be a string; tags are read, whatever they hold.
class RecordingSettings final : public JsonSettingsReader {
 public:
  std::vector<std::string> events;

  std::span<const std::string_view> keys() const override { return kKeys; }
  std::optional<std::string> scalar(const JsonScalar& scalar, const JsonPath& path) override {
    if (path.text() == "$.title" && scalar.kind != JsonScalar::Kind::string) {
      return path.text() + " must be a string";
    }
    events.push_back(path.text() + " = " + describe(scalar));
    return std::nullopt;
  }
  std::optional<std::string> begin_container(JsonContainer, const JsonPath& path) override {
    events.push_back(path.text() + " begins");
    return std::nullopt;
  }

 private:
  static constexpr std::array<std::string_view, 2> kKeys = {"title", "tags"};
};

struct Read {
  ReadOutcome outcome;
  RecordingReader records;
  RecordingSettings settings;
  std::vector<std::string> warnings;
};

Read read_document(const std::string& text) {
  Read read;
  const testing::TextInput input(text);
  LineReader reader(input.fd());
  UnknownKeyWarnings warnings(
      [&read](std::string_view message) { read.warnings.emplace_back(message); });
  read.outcome = read_json_document(reader, "t", "objects", read.records, read.settings, warnings);
  return read;
}

Read read_lines(const std::string& text) {
  Read read;
  const testing::TextInput input(text);
  LineReader reader(input.fd());
  read.outcome = read_json_lines(reader, "t", read.records);
  return read;
}

// A nested record's events come in input order, each with its path below the record and
// its position (where the parser is, just past the value), and containers the reader reads
// end with an event of their own.
TEST(JsonStream, HandsOverNestedEventsWithRelativePathsAndPositions) {
  const Read read = read_document(
      "{\"objects\": [{\"name\": \"block\",\n"
      "  \"polygon\": [[0, 0], [3, 0]], \"fingers\": [{\"edge\": 1, \"at\": 0.25}]}]}");
  EXPECT_EQ(read.outcome.kind, ReadOutcome::Kind::finished);
  ASSERT_EQ(read.records.handed_over.size(), 1u);
  EXPECT_EQ(read.records.handed_over[0],
            "begin at t:1:15; name = \"block\" at t:1:30; polygon [; polygon/0 [; "
            "polygon/0/0 = 0 at t:2:18; polygon/0/1 = 0 at t:2:21; polygon/0 ]; polygon/1 [; "
            "polygon/1/0 = 3 at t:2:26; polygon/1/1 = 0 at t:2:29; polygon/1 ]; polygon ]; "
            "fingers [; fingers/0 {; fingers/0/edge = 1 at t:2:55; "
            "fingers/0/at = 0.25 at t:2:67; fingers/0 }; fingers ]; end $.objects[0]");
}

// A value the reader skips costs no events, however deep it goes, nor does its end.
TEST(JsonStream, ASkippedValueCostsNoEvents) {
  const Read read =
      read_document("{\"objects\": [{\"skipped\": {\"a\": [1, {\"b\": 2}]}, \"c\": 3}]}");
  ASSERT_EQ(read.records.handed_over.size(), 1u);
  EXPECT_EQ(read.records.handed_over[0],
            "begin at t:1:15; skipped {; c = 3 at t:1:55; end $.objects[0]");
}

// A key that appears twice in any object the reader reads is a fault of the record,
// named by its whole path; a skipped object is not looked into.
TEST(JsonStream, KeysThatAppearTwiceAreFaultsOfTheRecord) {
  const Read read = read_document(
      "{\"objects\": [{\"a\": 1, \"a\": 2, \"n\": {\"b\": 1, \"b\": 2},"
      " \"skipped\": {\"c\": 1, \"c\": 2}}]}");
  ASSERT_EQ(read.records.handed_over.size(), 1u);
  const std::string& record = read.records.handed_over[0];
  EXPECT_NE(record.find("fault t:1:26: $.objects[0].a appears twice"), std::string::npos)
      << record;
  EXPECT_NE(record.find("fault t:1:48: $.objects[0].n.b appears twice"), std::string::npos)
      << record;
  EXPECT_EQ(record.find("$.objects[0].skipped.c"), std::string::npos) << record;
}

// Elements of the records array that are not objects are each one unreadable record,
// named by their index, and reading goes on past them.
TEST(JsonStream, ElementsThatAreNotObjectsAreUnreadableRecords) {
  const Read read = read_document("{\"objects\": [3, [1, {\"a\": 1}], {\"a\": 1}]}");
  EXPECT_EQ(read.outcome.kind, ReadOutcome::Kind::finished);
  ASSERT_EQ(read.records.handed_over.size(), 3u);
  EXPECT_EQ(read.records.handed_over[0],
            "unreadable t:1:16: $.objects[0] must be a thing, not a number");
  EXPECT_EQ(read.records.handed_over[1],
            "unreadable t:1:18: $.objects[1] must be a thing, not an array");
  EXPECT_EQ(read.records.handed_over[2], "begin at t:1:33; a = 1 at t:1:40; end $.objects[2]");
}

// The settings reader gets its keys' values with paths from the document root, and what it
// refuses makes the document invalid at the value's place; unknown keys are warned about
// once and skipped whole.
TEST(JsonStream, SettingsAndUnknownDocumentKeys) {
  const Read read = read_document(
      "{\"tags\": [\"a\", {\"b\": null}], \"x\": {\"y\": [1]}, \"x\": 2, \"objects\": []}");
  EXPECT_EQ(read.outcome.kind, ReadOutcome::Kind::finished);
  EXPECT_EQ(read.settings.events,
            (std::vector<std::string>{"$.tags begins", "$.tags[0] = \"a\"", "$.tags[1] begins",
                                      "$.tags[1].b = null"}));
  EXPECT_EQ(read.warnings, (std::vector<std::string>{
                               "t:1:33: ignoring unknown key $.x (known: objects, title, tags)"}));
  const Read refused = read_document("{\"objects\": [], \"title\": 3}");
  EXPECT_EQ(refused.outcome.kind, ReadOutcome::Kind::invalid);
  EXPECT_EQ(refused.outcome.message, "t:1:27: $.title must be a string");
}

// The document's shape is checked: an object with the records array, each key once.
TEST(JsonStream, TheDocumentMustHoldTheRecordsArrayOnce) {
  EXPECT_EQ(read_document("[]").outcome.message,
            "t:1:2: expected a JSON object {\"objects\": [...]}, found an array");
  EXPECT_EQ(read_document("{\"objects\": 3}").outcome.message,
            "t:1:14: $.objects must be an array of things");
  EXPECT_EQ(read_document("{\"title\": \"a\"}").outcome.message,
            "t: $ has no \"objects\" array (write {\"objects\": []} for none)");
  EXPECT_EQ(read_document("{\"objects\": [], \"objects\": []}").outcome.message,
            "t:1:26: $.objects appears twice");
}

// A syntax error names its line and column; a number too large for a double also names
// the key whose value it is.
TEST(JsonStream, SyntaxErrorsAndHugeNumbersNameTheirPlace) {
  const Read truncated = read_document("{\"objects\": [\n{\"a\": ");
  EXPECT_EQ(truncated.outcome.kind, ReadOutcome::Kind::invalid);
  EXPECT_EQ(truncated.outcome.message.rfind("t:2:6: invalid JSON: ", 0), 0u)
      << truncated.outcome.message;
  EXPECT_EQ(read_document("{\"objects\": [{\"a\": 1e400}]}").outcome.message,
            "t:1:26: $.objects[0].a: \"1e400\" is out of the range of a finite double");
}

// In JSON Lines each line is a record, named by its line, and handed over once the whole
// line has parsed: text after the object makes the line one unreadable record.
TEST(JsonStream, JsonLinesHandsOverARecordALine) {
  const Read read = read_lines("{\"a\": 1}\n\n[2]\n{\"a\": 3} 4\n{\"a\": {\"b\": 5}}\n");
  EXPECT_EQ(read.outcome.kind, ReadOutcome::Kind::finished);
  ASSERT_EQ(read.records.handed_over.size(), 4u);
  EXPECT_EQ(read.records.handed_over[0], "begin at t:1; a = 1 at t:1; end $");
  EXPECT_EQ(read.records.handed_over[1],
            "unreadable t:3: expected a thing {\"a\": ...}, found an array");
  EXPECT_EQ(read.records.handed_over[2].rfind("unreadable t:4:10: invalid JSON: ", 0), 0u)
      << read.records.handed_over[2];
  EXPECT_EQ(read.records.handed_over[3], "begin at t:5; a {; a/b = 5 at t:5; a }; end $");
}

}  // namespace
}  // namespace iglic::io
