// End-to-end: what the command line says when it cannot do what it is asked, and what its
// --help shows. Each message is one `iglic: ` line that names what was not understood, and
// each test states the exit status and the exact standard error (docs/reliability.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "support/run_binary.h"

namespace iglic::testing {
namespace {

struct MessageCase {
  std::vector<std::string> arguments{};
  int status{};
  std::string standard_error{};
};

void expect_messages(const std::vector<MessageCase>& cases) {
  for (const MessageCase& expected : cases) {
    std::string command;
    for (const std::string& argument : expected.arguments) command += " " + argument;
    const ProcessResult result = run_iglic(expected.arguments);
    EXPECT_EQ(result.exit_status, expected.status) << command;
    EXPECT_EQ(result.standard_error, expected.standard_error) << command;
  }
}

// An unknown subcommand or option is named, not taken for a missing subcommand.
TEST(ParseErrors, NameWhatWasNotUnderstoodBeforeASubcommand) {
  expect_messages({
      {{"foo"}, 1,
       "iglic: unknown subcommand \"foo\" (classify, plot, analyze, robust, plan, chart or draw); see iglic "
       "--help\n"},
      {{"-V"}, 1, "iglic: unknown option \"-V\"; see iglic --help\n"},
      {{"--bogus", "classify"}, 1, "iglic: unknown option \"--bogus\"; see iglic --help\n"},
      {{}, 1,
       "iglic: a subcommand is required: classify, plot, analyze, robust, plan, chart or draw; see iglic "
       "--help\n"},
  });
}

// CLI11's own errors inside every subcommand come out as iglic's messages, status 1.
TEST(ParseErrors, EverySubcommandWordsCli11sErrorsAsItsOwn) {
  expect_messages({
      {{"classify", "--bogus"}, 1,
       "iglic: classify: unknown option \"--bogus\"; see iglic classify --help\n"},
      {{"classify", "foo"}, 1,
       "iglic: classify: unexpected argument \"foo\"; see iglic classify --help\n"},
      {{"plot"}, 1, "iglic: plot: GRASPS is missing; see iglic plot --help\n"},
      {{"plot", "a.csv", "b.csv"}, 1,
       "iglic: plot: unexpected argument \"b.csv\"; see iglic plot --help\n"},
      {{"analyze"}, 1, "iglic: analyze: OBJECTS is missing; see iglic analyze --help\n"},
      {{"draw"}, 1, "iglic: draw: OBJECT is missing; see iglic draw --help\n"},
      {{"chart", "-x"}, 1, "iglic: chart: unknown option \"-x\"; see iglic chart --help\n"},
      {{"classify", "--psi1"}, 1,
       "iglic: --psi1 needs a value (ANGLE); see iglic classify --help\n"},
      {{"classify", "--psi1", "1", "--psi1", "2"}, 1,
       "iglic: --psi1 is given more than once; see iglic classify --help\n"},
      {{"chart", "--width"}, 1, "iglic: --width needs a value (SIZE); see iglic chart --help\n"},
      {{"draw", "o.json", "--object"}, 1,
       "iglic: --object needs a value (NAME|INDEX); see iglic draw --help\n"},
      {{"chart", "--degrees=maybe"}, 1,
       "iglic: --degrees is a flag: it takes no value; see iglic chart --help\n"},
  });
}

// An unknown option in a subcommand is named, even where a positional is missing too: CLI11
// checks what is required first, which said "GRASPS is missing" for `iglic plot --bogus`.
TEST(ParseErrors, UnknownOptionIsNamedBeforeAMissingPositional) {
  expect_messages({
      {{"plot", "--bogus"}, 1, "iglic: plot: unknown option \"--bogus\"; see iglic plot --help\n"},
      {{"plot", "-V"}, 1, "iglic: plot: unknown option \"-V\"; see iglic plot --help\n"},
      {{"analyze", "--bogus"}, 1,
       "iglic: analyze: unknown option \"--bogus\"; see iglic analyze --help\n"},
      {{"draw", "--bogus"}, 1, "iglic: draw: unknown option \"--bogus\"; see iglic draw --help\n"},
      {{"draw", "--no-chart", "-q"}, 1,
       "iglic: draw: unknown option \"-q\"; see iglic draw --help\n"},
      {{"--bogus", "plot"}, 1, "iglic: unknown option \"--bogus\"; see iglic --help\n"},
  });
}

// "--" ends a subcommand's options, as POSIX has it: what follows is an operand (a file
// named "-x.csv"), and an operand the subcommand has no place for is named as its own, not
// taken for a subcommand or a top-level option. Before the subcommand it means nothing.
TEST(ParseErrors, DoubleDashEndsASubcommandsOptions) {
  expect_messages({
      {{"classify", "--", "x"}, 1,
       "iglic: classify: unexpected argument \"x\"; see iglic classify --help\n"},
      {{"chart", "--", "x"}, 1,
       "iglic: chart: unexpected argument \"x\"; see iglic chart --help\n"},
      {{"classify", "--", "--psi1", "pi"}, 1,
       "iglic: classify: unexpected argument \"--psi1\"; see iglic classify --help\n"},
      {{"classify", "--psi1", "pi", "--", "--psi2", "-pi/4"}, 1,
       "iglic: classify: unexpected argument \"--psi2\"; see iglic classify --help\n"},
      {{"plot", "--", "samples/paper-grasps.csv", "-o", "p.png"}, 1,
       "iglic: plot: unexpected argument \"-o\"; see iglic plot --help\n"},
      {{"plot", "samples/paper-grasps.csv", "--", "y.csv"}, 1,
       "iglic: plot: unexpected argument \"y.csv\"; see iglic plot --help\n"},
      {{"analyze", "--", "a.json", "-b"}, 1,
       "iglic: analyze: unexpected argument \"-b\"; see iglic analyze --help\n"},
      {{"plot", "--"}, 1, "iglic: plot: GRASPS is missing; see iglic plot --help\n"},
      {{"--", "classify"}, 1,
       "iglic: unexpected argument \"--\" before the subcommand; see iglic --help\n"},
  });

  // A file whose name starts with '-' is read after "--", by every command that reads one.
  const std::string directory = make_scratch_directory("DoubleDash");
  write_file(directory + "/-grasps.csv", read_file(source_root() + "/samples/paper-grasps.csv"));
  write_file(directory + "/-block.json",
             read_file(source_root() + "/samples/objects-block.json"));
  const std::vector<std::vector<std::string>> accepted{
      {"plot", "-o", "p.png", "--", "-grasps.csv"},
      {"analyze", "--format", "csv", "--", "-block.json"},
      {"draw", "-o", "d.svg", "--", "-block.json"},
      {"chart", "-o", "c.svg", "--"},
  };
  for (const std::vector<std::string>& arguments : accepted) {
    const ProcessResult result = run_iglic(arguments, {}, directory);
    EXPECT_EQ(result.exit_status, 0) << arguments.front() << ": " << result.standard_error;
    EXPECT_EQ(result.standard_error, "") << arguments.front();
  }
  EXPECT_EQ(read_file(directory + "/p.png").substr(1, 3), "PNG");
  EXPECT_EQ(read_file(directory + "/d.svg").rfind("<?xml", 0), 0u);
}

// Refused values are quoted, the accepted ones listed, and numbers written as people do.
TEST(ParseErrors, RefusedValuesNameWhatIsAccepted) {
  expect_messages({
      {{"chart", "--width", "150"}, 1, "iglic: --width: 150 must be from 300 to 10000\n"},
      {{"plot", "x.csv", "--height", "1e9"}, 1,
       "iglic: --height: 1e9 must be from 200 to 10000\n"},
      {{"chart", "--width", "abc"}, 1, "iglic: --width: \"abc\" is not a number\n"},
      {{"draw", "o.json", "--scale", "0"}, 1, "iglic: --scale: 0 must be from 0.25 to 8\n"},
      {{"chart", "--format", "gif"}, 1,
       "iglic: --format: \"gif\" is not one of png, svg or pdf\n"},
      {{"classify", "--format", "xml"}, 1,
       "iglic: --format: \"xml\" is not one of text, csv, jsonl or json\n"},
      {{"classify", "--input-format", "tsv"}, 1,
       "iglic: --input-format: \"tsv\" is not one of csv, jsonl or json\n"},
      {{"analyze", "o.json", "--input-format", "csv"}, 1,
       "iglic: --input-format: \"csv\" is not one of json or jsonl\n"},
      {{"analyze", "o.json", "--threads", "0"}, 1, "iglic: --threads: 0 must be from 1 to 256\n"},
      {{"analyze", "o.json", "--threads", "many"}, 1,
       "iglic: --threads: \"many\" is not a whole number (1 to 256)\n"},
      {{"analyze", "o.json", "--vertex-margin", "abc"}, 1,
       "iglic: --vertex-margin: \"abc\" is not a number\n"},
      {{"draw", "o.json", "--vertex-margin", "wide"}, 1,
       "iglic: --vertex-margin: \"wide\" is not a number\n"},
  });
}

// A value that passes the check is taken as iglic reads numbers: "3e2" is 300.
TEST(ParseErrors, CheckedNumbersAreReadAsIglicReadsNumbers) {
  const std::string directory = make_scratch_directory("CheckedNumbers");
  const ProcessResult result =
      run_iglic({"chart", "--width", "3e2", "--height", "200", "-o", directory + "/c.svg"});
  EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_EQ(result.standard_error, "");
}

// One grasp from flags: the message names exactly the flags that are missing.
TEST(ClassifyMessages, NamesTheMissingFlags) {
  expect_messages({
      {{"classify", "--psi1", "pi"}, 1,
       "iglic: classify needs --psi2 and --ratio too (or --input FILE); see iglic classify "
       "--help\n"},
      {{"classify", "--psi1", "pi", "--psi2", "0"}, 1,
       "iglic: classify needs --ratio too (or --input FILE); see iglic classify --help\n"},
      {{"classify", "--tg-ratio", "-0.5"}, 1,
       "iglic: classify needs --psi1, --psi2 and --ratio too (or --input FILE); see iglic "
       "classify --help\n"},
      {{"classify"}, 1,
       "iglic: classify needs --psi1, --psi2 and --ratio (or --input FILE); see iglic classify "
       "--help\n"},
  });
}

// A name with a newline in it (a file, an -o path, an object) is escaped as \x0a, so that
// every line on standard error is a message that starts with "iglic: ".
TEST(Messages, NamesWithControlCharactersStayOnTheirLine) {
  const std::string directory = make_scratch_directory("ControlCharacters");
  const std::string objects = directory + "/n.jsonl";
  write_file(objects,
             "{\"name\": \"three\\nfingers\", \"polygon\": [[0, 0], [3, 0], [3, 2], [0, 2]], "
             "\"cg\": [1.5, 1], \"fingers\": [{\"edge\": 1, \"at\": 0.25}, {\"point\": [0, 0.5]}, "
             "{\"edge\": 2, \"at\": 0.5}]}\n"
             "{\"name\": \"bad\\nobject\", \"polygon\": [[0, 0], [3, 0], [3, 2]], \"cg\": [9, 9], "
             "\"fingers\": [{\"edge\": 1, \"at\": 0.25}, {\"point\": [0, 0.5]}]}\n");
  const std::string bad_object =
      "iglic: " + objects +
      ":2: $ (bad\\x0aobject): the weight's line of action (x = 9) does not pass strictly "
      "between the support contacts (x = 0 and 3): the object would tip over\n";
  expect_messages({
      {{"draw", "samples/objects.json", "--object", "a\nb", "-o", directory + "/a.png"}, 1,
       "iglic: samples/objects.json has no object named a\\x0ab\n"},
      {{"classify", "-i", "a\nb.csv"}, 3,
       "iglic: cannot read a\\x0ab.csv: No such file or directory\n"},
      {{"chart", "-o", "x\ny.gif"}, 1,
       "iglic: cannot tell the image format of x\\x0ay.gif from its extension (.png, .svg, "
       ".pdf): give --format\n"},
      {{"plot", objects, "--keep-going", "-o", directory + "/n.svg"}, 2,
       "iglic: warning: " + objects +
           ":1: $ (three\\x0afingers): 3 fingers: the chart shows two-finger grasps, so it is "
           "left off (iglic analyze answers it exactly)\n" +
           bad_object + "iglic: " + objects + " holds no grasps: drawing the bare chart\n"},
      {{"analyze", objects, "--format", "csv"}, 2, bad_object},
  });
}

// A directory is not a file: status 3 for every command that reads one, whatever its name
// says or --input-format.
TEST(InputMessages, ADirectoryIsRefusedAsUnreadable) {
  const std::string directory = make_scratch_directory("DirectoryInput");
  const std::string named_csv = directory + "/grasps.csv";
  std::filesystem::create_directory(named_csv);
  const std::string out = directory + "/out.png";
  const std::string samples_message =
      "iglic: cannot read samples: it is a directory, not a file\n";
  const std::string named_csv_message =
      "iglic: cannot read " + named_csv + ": it is a directory, not a file\n";
  expect_messages({
      {{"classify", "--input", "samples"}, 3, samples_message},
      {{"classify", "--input", "samples", "--input-format", "csv"}, 3, samples_message},
      {{"classify", "--input", named_csv}, 3, named_csv_message},
      {{"plot", "samples", "-o", out}, 3, samples_message},
      {{"plot", named_csv, "-o", out}, 3, named_csv_message},
      {{"plot", "samples", "--input-format", "jsonl", "-o", out}, 3, samples_message},
      {{"analyze", "samples"}, 3, samples_message},
      {{"analyze", "samples", "--input-format", "json"}, 3, samples_message},
      {{"draw", "samples", "-o", out}, 3, samples_message},
      {{"draw", "samples", "--input-format", "json", "-o", out}, 3, samples_message},
  });
  EXPECT_FALSE(std::filesystem::exists(out));
}

// --scale changes PNG pixels only: for SVG and PDF it is accepted with a warning.
TEST(ImageMessages, ScaleForVectorOutputIsAWarning) {
  const std::string directory = make_scratch_directory("ScaleWarning");
  expect_messages({
      {{"chart", "--scale", "2", "-o", directory + "/c.svg"}, 0,
       "iglic: warning: --scale applies to PNG only; ignored for svg output\n"},
      {{"chart", "--scale", "2", "-o", directory + "/c.png"}, 0, ""},
      {{"plot", "samples/paper-grasps.csv", "--scale", "3", "-o", directory + "/p.pdf"}, 0,
       "iglic: warning: --scale applies to PNG only; ignored for pdf output\n"},
      {{"draw", "samples/objects.json", "--object", "0", "--scale", "2", "-o",
        directory + "/d.svg"},
       0, "iglic: warning: --scale applies to PNG only; ignored for svg output\n"},
  });
}

// A PNG's pixels, --scale applied, must be ones Cairo can draw (32767 a side) and no fewer
// than the figure's smallest legible page (the chart 300 x 200, the grasp diagram
// 200 x 200): refused before any drawing, with status 1, where Cairo failed with 70 or a
// 75 x 50 chart was written. SVG and PDF, which --scale leaves alone, are drawn.
TEST(ImageMessages, ScaleThatMakesAPngTooLargeOrTooSmallIsRefused) {
  const std::string directory = make_scratch_directory("ScaleLimits");
  const std::string png = directory + "/x.png";
  write_file(png, "old");
  const std::string too_large =
      "iglic: --scale 8 makes a 32800 x 1600 pixel PNG; the largest is 32767 pixels a side\n";
  expect_messages({
      {{"chart", "--width", "4100", "--height", "200", "--scale", "8", "-o", png}, 1, too_large},
      {{"plot", "samples/paper-grasps.csv", "--width", "4100", "--height", "200", "--scale", "8",
        "-o", png},
       1, too_large},
      {{"draw", "samples/objects-block.json", "--width", "4100", "--height", "200", "--scale",
        "8", "-o", png},
       1, too_large},
      {{"chart", "--width", "300", "--height", "4096", "--scale", "8", "-o", png}, 1,
       "iglic: --scale 8 makes a 2400 x 32768 pixel PNG; the largest is 32767 pixels a side\n"},
      {{"plot", "samples/paper-grasps.csv", "--width", "300", "--height", "200", "--scale",
        "0.25", "-o", png},
       1,
       "iglic: --scale 0.25 makes a 75 x 50 pixel PNG; the smallest legible is 300 x 200 "
       "pixels\n"},
      {{"chart", "--scale", "0.37", "-o", png}, 1,
       "iglic: --scale 0.37 makes a 296 x 222 pixel PNG; the smallest legible is 300 x 200 "
       "pixels\n"},
      {{"draw", "samples/objects-block.json", "--width", "300", "--height", "300", "--scale",
        "0.5", "-o", png},
       1,
       "iglic: --scale 0.5 makes a 150 x 150 pixel PNG; the smallest legible is 200 x 200 "
       "pixels\n"},
  });
  EXPECT_EQ(read_file(png), "old");

  expect_messages({
      {{"chart", "--scale", "0.375", "-o", png}, 0, ""},
      {{"draw", "samples/objects-block.json", "--width", "400", "--height", "400", "--scale",
        "0.5", "-o", directory + "/d.png"},
       0, ""},
      {{"chart", "--width", "4100", "--height", "200", "--scale", "8", "-o",
        directory + "/c.svg"},
       0, "iglic: warning: --scale applies to PNG only; ignored for svg output\n"},
  });
  EXPECT_EQ(read_file(png).substr(1, 3), "PNG");
}

// --format and -o's extension must agree: a PDF is never written into x.svg.
TEST(ImageMessages, FormatThatContradictsTheExtensionIsRefused) {
  const std::string directory = make_scratch_directory("FormatContradiction");
  const std::string svg = directory + "/x.svg";
  write_file(svg, "old");
  const std::string refusal = "iglic: -o " + svg +
                              " names svg output, but --format is pdf: drop --format or change "
                              "the file's extension\n";
  expect_messages({
      {{"chart", "--format", "pdf", "-o", svg}, 1, refusal},
      {{"plot", "samples/paper-grasps.csv", "--format", "pdf", "-o", svg}, 1, refusal},
      {{"draw", "samples/objects.json", "--object", "0", "--format", "pdf", "-o", svg}, 1,
       refusal},
  });
  EXPECT_EQ(read_file(svg), "old");

  // Agreement, an extension that names no image format, and standard output all work.
  const std::string upper = directory + "/y.SVG";
  const std::string other = directory + "/chart.image";
  expect_messages({
      {{"chart", "-o", svg}, 0, ""},
      {{"chart", "--format", "svg", "-o", upper}, 0, ""},
      {{"chart", "--format", "pdf", "-o", other}, 0, ""},
  });
  EXPECT_EQ(read_file(svg).rfind("<?xml", 0), 0u);
  EXPECT_EQ(read_file(other).rfind("%PDF", 0), 0u);
  const ProcessResult piped = run_iglic({"chart", "--format", "pdf", "-o", "-"});
  EXPECT_EQ(piped.exit_status, 0);
  EXPECT_EQ(piped.standard_output.rfind("%PDF", 0), 0u);
}

// --help shows plain type names, and ranges and defaults as people write them.
TEST(Help, ShowsCleanTypesRangesAndDefaults) {
  for (const char* subcommand : {"classify", "plot", "analyze", "chart", "draw"}) {
    const ProcessResult help = run_iglic({subcommand, "--help"});
    EXPECT_EQ(help.exit_status, 0);
    for (const char* raw : {"{", "|json", "FLOAT", "in [", "TEXT REQUIRED", "=800", ":"}) {
      for (const std::string& line : lines_of(help.standard_output)) {
        // Descriptions may hold such text; the option column (up to 30 columns) may not.
        const std::string option_column = line.substr(0, std::min<std::size_t>(line.size(), 30));
        const bool option_line = line.size() > 2 && line.rfind("  ", 0) == 0 &&
                                 (line[2] == '-' || (line[2] >= 'A' && line[2] <= 'Z'));
        if (!option_line) continue;
        EXPECT_EQ(option_column.find(raw), std::string::npos)
            << subcommand << ": " << line;
      }
    }
  }
  const ProcessResult plot = run_iglic({"plot", "--help"});
  const std::string& text = plot.standard_output;
  // The usage line names the positionals a person gives, and nothing else.
  EXPECT_NE(text.find("\nUsage: iglic plot [OPTIONS] GRASPS\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("\n\n\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  --width SIZE                Page width: pixels for PNG, points for "
                      "SVG/PDF; 300 to 10000 (default 800)\n"),
            std::string::npos)
      << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("\n  --scale FACTOR {14}PNG only: [^\n]*; 0\\.25 "
                                                 "to 8 \\(default 1\\)\n")))
      << text;
  EXPECT_NE(text.find("  -f,--format FORMAT          png, svg or pdf: "), std::string::npos);
  EXPECT_NE(text.find("  --input-format FORMAT       csv, jsonl or json: "), std::string::npos);
  EXPECT_NE(text.find("  GRASPS REQUIRED             "), std::string::npos);
  const ProcessResult classify = run_iglic({"classify", "--help"});
  EXPECT_NE(classify.standard_output.find("\nUsage: iglic classify [OPTIONS]\n"),
            std::string::npos)
      << classify.standard_output;
  EXPECT_NE(classify.standard_output.find("  -f,--format FORMAT          text, csv, jsonl or "
                                          "json: the output format (default: text for one"),
            std::string::npos)
      << classify.standard_output;
}

}  // namespace
}  // namespace iglic::testing
