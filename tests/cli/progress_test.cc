// End-to-end: the progress line of a long batch, with standard error on a pseudo-terminal
// as on a user's screen. It says rows and rate, and percentage and time left for a regular
// file but not for a pipe; it comes only after about a second; it is cleared at the end
// and before each message; and there is none with --quiet or when standard error is not a
// terminal. Standard output never gets any of it.
//
// The line waits a second and updates five times a second; most tests here set the hidden
// IGLIC_PROGRESS_DELAY_MS and IGLIC_PROGRESS_INTERVAL_MS (cli/progress.cc) to 0 so that
// a run of a fraction of a second draws it many times. One test keeps the real timing, on
// a pipe that brings rows for a second and a half.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iterator>
#include <cstdlib>
#include <regex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "support/run_binary.h"

namespace iglic::testing {
namespace {

using Environment = std::vector<std::pair<std::string, std::string>>;

const Environment kAtOnce{{"IGLIC_PROGRESS_DELAY_MS", "0"}, {"IGLIC_PROGRESS_INTERVAL_MS", "0"}};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// What a run with standard error on a terminal left there and on standard output.
struct TerminalRun {
  int exit_status{-1};
  std::string terminal{};         ///< Every byte written to standard error.
  std::string standard_output{};
};

// Where standard input comes from: a file (a regular file has a size), or chunks written
// to a pipe one at a time with a pause before each.
struct Input {
  std::string path{};
  std::vector<std::string> chunks{};
  std::chrono::milliseconds pause{};
  bool output_on_terminal{false};  ///< Standard output on the terminal too, as typed bare.
  unsigned short columns{200};     ///< The terminal's width.
  /// Whose terminal it is. By default nobody's: the child has no controlling terminal, as
  /// when standard error is redirected to another window's. A job is started as a shell
  /// starts one, in a session whose controlling terminal this one is: in the foreground
  /// (typed bare) or in a process group of its own that is not the foreground one (`&`).
  enum class Job { none, foreground, background } job{Job::none};
  /// A signal sent to iglic as soon as the terminal shows its progress line (0: none).
  int signal_once_shown{0};
};

// Runs iglic in the child of a fork: as a background job, in a session that owns the
// terminal whose foreground process group stays the session leader's, which waits for it
// and exits as it did.
[[noreturn]] void exec_iglic(const std::vector<std::string>& arguments, Input::Job job,
                             int terminal_side) {
  if (job != Input::Job::none) {
    setsid();
    if (ioctl(terminal_side, TIOCSCTTY, 0) != 0) _exit(125);
  }
  if (job == Input::Job::background) {
    const pid_t iglic = fork();
    if (iglic != 0) {
      // The test closing the terminal once iglic has gone hangs it up: that is no news.
      std::signal(SIGHUP, SIG_IGN);
      // Nothing of the pipes and the terminal stays open here, so that their ends see
      // iglic's end, and iglic its input's.
      for (int fd = 0; fd < 1024; ++fd) close(fd);
      int status = 0;
      if (iglic < 0 || waitpid(iglic, &status, 0) != iglic) _exit(124);
      _exit(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
    }
    setpgid(0, 0);
  }
  close(terminal_side);
  std::signal(SIGPIPE, SIG_DFL);
  std::vector<char*> argv{const_cast<char*>(IGLIC_BINARY)};
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  execv(IGLIC_BINARY, argv.data());
  _exit(127);
}

// Runs iglic with `arguments` from the source tree's root, standard error on a fresh
// pseudo-terminal (raw, so its bytes arrive as written; 200 columns unless `input` says
// otherwise, so that no line is cut), standard output on a pipe, and `environment` added.
TerminalRun run_on_terminal(const std::vector<std::string>& arguments, const Input& input,
                            const Environment& environment = {}) {
  TerminalRun run;
  // A feeder still writing to a process that a signal has ended gets EPIPE, not the end.
  std::signal(SIGPIPE, SIG_IGN);
  termios raw{};
  cfmakeraw(&raw);
  winsize size{};
  size.ws_row = 24;
  size.ws_col = input.columns;
  int terminal = -1;
  int terminal_side = -1;
  if (openpty(&terminal, &terminal_side, nullptr, &raw, &size) != 0) {
    ADD_FAILURE() << "openpty failed";
    return run;
  }
  int output[2];
  int feed[2] = {-1, -1};
  EXPECT_EQ(pipe2(output, O_CLOEXEC), 0);
  if (input.path.empty()) {
    EXPECT_EQ(pipe2(feed, O_CLOEXEC), 0);
  }
  const std::string root = source_root();
  const pid_t pid = fork();
  if (pid == 0) {
    const int in = input.path.empty() ? feed[0] : open(input.path.c_str(), O_RDONLY);
    dup2(in, STDIN_FILENO);
    dup2(input.output_on_terminal ? terminal_side : output[1], STDOUT_FILENO);
    dup2(terminal_side, STDERR_FILENO);
    for (const auto& [name, value] : environment) setenv(name.c_str(), value.c_str(), 1);
    if (chdir(root.c_str()) != 0) _exit(126);
    exec_iglic(arguments, input.job, terminal_side);
  }
  close(terminal_side);
  close(output[1]);
  std::thread feeder;
  if (input.path.empty()) {
    close(feed[0]);
    feeder = std::thread([&input, fd = feed[1]] {
      for (const std::string& chunk : input.chunks) {
        std::this_thread::sleep_for(input.pause);
        if (write(fd, chunk.data(), chunk.size()) != static_cast<ssize_t>(chunk.size())) break;
      }
      close(fd);
    });
  }
  // Both until their end: the terminal's reads fail with EIO once the process has gone.
  pollfd ends[2] = {{terminal, POLLIN, 0}, {output[0], POLLIN, 0}};
  std::string* into[2] = {&run.terminal, &run.standard_output};
  int open_ends = 2;
  char buffer[65536];
  bool signalled = false;
  while (open_ends > 0) {
    if (input.signal_once_shown != 0 && !signalled && contains(run.terminal, "\riglic ")) {
      kill(pid, input.signal_once_shown);
      signalled = true;
    }
    if (poll(ends, 2, -1) < 0 && errno != EINTR) break;
    for (int i = 0; i < 2; ++i) {
      if (ends[i].fd < 0 || ends[i].revents == 0) continue;
      const ssize_t count = read(ends[i].fd, buffer, sizeof buffer);
      if (count > 0) {
        into[i]->append(buffer, static_cast<std::size_t>(count));
      } else if (count == 0 || errno != EINTR) {
        close(ends[i].fd);
        ends[i].fd = -1;
        --open_ends;
      }
    }
  }
  if (feeder.joinable()) feeder.join();
  int status = 0;
  waitpid(pid, &status, 0);
  run.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return run;
}

// What the terminal shows after the last line was cleared or ended: nothing is left of
// the progress line.
std::string left_on_the_last_line(const std::string& terminal) {
  const std::size_t cleared = terminal.rfind("\r\033[K");
  const std::size_t newline = terminal.rfind('\n');
  std::size_t from = 0;
  if (cleared != std::string::npos) from = cleared + 4;
  if (newline != std::string::npos && newline + 1 > from) from = newline + 1;
  return terminal.substr(from);
}

// `rows` CSV rows after a header, each a good grasp.
std::string grasp_rows(int rows) {
  std::string text;
  for (int i = 0; i < rows; ++i) text.append("g").append(std::to_string(i)).append(",pi,-pi/4,-0.75,-0.5\n");
  return text;
}
const std::string kHeader = "name,psi1,psi2,ratio,tg_ratio\n";

// A CSV file of `rows` grasps in a fresh scratch directory.
std::string grasp_file(const std::string& test, int rows, const std::string& tail = "") {
  const std::string path = make_scratch_directory(test) + "/grasps.csv";
  write_file(path, kHeader + grasp_rows(rows) + tail);
  return path;
}

// A file with a size: rows done, their rate, the share of the file and the time left, the
// line redrawn in place ("\r") and cleared at the end; standard output is what it is
// without a terminal, byte for byte.
TEST(ProgressLine, FromARegularFileShowsPercentageAndTimeLeft) {
  const std::string path = grasp_file("progress-file", 200000);
  const TerminalRun run =
      run_on_terminal({"classify", "--input", "-", "--input-format", "csv"}, {path}, kAtOnce);
  EXPECT_EQ(run.exit_status, 0);
  EXPECT_TRUE(std::regex_search(
      run.terminal, std::regex("\riglic classify: [0-9,]+ rows, [0-9.]+( [kM])? rows/s, "
                               "[0-9]+%, <?[0-9]+ s left\033\\[K")))
      << run.terminal.substr(0, 400);
  EXPECT_TRUE(run.terminal.ends_with("\r\033[K")) << run.terminal.substr(run.terminal.size() - 80);
  EXPECT_EQ(left_on_the_last_line(run.terminal), "");
  const ProcessResult plain = run_iglic({"classify", "--input", path});
  EXPECT_EQ(run.standard_output, plain.standard_output);
  EXPECT_EQ(plain.standard_error, "");
}

// From a pipe, with the real timing: rows and rate but no percentage or time left, as the
// size is unknown; nothing in the first second (by then a hundred rows have come), and
// updates as rows come however slowly; cleared at the end.
TEST(ProgressLine, FromAPipeShowsRowsAndRateAfterASecond) {
  Input input;
  input.chunks.push_back(kHeader);
  for (int i = 0; i < 15; ++i) input.chunks.push_back(grasp_rows(10));
  input.pause = std::chrono::milliseconds(100);
  const TerminalRun run =
      run_on_terminal({"classify", "--input", "-", "--input-format", "csv"}, input);
  EXPECT_EQ(run.exit_status, 0);
  std::smatch first;
  ASSERT_TRUE(std::regex_search(run.terminal, first,
                                std::regex("\riglic classify: ([0-9,]+) rows, [0-9.]+( k)? rows/s"
                                           "\033\\[K")))
      << run.terminal;
  EXPECT_GE(std::stoi(first[1].str()), 50) << "shown before about a second: " << run.terminal;
  EXPECT_FALSE(contains(run.terminal, "%")) << run.terminal;
  EXPECT_FALSE(contains(run.terminal, "left")) << run.terminal;
  EXPECT_EQ(left_on_the_last_line(run.terminal), "");
  EXPECT_EQ(lines_of(run.standard_output).size(), 151u);
}

// Output on the same terminal comes out whole: the line is cleared before each write of
// output, so no row starts after the line's text, and the rows are all there.
TEST(ProgressLine, MakesWayForOutputOnTheSameTerminal) {
  const std::string path = grasp_file("progress-same-terminal", 50000);
  Input input{path};
  input.output_on_terminal = true;
  const TerminalRun run = run_on_terminal({"classify", "--input", path}, input, kAtOnce);
  EXPECT_EQ(run.exit_status, 0);
  const std::regex drawn("\riglic classify: [^\r\n]*\033\\[K");
  std::size_t draws = 0;
  for (auto match = std::sregex_iterator(run.terminal.begin(), run.terminal.end(), drawn);
       match != std::sregex_iterator(); ++match) {
    ++draws;
    const std::size_t after = static_cast<std::size_t>(match->position() + match->length());
    EXPECT_TRUE(after == run.terminal.size() || run.terminal[after] == '\r')
        << "output right after the line: " << run.terminal.substr(after, 40);
  }
  EXPECT_GT(draws, 1u);
  const std::string rows = std::regex_replace(
      std::regex_replace(run.terminal, drawn, ""), std::regex("\r\033\\[K"), "");
  EXPECT_EQ(rows, run_iglic({"classify", "--input", path}).standard_output);
}

// A terminal that knows no ANSI erase (TERM=dumb) gets none: the line is overwritten and
// cleared with spaces.
TEST(ProgressLine, DumbTerminalIsClearedWithSpaces) {
  const std::string path = grasp_file("progress-dumb", 100000);
  Environment environment = kAtOnce;
  environment.emplace_back("TERM", "dumb");
  const TerminalRun run = run_on_terminal({"classify", "--input", path}, {"/dev/null"},
                                          environment);
  EXPECT_EQ(run.exit_status, 0);
  EXPECT_TRUE(contains(run.terminal, "\riglic classify: ")) << run.terminal.substr(0, 200);
  EXPECT_FALSE(contains(run.terminal, "\033"));
  EXPECT_TRUE(std::regex_search(run.terminal, std::regex("\r {20,}\r$")))
      << run.terminal.substr(run.terminal.size() > 100 ? run.terminal.size() - 100 : 0);
}

// robust counts samples, not objects: their rate, and the share of the input by the
// samples done of its object, and the time left; cleared at the end; the output is the
// same as without a terminal. With --quiet, or standard error not a terminal, nothing.
TEST(ProgressLine, RobustShowsSamplesPercentageAndTimeLeft) {
  const std::vector<std::string> arguments{
      "robust", "samples/objects-block.json", "--sigma-pos", "0.05", "--sigma-angle", "0.02",
      "--sigma-cg", "0.05", "--samples", "1000000", "--format", "jsonl"};
  const TerminalRun run = run_on_terminal(arguments, {"/dev/null"}, kAtOnce);
  EXPECT_EQ(run.exit_status, 0);
  EXPECT_TRUE(std::regex_search(
      run.terminal, std::regex("\riglic robust: [0-9,]+ samples, [0-9.]+( [kM])? samples/s, "
                               "[0-9]+%, <?[0-9]+ s left\033\\[K")))
      << run.terminal.substr(0, 400);
  EXPECT_EQ(left_on_the_last_line(run.terminal), "");
  setenv("IGLIC_PROGRESS_DELAY_MS", "0", 1);
  setenv("IGLIC_PROGRESS_INTERVAL_MS", "0", 1);
  const ProcessResult plain = run_iglic(arguments);
  unsetenv("IGLIC_PROGRESS_DELAY_MS");
  unsetenv("IGLIC_PROGRESS_INTERVAL_MS");
  EXPECT_EQ(run.standard_output, plain.standard_output);
  EXPECT_EQ(plain.standard_error, "");
  std::vector<std::string> quiet = arguments;
  quiet.push_back("--quiet");
  const TerminalRun quiet_run = run_on_terminal(quiet, {"/dev/null"}, kAtOnce);
  EXPECT_EQ(quiet_run.terminal, "");
  EXPECT_EQ(quiet_run.standard_output, plain.standard_output);
}

// A run that ends within the second shows nothing at all, plot's drawing included.
TEST(ProgressLine, AShortRunShowsNothing) {
  const TerminalRun run = run_on_terminal({"classify", "--input", "samples/paper-grasps.csv"},
                                          {"/dev/null"});
  EXPECT_EQ(run.exit_status, 0);
  EXPECT_EQ(run.terminal, "");
  const std::string chart = make_scratch_directory("progress-short-plot") + "/chart.png";
  const TerminalRun plotted =
      run_on_terminal({"plot", "samples/paper-grasps.csv", "-o", chart}, {"/dev/null"});
  EXPECT_EQ(plotted.exit_status, 0);
  EXPECT_EQ(plotted.terminal, "");
}

// --quiet: nothing on the terminal, the same output, in every streaming command.
TEST(ProgressLine, QuietShowsNothing) {
  const std::string path = grasp_file("progress-quiet", 20000);
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"classify", "--input", path, "--quiet"},
        {"classify", "--input", path, "-q"},
        {"plot", path, "-o", "-", "--quiet"},
        {"analyze", "samples/objects.json", "--quiet"}}) {
    SCOPED_TRACE(arguments[0] + " " + arguments.back());
    const TerminalRun run = run_on_terminal(arguments, {"/dev/null"}, kAtOnce);
    EXPECT_EQ(run.exit_status, 0);
    EXPECT_EQ(run.terminal, "");
    EXPECT_FALSE(run.standard_output.empty());
  }
}

