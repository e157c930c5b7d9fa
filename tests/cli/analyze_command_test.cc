// End-to-end: `iglic analyze` through the real binary. The paper's objects reproduce its
// examples (16) and (17); every refusal of the object input ends with status 2 and one
// message naming its place and the object; --keep-going gives bad objects error rows; each
// format carries the same fields; and plot draws two-finger objects.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "iglic/core/number_format.h"
#include "support/run_binary.h"

namespace iglic::testing {
namespace {

using json = nlohmann::ordered_json;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The JSON Lines records of an analyze run.
std::vector<json> records_of(const ProcessResult& result) {
  std::vector<json> records;
  for (const std::string& line : lines_of(result.standard_output)) records.push_back(json::parse(line));
  return records;
}

json record_named(const std::vector<json>& records, const std::string& name) {
  for (const json& record : records) {
    if (record["name"] == name) return record;
  }
  ADD_FAILURE() << "no record " << name;
  return {};
}

// Within a few ulps of the paper's value: the object's geometry passes through sqrt 2.
void expect_near_exact(const json& value, double expected) {
  ASSERT_TRUE(value.is_number()) << value;
  EXPECT_NEAR(value.get<double>(), expected, 8 * 2.2e-16 * std::max(1.0, std::abs(expected)));
}

// Example (16), Fig. 6: the object P1 gives psi1 = pi, psi2 = -pi/4, t2/t3 = -0.75,
// t_g/t3 = -0.5 and contact 4 breaks at c2* = 11.657 mg, c1* = 8.243 mg (Eq. (8)).
TEST(AnalyzeSamples, PaperObjectP1ReproducesExample16) {
  const ProcessResult result = run_iglic({"analyze", "samples/objects.json", "--format", "jsonl"});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  const json p1 = record_named(records_of(result), "paper-example-16");
  EXPECT_EQ(p1["outcome"], "break4");
  expect_near_exact(p1["psi1"], std::numbers::pi);
  expect_near_exact(p1["psi2"], -std::numbers::pi / 4);
  expect_near_exact(p1["ratio"], -0.75);
  EXPECT_EQ(p1["tg_ratio"], -0.5);
  EXPECT_EQ(p1["t3"], -4);
  EXPECT_EQ(p1["t_g"], 2);
  expect_near_exact(p1["t2"], 3);
  EXPECT_NEAR(p1["c2_star"].get<double>(), 11.65685, 1e-5);
  EXPECT_NEAR(p1["c1_star"].get<double>(), 8.242641, 1e-6);
  EXPECT_EQ(p1["finger1"], "finger 1");
  EXPECT_EQ(p1["finger2"], "finger 2");
  EXPECT_EQ(p1["contact3"], json::parse("[0, 0]"));
  EXPECT_EQ(p1["contact4"], json::parse("[4, 0]"));
}

// Example (17), Fig. 8: P2 gives psi1 = 7pi/6, psi2 = pi/4, t2/t3 = 0.7, t_g/t3 = -0.5, and
// contact 3 breaks at c2* = 0.714 mg, c1* = 0.583 mg: classify's numbers for the same grasp.
TEST(AnalyzeSamples, PaperObjectP2ReproducesExample17) {
  const ProcessResult result = run_iglic({"analyze", "samples/objects.json", "--format", "jsonl"});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  const json p2 = record_named(records_of(result), "paper-example-17");
  const ProcessResult classified =
      run_iglic({"classify", "--psi1", "7pi/6", "--psi2", "pi/4", "--ratio", "0.7", "--tg-ratio",
                 "-0.5", "--format", "jsonl"});
  const json expected = json::parse(classified.standard_output);
  EXPECT_EQ(p2["outcome"], "break3");
  for (const char* field : {"psi1", "psi2", "ratio", "tg_ratio", "n21", "n23", "n24", "c2_star",
                            "c1_star"}) {
    SCOPED_TRACE(field);
    expect_near_exact(p2[field], expected[field].get<double>());
  }
}

// Fig. 10: three fingers lift the object clear; the witness's forces hold it with both
// support forces zero, and the paper's rule, from its pairs on the chart, agrees.
TEST(AnalyzeSamples, ThreeFingersLiftClearWithAWitness) {
  const ProcessResult result = run_iglic({"analyze", "samples/objects.json", "--format", "jsonl"});
  const json three = record_named(records_of(result), "three-fingers-lift-clear");
  EXPECT_EQ(three["outcome"], "");
  EXPECT_TRUE(three["psi1"].is_null());
  EXPECT_EQ(three["can_lift_clear"], true);
  EXPECT_EQ(three["lift_clear_witness"]["c3"], 0);
  EXPECT_EQ(three["lift_clear_witness"]["c4"], 0);
  EXPECT_EQ(three["lift_clear_witness"]["finger_forces"].size(), 3u);
  EXPECT_EQ(three["can_break3"], true);
  EXPECT_EQ(three["can_break4"], false);
  EXPECT_TRUE(three["break4_witness"].is_null());
  EXPECT_EQ(three["paper_rule_pairs"].size(), 3u);
  EXPECT_EQ(three["paper_rule_pairs"][0]["fingers"], json::parse(R"(["right-under", "left-under"])"));
  EXPECT_EQ(three["paper_rule_lift_clear"], true);
  EXPECT_EQ(three["paper_rule_agrees"], true);
}

// Figs. 11 and 12: a contact in a concavity and one near a vertex are warned about, naming
// the finger; --vertex-margin sets how near.
TEST(AnalyzeSamples, WarningsNameTheFinger) {
  const ProcessResult result = run_iglic({"analyze", "samples/objects.json", "--format", "jsonl"});
  const std::vector<json> records = records_of(result);
  const json u = record_named(records, "u-shape-concavity");
  ASSERT_EQ(u["warnings"].size(), 1u);
  EXPECT_TRUE(contains(u["warnings"][0], "finger 0 (inside) is in a concavity")) << u["warnings"];
  const json near = record_named(records, "block-near-vertex");
  ASSERT_EQ(near["warnings"].size(), 1u);
  EXPECT_TRUE(contains(near["warnings"][0], "finger 0 (near-corner) is 0.04 from vertex 2"));
  const ProcessResult narrow = run_iglic(
      {"analyze", "samples/objects.json", "--format", "jsonl", "--vertex-margin", "0.01"});
  EXPECT_TRUE(record_named(records_of(narrow), "block-near-vertex")["warnings"].empty());
  const ProcessResult wide = run_iglic({"analyze", "samples/objects.json", "--vertex-margin", "0.7"});
  EXPECT_EQ(wide.exit_status, 1);
  EXPECT_EQ(wide.standard_error,
            "iglic: --vertex-margin: 0.7 must lie in [0, 0.5), a fraction of the edge's length\n");
}

// The fields, in the documented order, in JSON and as CSV columns (points as _x and _y).
TEST(AnalyzeFormats, FieldsInTheirOrder) {
  const ProcessResult jsonl = run_iglic({"analyze", "samples/objects.json", "--format", "jsonl"});
  std::vector<std::string> keys;
  const std::vector<json> records = records_of(jsonl);
  for (const auto& item : records.front().items()) keys.push_back(item.key());
  const std::vector<std::string> head(keys.begin(), keys.begin() + 21);
  EXPECT_EQ(head, (std::vector<std::string>{
                      "name", "psi1", "psi2", "ratio", "tg_ratio", "outcome", "n21", "n23", "n24",
                      "c2_star", "c1_star", "finger1", "finger2", "contact3", "contact4", "cg", "q",
                      "t2", "t3", "t_g", "warnings"}));
  const ProcessResult csv = run_iglic({"analyze", "samples/objects.json", "--format", "csv"});
  ASSERT_EQ(csv.exit_status, 0);
  EXPECT_EQ(lines_of(csv.standard_output)[0].substr(0, 162),
            "name,psi1,psi2,ratio,tg_ratio,outcome,n21,n23,n24,c2_star,c1_star,finger1,finger2,"
            "contact3_x,contact3_y,contact4_x,contact4_y,cg_x,cg_y,q_x,q_y,t2,t3,t_g,warnings");
  EXPECT_EQ(lines_of(csv.standard_output).size(), 7u);
  // The spec's own example: the unnamed finger is named by its index.
  EXPECT_EQ(lines_of(csv.standard_output)[1].substr(0, 94),
            "block,3.141592653589793,0,0,-0.5,jam,1,0,-1.2246467991473532e-16,,,thumb,1,0,0,3,0,"
            "1.5,1,3,0.5");
}

// The margins come last. Example (16)'s finger 2 sits on an edge along which t2/t3 changes
// by 1/|t3| = 0.25 per unit of arc, so the ratio margin 0.75 - sqrt(2)/2 (C lies at
// t2/t3 = -sin(psi1 - psi2)/cos psi1 = -sqrt(2)/2) is reached after 4 times as much arc:
// 3 - 2 sqrt(2), the grasp jamming there.
TEST(AnalyzeFormats, MarginsComeLast) {
  const ProcessResult result = run_iglic({"analyze", "samples/objects.json", "--format", "jsonl"});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  const std::vector<json> records = records_of(result);
  std::vector<std::string> keys;
  for (const auto& item : records.front().items()) keys.push_back(item.key());
  EXPECT_EQ(std::vector<std::string>(keys.end() - 4, keys.end()),
            (std::vector<std::string>{"margin_angle", "margin_ratio", "margin_arc",
                                      "margin_arc_finger"}));
  const json p1 = record_named(records, "paper-example-16");
  expect_near_exact(p1["margin_ratio"], 0.75 - std::sqrt(0.5));
  expect_near_exact(p1["margin_arc"], 3 - 2 * std::sqrt(2.0));
  EXPECT_EQ(p1["margin_arc_finger"], "finger 2");
  EXPECT_NEAR(p1["margin_angle"].get<double>(), 0.0439168, 1e-7);
  // Three fingers: no margins; a grasp on C (the block, level fingers): none to spare.
  const json three = record_named(records, "three-fingers-lift-clear");
  EXPECT_TRUE(three["margin_angle"].is_null() && three["margin_arc"].is_null());
  const json block = record_named(records, "block");
  EXPECT_EQ(block["margin_angle"], 0.0);
  EXPECT_TRUE(block["margin_arc"].is_null());
  const ProcessResult text = run_iglic({"analyze", "samples/objects.json", "--format", "text"});
  EXPECT_TRUE(contains(text.standard_output,
                       "margin: moving finger 1 (finger 2) 0.1715729 along the boundary toward "
                       "vertex 3 makes the grasp jam (margin_arc), at (0.6213203, 3.62132) on "
                       "edge 3.\n"))
      << text.standard_output;
}

// A JSON input gives a JSON document by default, {"analyses": [...]}; JSON Lines gives
// JSON Lines; text walks the geometry and then Fig. 5, ending with the outcome.
TEST(AnalyzeFormats, DefaultsFollowTheInputAndTextExplains) {
  const ProcessResult document = run_iglic({"analyze", "samples/objects.json"});
  ASSERT_EQ(document.exit_status, 0);
  EXPECT_EQ(json::parse(document.standard_output)["analyses"].size(), 6u);
  const ProcessResult lines = run_iglic({"analyze", "tests/bad_inputs/objects/clockwise.json",
                                         "--format", "text"});
  EXPECT_TRUE(contains(lines.standard_output, "Support: y = 0; contact 3 (left) at (0, 0)"));
  EXPECT_TRUE(contains(lines.standard_output, "Moment arms about q: t2 ="));
  EXPECT_TRUE(std::regex_search(lines.standard_output, std::regex("outcome: jam\n$")));
  const ProcessResult slide = run_iglic(
      {"analyze", "tests/bad_inputs/objects/fingers-do-not-oppose.jsonl", "--format", "text"});
  EXPECT_EQ(slide.exit_status, 0);
  EXPECT_TRUE(contains(slide.standard_output, "finger 0 and finger 1 both push toward -x"))
      << slide.standard_output;
  EXPECT_TRUE(std::regex_search(slide.standard_output, std::regex("outcome: slide\n$")));
  const ProcessResult piped = run_iglic({"analyze", "-", "--input-format", "jsonl"},
                                        read_file(source_root() + "/tests/bad_inputs/objects/"
                                                  "fingers-do-not-oppose.jsonl"));
  EXPECT_EQ(records_of(piped).front()["outcome"], "slide");
  // The support and the weight alone give tg_ratio, so an object that slides has it too.
  EXPECT_TRUE(records_of(piped).front()["tg_ratio"].is_number());
}

// Without --keep-going a bad object stops the run after the good ones before it; with it,
// the bad object gets a row with outcome `error` and its message, and the run goes on.
TEST(AnalyzeKeepGoing, BadObjectsBecomeErrorRows) {
  const std::string mixed = "tests/bad_inputs/objects/mixed.jsonl";
  const ProcessResult stopped = run_iglic({"analyze", mixed});
  EXPECT_EQ(stopped.exit_status, 2);
  EXPECT_EQ(stopped.standard_output_lines, 1u);
  EXPECT_EQ(stopped.standard_error,
            "iglic: tests/bad_inputs/objects/mixed.jsonl:2: $ (bowtie): edges 0 and 2 cross\n");
  const ProcessResult going = run_iglic({"analyze", mixed, "--keep-going"});
  EXPECT_EQ(going.exit_status, 2);
  const std::vector<json> records = records_of(going);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[1]["name"], "bowtie");
  EXPECT_EQ(records[1]["outcome"], "error");
  EXPECT_TRUE(records[1]["psi1"].is_null());
  EXPECT_EQ(records[1]["error"], "tests/bad_inputs/objects/mixed.jsonl:2: $ (bowtie): edges 0 and 2 cross");
  EXPECT_EQ(records[2]["name"], "good-2");
  const ProcessResult csv = run_iglic({"analyze", mixed, "--keep-going", "--format", "csv"});
  const std::vector<std::string> rows = lines_of(csv.standard_output);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].substr(rows[0].size() - 6), ",error");
  EXPECT_EQ(rows[2].substr(0, 13), "bowtie,,,,,er");
}

