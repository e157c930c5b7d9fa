// End-to-end: every file of the bad-input corpus tests/bad_inputs/, and the inputs too large
// to commit (generated here), through the real binary. Each case states its exit status and
// a regular expression its standard error must match. Every case must also end as a value,
// never as a crash, a hang or a raw exception: an exit status of 0 to 3, every line of
// standard error an `iglic: ` line in valid UTF-8, and every error naming its place.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "iglic/io/text_quote.h"
#include "support/run_binary.h"

namespace iglic::testing {
namespace {

struct BadInputCase {
  const char* file;         ///< In tests/bad_inputs/; read with `classify --input FILE`.
  int status;               ///< Expected exit status.
  const char* stderr_regex;  ///< Searched in standard error; "^$" for none.
  int output_lines{-1};     ///< Lines expected on standard output, -1 for any.
};

// {file, status, stderr regex, output lines}. Places are FILE:LINE for CSV and JSON Lines
// and FILE:LINE:COLUMN for JSON documents, followed by the JSON path where there is one.
const BadInputCase kCases[] = {
    // CSV
    {"empty.csv", 2, R"(bad_inputs/empty\.csv: empty input: expected a header row)"},
    {"blank-lines-only.csv", 2, R"(bad_inputs/blank-lines-only\.csv: empty input)"},
    {"header-only.csv", 0, "^$", 1},
    {"missing-column.csv", 2, R"(missing-column\.csv:1: header lacks the column ratio)"},
    {"duplicate-column.csv", 2,
     R"(duplicate-column\.csv:1: column psi2 appears twice \(columns 2 and 4\))"},
    {"unknown-column.csv", 0,
     R"(^iglic: warning: tests/bad_inputs/unknown-column\.csv:1: ignoring unknown column "colour")",
     2},
    {"wrong-type-angle.csv", 2, R"(wrong-type-angle\.csv:3: grasp 2: column psi2: "abc" is not an angle)",
     2},
    {"wrong-type-ratio.csv", 2, R"(wrong-type-ratio\.csv:2: grasp 1: column ratio: "pi" is not a number)"},
    {"nan.csv", 2, R"(nan\.csv:2: grasp 1: column psi1: "NaN" is not an angle)"},
    {"infinity.csv", 2, R"(infinity\.csv:2: grasp 1: column ratio: "Infinity" is not a number)"},
    {"huge-exponent.csv", 2,
     R"(huge-exponent\.csv:2: grasp 1: column ratio: "1e400" is out of the range of a finite double)"},
    // Too small for a double reads as 0, as the JSON reader reads it: accepted.
    {"underflow.csv", 0, "^$", 2},
    {"denormal.csv", 0, "^$", 3},
    {"tg-ratio-zero.csv", 2, R"(tg-ratio-zero\.csv:2: grasp 1: column tg_ratio: 0 must lie strictly)"},
    {"tg-ratio-minus-one.csv", 2,
     R"(tg-ratio-minus-one\.csv:2: grasp 1: column tg_ratio: -1 must lie strictly between -1 and 0)"},
    {"tg-ratio-positive.csv", 2, R"(tg-ratio-positive\.csv:2: grasp 1: column tg_ratio: 0\.5 must lie)"},
    {"tg-ratio-below-minus-one.csv", 2,
     R"(tg-ratio-below-minus-one\.csv:2: grasp 1: column tg_ratio: -1\.5 must lie)"},
    {"too-few-cells.csv", 2, R"(too-few-cells\.csv:2: grasp 1: 2 cells, but the header has 3 columns)"},
    {"too-many-cells.csv", 2, R"(too-many-cells\.csv:2: grasp 1: 4 cells, but the header has 3 columns)"},
    {"unterminated-quote.csv", 2,
     R"(unterminated-quote\.csv:2: grasp 1: a quoted cell is not closed before the end of the input)"},
    {"misplaced-quote-header.csv", 2,
     R"(misplaced-quote-header\.csv:1: header row has a misplaced quote)"},
    {"empty-required-cell.csv", 2, R"(empty-required-cell\.csv:2: grasp 1: column psi2: empty cell)"},
    {"division-by-zero.csv", 2, R"(division-by-zero\.csv:2: grasp 1: column psi2: "pi/0" divides by zero)"},
    {"invalid-utf8-name.csv", 2,
     R"(invalid-utf8-name\.csv:2: grasp 1: column name: "\\xff\\xfename" is not valid UTF-8)"},
    {"invalid-utf8-angle.csv", 2,
     R"(invalid-utf8-angle\.csv:2: grasp 1: column psi1: "\\xce\\xc0\\x00\\x01\\x02\\x9b" is not an angle)"},
    {"binary-garbage.csv", 2, R"(binary-garbage\.csv:1: header row has a misplaced quote)"},
    {"byte-order-mark.csv", 0, "^$", 2},
    {"windows-line-endings.csv", 0, "^$", 3},
    // JSON Lines
    {"empty.jsonl", 0, "^$", 0},
    {"not-an-object.jsonl", 2, R"(not-an-object\.jsonl:1: grasp 1: expected a grasp object)"},
    {"truncated.jsonl", 2,
     R"(truncated\.jsonl:2:31: grasp 2: invalid JSON: syntax error while parsing object key)", 1},
    {"wrong-type.jsonl", 2,
     R"(wrong-type\.jsonl:1: grasp 1: \$\.psi1 must be a number \(radians\) or an angle string)"},
    {"missing-field.jsonl", 2, R"(missing-field\.jsonl:1: grasp 1: \$: missing ratio)"},
    {"nan.jsonl", 2, R"(nan\.jsonl:1:10: grasp 1: invalid JSON: syntax error while parsing value)"},
    {"huge-exponent.jsonl", 2,
     R"(huge-exponent\.jsonl:1:40: grasp 1: \$\.ratio: "1e400" is out of the range of a finite double)"},
    {"duplicate-key.jsonl", 2, R"(duplicate-key\.jsonl:1: grasp 1: \$\.psi2 appears twice)"},
    {"invalid-utf8.jsonl", 2,
     R"(invalid-utf8\.jsonl:1:12: grasp 1: invalid JSON: .*ill-formed UTF-8 byte; last read: '"\\xc3\(')"},
    {"nested-value.jsonl", 2,
     R"(nested-value\.jsonl:1: grasp 1: \$\.psi1 must be a number or a string, not an array)"},
    {"tg-ratio-outside.jsonl", 2,
     R"(tg-ratio-outside\.jsonl:1: grasp 1: \$\.tg_ratio: 0\.25 must lie strictly between -1 and 0)"},
    {"binary-garbage.jsonl", 2, R"(binary-garbage\.jsonl:1:1: grasp 1: invalid JSON)"},
    {"windows-line-endings.jsonl", 0, "^$", 2},
    {"unknown-key.jsonl", 0,
     R"(^iglic: warning: tests/bad_inputs/unknown-key\.jsonl:1: ignoring unknown key "colour")", 1},
    // JSON documents
    {"empty.json", 2, R"(empty\.json:1:1: invalid JSON: .*unexpected end of input)"},
    {"truncated.json", 2, R"(truncated\.json:3:31: invalid JSON: .*missing closing quote)"},
    {"no-grasps.json", 2, R"(no-grasps\.json: \$ has no "grasps" array)"},
    {"grasps-not-an-array.json", 2,
     R"(grasps-not-an-array\.json:1:13: \$\.grasps must be an array of grasp objects)"},
    {"grasp-not-an-object.json", 2,
     R"(grasp-not-an-object\.json:4:1: grasp 2: \$\.grasps\[1\] must be a grasp object, not a number)"},
    {"wrong-type.json", 2, R"(wrong-type\.json:2:44: grasp 1: \$\.grasps\[0\]\.ratio must be a number)"},
    {"top-level-array.json", 2,
     R"(top-level-array\.json:1:2: expected a JSON object \{"grasps": \[\.\.\.\]\}, found an array)"},
    {"duplicate-key.json", 2, R"(duplicate-key\.json:2:50: grasp 1: \$\.grasps\[0\]\.ratio appears twice)"},
    {"bad-units.json", 2, R"(bad-units\.json:1:17: \$\.units must be "rad" or "deg", not "grad")"},
    {"bad-ratios.json", 2, R"(bad-ratios\.json:1:21: \$\.ratios\[1\] must be a finite number)"},
    {"infinity.json", 2, R"(infinity\.json:2:13: invalid JSON: syntax error while parsing value)"},
    {"huge-exponent.json", 2,
     R"(huge-exponent\.json:2:44: \$\.grasps\[0\]\.ratio: "1e400" is out of the range)"},
    {"trailing-garbage.json", 2, R"(trailing-garbage\.json:3:7: invalid JSON: .*expected end of input)"},
    {"tg-ratio-outside.json", 2,
     R"(tg-ratio-outside\.json:2:66: grasp 1: \$\.grasps\[0\]\.tg_ratio: -1 must lie strictly between)"},
    {"unknown-key.json", 0,
     R"(^iglic: warning: tests/bad_inputs/unknown-key\.json:2:58: ignoring unknown key "colour" in grasp records .*
iglic: warning: tests/bad_inputs/unknown-key\.json:3:12: ignoring unknown key \$\.author \(known)",
     3},
    // Unknown keys are skipped whatever their value, even an object, with one warning each.
    {"key-with-control-characters.json", 0,
     R"(^iglic: warning: tests/bad_inputs/key-with-control-characters\.json:2:12: ignoring unknown key \$\["odd\\x0akey"\] .*
iglic: warning: tests/bad_inputs/key-with-control-characters\.json:3:56: ignoring unknown key "bad\\x09key" in grasp records)"},
    {"deeply-nested.json", 2,
     R"(deeply-nested\.json:2:13: grasp 1: \$\.grasps\[0\]\.psi1 must be a number or a string, not an array)"},
    {"byte-order-mark-and-crlf.json", 0, "^$", 3},
    {"binary-garbage.json", 2, R"(binary-garbage\.json:1:2: invalid JSON)"},
};

// What every run must satisfy, whatever its input: a status of ours, one `iglic: ` line per
// message in valid UTF-8, no exception text, and for a failed run an error naming `place`.
void expect_clean_ending(const ProcessResult& result, const std::string& place) {
  EXPECT_GE(result.exit_status, 0);
  EXPECT_LE(result.exit_status, 3) << result.standard_error;
  EXPECT_TRUE(io::is_valid_utf8(result.standard_error)) << result.standard_error;
  for (const std::string& line : lines_of(result.standard_error)) {
    EXPECT_EQ(line.rfind("iglic: ", 0), 0u) << line;
    for (const char* raw : {"json.exception", "internal error", "what()", "terminate called"}) {
      EXPECT_EQ(line.find(raw), std::string::npos) << line;
    }
  }
  if (result.exit_status != 0) {
    const std::vector<std::string> lines = lines_of(result.standard_error);
    ASSERT_FALSE(lines.empty());
    // The error (the last line; warnings come before it) begins with its place.
    EXPECT_EQ(lines.back().rfind("iglic: " + place + ":", 0), 0u) << lines.back();
  }
}

// Each committed bad input ends with its stated status and message.
TEST(BadInputCorpus, EveryCaseEndsWithItsStatusAndMessage) {
  for (const BadInputCase& bad : kCases) {
    SCOPED_TRACE(bad.file);
    const std::string path = std::string("tests/bad_inputs/") + bad.file;
    const ProcessResult result = run_iglic({"classify", "--input", path});
    EXPECT_EQ(result.exit_status, bad.status) << result.standard_error;
    EXPECT_TRUE(std::regex_search(result.standard_error, std::regex(bad.stderr_regex)))
        << result.standard_error;
    if (bad.output_lines >= 0) {
      EXPECT_EQ(result.standard_output_lines, static_cast<std::size_t>(bad.output_lines))
          << result.standard_output;
    }
    expect_clean_ending(result, path);
  }
}

// The table and the directory agree: no committed bad input goes untested.
TEST(BadInputCorpus, TableListsEveryFile) {
  std::set<std::string> listed;
  for (const BadInputCase& bad : kCases) EXPECT_TRUE(listed.insert(bad.file).second) << bad.file;
  std::set<std::string> present;
  for (const auto& entry :
       std::filesystem::directory_iterator(source_root() + "/tests/bad_inputs")) {
    // objects/ is the object corpus, with its own table (object_corpus_test.cc).
    if (entry.is_regular_file()) present.insert(entry.path().filename().string());
  }
  EXPECT_EQ(listed, present);
  EXPECT_GE(present.size(), 40u);
}

// Accepted oddities read as their plain forms: a byte-order mark and CRLF line endings give
// the same output bytes as the file without them.
TEST(BadInputCorpus, ByteOrderMarkAndCrlfReadAsPlainText) {
  const std::string directory = make_scratch_directory("bad_input_plain");
  const std::string plain = directory + "/plain.csv";
  write_file(plain, "name,psi1,psi2,ratio\nP1,pi,-pi/4,-0.75\n");
  const ProcessResult expected = run_iglic({"classify", "--input", plain});
  ASSERT_EQ(expected.exit_status, 0);
  EXPECT_EQ(run_iglic({"classify", "--input", "tests/bad_inputs/byte-order-mark.csv"})
                .standard_output,
            expected.standard_output);
  const std::string crlf = run_iglic({"classify", "--input",
                                      "tests/bad_inputs/windows-line-endings.csv"})
                               .standard_output;
  EXPECT_EQ(crlf.substr(0, expected.standard_output.size()), expected.standard_output);
}

// Denormal inputs are ordinary finite numbers and come out as the same doubles (4.9e-324
// is the smallest denormal, whose shortest form is 5e-324).
TEST(BadInputCorpus, DenormalsAreAcceptedAndRoundTrip) {
  const ProcessResult result = run_iglic({"classify", "--input", "tests/bad_inputs/denormal.csv"});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_NE(result.standard_output.find(",5e-324,"), std::string::npos) << result.standard_output;
  EXPECT_NE(result.standard_output.find(",2.2250738585072e-310,"), std::string::npos)
      << result.standard_output;
  EXPECT_NE(result.standard_output.find(",-1e-310,"), std::string::npos) << result.standard_output;
}

// A line longer than the 1 MiB limit is refused with its line number, in CSV and JSON Lines.
TEST(GeneratedBadInputs, OverlongLineIsRefusedWithItsPlace) {
  const std::string long_name(std::size_t{3} << 20, 'x');
  const ProcessResult csv =
      run_iglic({"classify", "--input", "-", "--input-format", "csv"},
                "name,psi1,psi2,ratio\nP1,pi,0,0.5\n" + long_name + ",pi,0,0.5\n");
  EXPECT_EQ(csv.exit_status, 2);
  EXPECT_EQ(csv.standard_error, "iglic: <stdin>:3: line longer than 1048576 bytes\n");
  expect_clean_ending(csv, "<stdin>");
  const ProcessResult jsonl = run_iglic(
      {"classify", "--input", "-", "--input-format", "jsonl"},
      "{\"psi1\": 3, \"psi2\": 0, \"ratio\": 0.5}\n{\"name\": \"" + long_name + "\"}\n");
  EXPECT_EQ(jsonl.exit_status, 2);
  EXPECT_EQ(jsonl.standard_error, "iglic: <stdin>:2: line longer than 1048576 bytes\n");
  EXPECT_EQ(jsonl.standard_output_lines, 1u);
}

// A header line longer than the limit is refused too, before any row is read.
TEST(GeneratedBadInputs, OverlongHeaderIsRefused) {
  const ProcessResult result =
      run_iglic({"classify", "--input", "-", "--input-format", "csv"},
                "psi1,psi2,ratio," + std::string(std::size_t{2} << 20, 'c') + "\npi,0,0.5,1\n");
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_EQ(result.standard_error, "iglic: <stdin>:1: line longer than 1048576 bytes\n");
}

// Nesting a million arrays deep inside a grasp value neither overflows the stack nor
// stops the reader: it is one bad record, named by its path.
TEST(GeneratedBadInputs, MillionDeepNestingIsOneBadRecord) {
  constexpr std::size_t kDepth = 1000000;
  const std::string input = "{\"grasps\": [{\"psi1\": " + std::string(kDepth, '[') +
                            std::string(kDepth, ']') + ", \"psi2\": 0, \"ratio\": 0.5}]}\n";
  const ProcessResult result =
      run_iglic({"classify", "--input", "-", "--input-format", "json"}, input);
  EXPECT_EQ(result.exit_status, 2);
  // (The column is that of the byte after the opening bracket, where the parser stands.)
  EXPECT_EQ(result.standard_error,
            "iglic: <stdin>:1:23: grasp 1: $.grasps[0].psi1 must be a number or a string, not an array\n");
}

// Ten million grasps in one {"grasps": [...]} document, written through a pipe as the test
// generates them, all come out, and the process's peak memory stays that of a small
// program: the document is streamed, not loaded whole (its text alone is about 400 MB).
// Sanitizer builds run a tenth of it (AddressSanitizer keeps freed memory in quarantine,
// so its resident size says nothing about streaming, and it is ten times slower).
TEST(GeneratedBadInputs, TenMillionGraspsStreamInSmallMemory) {
#if defined(__SANITIZE_ADDRESS__)
  constexpr std::size_t kGrasps = 1000000;
  constexpr bool kCheckMemory = false;
#else
  constexpr std::size_t kGrasps = 10000000;
  constexpr bool kCheckMemory = true;
#endif
  IglicProcess process({"classify", "--input", "-", "--input-format", "json", "--format", "csv"},
                       {.count_output_only = true});
  // A block of 1000 distinct grasps, repeated.
  std::string block;
  for (int i = 0; i < 1000; ++i) {
    block += "{\"name\":\"g" + std::to_string(i) + "\",\"psi1\":3.0,\"psi2\":" +
             std::to_string((i % 300) * 0.01 - 1.5) + ",\"ratio\":" +
             std::to_string((i % 7) * 0.5 - 1.5) + ",\"tg_ratio\":-0.5},\n";
  }
  ASSERT_TRUE(process.write_input("{\"title\": \"many\", \"grasps\": [\n"));
  for (std::size_t written = 1000; written < kGrasps; written += 1000) {
    ASSERT_TRUE(process.write_input(block));
  }
  // The last block without the comma after its last grasp.
  ASSERT_TRUE(process.write_input(block.substr(0, block.size() - 2) + "\n]}\n"));
  const ProcessResult result = process.wait();
  EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_EQ(result.standard_error, "");
  // A header line, then one line per grasp.
  EXPECT_EQ(result.standard_output_lines, 1 + kGrasps);
  if (kCheckMemory) {
    EXPECT_LT(result.peak_resident_kib, 64 * 1024);
  }
}

}  // namespace
}  // namespace iglic::testing