// Standard error on a pipe (a script's capture, a log): nothing but the messages, even
// with the line due at once.
TEST(ProgressLine, NothingWhenStandardErrorIsNotATerminal) {
  const std::string path = grasp_file("progress-no-terminal", 20000);
  setenv("IGLIC_PROGRESS_DELAY_MS", "0", 1);
  setenv("IGLIC_PROGRESS_INTERVAL_MS", "0", 1);
  const ProcessResult classified = run_iglic({"classify", "--input", path});
  const ProcessResult analysed = run_iglic({"analyze", "samples/objects.json"});
  unsetenv("IGLIC_PROGRESS_DELAY_MS");
  unsetenv("IGLIC_PROGRESS_INTERVAL_MS");
  EXPECT_EQ(classified.exit_status, 0);
  EXPECT_EQ(classified.standard_error, "");
  EXPECT_EQ(analysed.exit_status, 0);
  EXPECT_EQ(analysed.standard_error, "");
}

// A message never starts in the middle of the line: the line is cleared first, whether
// the message comes early (an unknown column, at the header) or late (a bad row), and
// comes back after it.
TEST(ProgressLine, MessagesClearTheLineFirst) {
  const std::string path = make_scratch_directory("progress-messages") + "/grasps.csv";
  write_file(path, "name,psi1,psi2,ratio,tg_ratio,colour\n" + grasp_rows(100000) +
                       "bad,abc,0,1,-0.5,red\n" + grasp_rows(100000));
  const TerminalRun run =
      run_on_terminal({"classify", "--input", path, "--keep-going"}, {"/dev/null"}, kAtOnce);
  EXPECT_EQ(run.exit_status, 2);
  for (const std::string& message :
       std::vector<std::string>{"iglic: warning: ", "iglic: " + path + ":100002"}) {
    const std::size_t at = run.terminal.find(message);
    ASSERT_NE(at, std::string::npos) << message << run.terminal.substr(0, 300);
    EXPECT_TRUE(at == 0 || run.terminal.substr(0, at).ends_with("\r\033[K") ||
                run.terminal[at - 1] == '\n')
        << message << " follows: " << run.terminal.substr(at > 80 ? at - 80 : 0, 80);
  }
  const std::size_t late = run.terminal.find("iglic: " + path + ":100002");
  EXPECT_TRUE(contains(run.terminal.substr(late), "\riglic classify: ")) << "not back after it";
  EXPECT_EQ(left_on_the_last_line(run.terminal), "");
}

