#include "iglic/io/object_reader.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "support/run_binary.h"

namespace iglic::io {
namespace {

// Collects what a reader hands over.
struct Collected : ObjectVisitor {
  std::vector<ObjectDescription> objects;
  std::vector<std::string> places;
  std::vector<RecordError> errors;
  std::vector<std::string> warnings;
  bool on_object(const ObjectDescription& object, std::string_view place) override {
    objects.push_back(object);
    places.emplace_back(place);
    return true;
  }
  bool on_record_error(const RecordError& error) override {
    errors.push_back(error);
    return true;
  }
  void on_warning(std::string_view message) override { warnings.emplace_back(message); }
};

struct ReadResult {
  ReadOutcome outcome;
  Collected collected;
};

ReadResult read_text(const std::string& text, ObjectInputFormat format) {
  const testing::TextInput input(text);
  LineReader reader(input.fd());
  ReadResult result;
  result.outcome = read_objects(reader, format, "in", result.collected);
  return result;
}

// The first error message for one bad object in a document.
std::string error_of(const std::string& text, ObjectInputFormat format = ObjectInputFormat::json) {
  const ReadResult result = read_text(text, format);
  if (result.collected.errors.empty()) return "no error; outcome: " + result.outcome.message;
  return result.collected.errors.front().message;
}

constexpr const char* kBlock =
    R"({"name": "block", "polygon": [[0, 0], [3, 0], [3, 2], [0, 2]], "cg": [1.5, 1.0],)"
    R"( "rest_on_edge": 0, "fingers": [{"edge": 1, "at": 0.25, "name": "thumb"},)"
    R"( {"point": [0, 0.5], "normal_deg": 0}]})";

// A single object document reads every key: vertices, weight, resting edge, both kinds
// of finger, names, and the normal in degrees turned to radians.
TEST(ObjectReader, ReadsOneObjectDocument) {
  const ReadResult result = read_text(kBlock, ObjectInputFormat::json);
  EXPECT_EQ(result.outcome.kind, ReadOutcome::Kind::finished) << result.outcome.message;
  ASSERT_EQ(result.collected.objects.size(), 1u);
  const ObjectDescription& block = result.collected.objects[0];
  EXPECT_EQ(block.name, "block");
  ASSERT_EQ(block.polygon.vertices.size(), 4u);
  EXPECT_EQ(block.polygon.vertices[2].x, 3);
  EXPECT_EQ(block.polygon.vertices[2].y, 2);
  EXPECT_EQ(block.centre_of_gravity->x, 1.5);
  EXPECT_EQ(*block.rest_on_edge, 0u);
  ASSERT_EQ(block.fingers.size(), 2u);
  const auto& edge = std::get<EdgePosition>(block.fingers[0].where);
  EXPECT_EQ(edge.edge, 1u);
  EXPECT_EQ(edge.at, 0.25);
  EXPECT_EQ(block.fingers[0].name, "thumb");
  EXPECT_FALSE(block.fingers[0].normal_angle);
  EXPECT_EQ(std::get<PlanarPoint>(block.fingers[1].where).y, 0.5);
  EXPECT_EQ(*block.fingers[1].normal_angle, 0.0);
  EXPECT_EQ(result.collected.places[0], "in:1:2: $");
}

// {"objects": [...]} hands each object over with its place; normal_deg is degrees.
TEST(ObjectReader, ReadsObjectsArrayWithPlaces) {
  const std::string text = std::string("{\"objects\": [\n") + kBlock + ",\n" + kBlock + "\n]}";
  const ReadResult result = read_text(text, ObjectInputFormat::json);
  EXPECT_EQ(result.outcome.kind, ReadOutcome::Kind::finished) << result.outcome.message;
  ASSERT_EQ(result.collected.objects.size(), 2u);
  EXPECT_EQ(result.collected.places[0], "in:2:2: $.objects[0]");
  EXPECT_EQ(result.collected.places[1], "in:3:2: $.objects[1]");
}

TEST(ObjectReader, ReadsJsonLinesWithLinePlaces) {
  const std::string text = std::string(kBlock) + "\n\n" + kBlock + "\n";
  const ReadResult result = read_text(text, ObjectInputFormat::jsonl);
  ASSERT_EQ(result.collected.objects.size(), 2u);
  EXPECT_EQ(result.collected.places[1], "in:3: $");
}

TEST(ObjectReader, NormalDegreesBecomeRadians) {
  const ReadResult result = read_text(
      R"({"polygon": [[0,0],[1,0],[0,1]], "fingers": [{"point": [0,0.5], "normal_deg": 90}]})",
      ObjectInputFormat::json);
  ASSERT_EQ(result.collected.objects.size(), 1u);
  EXPECT_DOUBLE_EQ(*result.collected.objects[0].fingers[0].normal_angle, std::numbers::pi / 2);
}

// A wrong value names its line, column and full JSON path, nested as deep as it lies. The
// column is where the stream stands when it reports the value, just past it, as every
// JSON message of iglic names it.
TEST(ObjectReader, RefusalsNamePositionAndPath) {
  EXPECT_EQ(error_of("{\"objects\": [{\"polygon\": [[0, 0], [1, 0]], \"fingers\": []},\n"
                     "{\"polygon\": [[0, 0], [1, 0], [1, \"a\"]], \"fingers\": []}]}"),
            "in:2:37: $.objects[1].polygon[2][1]: must be a finite number");
  EXPECT_EQ(error_of(R"({"polygon": [[0, 0, 1]], "fingers": []})"),
            "in:1:23: $.polygon[0]: must be [x, y]");
  EXPECT_EQ(error_of(R"({"polygon": [[0]], "fingers": []})"), "in:1:17: $.polygon[0]: must be [x, y]");
  EXPECT_EQ(error_of(R"({"polygon": [3], "fingers": []})"),
            "in:1:16: $.polygon[0]: must be a vertex [x, y]");
  EXPECT_EQ(error_of(R"({"polygon": [[[0], 1]], "fingers": []})"),
            "in:1:16: $.polygon[0][0]: must be a vertex [x, y]");
  EXPECT_EQ(error_of(R"({"polygon": {}, "fingers": []})"),
            "in:1:14: $.polygon: must be an array of vertices [x, y]");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": 2})"),
            "in:1:29: $.fingers: must be an array of fingers");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [], "cg": [1]})"),
            "in:1:41: $.cg: must be [x, y]");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [], "cg": [1, null]})"),
            "in:1:46: $.cg[1]: must be a finite number");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [], "name": 3})"),
            "in:1:41: $.name: must be a string");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [], "rest_on_edge": 1.5})"),
            "in:1:51: $.rest_on_edge: must be an edge index, an integer from 0");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [], "rest_on_edge": -1})"),
            "in:1:50: $.rest_on_edge: must be an edge index, an integer from 0");
}

