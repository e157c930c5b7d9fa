// The plain-line path of the grasp reader (GraspJsonReader::read_plain_line) reads what
// the JSON stream reads: on every line, good or bad, the same grasps bit for bit, the
// same errors and the same warnings, in the same order, as the stream's walk alone. And it
// does take the lines that batches are made of, so that the comparison is not empty.

#include "grasp_record_reader.h"

#include <gtest/gtest.h>

#include <bit>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "json_stream.h"
#include "iglic/io/unknown_key_warnings.h"
#include "support/run_binary.h"

namespace iglic::io {
namespace {

// Everything a reader hands over, as text, so that two runs compare as strings: the
// grasps' numbers as bit patterns (so that -0 and 0 differ), errors and warnings.
struct Transcript : GraspVisitor {
  std::vector<std::string> events;
  bool on_grasp(const GraspInput& input) override {
    std::string event = std::string("grasp ").append(input.name.value_or("(no name)"));
    for (const double value : {input.grasp.psi1, input.grasp.psi2, input.grasp.ratio}) {
      event.append(" ").append(std::to_string(std::bit_cast<std::uint64_t>(value)));
    }
    event.append(" ").append(input.grasp.tg_ratio
                                 ? std::to_string(std::bit_cast<std::uint64_t>(*input.grasp.tg_ratio))
                                 : "(no tg_ratio)");
    events.push_back(event);
    return true;
  }
  bool on_record_error(const RecordError& error) override {
    events.push_back(std::string("error ").append(error.message).append(" / ").append(error.name.value_or("(no name)")));
    return true;
  }
  void on_warning(std::string_view message) override {
    events.push_back(std::string("warning ").append(message));
  }
};

// The grasp reader with its plain-line path turned off: every line goes the stream's way.
class StreamOnly : public JsonRecordReader {
 public:
  explicit StreamOnly(GraspJsonReader& reader) : reader_(reader) {}
  std::string_view record_name() const override { return reader_.record_name(); }
  std::string record_shape() const override { return reader_.record_shape(); }
  void begin_record(const JsonPosition& position) override { reader_.begin_record(position); }
  void scalar(const JsonScalar& scalar, const JsonPath& path,
              const JsonPosition& position) override {
    reader_.scalar(scalar, path, position);
  }
  JsonNext begin_container(JsonContainer container, const JsonPath& path,
                           const JsonPosition& position) override {
    return reader_.begin_container(container, path, position);
  }
  void end_container(JsonContainer container, const JsonPath& path,
                     const JsonPosition& position) override {
    reader_.end_container(container, path, position);
  }
  void fault(std::string place, std::string problem) override {
    reader_.fault(std::move(place), std::move(problem));
  }
  void end_record(const JsonPath& path, const JsonPosition& position) override {
    reader_.end_record(path, position);
  }
  bool hand_over() override { return reader_.hand_over(); }
  bool hand_over_unreadable(std::string place, std::string problem) override {
    return reader_.hand_over_unreadable(std::move(place), std::move(problem));
  }

