// End-to-end: `iglic plot` and `iglic chart`, the real binary, checked on the files it
// writes, its messages and its exit status.

#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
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
const std::string kFig7 = "samples/fig7.json";

// Fig. 7's sample plots to each format, named by the extension.
TEST(Plot, WritesEachFormatByExtension) {
  const std::string directory = make_scratch_directory("PlotWritesEachFormat");
  for (const std::string extension : {"png", "svg", "pdf"}) {
    const std::string path = directory + "/fig7." + extension;
    const ProcessResult result = run_iglic({"plot", kFig7, "-o", path});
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

// Two runs give identical bytes, in every format (SVG ids and PDF dates included).
TEST(Plot, TwoRunsGiveIdenticalBytes) {
  const std::string directory = make_scratch_directory("PlotTwoRunsIdentical");
  for (const std::string extension : {"png", "svg", "pdf"}) {
    const std::string first = directory + "/first." + extension;
    const std::string second = directory + "/second." + extension;
    ASSERT_EQ(run_iglic({"plot", "samples/paper-grasps.json", "-o", first}).exit_status, 0);
    ASSERT_EQ(run_iglic({"plot", "samples/paper-grasps.json", "-o", second}).exit_status, 0);
    const std::string bytes = read_file(first);
    EXPECT_FALSE(bytes.empty());
    EXPECT_TRUE(bytes == read_file(second)) << extension;
    const std::string chart_first = directory + "/chart-first." + extension;
    const std::string chart_second = directory + "/chart-second." + extension;
    ASSERT_EQ(run_iglic({"chart", "--ratio", "-0.6", "--shade", "-o", chart_first}).exit_status, 0);
    ASSERT_EQ(run_iglic({"chart", "--ratio", "-0.6", "--shade", "-o", chart_second}).exit_status, 0);
    EXPECT_TRUE(read_file(chart_first) == read_file(chart_second)) << extension;
  }
}

// -o - writes the chart to standard output, PNG unless --format says otherwise.
TEST(Plot, DashWritesToStandardOutput) {
  const ProcessResult png = run_iglic({"plot", kFig7, "-o", "-"});
  EXPECT_EQ(png.exit_status, 0) << png.standard_error;
  EXPECT_TRUE(is_png(png.standard_output));
  const ProcessResult svg = run_iglic({"chart", "-o", "-", "--format", "svg"});
  EXPECT_EQ(svg.exit_status, 0) << svg.standard_error;
  EXPECT_TRUE(contains(svg.standard_output.substr(0, 200), "<svg"));
}

// CSV from standard input with --input-format plots like the file.
TEST(Plot, ReadsStandardInput) {
  const std::string csv = read_file(source_root() + "/samples/paper-grasps.csv");
  const ProcessResult from_stdin =
      run_iglic({"plot", "-", "--input-format", "csv", "-o", "-"}, csv);
  EXPECT_EQ(from_stdin.exit_status, 0) << from_stdin.standard_error;
  EXPECT_TRUE(is_png(from_stdin.standard_output));
  const ProcessResult no_output = run_iglic({"plot", "-", "--input-format", "csv"}, csv);
  EXPECT_EQ(no_output.exit_status, 1);
}

// An unknown extension is a usage error (1), and nothing is written.
TEST(Plot, UnknownExtensionIsAUsageError) {
  const std::string directory = make_scratch_directory("PlotUnknownExtension");
  const std::string path = directory + "/chart.jpg";
  const ProcessResult result = run_iglic({"plot", kFig7, "-o", path});
  EXPECT_EQ(result.exit_status, 1);
  EXPECT_TRUE(contains(result.standard_error, "cannot tell the image format of " + path))
      << result.standard_error;
  EXPECT_FALSE(exists(path));
  // --format settles it.
  EXPECT_EQ(run_iglic({"plot", kFig7, "-o", path, "--format", "png"}).exit_status, 0);
  EXPECT_TRUE(is_png(read_file(path)));
}

// A directory that cannot be written to is a file error (3).
TEST(Plot, UnwritableDirectoryIsAFileError) {
  const std::string directory = make_scratch_directory("PlotUnwritableDirectory");
  const ProcessResult missing = run_iglic({"plot", kFig7, "-o", directory + "/no/such/dir/c.png"});
  EXPECT_EQ(missing.exit_status, 3);
  EXPECT_TRUE(contains(missing.standard_error, "cannot write")) << missing.standard_error;
  const ProcessResult chart = run_iglic({"chart", "-o", directory + "/no/such/dir/c.svg"});
  EXPECT_EQ(chart.exit_status, 3);
  const ProcessResult unreadable = run_iglic({"plot", directory + "/absent.csv", "-o", "-"});
  EXPECT_EQ(unreadable.exit_status, 3);
}

// A bad record stops the run with status 2 and a message naming file:line, and an existing
// output file is left as it was; --keep-going draws the good records and still ends with 2.
TEST(Plot, BadRecordLeavesTheOutputAlone) {
  const std::string directory = make_scratch_directory("PlotBadRecord");
  const std::string input = directory + "/bad.csv";
  write_file(input, "name,psi1,psi2,ratio\nP1,pi,-pi/4,-0.75\nP2,7pi/6,abc,0.7\n");
  const std::string output = directory + "/chart.png";
  write_file(output, "the chart from before");
  const ProcessResult result = run_iglic({"plot", input, "-o", output});
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_TRUE(contains(result.standard_error, input + ":3:")) << result.standard_error;
  EXPECT_EQ(read_file(output), "the chart from before");

  const ProcessResult kept = run_iglic({"plot", input, "-o", output, "--keep-going"});
  EXPECT_EQ(kept.exit_status, 2);
  EXPECT_TRUE(is_png(read_file(output)));
}

// A message about a record and the chart name a grasp alike: "grasp N" is its number among
// the input's records, bad ones too, so that with --keep-going the slide note's "grasp 3"
// is the record the messages would call grasp 3, not the second good one.
TEST(Plot, ChartAndMessagesNumberGraspsAlike) {
  const std::string directory = make_scratch_directory("PlotNumbersGraspsAlike");
  const std::string input = directory + "/grasps.csv";
  write_file(input, "psi1,psi2,ratio\npi,0,0.5\npi,abc,0.5\n0.3,0.2,0.5\n");
  const std::string path = directory + "/grasps.pdf";
  const ProcessResult result = run_iglic({"plot", input, "--keep-going", "-o", path});
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_EQ(result.standard_error,
            "iglic: " + input +
                ":3: grasp 2: column psi2: \"abc\" is not an angle (write radians as -0.785, "
                "degrees as -45deg, or a multiple of pi as -pi/4)\n");
  std::string text;
  ASSERT_EQ(run_shell("pdftotext " + path + " -", text), 0);
  EXPECT_TRUE(std::regex_search(text, std::regex("(^|\n)grasp 1\n"))) << text;  // its marker
  EXPECT_TRUE(std::regex_search(text, std::regex("(^|\n)grasp 3\n"))) << text;  // the slide
  EXPECT_FALSE(contains(text, "grasp 2")) << text;
}

// Unnamed objects are numbered as unnamed grasps are, among all the input's records: an
// object left off the chart (three fingers) and a bad one still count, so the good third
// object is "grasp 3" on the chart, the record the messages place on line 3.
TEST(Plot, ChartNumbersUnnamedObjectsAmongAllRecords) {
  const std::string directory = make_scratch_directory("PlotNumbersObjects");
  const std::string input = directory + "/o.jsonl";
  write_file(input,
             "{\"polygon\": [[0, 0], [3, 0], [3, 2], [0, 2]], \"cg\": [1.5, 1], \"fingers\": "
             "[{\"edge\": 1, \"at\": 0.25}, {\"point\": [0, 0.5]}, {\"edge\": 2, \"at\": 0.5}]}\n"
             "{\"polygon\": [[0, 0], [3, 0], [3, 2]], \"cg\": [9, 9], \"fingers\": "
             "[{\"edge\": 1, \"at\": 0.25}, {\"point\": [0, 0.5]}]}\n"
             "{\"polygon\": [[0, 0], [4, 0], [4, 5], [2, 5], [0, 3]], \"cg\": [2, 2], "
             "\"fingers\": [{\"point\": [4, 4.242640687119286]}, {\"edge\": 3, \"at\": 0.75}]}\n");
  const std::string path = directory + "/o.pdf";
  const ProcessResult result =
      run_iglic({"plot", input, "--objects", "--keep-going", "-o", path});
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_EQ(result.standard_error,
            "iglic: warning: " + input +
                ":1: $: 3 fingers: the chart shows two-finger grasps, so it is left off (iglic "
                "analyze answers it exactly)\n"
                "iglic: " + input +
                ":2: $: the weight's line of action (x = 9) does not pass strictly between the "
                "support contacts (x = 0 and 3): the object would tip over\n");
  std::string text;
  ASSERT_EQ(run_shell("pdftotext " + path + " -", text), 0);
  EXPECT_TRUE(contains(text, "1 grasp from o.jsonl")) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("(^|\n)grasp 3\n"))) << text;  // its marker
  EXPECT_FALSE(contains(text, "grasp 1\n")) << text;
}