// A shape refusal names the object too, once its name has been read, wherever it stands.
TEST(ObjectReader, ShapeRefusalsNameTheObject) {
  EXPECT_EQ(error_of(R"({"polygon": [1], "name": "plate", "fingers": []})"),
            "in:1:16: $.polygon[0] (plate): must be a vertex [x, y]");
  EXPECT_EQ(error_of(R"({"name": "plate", "fingers": []})"), "in:1:2: $ (plate): missing polygon");
}

TEST(ObjectReader, FingerRefusals) {
  const auto finger = [](const std::string& f) {
    return error_of(R"({"polygon": [], "fingers": [{}, )" + f + "]}");
  };
  EXPECT_EQ(finger("{}").substr(0, 44), "in:1:31: $.fingers[0]: missing \"edge\" and \"a");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [{"edge": 1}]})"),
            "in:1:40: $.fingers[0]: missing at");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [{"at": 0.5}]})"),
            "in:1:40: $.fingers[0]: missing edge");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [{"edge": 1, "at": 0.5, "point": [0, 0]}]})"),
            "in:1:68: $.fingers[0]: give either \"edge\" and \"at\" or \"point\", not both");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [{"point": [0]}]})"),
            "in:1:42: $.fingers[0].point: must be [x, y]");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [{"point": [0, "1"]}]})"),
            "in:1:46: $.fingers[0].point[1]: must be a finite number");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [{"edge": -2, "at": 0.5}]})"),
            "in:1:41: $.fingers[0].edge: must be an edge index, an integer from 0");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [{"edge": 0, "at": "x"}]})"),
            "in:1:50: $.fingers[0].at: must be a finite number");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [{"point": [0, 0], "normal_deg": true}]})"),
            "in:1:65: $.fingers[0].normal_deg: must be a finite number (degrees)");
  EXPECT_EQ(error_of(R"({"polygon": [], "fingers": [3]})"),
            "in:1:31: $.fingers[0]: must be a finger object");
}

TEST(ObjectReader, MissingKeysNameTheObject) {
  EXPECT_EQ(error_of(R"({"objects": [{"fingers": []}]})"), "in:1:15: $.objects[0]: missing polygon");
  EXPECT_EQ(error_of(R"({"polygon": []})"), "in:1:2: $: missing fingers");
  EXPECT_EQ(error_of("{\"polygon\": []}", ObjectInputFormat::jsonl), "in:1: $: missing fingers");
}

