#include "block_output.h"

#include <poll.h>

namespace iglic::cli {

std::function<bool()> wait_for_input_unless_stopped(int fd, const std::atomic<bool>& stopped) {
  return [fd, &stopped] {
    pollfd readable{fd, POLLIN, 0};
    constexpr int kCheckEveryMilliseconds = 20;
    while (!stopped.load()) {
      if (::poll(&readable, 1, kCheckEveryMilliseconds) != 0) return !stopped.load();
    }
    return false;
  };
}

}  // namespace iglic::cli