// analyze counts objects, on one thread and on several (where the writer thread draws the
// line and counts what it has written), with a percentage from the file; plot counts the
// rows it reads before drawing.
TEST(ProgressLine, AnalyzeAndPlotShowItToo) {
  const std::string directory = make_scratch_directory("progress-analyze");
  std::string objects;
  const std::string square =
      "{\"polygon\": [[0, 0], [2, 0], [2, 2], [0, 2]], \"fingers\": [{\"edge\": 1, \"at\": "
      "0.5}, {\"edge\": 3, \"at\": 0.5}]}\n";
  for (int i = 0; i < 20000; ++i) objects += square;
  write_file(directory + "/objects.jsonl", objects);
  for (const char* threads : {"1", "2"}) {
    SCOPED_TRACE(threads);
    const TerminalRun run = run_on_terminal(
        {"analyze", directory + "/objects.jsonl", "--threads", threads}, {"/dev/null"}, kAtOnce);
    EXPECT_EQ(run.exit_status, 0);
    EXPECT_TRUE(std::regex_search(
        run.terminal, std::regex("\riglic analyze: [0-9,]+ objects, [0-9.]+( [kM])? objects/s, "
                                 "[0-9]+%, <?[0-9]+ s left\033\\[K")))
        << run.terminal.substr(0, 300);
    EXPECT_EQ(left_on_the_last_line(run.terminal), "");
    EXPECT_EQ(run.standard_output,
              run_iglic({"analyze", directory + "/objects.jsonl", "--threads", threads})
                  .standard_output);
  }
  const std::string grasps = grasp_file("progress-plot", 50000);
  const TerminalRun plotted =
      run_on_terminal({"plot", grasps, "-o", directory + "/chart.png"}, {"/dev/null"}, kAtOnce);
  EXPECT_EQ(plotted.exit_status, 0);
  EXPECT_TRUE(contains(plotted.terminal, "\riglic plot: ")) << plotted.terminal.substr(0, 200);
  EXPECT_TRUE(contains(plotted.terminal, " rows/s, ")) << plotted.terminal.substr(0, 200);
  EXPECT_EQ(left_on_the_last_line(plotted.terminal), "");
}

