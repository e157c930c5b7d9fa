// End-to-end: the real iglic binary, checked on its output and exit status.

#include <gtest/gtest.h>

#include <regex>

#include "support/run_binary.h"

namespace iglic::testing {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Example (16) from flags: the explanation walks Fig. 5 and ends with the outcome.
TEST(ClassifyOne, ExplainsPaperExample16) {
  const ProcessResult result =
      run_iglic({"classify", "--psi1", "pi", "--psi2", "-pi/4", "--ratio", "-0.75",
                 "--tg-ratio", "-0.5"});
  EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_TRUE(contains(result.standard_output, "at psi1 = 3.202179")) << result.standard_output;
  EXPECT_TRUE(contains(result.standard_output, "n24 = t2/t3 + sin(psi1 - psi2) / cos psi1 = -0.04289322"));
  EXPECT_TRUE(contains(result.standard_output, "c2* = 11.65685 mg, c1* = 8.242641 mg"));
  EXPECT_TRUE(std::regex_search(result.standard_output, std::regex("outcome: break4\n$")));
  EXPECT_EQ(result.standard_error, "");
}

// Negative values work separated, joined with '=', and in every angle form.
TEST(ClassifyOne, AcceptsNegativeValuesInEveryForm) {
  for (const std::vector<std::string>& psi2 :
       {std::vector<std::string>{"--psi2", "-pi/4"}, {"--psi2", "-0.785"}, {"--psi2=-0.785"},
        {"--psi2", "-45deg"}}) {
    std::vector<std::string> arguments{"classify", "--psi1", "pi", "--ratio", "-0.75",
                                       "--format", "csv"};
    arguments.insert(arguments.end(), psi2.begin(), psi2.end());
    const ProcessResult result = run_iglic(arguments);
    EXPECT_EQ(result.exit_status, 0) << psi2.back() << result.standard_error;
    EXPECT_TRUE(contains(result.standard_output, ",break4,")) << result.standard_output;
  }
}

// JSON output of one grasp is a {"grasps": [...]} document, like the batch's.
TEST(ClassifyOne, JsonFormatIsAGraspsDocument) {
  const ProcessResult result = run_iglic({"classify", "--psi1", "7pi/6", "--psi2", "pi/4",
                                          "--ratio", "0.7", "--tg-ratio", "-0.5", "--format",
                                          "json"});
  EXPECT_EQ(result.exit_status, 0);
  EXPECT_TRUE(std::regex_search(result.standard_output,
                                std::regex("^\\{\"grasps\": \\[\n\\{\"name\":null,\"psi1\":3.66519"
                                           "1429188092,.*\"outcome\":\"break3\".*\"c2_star\":0.7"
                                           "142857142857143,\"c1_star\":0.5832118435198043,"
                                           "\"margin_angle\":0.7853981633974483,\"margin_ratio\":"
                                           "0.5505707546386576\\}\n"
                                           "\\]\\}\n$")))
      << result.standard_output;
}

// Exit statuses: 1 for a wrong command line, 2 for bad values, 3 for unreadable files.
TEST(ClassifyErrors, ExitStatusesAndMessages) {
  const ProcessResult usage = run_iglic({"classify", "--psi1", "pi"});
  EXPECT_EQ(usage.exit_status, 1);
  EXPECT_EQ(usage.standard_error,
            "iglic: classify needs --psi2 and --ratio too (or --input FILE); see iglic classify "
            "--help\n");

  const ProcessResult unknown = run_iglic({"classify", "--colour", "red"});
  EXPECT_EQ(unknown.exit_status, 1);

  const ProcessResult bad_angle = run_iglic({"classify", "--psi1", "abc", "--psi2", "0",
                                             "--ratio", "1"});
  EXPECT_EQ(bad_angle.exit_status, 2);
  EXPECT_EQ(bad_angle.standard_error,
            "iglic: --psi1: \"abc\" is not an angle (write radians as -0.785, degrees as -45deg, "
            "or a multiple of pi as -pi/4)\n");

  const ProcessResult nan = run_iglic({"classify", "--psi1", "nan", "--psi2", "0", "--ratio", "1"});
  EXPECT_EQ(nan.exit_status, 2);

  const ProcessResult tg = run_iglic({"classify", "--psi1", "pi", "--psi2", "0", "--ratio", "1",
                                      "--tg-ratio", "0.2"});
  EXPECT_EQ(tg.exit_status, 2);
  EXPECT_TRUE(contains(tg.standard_error, "--tg-ratio: 0.2 must lie strictly between -1 and 0"));

  const ProcessResult missing = run_iglic({"classify", "--input", "no/such/file.csv"});
  EXPECT_EQ(missing.exit_status, 3);
  EXPECT_EQ(missing.standard_error, "iglic: cannot read no/such/file.csv: No such file or directory\n");

  const ProcessResult no_format = run_iglic({"classify", "--input", "-"}, "psi1,psi2,ratio\n");
  EXPECT_EQ(no_format.exit_status, 1);
  EXPECT_TRUE(contains(no_format.standard_error, "--input-format"));
}

// The shipped CSV sample covers every outcome, one row out per row in, in order.
TEST(ClassifyStream, SampleCsvCoversEveryOutcome) {
  const ProcessResult result = run_iglic({"classify", "--input", "samples/paper-grasps.csv"});
  EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  const std::vector<std::string> lines = lines_of(result.standard_output);
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0],
            "name,psi1,psi2,ratio,tg_ratio,outcome,n21,n23,n24,c2_star,c1_star,margin_angle,"
            "margin_ratio");
  const std::vector<std::string> outcomes{"break4", "break3",    "jam",    "slide",
                                          "break3or4", "break34", "break3", "break4"};
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    EXPECT_TRUE(contains(lines[i + 1], "," + outcomes[i] + ",")) << lines[i + 1];
  }
}

