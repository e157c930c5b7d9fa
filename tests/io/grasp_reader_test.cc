#include "iglic/io/grasp_reader.h"

#include <gtest/gtest.h>

#include <numbers>

#include "support/run_binary.h"

namespace iglic::io {
namespace {

// Collects what a reader hands over.
struct Collected : GraspVisitor {
  std::vector<GraspInput> grasps;
  std::vector<RecordError> errors;
  std::vector<std::string> warnings;
  bool keep_going = true;
  bool on_grasp(const GraspInput& input) override {
    grasps.push_back(input);
    return true;
  }
  bool on_record_error(const RecordError& error) override {
    errors.push_back(error);
    return keep_going;
  }
  void on_warning(std::string_view message) override { warnings.emplace_back(message); }
};

struct ReadResult {
  ReadOutcome outcome;
  Collected collected;
};

ReadResult read_text(const std::string& text, InputFormat format, bool keep_going = true) {
  const testing::TextInput input(text);
  LineReader reader(input.fd());
  ReadResult result;
  result.collected.keep_going = keep_going;
  result.outcome = read_grasps(reader, format, "in", result.collected);
  return result;
}

constexpr double kPi = std::numbers::pi;

// CSV columns come in any order; tg_ratio and name are optional, cells take angle syntax.
TEST(CsvReader, ReadsColumnsInAnyOrderWithAngleSyntax) {
  const ReadResult result = read_text(
      "ratio,name,psi2,psi1,tg_ratio\n-0.75,P1,-pi/4,pi,-0.5\n0.7,P2,45deg,7pi/6,\n",
      InputFormat::csv);
  EXPECT_EQ(result.outcome.kind, ReadOutcome::Kind::finished);
  ASSERT_EQ(result.collected.grasps.size(), 2u);
  const GraspInput& p1 = result.collected.grasps[0];
  EXPECT_EQ(*p1.name, "P1");
  EXPECT_EQ(p1.grasp.psi1, kPi);
  EXPECT_EQ(p1.grasp.psi2, -kPi / 4);
  EXPECT_EQ(p1.grasp.ratio, -0.75);
  EXPECT_EQ(*p1.grasp.tg_ratio, -0.5);
  EXPECT_FALSE(result.collected.grasps[1].grasp.tg_ratio);
}

// A byte-order mark, Windows line endings, blank lines and quoted names are all accepted.
TEST(CsvReader, AcceptsByteOrderMarkCrLfAndQuotes) {
  const ReadResult result = read_text(
      "\xEF\xBB\xBFpsi1,psi2,ratio,name\r\n\r\npi,0,0.5,\"a, \"\"quoted\"\" name\"\r\n",
      InputFormat::csv);
  EXPECT_EQ(result.outcome.kind, ReadOutcome::Kind::finished);
  ASSERT_EQ(result.collected.grasps.size(), 1u);
  EXPECT_EQ(*result.collected.grasps[0].name, "a, \"quoted\" name");
}

// Errors name the line and column, and the run goes on past a bad record if asked.
TEST(CsvReader, BadCellsNameLineAndColumn) {
  const ReadResult result =
      read_text("psi1,psi2,ratio\npi,abc,0.5\npi,0,0.5\npi,0\n", InputFormat::csv);
  ASSERT_EQ(result.collected.errors.size(), 2u);
  EXPECT_EQ(result.collected.errors[0].message,
            "in:2: grasp 1: column psi2: \"abc\" is not an angle (write radians as -0.785, degrees as "
            "-45deg, or a multiple of pi as -pi/4)");
  EXPECT_EQ(result.collected.errors[1].message, "in:4: grasp 3: 2 cells, but the header has 3 columns");
  EXPECT_EQ(result.collected.grasps.size(), 1u);
}

// The model's own limits are reported with the offending value (Eq. 7).
TEST(CsvReader, TgRatioOutsideTheSupportIsARecordError) {
  const ReadResult result =
      read_text("psi1,psi2,ratio,tg_ratio\npi,0,0.5,-1.5\n", InputFormat::csv);
  ASSERT_EQ(result.collected.errors.size(), 1u);
  EXPECT_EQ(result.collected.errors[0].message.rfind("in:2: grasp 1: column tg_ratio: -1.5 must lie", 0),
            0u)
      << result.collected.errors[0].message;
}

// Header problems stop the whole input; unknown columns are ignored with one warning.
TEST(CsvReader, HeaderRules) {
  EXPECT_EQ(read_text("", InputFormat::csv).outcome.kind, ReadOutcome::Kind::invalid);
  const ReadResult missing = read_text("psi1,ratio\n1,2\n", InputFormat::csv);
  EXPECT_EQ(missing.outcome.kind, ReadOutcome::Kind::invalid);
  EXPECT_NE(missing.outcome.message.find("lacks the column psi2"), std::string::npos);
  const ReadResult twice = read_text("psi1,psi2,ratio,psi1\n", InputFormat::csv);
  EXPECT_EQ(twice.outcome.message, "in:1: column psi1 appears twice (columns 1 and 4)");
  const ReadResult unknown = read_text("psi1,psi2,ratio,colour\npi,0,1,red\n", InputFormat::csv);
  EXPECT_EQ(unknown.outcome.kind, ReadOutcome::Kind::finished);
  ASSERT_EQ(unknown.collected.warnings.size(), 1u);
  EXPECT_NE(unknown.collected.warnings[0].find("\"colour\""), std::string::npos);
  // classify's own output columns read back silently.
  const ReadResult output = read_text(
      "name,psi1,psi2,ratio,tg_ratio,outcome,n21,n23,n24,c2_star,c1_star\n,3,0,1,,jam,,,,,\n",
      InputFormat::csv);
  EXPECT_TRUE(output.collected.warnings.empty());
  EXPECT_EQ(output.collected.grasps.size(), 1u);
}

// JSON Lines: one object per line; psi as a number or an angle string.
TEST(JsonLinesReader, ReadsObjectsAndReportsBadLines) {
  const ReadResult result = read_text(
      "{\"psi1\": \"7pi/6\", \"psi2\": 0.785, \"ratio\": 0.7, \"tg_ratio\": null, \"name\": "
      "\"P2\"}\n"
      "{\"psi1\": 1, \"psi2\": 0}\n"
      "not json\n"
      "{\"psi1\": 3, \"psi2\": 0, \"ratio\": \"1\"}\n",
      InputFormat::jsonl);
  ASSERT_EQ(result.collected.grasps.size(), 1u);
  EXPECT_EQ(result.collected.grasps[0].grasp.psi1, 7 * kPi / 6);
  ASSERT_EQ(result.collected.errors.size(), 3u);
  EXPECT_EQ(result.collected.errors[0].message, "in:2: grasp 2: $: missing ratio");
  EXPECT_EQ(result.collected.errors[1].message.rfind("in:3:", 0), 0u);
  EXPECT_NE(result.collected.errors[1].message.find(": grasp 3: invalid JSON"), std::string::npos)
      << result.collected.errors[1].message;
  EXPECT_EQ(result.collected.errors[2].message, "in:4: grasp 4: $.ratio must be a number");
}

// The JSON document streams its grasps and carries the chart settings beside them.
TEST(JsonDocumentReader, ReadsGraspsAndChartSettings) {
  const ReadResult result = read_text(
      "{\"title\": \"Fig. 7\", \"ratios\": [-0.75, 0.7], \"units\": \"deg\",\n"
      " \"grasps\": [{\"name\": \"P1\", \"psi1\": \"pi\", \"psi2\": \"-pi/4\", \"ratio\": -0.75},\n"
      "             {\"psi1\": 3, \"psi2\": \"x\", \"ratio\": 1}]}\n",
      InputFormat::json);
  EXPECT_EQ(result.outcome.kind, ReadOutcome::Kind::finished);
  EXPECT_EQ(*result.outcome.settings.title, "Fig. 7");
  EXPECT_EQ(*result.outcome.settings.ratios, (std::vector<double>{-0.75, 0.7}));
  EXPECT_TRUE(*result.outcome.settings.degrees);
  ASSERT_EQ(result.collected.grasps.size(), 1u);
  ASSERT_EQ(result.collected.errors.size(), 1u);
  EXPECT_NE(result.collected.errors[0].message.find(": grasp 2: $.grasps[1].psi2: \"x\" is not an angle"),
            std::string::npos)
      << result.collected.errors[0].message;
  EXPECT_EQ(result.collected.errors[0].message.rfind("in:3:", 0), 0u);
}

// A chart setting of the wrong kind makes the whole document invalid, named by its path.
TEST(JsonDocumentReader, BadChartSettingsAreRefusedByPath) {
  const auto message = [](const std::string& text) {
    return read_text(text, InputFormat::json).outcome.message;
  };
  EXPECT_EQ(message("{\"grasps\": [], \"ratios\": [0.5, null]}"),
            "in:1:36: $.ratios[1] must be a finite number");
  EXPECT_EQ(message("{\"grasps\": [], \"ratios\": 2}"),
            "in:1:27: $.ratios must be an array of numbers, not a single value");
  EXPECT_EQ(message("{\"units\": \"grad\", \"grasps\": []}"),
            "in:1:17: $.units must be \"rad\" or \"deg\", not \"grad\"");
  EXPECT_EQ(message("{\"title\": [], \"grasps\": []}"),
            "in:1:12: $.title must be a string, not an array");
  const ReadResult untitled = read_text("{\"title\": null, \"grasps\": []}", InputFormat::json);
  EXPECT_EQ(untitled.outcome.kind, ReadOutcome::Kind::finished);
  EXPECT_FALSE(untitled.outcome.settings.title);
}

// Syntax errors give line and column; a document without "grasps" is refused.
TEST(JsonDocumentReader, SyntaxErrorsAndMissingGrasps) {
  const ReadResult truncated = read_text("{\"grasps\": [\n{\"psi1\": 1,", InputFormat::json);
  EXPECT_EQ(truncated.outcome.kind, ReadOutcome::Kind::invalid);
  EXPECT_EQ(truncated.outcome.message.rfind("in:2:", 0), 0u) << truncated.outcome.message;
  EXPECT_NE(truncated.outcome.message.find("invalid JSON"), std::string::npos);
  const ReadResult no_grasps = read_text("{\"title\": \"x\"}", InputFormat::json);
  EXPECT_EQ(no_grasps.outcome.kind, ReadOutcome::Kind::invalid);
  EXPECT_NE(no_grasps.outcome.message.find("no \"grasps\" array"), std::string::npos);
}

// A visitor that says stop stops the reading at once.
TEST(JsonDocumentReader, StopsWhenTheVisitorSaysSo) {
  const ReadResult result = read_text(
      "{\"grasps\": [{\"psi1\": 3}, {\"psi1\": 3, \"psi2\": 0, \"ratio\": 1}]}", InputFormat::json,
      /*keep_going=*/false);
  EXPECT_EQ(result.outcome.kind, ReadOutcome::Kind::stopped);
  EXPECT_TRUE(result.collected.grasps.empty());
}

// Blanks around a quoted cell are allowed, and a quoted cell may hold line breaks, so that
// classify's own CSV output, which quotes such names, reads back.
TEST(CsvReader, QuotedCellsMayHaveBlanksAroundAndSpanLines) {
  const ReadResult result = read_text(
      "\"psi1\" , psi2,ratio,name\npi, \"0\" ,0.5,\"two\nline\r\nname\"\npi,0,abc,x\n",
      InputFormat::csv);
  ASSERT_EQ(result.collected.grasps.size(), 1u);
  EXPECT_EQ(*result.collected.grasps[0].name, "two\nline\nname");
  ASSERT_EQ(result.collected.errors.size(), 1u);
  // The record after the three-line one is on line 5.
  EXPECT_EQ(result.collected.errors[0].message, "in:5: grasp 2: column ratio: \"abc\" is not a number");
}

// A quote left open to the end of the input is one bad record, named by its first line.
TEST(CsvReader, UnterminatedQuoteIsABadRecord) {
  const ReadResult result = read_text("psi1,psi2,ratio,name\npi,0,0.5,\"open\nmore\n",
                                      InputFormat::csv);
  ASSERT_EQ(result.collected.errors.size(), 1u);
  EXPECT_EQ(result.collected.errors[0].message,
            "in:2: grasp 1: a quoted cell is not closed before the end of the input");
}

// An unknown key is skipped whatever its value, even an object or an array, with one
// warning; a known key with such a value is an error.
TEST(JsonLinesReader, UnknownKeysWithNestedValuesAreSkipped) {
  const ReadResult result = read_text(
      "{\"psi1\": \"pi\", \"psi2\": 0, \"ratio\": 1, \"meta\": {\"a\": [1, {\"b\": 2}]}}\n"
      "{\"psi1\": \"pi\", \"psi2\": 0, \"ratio\": 1, \"meta\": [3]}\n"
      "{\"psi1\": [3], \"psi2\": 0, \"ratio\": 1}\n",
      InputFormat::jsonl);
  EXPECT_EQ(result.collected.grasps.size(), 2u);
  ASSERT_EQ(result.collected.warnings.size(), 1u);
  EXPECT_NE(result.collected.warnings[0].find("\"meta\""), std::string::npos);
  ASSERT_EQ(result.collected.errors.size(), 1u);
  EXPECT_EQ(result.collected.errors[0].message,
            "in:3: grasp 3: $.psi1 must be a number or a string, not an array");
}

// A line with text after its object is one bad record: no result row for it.
TEST(JsonLinesReader, TextAfterTheObjectMakesTheLineBad) {
  const ReadResult result = read_text(
      "{\"psi1\": 3, \"psi2\": 0, \"ratio\": 0} {\"psi1\": 3, \"psi2\": 0, \"ratio\": 0}\n",
      InputFormat::jsonl);
  EXPECT_TRUE(result.collected.grasps.empty());
  ASSERT_EQ(result.collected.errors.size(), 1u);
  EXPECT_NE(result.collected.errors[0].message.find(": grasp 1: invalid JSON"), std::string::npos)
      << result.collected.errors[0].message;
}

// A bad record is named by its number among the records, bad ones too, as the chart names
// a grasp without a name: an element that is no object counts, a key twice is the record's.
TEST(JsonDocumentReader, BadRecordsAreNumberedAmongAllRecords) {
  const ReadResult result = read_text(
      "{\"grasps\": [{\"psi1\": 3, \"psi2\": 0, \"ratio\": 0},\n"
      "  5,\n"
      "  {\"psi1\": 3, \"psi1\": 3, \"psi2\": 0, \"ratio\": 0},\n"
      "  {\"psi1\": 3, \"psi2\": 0}]}\n",
      InputFormat::json);
  ASSERT_EQ(result.collected.grasps.size(), 1u);
  ASSERT_EQ(result.collected.errors.size(), 3u);
  EXPECT_EQ(result.collected.errors[0].message,
            "in:2:5: grasp 2: $.grasps[1] must be a grasp object, not a number");
  EXPECT_EQ(result.collected.errors[1].message, "in:3:21: grasp 3: $.grasps[2].psi1 appears twice");
  EXPECT_EQ(result.collected.errors[2].message, "in:4:4: grasp 4: $.grasps[3]: missing ratio");
}

// Unknown keys warn once each, and at most twenty times, then once more to say so.
TEST(JsonDocumentReader, WarningsAboutUnknownKeysAreCapped) {
  std::string text = "{\"grasps\": [";
  for (int i = 0; i < 100; ++i) {
    text += std::string(i ? "," : "") + "{\"psi1\": 3, \"psi2\": 0, \"ratio\": 0, \"k" +
            std::to_string(i) + "\": [1]}";
  }
  text += "]}";
  const ReadResult result = read_text(text, InputFormat::json);
  EXPECT_EQ(result.collected.grasps.size(), 100u);
  ASSERT_EQ(result.collected.warnings.size(), 21u);
  EXPECT_NE(result.collected.warnings.back().find("further unknown keys are ignored"),
            std::string::npos);
}

// Formats by extension and by name.
TEST(InputFormat, FromPathAndName) {
  EXPECT_EQ(input_format_from_path("a/b.csv"), InputFormat::csv);
  EXPECT_EQ(input_format_from_path("b.jsonl"), InputFormat::jsonl);
  EXPECT_EQ(input_format_from_path("b.ndjson"), InputFormat::jsonl);
  EXPECT_EQ(input_format_from_path("b.json"), InputFormat::json);
  EXPECT_FALSE(input_format_from_path("b.txt"));
  EXPECT_FALSE(input_format_from_path("dir.csv/b"));
  EXPECT_EQ(input_format_from_name("jsonl"), InputFormat::jsonl);
  EXPECT_FALSE(input_format_from_name("xml"));
}

}  // namespace
}  // namespace iglic::io
