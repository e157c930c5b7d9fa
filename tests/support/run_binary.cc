#include "support/run_binary.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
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

ProcessResult run_iglic(const std::vector<std::string>& arguments,
                        const std::string& standard_input, const std::string& directory) {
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
  const std::string working_directory = directory.empty() ? source_root() : directory;
  posix_spawn_file_actions_addchdir_np(&actions, working_directory.c_str());

  std::vector<std::string> argv_storage{IGLIC_BINARY};
  argv_storage.insert(argv_storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& argument : argv_storage) argv.push_back(argument.data());
  argv.push_back(nullptr);

  pid_t pid = 0;
  const int spawn_error =
      posix_spawn(&pid, IGLIC_BINARY, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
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
  waitpid(pid, &status, 0);
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

}  // namespace iglic::testing