// A bad object never clobbers the output file; a good run replaces it.
TEST(AnalyzeOutput, BadInputLeavesTheOutputFileAlone) {
  const std::string directory = make_scratch_directory("analyze_output");
  const std::string out = directory + "/out.csv";
  write_file(out, "old\n");
  EXPECT_EQ(run_iglic({"analyze", "tests/bad_inputs/objects/mixed.jsonl", "-o", out}).exit_status, 2);
  EXPECT_EQ(read_file(out), "old\n");
  EXPECT_EQ(run_iglic({"analyze", "samples/objects.json", "-o", out, "--format", "csv"}).exit_status,
            0);
  EXPECT_EQ(lines_of(read_file(out)).size(), 7u);
}

// The command line: an input whose format cannot be told, a missing file.
TEST(AnalyzeUsage, ExitStatuses) {
  const ProcessResult unknown = run_iglic({"analyze", "samples/paper-grasps.csv"});
  EXPECT_EQ(unknown.exit_status, 1);
  EXPECT_TRUE(contains(unknown.standard_error, "cannot tell the format of samples/paper-grasps.csv"));
  const ProcessResult missing = run_iglic({"analyze", "no-such-file.json"});
  EXPECT_EQ(missing.exit_status, 3);
  EXPECT_EQ(missing.standard_error, "iglic: cannot read no-such-file.json: No such file or directory\n");
  EXPECT_EQ(run_iglic({"analyze"}).exit_status, 1);
}

