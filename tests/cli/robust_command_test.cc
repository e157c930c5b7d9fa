// End-to-end: `iglic robust` through the real binary. Without errors every sample is
// analyze's grasp; the formats carry the same fields in the documented order; the same
// seed gives the same bytes on any number of threads; bad options are usage errors (1),
// bad objects bad input (2) with one message naming the object, and -o is replaced only by
// a run that completes.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_binary.h"
#include "support/thread_runs.h"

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

// robust's arguments for `input` with the given sigmas, as JSON Lines, --keep-going.
std::vector<std::string> robust_arguments(const std::string& input, const std::string& sigma_pos,
                                          const std::string& sigma_angle,
                                          const std::string& sigma_cg,
                                          const std::string& samples) {
  return {"robust", input, "--sigma-pos", sigma_pos, "--sigma-angle", sigma_angle, "--sigma-cg",
          sigma_cg, "--samples", samples, "--format", "jsonl", "--keep-going"};
}

const std::vector<std::string> kOutcomes{"slide", "jam", "break3", "break4", "break34", "invalid"};

// With every sigma 0 each sample is the object as placed: for every two-finger object of
// the samples and of the object corpus that analyze accepts, all samples have analyze's
// outcome, and for a lift every percentile of c2* is analyze's c2*.
TEST(RobustSamples, WithoutErrorsEverySampleHasAnalyzesOutcome) {
  std::vector<std::string> inputs{"samples/objects.json", "samples/objects.jsonl",
                                  "samples/objects-block.json"};
  for (const auto& entry :
       std::filesystem::directory_iterator(source_root() + "/tests/bad_inputs/objects")) {
    inputs.push_back("tests/bad_inputs/objects/" + entry.path().filename().string());
  }
  std::size_t compared = 0;
  for (const std::string& input : inputs) {
    SCOPED_TRACE(input);
    const ProcessResult analyzed = run_iglic({"analyze", input, "--format", "jsonl", "--keep-going"});
    const ProcessResult sampled = run_iglic(robust_arguments(input, "0", "0", "0", "300"));
    const std::vector<json> analyses = records_of(analyzed);
    const std::vector<json> estimates = records_of(sampled);
    ASSERT_EQ(estimates.size(), analyses.size());
    bool refused_here_only = false;
    for (std::size_t i = 0; i < estimates.size(); ++i) {
      const json& estimate = estimates[i];
      const json& analysis = analyses[i];
      if (estimate["nominal_outcome"].is_null()) {
        // Refused: analyze refused it too, or it has three fingers or more (no outcome).
        EXPECT_TRUE(analysis["outcome"] == "error" || analysis["outcome"] == "") << analysis;
        if (analysis["outcome"] == "") refused_here_only = true;
        continue;
      }
      ++compared;
      const std::string outcome = analysis["outcome"];
      EXPECT_EQ(estimate["nominal_outcome"], outcome);
      EXPECT_EQ(estimate[outcome + "_count"], 300);
      EXPECT_EQ(estimate[outcome + "_share"], 1);
      if (analysis["c2_star"].is_number()) {
        for (const char* percentile : {"c2_star_p5", "c2_star_p50", "c2_star_p95"}) {
          EXPECT_EQ(estimate[percentile], analysis["c2_star"]) << percentile;
        }
      } else {
        EXPECT_TRUE(estimate["c2_star_p50"].is_null());
      }
    }
    EXPECT_EQ(sampled.exit_status, refused_here_only ? 2 : analyzed.exit_status);
  }
  EXPECT_GE(compared, 10u);
}