 protected:
  GraspJsonReader& reader_;
};

// The reader with its plain-line path, counting the lines it takes.
class Counting final : public StreamOnly {
 public:
  using StreamOnly::StreamOnly;
  std::optional<bool> read_plain_line(std::string_view line) override {
    const std::optional<bool> handled = reader_.read_plain_line(line);
    if (handled) ++plain_lines;
    return handled;
  }
  std::size_t plain_lines{0};
};

struct Run {
  std::vector<std::string> events;
  std::size_t plain_lines{0};
};

Run read_lines(const std::string& text, bool plain) {
  const testing::TextInput input(text);
  LineReader lines(input.fd());
  Transcript transcript;
  UnknownKeyWarnings warnings(
      [&transcript](std::string_view message) { transcript.on_warning(message); });
  GraspJsonReader grasps(transcript, warnings);
  Run run;
  if (plain) {
    Counting counting(grasps);
    EXPECT_EQ(read_json_lines(lines, "in", counting).kind, ReadOutcome::Kind::finished);
    run.plain_lines = counting.plain_lines;
  } else {
    StreamOnly stream(grasps);
    EXPECT_EQ(read_json_lines(lines, "in", stream).kind, ReadOutcome::Kind::finished);
  }
  run.events = std::move(transcript.events);
  return run;
}

void expect_same_reading(const std::string& text) {
  const Run plain = read_lines(text, true);
  const Run stream = read_lines(text, false);
  ASSERT_EQ(plain.events.size(), stream.events.size()) << text;
  for (std::size_t i = 0; i < plain.events.size(); ++i) {
    EXPECT_EQ(plain.events[i], stream.events[i]) << "event " << i;
  }
}

// Lines at the edges of what the plain path takes, each against the stream: numbers in
// every JSON form and some that are not JSON, zeros of both signs, integers past 2^53 and
// 2^64, overflow and underflow, angle strings good and bad, names with escapes and
// non-ASCII text, null, keys twice, unknown keys, classify's own output fields, nesting,
// missing fields, values the model refuses, whitespace, and text after the object.
TEST(PlainJsonLines, EdgeCasesReadAsTheStreamReadsThem) {
  const std::vector<std::string> lines = {
      R"({"psi1": 3.3, "psi2": -0.5, "ratio": 0.7, "tg_ratio": -0.5})",
      R"({"psi1":3.3,"psi2":-0.5,"ratio":0.7})",
      "\t{ \"psi1\" : 3.3 , \"psi2\" : -0.5 , \"ratio\" : 0.7 }  \r",
      R"({"psi1": 3, "psi2": -0, "ratio": -0, "tg_ratio": -0.25})",
      R"({"psi1": 3.0, "psi2": -0.0, "ratio": -0.0e5})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 9007199254740993})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": -9223372036854775809})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 18446744073709551617})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 123456789012345678901234567890})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 1e400})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 1e-400})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 4.9e-324})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 1E+2})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 01})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": .5})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 1.})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": +1})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 1e})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0x10})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": NaN})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 1x})",
      R"({"psi1": "7pi/6", "psi2": "45deg", "ratio": 0.7})",
      R"({"psi1": "abc", "psi2": "45deg", "ratio": 0.7})",
      R"({"psi1": "pi/0", "psi2": 0, "ratio": 0.7})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": "0.7"})",
      R"({"name": "P1", "psi1": 3.3, "psi2": 0, "ratio": 0.7})",
      R"({"name": "a \"quoted\" name", "psi1": 3.3, "psi2": 0, "ratio": 0.7})",
      R"({"name": "caf\u00e9", "psi1": 3.3, "psi2": 0, "ratio": 0.7})",
      "{\"name\": \"caf\xC3\xA9\", \"psi1\": 3.3, \"psi2\": 0, \"ratio\": 0.7}",
      "{\"name\": \"bad \xFF\", \"psi1\": 3.3, \"psi2\": 0, \"ratio\": 0.7}",
      "{\"name\": \"tab\there\", \"psi1\": 3.3, \"psi2\": 0, \"ratio\": 0.7}",
      R"({"name": 5, "psi1": 3.3, "psi2": 0, "ratio": 0.7})",
      R"({"name": null, "psi1": 3.3, "psi2": 0, "ratio": 0.7, "tg_ratio": null})",
      R"({"psi1": null, "psi2": 0, "ratio": 0.7})",
      R"({"psi1": nul, "psi2": 0, "ratio": 0.7})",
      R"({"psi1": nullx, "psi2": 0, "ratio": 0.7})",
      R"({"psi1": true, "psi2": 0, "ratio": 0.7})",
      R"({"psi1": 3.3, "psi1": 3.4, "psi2": 0, "ratio": 0.7})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7, "outcome": "jam", "outcome": "jam"})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7, "colour": "red"})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7, "colour": "blue"})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7, "outcome": "break3", "n21": 1.5, "n24": null, "c2_star": null})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7, "outcome": {"x": 1}})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7, "error": "x"})",
      R"({"psi1": [3.3], "psi2": 0, "ratio": 0.7})",
      R"({"psi1": 3.3, "ratio": 0.7})",
      R"({})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7, "tg_ratio": 0.5})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7, "tg_ratio": -1})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7} {"psi1": 1})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7},)",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7,})",
      R"({"psi1": 3.3 "psi2": 0, "ratio": 0.7})",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7)",
      R"({"psi1": 3.3, "psi2": 0, "ratio": 0.7}})",
      R"({psi1: 3.3, "psi2": 0, "ratio": 0.7})",
      R"({"psi 1": 3.3, "psi2": 0, "ratio": 0.7})",
      R"({"psi1\u0031": 3.3, "psi2": 0, "ratio": 0.7})",
      R"([{"psi1": 3.3, "psi2": 0, "ratio": 0.7}])",
      R"("psi1")",
      R"(3.3)",
      "   ",
      "",
  };
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  expect_same_reading(text);
  // Each line alone too, so that no line hides behind an earlier one's warning.
  for (const std::string& line : lines) {
    SCOPED_TRACE(line);
    expect_same_reading(line + "\n");
  }
}

// Random lines of grasp records, mostly good, with random numbers written in every form
// (shortest digits, 17 digits, exponents, integers) and random damage; the same reading
// both ways, and many lines on the plain path (not most: a tg_ratio outside (-1, 0), which
// the model refuses, makes a bad record, worded by the stream).
TEST(PlainJsonLines, RandomLinesReadAsTheStreamReadsThem) {
  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> form(0, 9);
  const auto number = [&](double scale) {
    const double value = unit(random) * scale;
    char buffer[64];
    switch (form(random)) {
      case 0: std::snprintf(buffer, sizeof buffer, "%.17g", value); break;
      case 1: std::snprintf(buffer, sizeof buffer, "%.3e", value); break;
      case 2: std::snprintf(buffer, sizeof buffer, "%d", static_cast<int>(value * 10)); break;
      case 3: std::snprintf(buffer, sizeof buffer, "%.0f", value * 1e20); break;
      default: std::snprintf(buffer, sizeof buffer, "%.6f", value); break;
    }
    return std::string(buffer);
  };
  std::string text;
  for (int i = 0; i < 20000; ++i) {
    std::string line = std::string("{\"name\": \"g");
    line.append(std::to_string(i)).append("\", \"psi1\": ").append(number(4));
    line.append(", \"psi2\": ").append(number(2)).append(", \"ratio\": ").append(number(3));
    line.append(", \"tg_ratio\": ").append(number(1)).append("}");
    const int damage = form(random) + 10 * form(random);
    if (damage < 3) {
      line.erase(line.size() / 2 + static_cast<std::size_t>(damage), 1);  // a character gone
    } else if (damage < 5) {
      line.insert(line.size() / 3, 1, ',');
    }
    text += line + "\n";
  }
  expect_same_reading(text);
  EXPECT_GT(read_lines(text, true).plain_lines, 5000u);
}

}  // namespace
}  // namespace iglic::io
