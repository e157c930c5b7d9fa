// End-to-end: `iglic classify --input ... --threads N` writes exactly what one thread
// writes: the same standard output byte for byte, the same messages in the same order on
// standard error, the same exit status, for every input and output format, with and
// without --keep-going, from a file and from a pipe; and it streams, ends quietly on a
// closed pipe and fails on a full disk as one thread does.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "support/run_binary.h"
#include "support/thread_runs.h"

namespace iglic::testing {
namespace {

const std::vector<std::string> kFormats{"csv", "jsonl", "json", "text"};

// A grasp row of CSV: name,psi1,psi2,ratio,tg_ratio, and sometimes an unknown column.
// Mostly good grasps, and among them (after `first_bad` rows) bad ones: an angle that is
// not one, a row of too few cells, a tg_ratio outside (-1, 0), a quoted name over two
// lines; blank lines and CRLF line ends. Seeded: the same stream every run.
std::string random_csv(std::size_t count, std::size_t first_bad, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> kind(0, 99);
  std::uniform_real_distribution<double> angle(-0.2, 0.2);
  std::string text = "name,psi1,psi2,ratio,tg_ratio,colour\n";
  for (std::size_t i = 0; i < count; ++i) {
    const std::string name = std::string("g").append(std::to_string(i));
    const std::string psi1 = std::to_string(3.3 + angle(random));
    const std::string psi2 = std::to_string(-0.5 + angle(random));
    const int k = i < first_bad ? kind(random) % 80 : kind(random);
    if (k < 60) {
      text += name + "," + psi1 + "," + psi2 + ",0.7,-0.5,red";
    } else if (k < 65) {
      text += "\"" + name + ", quoted\"," + psi1 + ",pi/4,-0.75,,";
    } else if (k < 70) {
      text += "   ";
    } else if (k < 75) {
      text += name + "," + psi1 + "," + psi2 + ",0.7,,blue\r";
    } else if (k < 80) {
      text += "\"" + name + "\nover two lines\",7pi/6,45deg,0.7,-0.5,";
    } else if (k < 85) {
      text += name + ",abc," + psi2 + ",0.7,-0.5,";
    } else if (k < 90) {
      text += name + "," + psi1;
    } else if (k < 95) {
      text += name + "," + psi1 + "," + psi2 + ",0.7,0.5,";
    } else {
      text += name + "," + psi1 + ",pi/0,0.7,-0.5,";
    }
    text += '\n';
  }
  return text;
}

// The same kinds of grasp as JSON Lines, with unknown keys (more distinct ones than are
// warned about), broken JSON and records that are not objects.
std::string random_json_lines(std::size_t count, std::size_t first_bad, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> kind(0, 99);
  std::uniform_int_distribution<int> key(0, 29);
  std::string text;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string name = std::string("\"name\": \"g").append(std::to_string(i)).append("\", ");
    const int k = i < first_bad ? kind(random) % 80 : kind(random);
    if (k < 60) {
      text += "{" + name + "\"psi1\": 3.3, \"psi2\": -0.5, \"ratio\": 0.7, \"tg_ratio\": -0.5}";
    } else if (k < 70) {
      text += "{" + name + "\"key" + std::to_string(key(random)) +
              "\": 1, \"psi1\": \"7pi/6\", \"psi2\": \"45deg\", \"ratio\": -0.75}";
    } else if (k < 75) {
      text += "   ";
    } else if (k < 80) {
      text += "{" + name + "\"psi1\": 3.3, \"psi2\": -0.5, \"ratio\": 0.7}\r";
    } else if (k < 85) {
      text += "{" + name + "\"psi1\": 3.3, \"psi2\": -0.5, \"ratio\": 0.7, \"tg_ratio\": 2}";
    } else if (k < 90) {
      text += "{" + name + "\"psi1\": 3.3, \"psi2\": [";
    } else if (k < 95) {
      text += "[1, 2]";
    } else {
      text += "{" + name + "\"psi2\": -0.5, \"ratio\": 0.7}";
    }
    text += '\n';
  }
  return text;
}

// The random JSON Lines as one document: {"grasps": [...]}, a grasp a line.
std::string random_document(std::size_t count, std::size_t first_bad, unsigned seed) {
  std::string text = "{\"grasps\": [\n";
  bool first = true;
  for (const std::string& line : lines_of(random_json_lines(count, first_bad, seed))) {
    if (line.empty() || line.front() != '{' || line.back() != '}') continue;  // whole records only
    if (!first) text += ",\n";
    first = false;
    text += line;
  }
  return text + "\n]}\n";
}

// `count` good grasps as CSV rows, with their header.
std::string good_rows(int count) {
  std::string text = "name,psi1,psi2,ratio,tg_ratio\n";
  for (int i = 0; i < count; ++i) text.append("g").append(std::to_string(i)).append(",pi,-pi/4,-0.75,-0.5\n");
  return text;
}

// Every file of the grasp corpus, read as its extension says, written as JSON Lines and as
// text (the formats with and without separators between rows), with and without
// --keep-going.
TEST(ClassifyThreads, CorpusIsTheSameOnAnyNumberOfThreads) {
  for (const auto& entry :
       std::filesystem::directory_iterator(source_root() + "/tests/bad_inputs")) {
    if (!entry.is_regular_file()) continue;
    const std::string input = std::filesystem::relative(entry.path(), source_root()).string();
    for (const std::string format : {"jsonl", "text"}) {
      for (const bool keep_going : {false, true}) {
        SCOPED_TRACE(input + " " + format + (keep_going ? " --keep-going" : ""));
        std::vector<std::string> arguments{"classify", "--input", input, "--format", format};
        if (keep_going) arguments.push_back("--keep-going");
        expect_same_for_any_threads(arguments);
      }
    }
  }
}

// The sample grasps in every input and output format.
TEST(ClassifyThreads, SamplesAreTheSameOnAnyNumberOfThreads) {
  for (const char* sample : {"samples/paper-grasps.csv", "samples/paper-grasps.jsonl",
                             "samples/paper-grasps.json", "samples/long-names.json"}) {
    for (const std::string& format : kFormats) {
      SCOPED_TRACE(std::string(sample) + " " + format);
      expect_same_for_any_threads(
          {"classify", "--input", source_root() + "/" + sample, "--format", format});
    }
  }
}

// Long random streams with bad records and warnings in the middle, from a file and from a
// pipe, in every format, stopping at the first bad record or, with --keep-going, going to
// the end.
TEST(ClassifyThreads, RandomStreamsWithErrorsAndWarningsAreTheSame) {
  const std::string directory = make_scratch_directory("ClassifyThreadsRandom");
  struct Stream {
    std::string extension;
    std::string text;
  };
  const std::vector<Stream> streams{{"csv", random_csv(5000, 2500, 1)},
                                    {"jsonl", random_json_lines(5000, 2500, 2)},
                                    {"json", random_document(5000, 2500, 3)}};
  for (const Stream& stream : streams) {
    const std::string path = directory + "/stream." + stream.extension;
    write_file(path, stream.text);
    for (const std::string& format : kFormats) {
      for (const bool keep_going : {false, true}) {
        SCOPED_TRACE(stream.extension + " " + format + (keep_going ? " --keep-going" : ""));
        std::vector<std::string> from_file{"classify", "--input", path, "--format", format};
        std::vector<std::string> from_pipe{"classify", "--input", "-", "--input-format",
                                           stream.extension, "--format", format};
        if (keep_going) {
          from_file.push_back("--keep-going");
          from_pipe.push_back("--keep-going");
        }
        expect_same_for_any_threads(from_file);
        expect_same_for_any_threads(from_pipe, stream.text);
      }
    }
  }
}

// The random streams' runs really do carry what the comparison is about: warnings, error
// rows, the stop at the first bad record, and status 2.
TEST(ClassifyThreads, RandomStreamsHoldWarningsAndErrors) {
  for (const auto& [format, text] :
       std::vector<std::pair<std::string, std::string>>{{"csv", random_csv(5000, 2500, 1)},
                                                        {"jsonl", random_json_lines(5000, 2500, 2)}}) {
    SCOPED_TRACE(format);
    const ProcessResult kept = run_iglic(
        {"classify", "--input", "-", "--input-format", format, "--keep-going", "--threads", "2"},
        text);
    EXPECT_EQ(kept.exit_status, 2);
    EXPECT_NE(kept.standard_error.find("warning: "), std::string::npos);
    EXPECT_NE(kept.standard_output.find("error"), std::string::npos);
    const ProcessResult stopped =
        run_iglic({"classify", "--input", "-", "--input-format", format, "--threads", "2"}, text);
    EXPECT_EQ(stopped.exit_status, 2);
    EXPECT_GT(lines_of(stopped.standard_output).size(), 2000u);
    EXPECT_LT(lines_of(stopped.standard_output).size(), lines_of(kept.standard_output).size());
  }
}

// A line over the limit stops the run after the rows before it, as on one thread.
TEST(ClassifyThreads, LineOverTheLimitIsTheSame) {
  std::string stream = good_rows(3000);
  stream.append("long,").append(1 << 21, '1').append(",0,0.7,-0.5\n");
  stream.append("after,pi,-pi/4,-0.75,-0.5\n");
  expect_same_for_any_threads({"classify", "--input", "-", "--input-format", "csv"}, stream);
}

// Memory stays bounded by the blocks in flight however long the names: a block is handed
// over before each read of the input, so it ends long before its 1,024 grasps where those
// would be 90 MB of names.
// (Written to a file a row at a time: a child's peak memory counts this process's memory
// when it was forked, so the 90 MB are never held here.)
TEST(ClassifyThreads, LongNamesKeepMemoryBounded) {
  const std::string path = make_scratch_directory("ClassifyThreadsLongNames") + "/long.csv";
  {
    std::ofstream file(path, std::ios::binary);
    file << "name,psi1,psi2,ratio\n";
    const std::string name(900'000, 'n');
    for (int i = 0; i < 100; ++i) file << name << ",pi,-pi/4,-0.75\n";
  }
  const ProcessResult result = run_iglic({"classify", "--input", path, "--threads", "2"});
  EXPECT_EQ(result.exit_status, 0);
  EXPECT_EQ(result.standard_output_lines, 101u);
#if !defined(__SANITIZE_ADDRESS__)
  // (AddressSanitizer keeps freed memory in quarantine: its resident size says nothing.)
  EXPECT_LT(result.peak_resident_kib, 48 * 1024);
#endif
}

// A pipeline sees each row as soon as its line has been read, while more input is still
// to come.
TEST(ClassifyThreads, RowsComeOutWhileTheInputIsStillOpen) {
  IglicProcess process(
      {"classify", "--input", "-", "--input-format", "csv", "--threads", "2"}, {});
  ASSERT_TRUE(process.write_input("name,psi1,psi2,ratio,tg_ratio\n"));
  ASSERT_TRUE(process.read_output_line().has_value());  // the header
  for (int i = 0; i < 3; ++i) {
    const std::string name = std::string("g").append(std::to_string(i));
    ASSERT_TRUE(process.write_input(name + ",pi,-pi/4,-0.75,-0.5\n"));
    const std::optional<std::string> row = process.read_output_line();
    ASSERT_TRUE(row.has_value());
    EXPECT_EQ(row->rfind(name + ",", 0), 0u) << *row;
  }
  EXPECT_EQ(process.wait().exit_status, 0);
}

// The first bad record ends the run at once, as on one thread, while its input is still
// open: iglic closes its output (and exits) without waiting for more input.
TEST(ClassifyThreads, BadRecordEndsTheRunWhileTheInputIsStillOpen) {
  for (const char* threads : {"1", "2"}) {
    SCOPED_TRACE(threads);
    IglicProcess process(
        {"classify", "--input", "-", "--input-format", "csv", "--threads", threads}, {});
    ASSERT_TRUE(process.write_input(good_rows(3) + "bad,abc,0,0.7,-0.5\n"));
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(process.read_output_line().has_value());
    EXPECT_FALSE(process.read_output_line().has_value());  // the end of output, not a hang
    const ProcessResult result = process.wait();
    EXPECT_EQ(result.exit_status, 2);
    EXPECT_NE(result.standard_error.find("<stdin>:5: grasp 4: column psi1"), std::string::npos)
        << result.standard_error;
  }
}

// A reader that goes away ends the run quietly with status 0, as on one thread.
TEST(ClassifyThreads, ClosedPipeEndsQuietly) {
  IglicProcess process(
      {"classify", "--input", "-", "--input-format", "csv", "--threads", "2"}, {});
  ASSERT_TRUE(process.write_input(good_rows(2000)));
  ASSERT_TRUE(process.read_output_line().has_value());
  process.close_output();
  // Far more output than a pipe holds, so iglic must meet the closed pipe.
  const std::string many = good_rows(2000).substr(std::string("name,psi1,psi2,ratio,tg_ratio\n").size());
  for (int i = 0; i < 20 && process.write_input(many); ++i) {
  }
  const ProcessResult result = process.wait();
  EXPECT_EQ(result.exit_status, 0);
  EXPECT_EQ(result.standard_error, "");
}

// Standard output on a full disk: status 3 and the one message, as on one thread.
TEST(ClassifyThreads, FullDiskFailsWithStatus3) {
  for (const char* threads : {"1", "2"}) {
    SCOPED_TRACE(threads);
    IglicProcess process(
        {"classify", "--input", "-", "--input-format", "csv", "--threads", threads},
        {.standard_output_path = "/dev/full"});
    process.write_input(good_rows(2000));
    const ProcessResult result = process.wait();
    EXPECT_EQ(result.exit_status, 3);
    EXPECT_EQ(result.standard_error,
              "iglic: cannot write standard output: No space left on device\n");
  }
}

// --threads is for batches: with one grasp given by flags it is a usage error.
TEST(ClassifyThreads, ThreadsWithoutInputIsAUsageError) {
  const ProcessResult result =
      run_iglic({"classify", "--psi1", "pi", "--psi2", "0", "--ratio", "0.5", "--threads", "2"});
  EXPECT_EQ(result.exit_status, 1);
  EXPECT_EQ(result.standard_error, "iglic: --threads applies to --input only\n");
  EXPECT_EQ(run_iglic({"classify", "--input", "x.csv", "--threads", "0"}).exit_status, 1);
}

}  // namespace
}  // namespace iglic::testing