// The fields in the documented order, the same in JSON Lines, a JSON document and CSV;
// counts add up to the samples and each share lies in its interval.
TEST(RobustFormats, FieldsInTheirOrder) {
  std::vector<std::string> expected{"name", "samples", "seed", "sigma_pos", "sigma_angle",
                                    "sigma_cg", "nominal_outcome"};
  for (const std::string& outcome : kOutcomes) {
    for (const char* suffix : {"_count", "_share", "_share_low", "_share_high"}) {
      expected.push_back(outcome + suffix);
    }
  }
  for (const char* field : {"c2_star_p5", "c2_star_p50", "c2_star_p95"}) expected.push_back(field);

  std::vector<std::string> arguments =
      robust_arguments("samples/objects-block.json", "0.05", "0.02", "0.05", "5000");
  const ProcessResult lines = run_iglic(arguments);
  ASSERT_EQ(lines.exit_status, 0) << lines.standard_error;
  const std::vector<json> records = records_of(lines);
  ASSERT_EQ(records.size(), 1u);
  std::vector<std::string> keys;
  for (const auto& item : records[0].items()) keys.push_back(item.key());
  EXPECT_EQ(keys, expected);
  const json& block = records[0];
  EXPECT_EQ(block["name"], "block");
  EXPECT_EQ(block["samples"], 5000);
  EXPECT_EQ(block["seed"], 1);
  EXPECT_EQ(block["sigma_pos"], 0.05);
  EXPECT_EQ(block["nominal_outcome"], "jam");
  long total = 0;
  for (const std::string& outcome : kOutcomes) {
    total += block[outcome + "_count"].get<long>();
    EXPECT_LE(block[outcome + "_share_low"].get<double>(), block[outcome + "_share"].get<double>());
    EXPECT_GE(block[outcome + "_share_high"].get<double>(), block[outcome + "_share"].get<double>());
  }
  EXPECT_EQ(total, 5000);

  arguments[arguments.size() - 2] = "json";
  const ProcessResult document = run_iglic(arguments);
  EXPECT_EQ(json::parse(document.standard_output)["robustness"][0], block);

  arguments[arguments.size() - 2] = "csv";
  const ProcessResult csv = run_iglic(arguments);
  const std::vector<std::string> rows = lines_of(csv.standard_output);
  ASSERT_EQ(rows.size(), 2u);
  std::string header;
  for (const std::string& key : expected) header.append(header.empty() ? "" : ",").append(key);
  EXPECT_EQ(rows[0], header + ",error");  // --keep-going adds the error column
  EXPECT_EQ(rows[1].substr(0, 30), "block,5000,1,0.05,0.02,0.05,ja");
}

// The default is 100,000 samples with seed 1, and a JSON document for a JSON input; text
// reads as sentences, from the errors to the percentiles.
TEST(RobustFormats, DefaultsAndTextSentences) {
  const ProcessResult document = run_iglic({"robust", "samples/objects-block.json", "--sigma-pos",
                                            "0.01", "--sigma-angle", "0", "--sigma-cg", "0"});
  ASSERT_EQ(document.exit_status, 0) << document.standard_error;
  const json block = json::parse(document.standard_output)["robustness"][0];
  EXPECT_EQ(block["samples"], 100000);
  EXPECT_EQ(block["seed"], 1);
  const ProcessResult text =
      run_iglic({"robust", "samples/objects.jsonl", "--sigma-pos", "0.05", "--sigma-angle", "0.02",
                 "--sigma-cg", "0.05", "--samples", "2000", "--format", "text", "--keep-going"});
  EXPECT_EQ(text.exit_status, 2);
  EXPECT_TRUE(contains(text.standard_output,
                       "paper-example-16: 2,000 samples (seed 1) with normal errors of standard "
                       "deviation 0.05 along the boundary for each finger, 0.02 rad in each "
                       "finger's normal and 0.05 in each coordinate of the centre of gravity.\n"
                       "Without errors the grasp gives break4.\n"))
      << text.standard_output;
  EXPECT_TRUE(contains(text.standard_output, "  break4: ")) << text.standard_output;
  EXPECT_TRUE(contains(text.standard_output, " (95% Wilson interval ")) << text.standard_output;
  EXPECT_TRUE(contains(text.standard_output, "lifting samples, liftoff begins at c2* = "))
      << text.standard_output;
  EXPECT_TRUE(contains(text.standard_output, "error: samples/objects.jsonl:4: $ "
                                             "(three-fingers-lift-clear): robust samples two-"
                                             "finger grasps"))
      << text.standard_output;
}

