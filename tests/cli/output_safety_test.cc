// End-to-end: nothing is lost or half-written when the output cannot take everything. A
// reader that goes away (`| head -1`) ends the run quietly; a full disk ends it with status
// 3 and one line, leaving no partial file; an interrupted run leaves the old file as it
// was and no temporary file behind.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "support/run_binary.h"

namespace iglic::testing {
namespace {

constexpr std::string_view kHeader = "name,psi1,psi2,ratio,tg_ratio\n";

// `rows` CSV rows for kHeader.
std::string many_rows(int rows) {
  std::string input;
  for (int i = 0; i < rows; ++i) {
    input.append(1, 'g').append(std::to_string(i)).append(",pi,-pi/4,-0.75,-0.5\n");
  }
  return input;
}

std::vector<std::string> entries_of(const std::string& directory) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    names.push_back(entry.path().filename().string());
  }
  return names;
}

// Closing standard output after the first line, as `iglic classify ... | head -1` does,
// ends the run with status 0 and nothing on standard error (the documented choice: the
// reader has all it wanted), in every output format.
TEST(ClosedPipe, EndsQuietlyWithStatusZero) {
  for (const char* format : {"csv", "jsonl", "json", "text"}) {
    SCOPED_TRACE(format);
    IglicProcess process({"classify", "--input", "-", "--input-format", "csv", "--format", format},
                         {});
    ASSERT_TRUE(process.write_input(std::string(kHeader) + many_rows(10)));
    const std::optional<std::string> first = process.read_output_line();
    ASSERT_TRUE(first.has_value());
    EXPECT_FALSE(first->empty());
    process.close_output();
    // Far more output than a pipe holds, so iglic must meet the closed pipe.
    process.write_input(many_rows(200000));
    const ProcessResult result = process.wait();
    EXPECT_EQ(result.exit_status, 0);
    EXPECT_EQ(result.standard_error, "");
  }
}

// Standard output on a full disk: status 3 and a one-line message naming it.
TEST(FullDisk, StandardOutputOnDevFullFailsWithStatus3) {
  IglicProcess process({"classify", "--input", "-", "--input-format", "csv"},
                       {.standard_output_path = "/dev/full"});
  process.write_input(std::string(kHeader) + many_rows(1000));
  const ProcessResult result = process.wait();
  EXPECT_EQ(result.exit_status, 3);
  EXPECT_EQ(result.standard_error,
            "iglic: cannot write standard output: No space left on device\n");
}

// `-o /dev/full` writes to the device (a file that is not regular is never replaced by a
// rename) and fails with status 3; the device is still a character device afterwards.
TEST(FullDisk, OutputOptionOnDevFullFailsAndLeavesTheDevice) {
  const ProcessResult result =
      run_iglic({"classify", "--input", "samples/paper-grasps.csv", "-o", "/dev/full"});
  EXPECT_EQ(result.exit_status, 3);
  EXPECT_EQ(result.standard_error, "iglic: cannot write /dev/full: No space left on device\n");
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
}

// `-o LINK` where LINK is a symbolic link to a device writes through the link and keeps it.
TEST(FullDisk, OutputThroughALinkToADeviceKeepsTheLink) {
  const std::string directory = make_scratch_directory("output_link_to_device");
  const std::string link = directory + "/out.csv";
  std::filesystem::create_symlink("/dev/null", link);
  const ProcessResult result =
      run_iglic({"classify", "--input", "samples/paper-grasps.csv", "-o", link});
  EXPECT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(entries_of(directory), std::vector<std::string>{"out.csv"});
}

// A write that fails part-way into `-o FILE` (the file-size limit stands in for a disk
// that fills up) ends with status 3 and one line; the existing file is untouched and no
// partial or temporary file is left.
TEST(FullDisk, FailedWriteLeavesTheExistingFileAndNoTemporary) {
  const std::string directory = make_scratch_directory("output_full_disk");
  const std::string target = directory + "/out.csv";
  write_file(target, "precious\n");
  IglicProcess process({"classify", "--input", "-", "--input-format", "csv", "-o", target},
                       {.file_size_limit = 64 * 1024});
  process.write_input(std::string(kHeader) + many_rows(20000));  // about 2 MB of output
  const ProcessResult result = process.wait();
  EXPECT_EQ(result.exit_status, 3);
  EXPECT_EQ(result.standard_error, "iglic: cannot write " + target + ": File too large\n");
  EXPECT_EQ(read_file(target), "precious\n");
  EXPECT_EQ(entries_of(directory), std::vector<std::string>{"out.csv"});
}

// SIGTERM while iglic waits on a slow standard input with -o FILE: the process ends by the
// signal, the existing file is as it was and the temporary file is gone.
TEST(Interrupted, SigtermLeavesTheExistingFileAndNoTemporary) {
  for (const int signal_number : {SIGTERM, SIGINT, SIGHUP}) {
    SCOPED_TRACE(signal_number);
    const std::string directory = make_scratch_directory("output_interrupted");
    const std::string target = directory + "/out.csv";
    write_file(target, "precious\n");
    IglicProcess process({"classify", "--input", "-", "--input-format", "csv", "-o", target},
                         {});
    ASSERT_TRUE(process.write_input("psi1,psi2,ratio\npi,0,0.5\n"));
    // iglic writes the row into its temporary file before it waits for more input; wait
    // until that has happened, so the signal surely comes while the temporary file lives.
    bool temporary_written = false;
    while (!temporary_written) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      for (const auto& entry : std::filesystem::directory_iterator(directory)) {
        std::error_code error;
        temporary_written = temporary_written || (entry.path().filename() != "out.csv" &&
                                                  entry.file_size(error) > 0 && !error);
      }
    }
    process.send_signal(signal_number);
    const ProcessResult result = process.wait();
    EXPECT_EQ(result.exit_status, 128 + signal_number);
    EXPECT_EQ(read_file(target), "precious\n");
    EXPECT_EQ(entries_of(directory), std::vector<std::string>{"out.csv"});
  }
}

}  // namespace
}  // namespace iglic::testing