// A 100,000-vertex object is read and analysed in one pass: nothing in reading, placing or
// the warnings compares every vertex with every other. (Not timed; a quadratic step would
// take minutes.)
TEST(AnalyzeLargeObject, HundredThousandVertices) {
  constexpr int kVertices = 100000;
  std::string text = R"({"name": "many", "rest_on_edge": 0, "polygon": [)";
  for (int i = 0; i < kVertices; ++i) {
    const double angle = 2 * std::numbers::pi * i / kVertices;
    if (i > 0) text += ',';
    text += '[';
    append_number(text, 10 * std::cos(angle));
    text += ',';
    append_number(text, 10 * std::sin(angle));
    text += ']';
  }
  // After the turn onto edge 0, edge 20000 is on the right above the middle, 75000 on the left.
  text += R"(], "fingers": [{"edge": 20000, "at": 0.5}, {"edge": 75000, "at": 0.5}]})";
  const ProcessResult result = run_iglic({"analyze", "-", "--input-format", "json"}, text);
  EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  const json analysis = json::parse(result.standard_output)["analyses"][0];
  EXPECT_EQ(analysis["name"], "many");
  EXPECT_EQ(analysis["finger1"], 0);
  EXPECT_EQ(analysis["finger2"], 1);
  EXPECT_EQ(analysis["outcome"], "break4") << analysis;
}

