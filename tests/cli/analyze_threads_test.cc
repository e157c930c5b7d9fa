// End-to-end: `iglic analyze --threads N` on JSON Lines writes exactly what one thread
// writes: the same standard output byte for byte, the same messages in the same order on
// standard error, the same exit status, for every output format, with and without
// --keep-going, from a file and from a pipe; and it streams, ends quietly on a closed pipe
// and fails on a full disk as one thread does.

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "support/run_binary.h"
#include "support/thread_runs.h"

namespace iglic::testing {
namespace {

const std::vector<std::string> kFormats{"jsonl", "csv", "json", "text"};

// The name of object `i`: `o<i>`.
std::string object_name(std::size_t i) {
  std::string name = std::to_string(i);
  name.insert(0, 1, 'o');
  return name;
}

// A good object, the square of the object corpus, named `name`.
std::string square(const std::string& name, const std::string& extra = "") {
  std::string text = "{\"name\": \"";
  text.append(name).append("\", \"polygon\": [[0, 0], [2, 0], [2, 2], [0, 2]], ");
  text.append(extra).append("\"fingers\": [{\"edge\": 1, \"at\": 0.5}, {\"edge\": 3, \"at\": 0.5}]}");
  return text;
}

// `count` good objects, a line each.
std::string squares(int count) {
  std::string text;
  for (int i = 0; i < count; ++i) text.append(square(object_name(static_cast<std::size_t>(i)))).append("\n");
  return text;
}

// A random stream of `count` lines: mostly good objects, and among them bad ones (a
// polygon that crosses itself, broken JSON, a record that is not an object, a missing
// polygon), unknown keys (more distinct ones than are warned about), blank lines and
// CRLF line ends; the first bad line comes after `first_bad` lines. Seeded: the same
// stream every run.
std::string random_stream(std::size_t count, std::size_t first_bad, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> kind(0, 99);
  std::uniform_int_distribution<int> key(0, 29);
  std::string text;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string name = object_name(i);
    const int k = i < first_bad ? kind(random) % 80 : kind(random);
    if (k < 60) {
      text += square(name);
    } else if (k < 70) {
      text += square(name, "\"key" + std::to_string(key(random)) + "\": 1, ");
    } else if (k < 75) {
      text += "   ";
    } else if (k < 80) {
      text += square(name) + "\r";
    } else if (k < 85) {
      text += "{\"name\": \"" + name +
              "\", \"polygon\": [[0, 0], [2, 2], [2, 0], [0, 2]], \"fingers\": "
              "[{\"edge\": 1, \"at\": 0.5}, {\"edge\": 3, \"at\": 0.5}]}";
    } else if (k < 90) {
      text += "{\"name\": \"" + name + "\", \"polygon\": [[0, 0], [2,";
    } else if (k < 95) {
      text += "[1, 2]";
    } else {
      text += "{\"name\": \"" + name + "\", \"fingers\": []}";
    }
    text += '\n';
  }
  return text;
}

// Every file of the object corpus read as JSON Lines (a JSON document's lines are each a
// bad record), the JSON Lines files in every format, with and without --keep-going.
TEST(AnalyzeThreads, CorpusIsTheSameOnAnyNumberOfThreads) {
  for (const auto& entry :
       std::filesystem::directory_iterator(source_root() + "/tests/bad_inputs/objects")) {
    const std::string input = std::filesystem::relative(entry.path(), source_root()).string();
    const bool lines = entry.path().extension() == ".jsonl";
    for (const std::string& format : lines ? kFormats : std::vector<std::string>{"jsonl"}) {
      for (const bool keep_going : {false, true}) {
        SCOPED_TRACE(input + " " + format + (keep_going ? " --keep-going" : ""));
        std::vector<std::string> arguments{"analyze", input, "--input-format", "jsonl",
                                           "--format", format};
        if (keep_going) arguments.push_back("--keep-going");
        expect_same_for_any_threads(arguments);
      }
    }
  }
}

// The sample objects, turned into JSON Lines, in every format.
TEST(AnalyzeThreads, SamplesAreTheSameOnAnyNumberOfThreads) {
  // The document holds an object a line, each followed by `,` or by the closing `]}`.
  const std::string samples = read_file(source_root() + "/samples/objects.json");
  std::string objects;
  for (const std::string& line : lines_of(samples)) {
    const std::size_t start = line.find("{\"name\"");
    if (start == std::string::npos) continue;
    std::string object = line.substr(start);
    if (object.ends_with("]}")) object.resize(object.size() - 2);
    while (!object.empty() && (object.back() == ',' || object.back() == ' ')) object.pop_back();
    objects += object + "\n";
  }
  ASSERT_GE(lines_of(objects).size(), 5u);
  for (const std::string& format : kFormats) {
    SCOPED_TRACE(format);
    expect_same_for_any_threads({"analyze", "-", "--input-format", "jsonl", "--format", format},
                                objects);
  }
}

// A long random stream with bad objects and unknown keys in the middle, read from a file
// (blocks of 64 KiB) and from a pipe, in every format, stopping at its first bad object
// or, with --keep-going, going to the end; and a second stream in JSON Lines.
TEST(AnalyzeThreads, RandomStreamsWithErrorsAndWarningsAreTheSame) {
  const std::string directory = make_scratch_directory("AnalyzeThreadsRandom");
  for (const unsigned seed : {1u, 2u}) {
    const std::string stream = random_stream(3000, 1200 * seed, seed);
    const std::string path = directory + "/stream" + std::to_string(seed) + ".jsonl";
    write_file(path, stream);
    for (const std::string& format : seed == 1 ? kFormats : std::vector<std::string>{"jsonl"}) {
      for (const bool keep_going : {false, true}) {
        SCOPED_TRACE(std::to_string(seed) + " " + format + (keep_going ? " --keep-going" : ""));
        std::vector<std::string> from_file{"analyze", path, "--format", format};
        std::vector<std::string> from_pipe{"analyze", "-", "--input-format", "jsonl",
                                           "--format", format};
        if (keep_going) {
          from_file.push_back("--keep-going");
          from_pipe.push_back("--keep-going");
        }
        expect_same_for_any_threads(from_file);
        expect_same_for_any_threads(from_pipe, stream);
      }
    }
  }
}

// The random stream's run really does carry what the comparison is about: warnings, the
// limit on them, error rows, and status 2.
TEST(AnalyzeThreads, RandomStreamHoldsWarningsAndErrors) {
  const ProcessResult result = run_iglic(
      {"analyze", "-", "--input-format", "jsonl", "--keep-going", "--threads", "2"},
      random_stream(3000, 1200, 1));
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_NE(result.standard_error.find("warning: <stdin>:"), std::string::npos);
  EXPECT_NE(result.standard_error.find("further unknown keys are ignored"), std::string::npos);
  EXPECT_NE(result.standard_error.find("cross"), std::string::npos);
  EXPECT_NE(result.standard_output.find("\"outcome\":\"error\""), std::string::npos);
}

// A line over the limit stops the run after the rows before it, as on one thread.
TEST(AnalyzeThreads, LineOverTheLimitIsTheSame) {
  std::string stream = squares(3000);
  stream.append("{\"name\": \"").append(1 << 21, 'x').append("\"}\n");
  stream.append(square("after")).append("\n");
  expect_same_for_any_threads({"analyze", "-", "--input-format", "jsonl"}, stream);
}

// A pipeline sees each row as soon as its line has been read, while more input is still
// to come.
TEST(AnalyzeThreads, RowsComeOutWhileTheInputIsStillOpen) {
  IglicProcess process({"analyze", "-", "--input-format", "jsonl", "--threads", "2"}, {});
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(process.write_input(square(object_name(static_cast<std::size_t>(i))).append("\n")));
    const std::optional<std::string> row = process.read_output_line();
    ASSERT_TRUE(row.has_value());
    EXPECT_NE(row->find(object_name(static_cast<std::size_t>(i))), std::string::npos) << *row;
  }
  EXPECT_EQ(process.wait().exit_status, 0);
}