// The same seed gives the same bytes, on 1, 2 or 8 threads, in every format; another
// seed gives other samples.
TEST(RobustThreads, SameSeedSameBytesOnAnyThreads) {
  for (const char* format : {"jsonl", "text", "csv"}) {
    SCOPED_TRACE(format);
    std::vector<std::string> arguments =
        robust_arguments("samples/objects.jsonl", "0.05", "0.02", "0.05", "30000");
    arguments[arguments.size() - 2] = format;
    arguments.insert(arguments.end(), {"--seed", "42"});
    expect_same_for_any_threads(arguments);
  }
  const ProcessResult seed_1 =
      run_iglic(robust_arguments("samples/objects-block.json", "0.05", "0.02", "0.05", "30000"));
  std::vector<std::string> other = robust_arguments("samples/objects-block.json", "0.05", "0.02",
                                                    "0.05", "30000");
  other.insert(other.end(), {"--seed", "2"});
  const ProcessResult seed_2 = run_iglic(other);
  EXPECT_NE(records_of(seed_1)[0]["jam_count"], records_of(seed_2)[0]["jam_count"]);
  EXPECT_EQ(run_iglic(other).standard_output, seed_2.standard_output);
}

// Every option's value is checked before any input is read, with a message naming the
// option and the value: status 1.
TEST(RobustUsage, BadOptionsAreUsageErrors) {
  const auto run_with = [](std::vector<std::string> extra) {
    std::vector<std::string> arguments{"robust", "samples/objects-block.json", "--sigma-pos",
                                       "0.1", "--sigma-angle", "0.1", "--sigma-cg", "0.1"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return run_iglic(arguments);
  };
  const ProcessResult negative =
      run_iglic({"robust", "samples/objects-block.json", "--sigma-pos", "0.1", "--sigma-angle",
                 "-0.5", "--sigma-cg", "0.1"});
  EXPECT_EQ(negative.exit_status, 1);
  EXPECT_EQ(negative.standard_error,
            "iglic: --sigma-angle: -0.5 must be at least 0 (a standard deviation, radians)\n");
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--sigma-pos", "nan"},
                                             {"--sigma-cg", "inf"},
                                             {"--sigma-pos", "wide"},
                                             {"--samples", "0"},
                                             {"--samples", "1.5"},
                                             {"--samples", "100000001"},
                                             {"--seed", "-1"},
                                             {"--seed", "18446744073709551616"},
                                             {"--seed", "x"},
                                             {"--threads", "0"},
                                             {"--format", "png"}}) {
    SCOPED_TRACE(bad[0] + " " + bad[1]);
    const ProcessResult result = run_with(bad);
    EXPECT_EQ(result.exit_status, 1);
    EXPECT_TRUE(contains(result.standard_error, "iglic: ")) << result.standard_error;
    EXPECT_TRUE(result.standard_output.empty());
  }
  const ProcessResult missing =
      run_iglic({"robust", "samples/objects-block.json", "--sigma-pos", "0.1"});
  EXPECT_EQ(missing.exit_status, 1);
  EXPECT_EQ(missing.standard_error, "iglic: robust: an argument is missing; see iglic robust --help\n");
  const ProcessResult largest = run_with({"--seed", "18446744073709551615", "--samples", "10",
                                          "--format", "jsonl"});
  EXPECT_EQ(largest.exit_status, 0) << largest.standard_error;
  EXPECT_TRUE(contains(largest.standard_output, "\"seed\":18446744073709551615,"));
  EXPECT_EQ(run_with({"--input-format", "jsonl"}).exit_status, 2);  // a document is not a line
  EXPECT_EQ(run_iglic({"robust", "no-such-file.json", "--sigma-pos", "0", "--sigma-angle", "0",
                       "--sigma-cg", "0"})
                .exit_status,
            3);
}