// An empty grasp list draws the bare chart and says so on standard error.
TEST(Plot, EmptyGraspListDrawsTheBareChart) {
  const std::string directory = make_scratch_directory("PlotEmpty");
  const std::string input = directory + "/empty.json";
  write_file(input, "{\"grasps\": []}\n");
  const std::string output = directory + "/empty.png";
  const ProcessResult result = run_iglic({"plot", input, "-o", output});
  EXPECT_EQ(result.exit_status, 0);
  EXPECT_TRUE(contains(result.standard_error, "holds no grasps: drawing the bare chart"))
      << result.standard_error;
  EXPECT_TRUE(is_png(read_file(output)));
}

// Without -o the chart is named after the input, in the working directory.
TEST(Plot, DefaultOutputIsNamedAfterTheInput) {
  const std::string directory = make_scratch_directory("PlotDefaultOutput");
  const ProcessResult result =
      run_iglic({"plot", source_root() + "/" + kFig7, "--format", "svg"}, {}, directory);
  EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_TRUE(contains(read_file(directory + "/fig7.svg").substr(0, 200), "<svg"));
}

// --shade needs one ratio: Fig. 3 works, a family does not (usage error, nothing written).
TEST(Chart, ShadeNeedsOneRatio) {
  const std::string directory = make_scratch_directory("ChartShade");
  const std::string path = directory + "/fig3.png";
  const ProcessResult fig3 = run_iglic({"chart", "--ratio", "-0.6", "--shade", "-o", path});
  EXPECT_EQ(fig3.exit_status, 0) << fig3.standard_error;
  EXPECT_TRUE(is_png(read_file(path)));
  const std::string family = directory + "/family.png";
  const ProcessResult two = run_iglic({"chart", "--ratios", "-2,1", "--shade", "-o", family});
  EXPECT_EQ(two.exit_status, 1);
  EXPECT_FALSE(exists(family));
  const ProcessResult plot = run_iglic({"plot", kFig7, "--shade", "-o", family});
  EXPECT_EQ(plot.exit_status, 1);
  EXPECT_TRUE(contains(plot.standard_error, "2 distinct ratios")) << plot.standard_error;
  EXPECT_FALSE(exists(family));
}