// The JSON sample gives the same answers as the CSV sample.
TEST(ClassifyStream, JsonAndCsvSamplesAgree) {
  const ProcessResult csv = run_iglic({"classify", "--input", "samples/paper-grasps.csv"});
  const ProcessResult json =
      run_iglic({"classify", "--input", "samples/paper-grasps.json", "--format", "csv"});
  EXPECT_EQ(json.exit_status, 0) << json.standard_error;
  EXPECT_EQ(csv.standard_output, json.standard_output);
}

// A bad row stops the run with status 2 after the good rows before it were written.
TEST(ClassifyStream, BadRowStopsAfterTheGoodRows) {
  const ProcessResult result = run_iglic(
      {"classify", "--input", "-", "--input-format", "csv"},
      "psi1,psi2,ratio\npi,0,0.5\npi,abc,0.5\npi,0,0.6\n");
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_EQ(lines_of(result.standard_output).size(), 2u);
  EXPECT_TRUE(contains(result.standard_error,
                       "iglic: <stdin>:3: grasp 2: column psi2: \"abc\" is not an angle"));
}

// With --keep-going the bad row gets an `error` row and the run goes on; status still 2.
TEST(ClassifyStream, KeepGoingWritesErrorRows) {
  const ProcessResult result = run_iglic(
      {"classify", "--input", "-", "--input-format", "csv", "--keep-going"},
      "psi1,psi2,ratio\npi,0,0.5\npi,abc,0.5\npi,0,0.6\n");
  EXPECT_EQ(result.exit_status, 2);
  const std::vector<std::string> lines = lines_of(result.standard_output);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].substr(lines[0].size() - 6), ",error");
  EXPECT_TRUE(contains(lines[2], ",error,")) << lines[2];
  EXPECT_TRUE(contains(lines[2], "is not an angle")) << lines[2];
  EXPECT_TRUE(contains(lines[3], ",0.6,")) << lines[3];
}

// JSON Lines in gives JSON Lines out; the output format follows the input's by default.
TEST(ClassifyStream, OutputFollowsInputFormat) {
  const ProcessResult result = run_iglic(
      {"classify", "--input", "-", "--input-format", "jsonl"},
      "{\"psi1\": \"pi\", \"psi2\": \"-pi/4\", \"ratio\": -0.75, \"name\": \"P1\"}\n");
  EXPECT_EQ(result.exit_status, 0);
  EXPECT_TRUE(std::regex_match(result.standard_output,
                               std::regex("\\{\"name\":\"P1\",.*\"outcome\":\"break4\".*\\}\n")))
      << result.standard_output;
}