// plot takes a file of objects, recognised by its keys: each two-finger grasp on the chart
// under its object's name, three-finger objects left off with a warning.
TEST(PlotObjects, DrawsEachTwoFingerObject) {
  const std::string directory = make_scratch_directory("plot_objects");
  const ProcessResult result =
      run_iglic({"plot", "samples/objects.json", "-o", directory + "/objects.svg"});
  EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_TRUE(contains(result.standard_error, "(three-fingers-lift-clear): 3 fingers"));
  const ProcessResult piped = run_iglic({"plot", "-", "--input-format", "json", "--objects", "-o",
                                         directory + "/piped.svg"},
                                        read_file(source_root() + "/samples/objects.json"));
  EXPECT_EQ(piped.exit_status, 0) << piped.standard_error;
}


// The README's example works verbatim: its command, run in the source tree with this
// build's binary, prints the block that follows it.
TEST(AnalyzeReadme, PastedExampleWorksVerbatim) {
  const std::string readme = read_file(source_root() + "/README.md");
  const std::string command = "iglic analyze samples/objects.json --format csv | cut -d, -f1,6,12,13";
  const std::size_t at = readme.find(command);
  ASSERT_NE(at, std::string::npos);
  const std::size_t block = readme.find("```\n", readme.find("```\n", at) + 4) + 4;
  const std::string expected = readme.substr(block, readme.find("```", block) - block);
  std::string output;
  ASSERT_EQ(run_shell("cd '" + source_root() + "' && '" + IGLIC_BINARY + "'" + command.substr(5),
                      output),
            0);
  EXPECT_EQ(output, expected);
}

}  // namespace
}  // namespace iglic::testing
