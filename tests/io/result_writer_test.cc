#include "iglic/io/result_writer.h"

#include <gtest/gtest.h>

#include <numbers>
#include <nlohmann/json.hpp>

#include "iglic/core/liftability.h"
#include "text_escapes.h"

namespace iglic::io {
namespace {

// A JSON string escapes quotes, backslashes and every control character, passes other
// bytes (UTF-8 included) through in runs, and reads back as the same text.
TEST(JsonString, EscapesWhatJsonRequiresAndReadsBack) {
  const std::string text = std::string("plain \"quoted\" back\\slash \n\r\t\x01\x1f end \xC3\xA9") +
                           std::string(1, '\0') + "\x7f";
  std::string out;
  append_json_string(out, text);
  EXPECT_EQ(out, "\"plain \\\"quoted\\\" back\\\\slash \\n\\r\\t\\u0001\\u001f end \xC3\xA9\\u0000\x7f\"");
  EXPECT_EQ(nlohmann::json::parse(out).get<std::string>(), text);
  out.clear();
  append_json_string(out, "");
  EXPECT_EQ(out, "\"\"");
}

constexpr double kPi = std::numbers::pi;

// Writes one grasp and one error record in `format` and returns the text.
std::string written(OutputFormat format, bool error_column = false) {
  OutputSink sink(-1);  // never flushed here: the text stays in the buffer
  const auto writer = make_result_writer(format, sink, error_column);
  GraspInput p1{"P1", {kPi, -kPi / 4, -0.75, -0.5}};
  writer->begin();
  writer->write(p1, classify(p1.grasp));
  writer->write_error({"in:3: column psi2: \"x\" is not an angle", "bad"});
  writer->end();
  return sink.buffer();
}

// The CSV columns are the contract's, in its order; unknown values are empty cells.
TEST(CsvWriter, WritesTheContractColumns) {
  EXPECT_EQ(written(OutputFormat::csv),
            "name,psi1,psi2,ratio,tg_ratio,outcome,n21,n23,n24,c2_star,c1_star,margin_angle,"
            "margin_ratio\n"
            "P1,3.141592653589793,-0.7853981633974483,-0.75,-0.5,break4,0.7071067811865476,0.75,"
            "-0.04289321881345254,11.656854249492364,8.242640687119273,0.043916839628118334,"
            "0.04289321881345254\n"
            "bad,,,,,error,,,,,,,\n");
}

// With --keep-going an error column carries each bad record's message, quoted.
TEST(CsvWriter, ErrorColumnCarriesTheMessage) {
  const std::string text = written(OutputFormat::csv, true);
  EXPECT_NE(text.find("margin_ratio,error\n"), std::string::npos);
  EXPECT_NE(text.find("bad,,,,,error,,,,,,,,\"in:3: column psi2: \"\"x\"\" is not an angle\"\n"),
            std::string::npos);
}

// JSON Lines records parse as JSON with the keys in the contract's order.
TEST(JsonLinesWriter, WritesOneParsableObjectPerLine) {
  const std::string text = written(OutputFormat::jsonl);
  const std::size_t newline = text.find('\n');
  const nlohmann::ordered_json first = nlohmann::ordered_json::parse(text.substr(0, newline));
  std::vector<std::string> keys;
  for (const auto& item : first.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "psi1", "psi2", "ratio", "tg_ratio",
                                            "outcome", "n21", "n23", "n24", "c2_star",
                                            "c1_star", "margin_angle", "margin_ratio"}));
  EXPECT_EQ(first["outcome"], "break4");
  const nlohmann::json second = nlohmann::json::parse(text.substr(newline + 1));
  EXPECT_EQ(second["outcome"], "error");
  EXPECT_TRUE(second["psi1"].is_null());
  EXPECT_EQ(second["error"], "in:3: column psi2: \"x\" is not an angle");
}

// The JSON document is {"grasps": [...]}, readable again as classify's input.
TEST(JsonDocumentWriter, WritesAGraspsDocument) {
  const nlohmann::json document = nlohmann::json::parse(written(OutputFormat::json));
  ASSERT_TRUE(document["grasps"].is_array());
  EXPECT_EQ(document["grasps"].size(), 2u);
  EXPECT_DOUBLE_EQ(document["grasps"][0]["c2_star"].get<double>(), 11.656854249492364);
  OutputSink sink(-1);
  const auto writer = make_result_writer(OutputFormat::json, sink, false);
  writer->begin();
  writer->end();
  EXPECT_EQ(sink.buffer(), "{\"grasps\": []}\n");
}

// The text format walks Fig. 5 and ends with the outcome.
TEST(TextWriter, ExplainsStepByStep) {
  const std::string text = written(OutputFormat::text);
  for (const std::string_view step : {"\n1. Curve C", "\n2. n23", "\n3. P = ", "\n4. P lies inside",
                                      "\n5. n24", "\n7. Contact 4 (right) breaks",
                                      "c2* = 11.65685 mg", "outcome: break4\n",
                                      "error: in:3: column psi2"}) {
    EXPECT_NE(text.find(step), std::string::npos) << step;
  }
}

}  // namespace
}  // namespace iglic::io
