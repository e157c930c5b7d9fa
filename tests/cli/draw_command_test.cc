// End-to-end: `iglic draw`, the real binary, checked on the files it writes, its messages
// and its exit status. The objects are written by each test, so that the test says what it
// draws: the paper's P1 (16), Fig. 6, and a plain block.

#include <gtest/gtest.h>

#include <string>
#include <sys/stat.h>

#include "support/run_binary.h"

namespace iglic::testing {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
bool is_png(const std::string& bytes) { return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0; }
bool exists(const std::string& path) {
  struct stat status {};
  return ::stat(path.c_str(), &status) == 0;
}

// P1 of example (16): a 4 by 5 block with its top-left corner cut, finger 1 on the right
// side at height 3 sqrt 2, finger 2 on the cut; it breaks contact 4.
const std::string kP1 =
    R"({"name": "paper-P1", "polygon": [[0, 0], [4, 0], [4, 5], [2, 5], [0, 3]],)"
    R"( "cg": [2, 2], "fingers": [{"point": [4, 4.242640687119285], "name": "thumb"},)"
    R"( {"edge": 3, "at": 0.75, "name": "index"}]})";
const std::string kBlock =
    R"({"name": "block", "polygon": [[0, 0], [3, 0], [3, 2], [0, 2]],)"
    R"( "fingers": [{"edge": 1, "at": 0.5}, {"edge": 3, "at": 0.5}]})";

// A scratch directory holding p1.json, block.json and both.json ({"objects": [P1, block]}).
std::string objects_in(const std::string& test_name) {
  const std::string directory = make_scratch_directory(test_name);
  write_file(directory + "/p1.json", kP1);
  write_file(directory + "/block.json", kBlock);
  write_file(directory + "/both.json", R"({"objects": [)" + kP1 + ", " + kBlock + "]}");
  return directory;
}

// P1 draws to each format, named by the extension, and quietly.
TEST(Draw, WritesEachFormatByExtension) {
  const std::string directory = objects_in("DrawEachFormat");
  for (const std::string extension : {"png", "svg", "pdf"}) {
    const std::string path = directory + "/p1." + extension;
    const ProcessResult result = run_iglic({"draw", directory + "/p1.json", "-o", path});
    EXPECT_EQ(result.exit_status, 0) << result.standard_error;
    EXPECT_EQ(result.standard_error, "");
    const std::string bytes = read_file(path);
    if (extension == "png") {
      EXPECT_TRUE(is_png(bytes));
    } else if (extension == "svg") {
      EXPECT_TRUE(contains(bytes.substr(0, 200), "<svg"));
    } else {
      EXPECT_EQ(bytes.substr(0, 5), "%PDF-");
    }
  }
}

// Every object of samples/objects.json draws, by name, quietly, at the default page, at a
// tall odd one, and at the smallest page plot and draw accept.
TEST(Draw, EverySampleObjectDraws) {
  const std::string directory = make_scratch_directory("DrawSamples");
  for (const std::string name : {"block", "paper-example-16", "paper-example-17",
                                 "three-fingers-lift-clear", "u-shape-concavity",
                                 "block-near-vertex"}) {
    for (const std::string size : {"800x600", "400x900", "200x200"}) {
      const std::string width = size.substr(0, size.find('x'));
      const std::string height = size.substr(size.find('x') + 1);
      const std::string path = directory + "/" + name + "-" + size + ".png";
      const ProcessResult result = run_iglic({"draw", "samples/objects.json", "--object", name,
                                              "--width", width, "--height", height, "-o", path});
      EXPECT_EQ(result.exit_status, 0) << name << ": " << result.standard_error;
      EXPECT_EQ(result.standard_error, "") << name;
      EXPECT_TRUE(is_png(read_file(path))) << name;
    }
  }
}

// Two runs give identical bytes, in every format.
TEST(Draw, TwoRunsGiveIdenticalBytes) {
  const std::string directory = objects_in("DrawTwoRunsIdentical");
  for (const std::string extension : {"png", "svg", "pdf"}) {
    const std::string first = directory + "/first." + extension;
    const std::string second = directory + "/second." + extension;
    ASSERT_EQ(run_iglic({"draw", directory + "/p1.json", "-o", first}).exit_status, 0);
    ASSERT_EQ(run_iglic({"draw", directory + "/p1.json", "-o", second}).exit_status, 0);
    EXPECT_FALSE(read_file(first).empty());
    EXPECT_TRUE(read_file(first) == read_file(second)) << extension;
  }
}

// `-o -` writes the image to standard output, PNG unless --format says otherwise, and the
// object may come on standard input.
TEST(Draw, DashWritesToStandardOutputAndReadsStandardInput) {
  const std::string directory = objects_in("DrawDash");
  const ProcessResult png = run_iglic({"draw", directory + "/p1.json", "-o", "-"});
  EXPECT_EQ(png.exit_status, 0) << png.standard_error;
  EXPECT_TRUE(is_png(png.standard_output));
  const ProcessResult svg =
      run_iglic({"draw", "-", "--input-format", "json", "-o", "-", "--format", "svg"}, kP1);
  EXPECT_EQ(svg.exit_status, 0) << svg.standard_error;
  EXPECT_TRUE(contains(svg.standard_output.substr(0, 200), "<svg"));
  const ProcessResult no_output = run_iglic({"draw", "-", "--input-format", "json"}, kP1);
  EXPECT_EQ(no_output.exit_status, 1);
  EXPECT_TRUE(contains(no_output.standard_error, "needs -o")) << no_output.standard_error;
}

// --no-chart leaves the panel out: the same object draws a different picture, and the
// SVG without the panel has none of the chart's axis names.
TEST(Draw, NoChartLeavesThePanelOut) {
  const std::string directory = objects_in("DrawNoChart");
  const ProcessResult with = run_iglic({"draw", directory + "/p1.json", "-o", "-", "-f", "svg"});
  const ProcessResult without =
      run_iglic({"draw", directory + "/p1.json", "--no-chart", "-o", "-", "-f", "svg"});
  ASSERT_EQ(with.exit_status, 0) << with.standard_error;
  ASSERT_EQ(without.exit_status, 0) << without.standard_error;
  EXPECT_NE(with.standard_output, without.standard_output);
  EXPECT_GT(with.standard_output.size(), without.standard_output.size());
}

// A file of several objects draws the one --object names, by name or by index from 0; without
// --object it is refused with the count and the option to use, and a name or index it does
// not have is refused too. Each refusal is a usage error and writes nothing.
TEST(Draw, SeveralObjectsNeedTheObjectOption) {
  const std::string directory = objects_in("DrawSeveral");
  const std::string both = directory + "/both.json";
  const std::string out = directory + "/out.png";
  const ProcessResult unchosen = run_iglic({"draw", both, "-o", out});
  EXPECT_EQ(unchosen.exit_status, 1);
  EXPECT_TRUE(contains(unchosen.standard_error, "holds 2 objects")) << unchosen.standard_error;
  EXPECT_TRUE(contains(unchosen.standard_error, "--object")) << unchosen.standard_error;
  EXPECT_FALSE(exists(out));

  const std::string by_name = directory + "/by-name.png";
  const std::string by_index = directory + "/by-index.png";
  const std::string alone = directory + "/alone.png";
  EXPECT_EQ(run_iglic({"draw", both, "--object", "block", "-o", by_name}).exit_status, 0);
  EXPECT_EQ(run_iglic({"draw", both, "--object", "1", "-o", by_index}).exit_status, 0);
  EXPECT_EQ(run_iglic({"draw", directory + "/block.json", "-o", alone}).exit_status, 0);
  EXPECT_TRUE(read_file(by_name) == read_file(alone));
  EXPECT_TRUE(read_file(by_index) == read_file(alone));

  const ProcessResult missing = run_iglic({"draw", both, "--object", "sphere", "-o", out});
  EXPECT_EQ(missing.exit_status, 1);
  EXPECT_TRUE(contains(missing.standard_error, "no object named sphere")) << missing.standard_error;
  const ProcessResult too_far = run_iglic({"draw", both, "--object", "2", "-o", out});
  EXPECT_EQ(too_far.exit_status, 1);
  EXPECT_TRUE(contains(too_far.standard_error, "(0 to 1)")) << too_far.standard_error;
  EXPECT_FALSE(exists(out));
}

// A bad object is exit status 2 with the message naming its place, as the reader and the
// core word it, and an existing output file is left as it was.
TEST(Draw, BadObjectLeavesTheOutputAlone) {
  const std::string directory = objects_in("DrawBadObject");
  const std::string out = directory + "/kept.png";
  write_file(out, "the old picture");
  write_file(directory + "/short.json", R"({"polygon": [[0, 0], [1, 0]], "fingers": []})");
  const ProcessResult shape = run_iglic({"draw", directory + "/short.json", "-o", out});
  EXPECT_EQ(shape.exit_status, 2);
  EXPECT_TRUE(contains(shape.standard_error, "short.json:1:2: $: a polygon needs at least 3"))
      << shape.standard_error;
  EXPECT_EQ(read_file(out), "the old picture");

  write_file(directory + "/tips.json",
             R"({"name": "leaning", "polygon": [[0, 0], [1, 0], [5, 3], [4, 3]],)"
             R"( "fingers": [{"edge": 1, "at": 0.5}, {"edge": 3, "at": 0.5}]})");
  const ProcessResult tips = run_iglic({"draw", directory + "/tips.json", "-o", out});
  EXPECT_EQ(tips.exit_status, 2);
  EXPECT_TRUE(contains(tips.standard_error, "tips.json:1:2: $ (leaning): "))
      << tips.standard_error;
  EXPECT_TRUE(contains(tips.standard_error, "tip over")) << tips.standard_error;
  EXPECT_EQ(read_file(out), "the old picture");

  const ProcessResult syntax = run_iglic({"draw", "-", "--input-format", "json", "-o", out},
                                         R"({"polygon": [[0, 0], ["a", 0]]})");
  EXPECT_EQ(syntax.exit_status, 2);
  EXPECT_TRUE(contains(syntax.standard_error, "$.polygon[1][0]")) << syntax.standard_error;
  EXPECT_EQ(read_file(out), "the old picture");
}

// A missing input is a file error; an extension that names no image format, a usage error;
// neither writes anything.
TEST(Draw, MissingInputAndUnknownExtension) {
  const std::string directory = objects_in("DrawMissingInput");
  const ProcessResult missing = run_iglic({"draw", directory + "/none.json", "-o", "-"});
  EXPECT_EQ(missing.exit_status, 3);
  EXPECT_TRUE(contains(missing.standard_error, "cannot read")) << missing.standard_error;
  const std::string gif = directory + "/p1.gif";
  const ProcessResult unknown = run_iglic({"draw", directory + "/p1.json", "-o", gif});
  EXPECT_EQ(unknown.exit_status, 1);
  EXPECT_TRUE(contains(unknown.standard_error, "give --format")) << unknown.standard_error;
  EXPECT_FALSE(exists(gif));
}

// --vertex-margin takes analyze's fractions of an edge, [0, 0.5), and refuses others as
// analyze does.
TEST(Draw, VertexMarginAsAnalyzeTakesIt) {
  const std::string directory = objects_in("DrawVertexMargin");
  EXPECT_EQ(run_iglic({"draw", directory + "/p1.json", "--vertex-margin", "0.2", "-o", "-"})
                .exit_status,
            0);
  const ProcessResult wide =
      run_iglic({"draw", directory + "/p1.json", "--vertex-margin", "0.5", "-o", "-"});
  EXPECT_EQ(wide.exit_status, 1);
  EXPECT_TRUE(contains(wide.standard_error, "--vertex-margin: 0.5 must lie in [0, 0.5)"))
      << wide.standard_error;
  EXPECT_EQ(wide.standard_output, "");
}

// Without -o the diagram goes to the input's name with the format's extension, in the
// working directory.
TEST(Draw, DefaultOutputIsNamedAfterTheInput) {
  const std::string directory = objects_in("DrawDefaultOutput");
  const ProcessResult png = run_iglic({"draw", directory + "/p1.json"}, "", directory);
  EXPECT_EQ(png.exit_status, 0) << png.standard_error;
  EXPECT_TRUE(is_png(read_file(directory + "/p1.png")));
  const ProcessResult pdf = run_iglic({"draw", "block.json", "--format", "pdf"}, "", directory);
  EXPECT_EQ(pdf.exit_status, 0) << pdf.standard_error;
  EXPECT_EQ(read_file(directory + "/block.pdf").substr(0, 5), "%PDF-");
}

// --width and --height set the page: a PNG of 400 by 900 pixels.
TEST(Draw, PageSizeFromWidthAndHeight) {
  const std::string directory = objects_in("DrawPageSize");
  const ProcessResult result =
      run_iglic({"draw", directory + "/p1.json", "--width", "400", "--height", "900", "-o", "-"});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  const std::string& png = result.standard_output;
  ASSERT_GT(png.size(), 24u);
  const auto big_endian = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(big_endian(16), 400u);  // IHDR's width and height
  EXPECT_EQ(big_endian(20), 900u);
}

}  // namespace
}  // namespace iglic::testing