// A bad object, or one with three fingers, stops the run after the objects before it with
// one message naming its place and the object (status 2); with --keep-going it gets a row
// with its error, and the run goes on.
TEST(RobustBadObjects, StopWithAMessageOrBecomeErrorRows) {
  const std::vector<std::string> arguments{"robust", "samples/objects.jsonl", "--sigma-pos", "0.01",
                                           "--sigma-angle", "0", "--sigma-cg", "0", "--samples",
                                           "100"};
  const ProcessResult stopped = run_iglic(arguments);
  EXPECT_EQ(stopped.exit_status, 2);
  EXPECT_EQ(stopped.standard_output_lines, 3u);
  EXPECT_EQ(stopped.standard_error,
            "iglic: samples/objects.jsonl:4: $ (three-fingers-lift-clear): robust samples "
            "two-finger grasps, and this object has 3 fingers (analyze answers three or more "
            "exactly)\n");
  std::vector<std::string> going = arguments;
  going.push_back("--keep-going");
  const std::vector<json> records = records_of(run_iglic(going));
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(records[3]["name"], "three-fingers-lift-clear");
  EXPECT_TRUE(records[3]["nominal_outcome"].is_null());
  EXPECT_TRUE(contains(records[3]["error"], "this object has 3 fingers"));
  EXPECT_EQ(records[5]["name"], "block-near-vertex");

  const ProcessResult bowtie = run_iglic({"robust", "tests/bad_inputs/objects/mixed.jsonl",
                                          "--sigma-pos", "0", "--sigma-angle", "0", "--sigma-cg",
                                          "0", "--samples", "10"});
  EXPECT_EQ(bowtie.exit_status, 2);
  EXPECT_EQ(bowtie.standard_error,
            "iglic: tests/bad_inputs/objects/mixed.jsonl:2: $ (bowtie): edges 0 and 2 cross\n");
  const ProcessResult truncated = run_iglic({"robust", "tests/bad_inputs/objects/truncated.json",
                                             "--sigma-pos", "0", "--sigma-angle", "0",
                                             "--sigma-cg", "0"});
  EXPECT_EQ(truncated.exit_status, 2);
  EXPECT_TRUE(contains(truncated.standard_error, "iglic: tests/bad_inputs/objects/truncated.json:"))
      << truncated.standard_error;
}

// A run that stops at a bad object leaves the output file as it was; a good run replaces
// it, and a JSON document is whole.
TEST(RobustOutput, OutputFileIsReplacedOnlyByACompleteRun) {
  const std::string directory = make_scratch_directory("robust_output");
  const std::string out = directory + "/out.json";
  write_file(out, "old\n");
  EXPECT_EQ(run_iglic({"robust", "samples/objects.jsonl", "--sigma-pos", "0", "--sigma-angle", "0",
                       "--sigma-cg", "0", "--samples", "10", "--format", "json", "-o", out})
                .exit_status,
            2);
  EXPECT_EQ(read_file(out), "old\n");
  EXPECT_EQ(run_iglic({"robust", "samples/objects-block.json", "--sigma-pos", "0.1",
                       "--sigma-angle", "0", "--sigma-cg", "0", "--samples", "10", "-o", out})
                .exit_status,
            0);
  EXPECT_EQ(json::parse(read_file(out))["robustness"].size(), 1u);
  const ProcessResult unwritable =
      run_iglic({"robust", "samples/objects-block.json", "--sigma-pos", "0", "--sigma-angle", "0",
                 "--sigma-cg", "0", "-o", directory + "/no-such-directory/out.json"});
  EXPECT_EQ(unwritable.exit_status, 3);
}

}  // namespace
}  // namespace iglic::testing