// Once its records are in, plot says what it is doing while the chart is drawn, which for
// millions of grasps takes far longer than reading them: the count read and the phase,
// kept up by a thread of the line's own while the renderer works, and cleared before the
// image is written.
TEST(ProgressLine, PlotSaysItIsDrawingTheChart) {
  const std::string directory = make_scratch_directory("progress-plot-drawing");
  const std::string grasps = grasp_file("progress-plot-drawing-input", 50000);
  const TerminalRun run =
      run_on_terminal({"plot", grasps, "-o", directory + "/chart.png"}, {"/dev/null"}, kAtOnce);
  EXPECT_EQ(run.exit_status, 0);
  const std::size_t drawing =
      run.terminal.find("\riglic plot: 50,000 rows read; drawing the chart");
  ASSERT_NE(drawing, std::string::npos) << run.terminal.substr(run.terminal.size() > 300 ? run.terminal.size() - 300 : 0);
  EXPECT_FALSE(contains(run.terminal.substr(drawing), " rows/s")) << "counting after reading";
  EXPECT_TRUE(run.terminal.ends_with("\r\033[K"));
  EXPECT_EQ(left_on_the_last_line(run.terminal), "");
  EXPECT_GT(read_file(directory + "/chart.png").size(), 1000u);
}

// A job in the background (`iglic classify ... &` at a shell) does not draw over the
// prompt and what is typed: the line is drawn only while iglic's process group is the
// terminal's foreground group. The same run in the foreground draws it.
TEST(ProgressLine, ABackgroundJobDrawsNothing) {
  const std::string path = grasp_file("progress-background", 100000);
  const std::string plain = run_iglic({"classify", "--input", path}).standard_output;
  Input in_background{path};
  in_background.job = Input::Job::background;
  const TerminalRun background =
      run_on_terminal({"classify", "--input", path}, in_background, kAtOnce);
  EXPECT_EQ(background.exit_status, 0);
  EXPECT_EQ(background.terminal, "");
  EXPECT_EQ(background.standard_output, plain);
  Input in_foreground{path};
  in_foreground.job = Input::Job::foreground;
  const TerminalRun foreground =
      run_on_terminal({"classify", "--input", path}, in_foreground, kAtOnce);
  EXPECT_EQ(foreground.exit_status, 0);
  EXPECT_TRUE(contains(foreground.terminal, "\riglic classify: ")) << foreground.terminal;
  EXPECT_EQ(left_on_the_last_line(foreground.terminal), "");
  EXPECT_EQ(foreground.standard_output, plain);
}