// The first bad object ends the run at once, as on one thread, while its input is still
// open: iglic closes its output (and exits) without waiting for more input.
TEST(AnalyzeThreads, BadObjectEndsTheRunWhileTheInputIsStillOpen) {
  for (const char* threads : {"1", "2"}) {
    SCOPED_TRACE(threads);
    IglicProcess process({"analyze", "-", "--input-format", "jsonl", "--threads", threads}, {});
    ASSERT_TRUE(process.write_input(squares(3) + "[1]\n"));
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(process.read_output_line().has_value());
    EXPECT_FALSE(process.read_output_line().has_value());  // the end of output, not a hang
    const ProcessResult result = process.wait();
    EXPECT_EQ(result.exit_status, 2);
    EXPECT_EQ(result.standard_error,
              "iglic: <stdin>:4: expected a planar object {\"polygon\": [[x, y], ...], "
              "\"fingers\": [...]}, found an array\n");
  }
}

// A reader that goes away ends the run quietly with status 0, as on one thread.
TEST(AnalyzeThreads, ClosedPipeEndsQuietly) {
  IglicProcess process({"analyze", "-", "--input-format", "jsonl", "--threads", "2"}, {});
  const std::string many = squares(2000);
  ASSERT_TRUE(process.write_input(many));
  ASSERT_TRUE(process.read_output_line().has_value());
  process.close_output();
  // Far more output than a pipe holds, so iglic must meet the closed pipe.
  for (int i = 0; i < 20 && process.write_input(many); ++i) {
  }
  const ProcessResult result = process.wait();
  EXPECT_EQ(result.exit_status, 0);
  EXPECT_EQ(result.standard_error, "");
}

// Standard output on a full disk: status 3 and the one message, as on one thread.
TEST(AnalyzeThreads, FullDiskFailsWithStatus3) {
  const std::string many = squares(2000);
  for (const char* threads : {"1", "2"}) {
    SCOPED_TRACE(threads);
    IglicProcess process({"analyze", "-", "--input-format", "jsonl", "--threads", threads},
                         {.standard_output_path = "/dev/full"});
    process.write_input(many);
    const ProcessResult result = process.wait();
    EXPECT_EQ(result.exit_status, 3);
    EXPECT_EQ(result.standard_error,
              "iglic: cannot write standard output: No space left on device\n");
  }
}

}  // namespace
}  // namespace iglic::testing
