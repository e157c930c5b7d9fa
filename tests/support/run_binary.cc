#include "support/run_binary.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace iglic::testing {

std::string source_root() { return IGLIC_SOURCE_DIR; }

std::string make_scratch_directory(const std::string& test_name) {
  const std::filesystem::path directory =
      std::filesystem::path(IGLIC_TEST_SCRATCH_DIR) / test_name;
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory.string();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

int run_shell(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  char buffer[4096];
  std::size_t read = 0;
  while ((read = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, read);
  return ::pclose(pipe);
}

std::string read_file(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream content;
  content << stream.rdbuf();
  return content.str();
}

void write_file(const std::string& path, const std::string& content) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream << content;
}

TextInput::TextInput(std::string_view text) : file_(std::tmpfile()) {
  if (file_ == nullptr) throw std::runtime_error("cannot create a temporary file");
  std::fwrite(text.data(), 1, text.size(), file_);
  std::fflush(file_);
  std::rewind(file_);
}

TextInput::~TextInput() { std::fclose(file_); }

int TextInput::fd() const { return fileno(file_); }

namespace {

// Starts iglic with `arguments` from `directory` (the source root when empty), its standard
// streams arranged by `actions`, which it then destroys. Returns posix_spawn's error.
int spawn_iglic(const std::vector<std::string>& arguments, const std::string& directory,
                posix_spawn_file_actions_t& actions, pid_t& pid) {
  const std::string working_directory = directory.empty() ? source_root() : directory;
  posix_spawn_file_actions_addchdir_np(&actions, working_directory.c_str());
  std::vector<std::string> argv_storage{IGLIC_BINARY};
  argv_storage.insert(argv_storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& argument : argv_storage) argv.push_back(argument.data());
  argv.push_back(nullptr);
  const int error = posix_spawn(&pid, IGLIC_BINARY, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error;
}

}  // namespace

ProcessResult run_iglic(const std::vector<std::string>& arguments,
                        const std::string& standard_input, const std::string& directory) {
  // iglic may exit before reading all its input (a usage error); writing on must then fail
  // with EPIPE, handled below, instead of killing the test with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  int in_pipe[2], out_pipe[2], err_pipe[2];
  if (pipe(in_pipe) != 0 || pipe(out_pipe) != 0 || pipe(err_pipe) != 0) {
    throw std::runtime_error("pipe failed");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  for (const int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0],
                       err_pipe[1]}) {
    posix_spawn_file_actions_addclose(&actions, fd);
  }
  pid_t pid = 0;
  const int spawn_error = spawn_iglic(arguments, directory, actions, pid);
  close(in_pipe[0]);
  close(out_pipe[1]);
  close(err_pipe[1]);
  if (spawn_error != 0) throw std::runtime_error("cannot start " IGLIC_BINARY);

  // Feed standard input and drain both outputs together, so no pipe fills and blocks.
  ProcessResult result;
  std::size_t fed = 0;
  int input_fd = in_pipe[1];
  if (standard_input.empty()) {
    close(input_fd);
    input_fd = -1;
  } else {
    fcntl(input_fd, F_SETFL, O_NONBLOCK);
  }
  bool out_open = true, err_open = true;
  char buffer[1 << 16];
  while (out_open || err_open || input_fd >= 0) {
    pollfd fds[3] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}, {input_fd, POLLOUT, 0}};
    if (!out_open) fds[0].fd = -1;
    if (!err_open) fds[1].fd = -1;
    if (poll(fds, 3, -1) < 0 && errno != EINTR) break;
    for (int k = 0; k < 2; ++k) {
      if (fds[k].revents == 0) continue;
      const ssize_t count = read(fds[k].fd, buffer, sizeof buffer);
      if (count <= 0) {
        (k == 0 ? out_open : err_open) = false;
      } else {
        (k == 0 ? result.standard_output : result.standard_error).append(buffer,
                                                                          static_cast<std::size_t>(count));
      }
    }
    if (input_fd >= 0 && fds[2].revents != 0) {
      const ssize_t count =
          write(input_fd, standard_input.data() + fed, standard_input.size() - fed);
      if (count > 0) fed += static_cast<std::size_t>(count);
      if (count < 0 && errno != EAGAIN) fed = standard_input.size();  // reader has gone
      if (fed == standard_input.size()) {
        close(input_fd);
        input_fd = -1;
      }
    }
  }
  close(out_pipe[0]);
  close(err_pipe[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.peak_resident_kib = usage.ru_maxrss;
  for (const char c : result.standard_output) result.standard_output_lines += c == '\n';
  return result;
}

IglicProcess::IglicProcess(const std::vector<std::string>& arguments, const Options& options)
    : count_output_only_(options.count_output_only) {
  std::signal(SIGPIPE, SIG_IGN);
  // Ignored signals stay ignored across exec, so iglic sees EFBIG rather than dying.
  if (options.file_size_limit) std::signal(SIGXFSZ, SIG_IGN);
  int in_pipe[2], out_pipe[2], err_pipe[2];
  if (pipe2(in_pipe, O_CLOEXEC) != 0 || pipe2(out_pipe, O_CLOEXEC) != 0 ||
      pipe2(err_pipe, O_CLOEXEC) != 0) {
    throw std::runtime_error("pipe failed");
  }
  int output_file = -1;
  if (!options.standard_output_path.empty()) {
    output_file = open(options.standard_output_path.c_str(),
                       O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (output_file < 0) throw std::runtime_error("cannot open " + options.standard_output_path);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, output_file >= 0 ? output_file : out_pipe[1],
                                   STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  const int spawn_error = spawn_iglic(arguments, options.directory, actions, pid_);
  close(in_pipe[0]);
  close(out_pipe[1]);
  close(err_pipe[1]);
  if (output_file >= 0) close(output_file);
  input_fd_ = in_pipe[1];
  output_fd_ = out_pipe[0];
  error_fd_ = err_pipe[0];
  if (output_file >= 0) {  // nothing will come through the pipe
    close(output_fd_);
    output_fd_ = -1;
  }
  if (spawn_error != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " IGLIC_BINARY);
  }
  if (options.file_size_limit) {
    const rlimit limit{*options.file_size_limit, *options.file_size_limit};
    if (prlimit(pid_, RLIMIT_FSIZE, &limit, nullptr) != 0) {
      throw std::runtime_error("cannot limit the file size");
    }
  }
  fcntl(input_fd_, F_SETFL, O_NONBLOCK);
}

IglicProcess::~IglicProcess() {
  for (const int fd : {input_fd_, output_fd_, error_fd_}) {
    if (fd >= 0) close(fd);
  }
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

void IglicProcess::read_from(int& fd, bool is_output) {
  char buffer[1 << 16];
  const ssize_t count = read(fd, buffer, sizeof buffer);
  if (count < 0 && errno == EINTR) return;
  if (count <= 0) {
    close(fd);
    fd = -1;
    return;
  }
  const auto size = static_cast<std::size_t>(count);
  if (!is_output) {
    result_.standard_error.append(buffer, size);
    return;
  }
  for (std::size_t i = 0; i < size; ++i) result_.standard_output_lines += buffer[i] == '\n';
  if (!count_output_only_) result_.standard_output.append(buffer, size);
}

// Reads whatever the outputs have ready; with `block`, waits until one of them has some.
void IglicProcess::read_ready(bool block) {
  pollfd fds[2] = {{output_fd_, POLLIN, 0}, {error_fd_, POLLIN, 0}};
  if (poll(fds, 2, block ? -1 : 0) <= 0) return;
  if (fds[0].revents != 0) read_from(output_fd_, true);
  if (fds[1].revents != 0) read_from(error_fd_, false);
}

bool IglicProcess::write_input(std::string_view data) {
  while (!data.empty()) {
    if (input_fd_ < 0) return false;
    pollfd fds[3] = {{input_fd_, POLLOUT, 0}, {output_fd_, POLLIN, 0}, {error_fd_, POLLIN, 0}};
    if (poll(fds, 3, -1) < 0) continue;
    if (fds[0].revents != 0) {
      const ssize_t count = write(input_fd_, data.data(), data.size());
      if (count > 0) {
        data.remove_prefix(static_cast<std::size_t>(count));
      } else if (count < 0 && errno != EAGAIN && errno != EINTR) {
        close_input();  // iglic has closed its standard input
        return false;
      }
    }
    if (fds[1].revents != 0) read_from(output_fd_, true);
    if (fds[2].revents != 0) read_from(error_fd_, false);
  }
  return true;
}

void IglicProcess::close_input() {
  if (input_fd_ >= 0) close(input_fd_);
  input_fd_ = -1;
}

std::optional<std::string> IglicProcess::read_output_line() {
  while (true) {
    const std::size_t newline = result_.standard_output.find('\n', line_start_);
    if (newline != std::string::npos) {
      std::string line = result_.standard_output.substr(line_start_, newline - line_start_);
      line_start_ = newline + 1;
      return line;
    }
    if (output_fd_ < 0) return std::nullopt;
    read_ready(true);
  }
}

void IglicProcess::close_output() {
  if (output_fd_ >= 0) close(output_fd_);
  output_fd_ = -1;
}

void IglicProcess::send_signal(int signal_number) { kill(pid_, signal_number); }

ProcessResult IglicProcess::wait() {
  close_input();
  while (output_fd_ >= 0 || error_fd_ >= 0) read_ready(true);
  int status = 0;
  rusage usage{};
  wait4(pid_, &status, 0, &usage);
  pid_ = -1;
  result_.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result_.peak_resident_kib = usage.ru_maxrss;
  return result_;
}

}  // namespace iglic::testing