// Ctrl-C (SIGINT) or a SIGTERM while the line is shown takes it off before the process
// ends with the signal, so that the shell's prompt starts on a clean line; the file being
// written is left as it was, with no temporary file beside it.
TEST(ProgressLine, ASignalClearsTheLine) {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signal_number);
    const std::string directory =
        make_scratch_directory("progress-signal-" + std::to_string(signal_number));
    const std::string output = directory + "/out.jsonl";
    write_file(output, "as it was\n");
    Input input;
    input.chunks.push_back(kHeader);
    for (int i = 0; i < 50; ++i) input.chunks.push_back(grasp_rows(10));
    input.pause = std::chrono::milliseconds(50);
    input.signal_once_shown = signal_number;
    const TerminalRun run = run_on_terminal(
        {"classify", "--input", "-", "--input-format", "csv", "-o", output}, input, kAtOnce);
    EXPECT_EQ(run.exit_status, 128 + signal_number);
    EXPECT_TRUE(contains(run.terminal, "\riglic classify: ")) << run.terminal;
    EXPECT_TRUE(run.terminal.ends_with("\r\033[K")) << run.terminal;
    EXPECT_EQ(left_on_the_last_line(run.terminal), "");
    EXPECT_EQ(read_file(output), "as it was\n");
    const auto entries = std::filesystem::directory_iterator(directory);
    EXPECT_EQ(std::distance(std::filesystem::begin(entries), std::filesystem::end(entries)), 1);
  }
}

