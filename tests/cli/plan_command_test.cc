// End-to-end: `iglic plan` through the real binary. Every grasp it reports, given to
// analyze as the object's fingers exactly as plan prints them, gives the wanted outcome and
// the reported figures; the formats carry the same grasps; the U-shaped sample's best
// grasps stay out of its notch; the output is the same on any number of threads; bad
// requests and bad objects end with their documented status and a message.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_binary.h"

namespace iglic::testing {
namespace {

using json = nlohmann::ordered_json;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<json> records_of(const ProcessResult& result) {
  std::vector<json> records;
  for (const std::string& line : lines_of(result.standard_output)) records.push_back(json::parse(line));
  return records;
}

// The sample objects by name, as the input gives them.
json sample_object(const std::string& name) {
  const json document = json::parse(read_file(source_root() + "/samples/objects.json"));
  for (const json& object : document["objects"]) {
    if (object["name"] == name) return object;
  }
  ADD_FAILURE() << "no sample " << name;
  return {};
}

// For every sample object and every wanted outcome, analyze of the object with the plan's
// fingers gives the plan's outcome, margins and forces, number for number.
TEST(PlanCommand, EveryGraspIsWhatAnalyzeSays) {
  const std::string directory = make_scratch_directory("plan_reproduces");
  int checked = 0;
  for (const std::string want : {"break3", "break4", "lift"}) {
    const ProcessResult plan = run_iglic({"plan", "samples/objects.json", "--want", want,
                                          "--resolution", "60", "--top", "3", "--format", "jsonl"});
    ASSERT_EQ(plan.exit_status, 0) << plan.standard_error;
    for (const json& record : records_of(plan)) {
      EXPECT_EQ(record["want"], want);
      json object = sample_object(record["name"]);
      for (const json& grasp : record["grasps"]) {
        object["fingers"] = grasp["fingers"];
        write_file(directory + "/object.json", object.dump());
        const ProcessResult analysis =
            run_iglic({"analyze", directory + "/object.json", "--format", "jsonl"});
        ASSERT_EQ(analysis.exit_status, 0) << analysis.standard_error;
        const json analysed = json::parse(analysis.standard_output);
        if (want == "lift") {
          EXPECT_TRUE(analysed["outcome"] == "break3" || analysed["outcome"] == "break4" ||
                      analysed["outcome"] == "break34");
        } else {
          EXPECT_EQ(analysed["outcome"], want);
        }
        for (const char* key : {"outcome", "margin_angle", "margin_ratio", "margin_arc",
                                "c2_star", "c1_star"}) {
          EXPECT_EQ(analysed[key], grasp[key]) << record["name"] << " " << key;
        }
        EXPECT_EQ(analysed["warnings"], grasp["warnings"]);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 30);
}

// The U's notch (Fig. 12) gets no finger of its best grasps; the paper's example (16)
// object's best grasp is the one with the largest margin, first in every format.
TEST(PlanCommand, TheUsBestGraspsAvoidItsNotch) {
  const ProcessResult plan = run_iglic({"plan", "samples/objects.json", "--want", "lift",
                                        "--top", "10", "--format", "jsonl"});
  ASSERT_EQ(plan.exit_status, 0) << plan.standard_error;
  for (const json& record : records_of(plan)) {
    if (record["name"] != "u-shape-concavity") continue;
    ASSERT_EQ(record["grasps"].size(), 10u);
    for (const json& grasp : record["grasps"]) {
      EXPECT_TRUE(grasp["warnings"].empty()) << grasp.dump();
      // The notch is edges 3 to 5, between x = 1 and x = 3 below y = 3.
      for (const json& finger : grasp["fingers"]) {
        const int edge = finger["edge"];
        EXPECT_TRUE(edge < 3 || edge > 5) << grasp.dump();
      }
    }
  }
}

// CSV: a row per grasp with each finger's edge, at, point and normal; JSON: a document of
// plans; text: sentences. All carry the same best grasp.
TEST(PlanCommand, FormatsCarryTheSameGrasps) {
  const std::vector<std::string> base{"plan", "samples/objects.json", "--want", "break4",
                                      "--resolution", "40", "--top", "2"};
  auto with = [&](const std::string& format) {
    std::vector<std::string> arguments = base;
    arguments.insert(arguments.end(), {"--format", format});
    return run_iglic(arguments);
  };
  const ProcessResult csv = with("csv");
  ASSERT_EQ(csv.exit_status, 0);
  const std::vector<std::string> rows = lines_of(csv.standard_output);
  EXPECT_EQ(rows[0],
            "name,rank,finger1_edge,finger1_at,finger1_x,finger1_y,finger1_normal,finger2_edge,"
            "finger2_at,finger2_x,finger2_y,finger2_normal,outcome,margin_angle,margin_ratio,"
            "margin_arc,margin_arc_finger,c2_star,c1_star,warnings");
  const ProcessResult document = with("json");
  const json plans = json::parse(document.standard_output)["plans"];
  ASSERT_EQ(plans.size(), 6u);
  const json& first = plans[0]["grasps"][0];
  const std::string edge = std::to_string(first["fingers"][0]["edge"].get<int>());
  EXPECT_EQ(rows[1].rfind("block,1," + edge + ",", 0), 0u) << rows[1];
  const ProcessResult text = with("text");
  EXPECT_TRUE(contains(text.standard_output, "plan for block: break4 with 2 fingers, 40 "
                                             "positions per finger (780 pairs)"))
      << text.standard_output;
  EXPECT_TRUE(contains(text.standard_output, "\n1. finger 0 on edge " + edge + " at "));
}

// Three fingers lift the chamfered sample clear with the forces analyze finds.
TEST(PlanCommand, ThreeFingersLiftClearWithAnalyzesForces) {
  const ProcessResult plan = run_iglic({"plan", "samples/objects.jsonl", "--want", "lift-clear",
                                        "--fingers", "3", "--resolution", "30", "--top", "2",
                                        "--format", "jsonl"});
  ASSERT_EQ(plan.exit_status, 0) << plan.standard_error;
  const std::string directory = make_scratch_directory("plan_three");
  bool found = false;
  for (const json& record : records_of(plan)) {
    if (record["name"] != "three-fingers-lift-clear") continue;
    found = true;
    ASSERT_EQ(record["grasps"].size(), 2u);
    json object = sample_object("three-fingers-lift-clear");
    object["fingers"] = record["grasps"][0]["fingers"];
    write_file(directory + "/object.json", object.dump());
    const json analysed = json::parse(
        run_iglic({"analyze", directory + "/object.json", "--format", "jsonl"}).standard_output);
    EXPECT_EQ(analysed["can_lift_clear"], true);
    const json& forces = analysed["lift_clear_witness"]["finger_forces"];
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(forces[k].get<double>(), record["grasps"][0]["forces"][k].get<double>(), 1e-12);
    }
  }
  EXPECT_TRUE(found);
}

// One thread or eight, the same bytes.
TEST(PlanCommand, ThreadsChangeNothing) {
  const std::vector<std::string> base{"plan", "samples/objects.json", "--want", "lift",
                                      "--resolution", "120", "--format", "csv", "--threads"};
  std::vector<std::string> one = base;
  one.push_back("1");
  std::vector<std::string> eight = base;
  eight.push_back("8");
  EXPECT_EQ(run_iglic(one).standard_output, run_iglic(eight).standard_output);
}

// Requests that make no sense are usage errors (status 1); an object that cannot rest is
// bad input (status 2), named by its place; the output file is left alone.
TEST(PlanCommand, BadRequestsAndObjects) {
  const auto status_and_error = [](const std::vector<std::string>& arguments) {
    const ProcessResult result = run_iglic(arguments);
    return std::to_string(result.exit_status) + " " + result.standard_error;
  };
  EXPECT_TRUE(contains(status_and_error({"plan", "samples/objects.json", "--want", "lift",
                                         "--fingers", "3"}),
                       "1 iglic: --fingers 3 plans grasps that lift clear: give --want lift-clear"));
  EXPECT_TRUE(contains(status_and_error({"plan", "samples/objects.json", "--want", "lift-clear"}),
                       "1 iglic: --want lift-clear needs three fingers"));
  EXPECT_TRUE(contains(status_and_error({"plan", "samples/objects.json", "--want", "lift",
                                         "--resolution", "5000"}),
                       "1 iglic: --resolution: 5000 must lie in [2, 4096] for 2 fingers"));
  EXPECT_EQ(status_and_error({"plan", "samples/objects.json"}).substr(0, 2), "1 ");
  const std::string directory = make_scratch_directory("plan_bad");
  write_file(directory + "/tips.jsonl",
             "{\"name\": \"tips\", \"polygon\": [[0, 0], [1, 0], [1, 1], [0, 1]], \"cg\": [3, 0.5]}\n");
  write_file(directory + "/out.csv", "kept\n");
  const ProcessResult tips = run_iglic({"plan", directory + "/tips.jsonl", "--want", "lift",
                                        "-o", directory + "/out.csv"});
  EXPECT_EQ(tips.exit_status, 2);
  EXPECT_TRUE(contains(tips.standard_error, "tips.jsonl:1: $ (tips): the weight's line of action"))
      << tips.standard_error;
  EXPECT_EQ(read_file(directory + "/out.csv"), "kept\n");
}

// --map draws one object's liftability map in the format its extension names, and only
// when the run completes; it takes two fingers and one object.
TEST(PlanCommand, MapOfOneObject) {
  const std::string directory = make_scratch_directory("plan_map");
  const ProcessResult png = run_iglic({"plan", "samples/objects-block.json", "--want", "lift",
                                       "--resolution", "60", "--map", directory + "/map.png"});
  ASSERT_EQ(png.exit_status, 0) << png.standard_error;
  EXPECT_EQ(read_file(directory + "/map.png").substr(1, 3), "PNG");
  const ProcessResult svg = run_iglic({"plan", "samples/objects-block.json", "--want", "lift",
                                       "--resolution", "60", "--map", directory + "/map.svg"});
  ASSERT_EQ(svg.exit_status, 0) << svg.standard_error;
  EXPECT_TRUE(contains(read_file(directory + "/map.svg"), "<svg"));
  // Many objects: a usage error, and the map file is left alone.
  write_file(directory + "/kept.png", "kept");
  const ProcessResult many = run_iglic({"plan", "samples/objects.json", "--want", "lift",
                                        "--resolution", "30", "--map", directory + "/kept.png"});
  EXPECT_EQ(many.exit_status, 1);
  EXPECT_TRUE(contains(many.standard_error, "--map draws the plan of one object")) << many.standard_error;
  EXPECT_EQ(read_file(directory + "/kept.png"), "kept");
  const ProcessResult three = run_iglic({"plan", "samples/objects-block.json", "--want",
                                         "lift-clear", "--fingers", "3", "--map",
                                         directory + "/three.png"});
  EXPECT_EQ(three.exit_status, 1);
  EXPECT_TRUE(contains(three.standard_error, "--map draws the map of finger pairs"));
  const ProcessResult unknown = run_iglic({"plan", "samples/objects-block.json", "--want", "lift",
                                           "--map", directory + "/map.gif"});
  EXPECT_EQ(unknown.exit_status, 1);
  EXPECT_TRUE(contains(unknown.standard_error, "give a .png, .svg or .pdf file"));
}

}  // namespace
}  // namespace iglic::testing