// 100,000 rows stream through in order, one row out per row in.
TEST(ClassifyStream, HundredThousandRowsInOrder) {
  std::string input = "name,psi1,psi2,ratio\n";
  constexpr int kRows = 100000;
  for (int i = 0; i < kRows; ++i) {
    input += std::to_string(i) + ",3.0," + std::to_string((i % 300) * 0.01 - 1.5) + "," +
             std::to_string((i % 7) * 0.5 - 1.5) + "\n";
  }
  const ProcessResult result =
      run_iglic({"classify", "--input", "-", "--input-format", "csv"}, input);
  EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  const std::vector<std::string> lines = lines_of(result.standard_output);
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(kRows + 1));
  for (int i = 0; i < kRows; ++i) {
    const std::string& line = lines[static_cast<std::size_t>(i + 1)];
    ASSERT_EQ(line.substr(0, line.find(',')), std::to_string(i)) << "row " << i;
  }
}

// --output writes the file only when the run completes; a failed run leaves it as it was.
TEST(ClassifyStream, OutputFileIsReplacedOnlyWhenComplete) {
  const std::string directory = make_scratch_directory("classify_output");
  const std::string target = directory + "/out.csv";
  write_file(target, "precious\n");
  const ProcessResult failed = run_iglic(
      {"classify", "--input", "-", "--input-format", "csv", "-o", target},
      "psi1,psi2,ratio\npi,0,0.5\npi,abc,0.5\n");
  EXPECT_EQ(failed.exit_status, 2);
  EXPECT_EQ(read_file(target), "precious\n");
  const ProcessResult good = run_iglic(
      {"classify", "--input", "-", "--input-format", "csv", "-o", target},
      "psi1,psi2,ratio\npi,0,0.5\n");
  EXPECT_EQ(good.exit_status, 0) << good.standard_error;
  EXPECT_EQ(lines_of(read_file(target)).size(), 2u);
  EXPECT_EQ(good.standard_output, "");
}

// --no-header leaves out CSV's header row and nothing else, so that a sharded run's
// shards after the first concatenate to the serial run's output; in classify and analyze
// alike. Other formats have no header row to leave out, and it is refused there.
TEST(ClassifyStream, NoHeaderLeavesOutTheHeaderRowOnly) {
  for (const std::vector<std::string>& run :
       {std::vector<std::string>{"classify", "--input", "samples/paper-grasps.csv"},
        {"analyze", "samples/objects.json", "--format", "csv"}}) {
    SCOPED_TRACE(run[0]);
    const ProcessResult with = run_iglic(run);
    std::vector<std::string> without_header = run;
    without_header.push_back("--no-header");
    const ProcessResult without = run_iglic(without_header);
    EXPECT_EQ(without.exit_status, 0) << without.standard_error;
    const std::size_t first_line = with.standard_output.find('\n') + 1;
    EXPECT_EQ(without.standard_output, with.standard_output.substr(first_line));
    EXPECT_EQ(without.standard_error, "");
  }
  const ProcessResult refused = run_iglic(
      {"classify", "--input", "samples/paper-grasps.csv", "--format", "jsonl", "--no-header"});
  EXPECT_EQ(refused.exit_status, 1);
  EXPECT_EQ(refused.standard_error,
            "iglic: --no-header applies to CSV output, which alone has a header row\n");
  EXPECT_EQ(refused.standard_output, "");
  EXPECT_EQ(run_iglic({"analyze", "samples/objects.json", "--no-header"}).exit_status, 1);
}

// --version and --help answer with status 0; help has examples on every subcommand.
TEST(Cli, VersionAndHelp) {
  const ProcessResult version = run_iglic({"--version"});
  EXPECT_EQ(version.exit_status, 0);
  EXPECT_TRUE(std::regex_match(version.standard_output, std::regex("iglic \\d+\\.\\d+\\.\\d+\n")));
  const ProcessResult help = run_iglic({"classify", "--help"});
  EXPECT_EQ(help.exit_status, 0);
  EXPECT_TRUE(contains(help.standard_output, "Examples:"));
  EXPECT_TRUE(contains(help.standard_output, "--keep-going"));
}

}  // namespace
}  // namespace iglic::testing