// A narrow terminal gets as much of the line as fits in whole fields, never a number cut
// short (at 20 columns, no "iglic classify: 1,8"), and a terminal too narrow for even the
// count gets nothing, rather than a line that wraps at every redraw.
TEST(ProgressLine, ANarrowTerminalGetsWholeFieldsOrNothing) {
  const std::string path = grasp_file("progress-narrow", 200000);
  Input narrow{path};
  narrow.columns = 20;
  const TerminalRun run = run_on_terminal({"classify", "--input", path}, narrow, kAtOnce);
  EXPECT_EQ(run.exit_status, 0);
  const std::regex drawn("\r([^\r\033]*)\033\\[K");
  const std::regex whole_fields(
      "((iglic )?classify: )?[0-9,]+ rows(, [0-9.]+( [kM])? rows/s(, [0-9]+%(, <?[0-9]+ s "
      "left)?)?)?");
  std::size_t draws = 0;
  for (auto match = std::sregex_iterator(run.terminal.begin(), run.terminal.end(), drawn);
       match != std::sregex_iterator(); ++match) {
    const std::string text = (*match)[1].str();
    if (text.empty()) continue;  // a clear
    ++draws;
    EXPECT_LT(text.size(), 20u) << text;
    EXPECT_TRUE(std::regex_match(text, whole_fields)) << text;
  }
  EXPECT_GT(draws, 1u);
  EXPECT_EQ(left_on_the_last_line(run.terminal), "");
  Input one_column{path};
  one_column.columns = 1;
  EXPECT_EQ(run_on_terminal({"classify", "--input", path}, one_column, kAtOnce).terminal, "");
}

}  // namespace
}  // namespace iglic::testing