// A ratio that is not a number is bad input data (2), named with its option.
TEST(Chart, BadRatioIsBadInputData) {
  const ProcessResult result = run_iglic({"chart", "--ratios", "-2,x,1", "-o", "-"});
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_TRUE(contains(result.standard_error, "--ratios")) << result.standard_error;
  EXPECT_EQ(result.standard_output, "");
}

// The PDF is one page of 800 x 600 points dated by SOURCE_DATE_EPOCH when it is set.
TEST(Chart, PdfPageAndDate) {
  const std::string directory = make_scratch_directory("ChartPdf");
  const std::string path = directory + "/chart.pdf";
  ASSERT_EQ(run_iglic({"chart", "-o", path}).exit_status, 0);
  std::string info;
  ASSERT_EQ(run_shell("pdfinfo -isodates " + path, info), 0);
  EXPECT_TRUE(std::regex_search(info, std::regex("Pages:\\s+1\n"))) << info;
  EXPECT_TRUE(std::regex_search(info, std::regex("Page size:\\s+800 x 600 pts"))) << info;
  EXPECT_TRUE(std::regex_search(info, std::regex("CreationDate:\\s+2000-01-01T00:00:00"))) << info;
  const std::string dated = directory + "/dated.pdf";
  ASSERT_EQ(run_shell("SOURCE_DATE_EPOCH=1700000000 " + std::string(IGLIC_BINARY) +
                            " chart -o " + dated,
                        info),
            0);
  ASSERT_EQ(run_shell("pdfinfo -isodates " + dated, info), 0);
  EXPECT_TRUE(std::regex_search(info, std::regex("CreationDate:\\s+2023-11-14T22:13:20"))) << info;
}

}  // namespace
}  // namespace iglic::testing

namespace iglic::testing {
namespace {

// Below the smallest legible page (300 x 200) the chart is refused, before anything is
// read or written, with a message that names that size; at it, it is drawn.
TEST(Plot, RefusesAPageTooSmallToBeLegible) {
  const std::string directory = make_scratch_directory("PlotRefusesTooSmall");
  const std::string path = directory + "/small.png";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"chart", "--width", "299", "-o", path},
        std::vector<std::string>{"plot", kFig7, "--width", "299.5", "--height", "900", "-o",
                                 path}}) {
    const ProcessResult result = run_iglic(args);
    EXPECT_EQ(result.exit_status, 1);
    EXPECT_TRUE(contains(result.standard_error, "must be from 300 to 10000"))
        << result.standard_error;
    EXPECT_FALSE(exists(path));
  }
  const ProcessResult smallest =
      run_iglic({"plot", kFig7, "--width", "300", "--height", "200", "-o", path});
  EXPECT_EQ(smallest.exit_status, 0) << smallest.standard_error;
  EXPECT_TRUE(is_png(read_file(path)));
}

}  // namespace
}  // namespace iglic::testing
