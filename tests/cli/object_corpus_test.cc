// End-to-end: every file of the object corpus tests/bad_inputs/objects/ through `iglic
// analyze`. Each case states its exit status and a regular expression its standard error
// must match; refusals name the place (FILE:LINE:COLUMN in a JSON document, FILE:LINE in
// JSON Lines), the JSON path and the object's name, as docs/objects.md lists them.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include "iglic/io/text_quote.h"
#include "support/run_binary.h"

namespace iglic::testing {
namespace {

struct ObjectCase {
  const char* file;          ///< In tests/bad_inputs/objects/; read with `analyze FILE`.
  int status;                ///< Expected exit status.
  const char* stderr_regex;  ///< Searched in standard error; "^$" for none.
};

const ObjectCase kCases[] = {
    // The polygon.
    {"too-few-vertices.json", 2,
     R"(too-few-vertices\.json:1:2: \$ \(segment\): a polygon needs at least 3 vertices, not 2)"},
    {"zero-area.json", 2, R"(zero-area\.json:1:2: \$ \(flat\): edges 1 and 2 fold back)"},
    {"self-intersecting.json", 2, R"(self-intersecting\.json:1:2: \$ \(bowtie\): edges 0 and 2 cross)"},
    {"zero-length-edge.json", 2,
     R"(zero-length-edge\.json:1:2: \$ \(repeated-vertex\): edge 1 has no length)"},
    {"huge-coordinate.json", 2,
     R"(huge-coordinate\.json:1:44: \$\.polygon\[1\]\[0\]: "1e400" is out of the range of a finite double)"},
    // Either orientation is a polygon: clockwise is valid.
    {"clockwise.json", 0, "^$"},
    // Resting.
    {"rests-on-one-point.json", 2,
     R"(rests-on-one-point\.json:1:2: \$ \(diamond\): the object touches the support at one point only)"},
    {"would-tip.json", 2,
     R"(would-tip\.json:1:2: \$ \(top-heavy\): the weight's line of action \(x = 3\) does not pass strictly between the support contacts \(x = 0 and 2\): the object would tip)"},
    {"rest-edge-not-on-hull.json", 2,
     R"(rest-edge-not-on-hull\.json:1:2: \$ \(notched\): edge 2 is not an edge of the convex hull)"},
    {"rest-edge-out-of-range.json", 2,
     R"(rest-edge-out-of-range\.json:1:2: \$ \(square\): there is no edge 4 to rest on)"},
    // Fingers.
    {"finger-at-vertex.json", 2,
     R"(finger-at-vertex\.json:1:2: \$ \(square\): finger 0 \(corner\) is at vertex 2, where the boundary has no single normal: give its normal)"},
    {"finger-at-vertex-with-normal.json", 0, "^$"},
    {"finger-off-boundary.json", 2,
     R"(finger-off-boundary\.json:1:2: \$ \(square\): finger 0 \(outside\) is 0\.5 from the boundary)"},
    {"finger-on-support.json", 2,
     R"(finger-on-support\.json:1:2: \$ \(square\): finger 0 \(under\) is on the part of the boundary that rests on the support)"},
    {"finger-past-its-edge.json", 2,
     R"(finger-past-its-edge\.json:1:2: \$ \(square\): finger 0 \(right\) is at 1\.5 along its edge)"},
    {"finger-edge-out-of-range.json", 2,
     R"(finger-edge-out-of-range\.json:1:2: \$ \(square\): finger 0 \(right\) is on edge 9, but the polygon has 4 edges)"},
    {"one-finger.json", 2, R"(one-finger\.json:1:2: \$ \(square\): an object takes 2 to 8 fingers, not 1)"},
    {"nine-fingers.json", 2,
     R"(nine-fingers\.json:1:2: \$ \(square\): an object takes 2 to 8 fingers, not 9)"},
    {"edge-and-point.json", 2,
     R"(edge-and-point\.json:1:116: \$\.fingers\[0\] \(square\): give either "edge" and "at" or "point", not both)"},
    {"fingers-do-not-oppose.jsonl", 0, "^$"},
    // The shape of the input.
    {"missing-polygon.jsonl", 2, R"(missing-polygon\.jsonl:1: \$ \(nothing\): missing polygon)"},
    {"not-an-object.jsonl", 2, R"(not-an-object\.jsonl:1: expected a planar object)"},
    {"top-level-array.json", 2,
     R"(top-level-array\.json:1:2: expected a planar object .* or \{"objects": \[\.\.\.\]\}, found an array)"},
    {"polygon-not-an-array.json", 2,
     R"(polygon-not-an-array\.json:1:32: \$\.polygon \(square\): must be an array of vertices)"},
    {"vertex-not-a-pair.json", 2,
     R"(vertex-not-a-pair\.json:1:49: \$\.polygon\[1\] \(square\): must be \[x, y\])"},
    {"truncated.json", 2, R"(truncated\.json:3:39: invalid JSON: .*unexpected end of input)"},
    {"mixed.jsonl", 2, R"(mixed\.jsonl:2: \$ \(bowtie\): edges 0 and 2 cross)"},
    {"unknown-key.json", 0,
     R"(^iglic: warning: tests/bad_inputs/objects/unknown-key\.json:1:35: ignoring unknown key "colour" .*
iglic: warning: tests/bad_inputs/objects/unknown-key\.json:1:128: ignoring unknown key "force")"},
};

// Each committed object input ends with its stated status and message, and cleanly: a
// status of ours, `iglic: ` lines in valid UTF-8, no exception text, the error naming the
// file first.
TEST(ObjectCorpus, EveryCaseEndsWithItsStatusAndMessage) {
  for (const ObjectCase& bad : kCases) {
    SCOPED_TRACE(bad.file);
    const std::string path = std::string("tests/bad_inputs/objects/") + bad.file;
    const ProcessResult result = run_iglic({"analyze", path, "--format", "jsonl"});
    EXPECT_EQ(result.exit_status, bad.status) << result.standard_error;
    EXPECT_TRUE(std::regex_search(result.standard_error, std::regex(bad.stderr_regex)))
        << result.standard_error;
    EXPECT_TRUE(io::is_valid_utf8(result.standard_error));
    const std::vector<std::string> lines = lines_of(result.standard_error);
    for (const std::string& line : lines) {
      EXPECT_EQ(line.rfind("iglic: ", 0), 0u) << line;
      EXPECT_EQ(line.find("json.exception"), std::string::npos) << line;
    }
    if (result.exit_status != 0) {
      ASSERT_EQ(lines.size(), 1u) << result.standard_error;
      EXPECT_EQ(lines.back().rfind("iglic: " + path + ":", 0), 0u) << lines.back();
    }
    // With --keep-going every object has a row, the bad ones with outcome error.
    const ProcessResult going = run_iglic({"analyze", path, "--keep-going", "--format", "jsonl"});
    EXPECT_EQ(going.exit_status, bad.status);
  }
}

// The table and the directory agree: no committed object input goes untested.
TEST(ObjectCorpus, TableListsEveryFile) {
  std::set<std::string> listed;
  for (const ObjectCase& bad : kCases) EXPECT_TRUE(listed.insert(bad.file).second) << bad.file;
  std::set<std::string> present;
  for (const auto& entry :
       std::filesystem::directory_iterator(source_root() + "/tests/bad_inputs/objects")) {
    present.insert(entry.path().filename().string());
  }
  EXPECT_EQ(listed, present);
}

}  // namespace
}  // namespace iglic::testing