// Unknown keys are warned about once each, at the object and at a finger, and read past.
TEST(ObjectReader, UnknownKeysWarnOnce) {
  const ReadResult result = read_text(
      "{\"polygon\": [[0,0],[1,0],[0,1]], \"colour\": [1], \"fingers\": [{\"point\": [0,0.5],"
      " \"force\": 1}]}\n{\"polygon\": [[0,0],[1,0],[0,1]], \"colour\": 2, \"fingers\": []}\n",
      ObjectInputFormat::jsonl);
  EXPECT_EQ(result.collected.objects.size(), 2u);
  ASSERT_EQ(result.collected.warnings.size(), 2u);
  EXPECT_EQ(result.collected.warnings[0],
            "in:1: ignoring unknown key \"colour\" (known: name, polygon, cg, rest_on_edge, fingers)");
  EXPECT_EQ(result.collected.warnings[1],
            "in:1: ignoring unknown key \"force\" (known: edge, at, point, name, normal_deg)");
}

// What is not an object where one belongs, broken JSON, and a document that is neither.
TEST(ObjectReader, DocumentRefusals) {
  EXPECT_EQ(error_of(R"({"objects": [1]})"), "in:1:16: $.objects[0] must be a planar object, not a number");
  EXPECT_EQ(read_text("[]", ObjectInputFormat::json).outcome.message,
            "in:1:2: expected a planar object {\"polygon\": [[x, y], ...], \"fingers\": [...]} or "
            "{\"objects\": [...]}, found an array");
  EXPECT_EQ(read_text(R"({"objects": {}})", ObjectInputFormat::json).outcome.message,
            "in:1:14: $.objects must be an array of planar objects");
  EXPECT_EQ(read_text("{}", ObjectInputFormat::json).outcome.message,
            "in: $ has no \"objects\" array (write {\"objects\": []} for none)");
  EXPECT_EQ(error_of("{\"polygon\": [}\n", ObjectInputFormat::jsonl).substr(0, 23),
            "in:1:14: invalid JSON: ");
  // A number too large for a double cannot be a finite coordinate: named by its path.
  EXPECT_EQ(read_text(R"({"polygon": [[0, 0], [1e400, 0]], "fingers": []})",
                      ObjectInputFormat::json).outcome.message,
            "in:1:29: $.polygon[1][0]: \"1e400\" is out of the range of a finite double");
  EXPECT_EQ(error_of(R"({"polygon": [], "polygon": [], "fingers": []})"),
            "in:1:26: $.polygon appears twice");
}

// A large object reads in one pass: 100,000 vertices.
TEST(ObjectReader, ReadsLargeObject) {
  std::string text = R"({"polygon": [)";
  constexpr int kVertices = 100000;
  for (int i = 0; i < kVertices; ++i) {
    const double angle = 2 * std::numbers::pi * i / kVertices;
    if (i > 0) text += ',';
    text.append("[").append(std::to_string(std::cos(angle))).append(",");
    text.append(std::to_string(std::sin(angle))).append("]");
  }
  text += R"(], "fingers": []})";
  const ReadResult result = read_text(text, ObjectInputFormat::json);
  ASSERT_EQ(result.collected.objects.size(), 1u);
  EXPECT_EQ(result.collected.objects[0].polygon.vertices.size(), std::size_t{kVertices});
}

// The core's refusal of a well-formed object is worded with the object's place and name.
TEST(ObjectReader, CoreRefusalsCarryPlaceAndName) {
  const ReadResult result = read_text(
      R"({"name": "sliver", "polygon": [[0,0],[1,0],[2,0]], "fingers": [{"edge": 0, "at": 0.5}]})",
      ObjectInputFormat::json);
  ASSERT_EQ(result.collected.objects.size(), 1u);
  const ObjectDescription& object = result.collected.objects[0];
  const auto placed = place_object(object);
  ASSERT_TRUE(std::holds_alternative<ObjectError>(placed));
  const std::string message =
      describe_object_error(result.collected.places[0], object, std::get<ObjectError>(placed));
  EXPECT_EQ(message.rfind("in:1:2: $ (sliver): ", 0), 0u) << message;
  EXPECT_EQ(message.substr(20), describe(std::get<ObjectError>(placed)));
}

TEST(ObjectInputFormat, ChosenByNameOrExtension) {
  std::string why;
  EXPECT_EQ(choose_object_input_format("a.json", std::nullopt, why), ObjectInputFormat::json);
  EXPECT_EQ(choose_object_input_format("a.ndjson", std::nullopt, why), ObjectInputFormat::jsonl);
  EXPECT_EQ(choose_object_input_format("-", std::string("jsonl"), why), ObjectInputFormat::jsonl);
  EXPECT_FALSE(choose_object_input_format("a.csv", std::nullopt, why));
  EXPECT_EQ(why, "cannot tell the format of a.csv from its extension (.jsonl, .ndjson, .json): "
                 "give --input-format");
  EXPECT_FALSE(choose_object_input_format("-", std::nullopt, why));
  EXPECT_FALSE(choose_object_input_format("a.json", std::string("csv"), why));
  EXPECT_EQ(why, "unknown input format \"csv\" for objects (jsonl or json)");
}

}  // namespace
}  // namespace iglic::io
