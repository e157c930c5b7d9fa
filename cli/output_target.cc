#include "output_target.h"

#include <unistd.h>

#include <cstring>

#include "exit_status.h"
#include "messages.h"

namespace iglic::cli {

OutputTarget::OutputTarget(const std::optional<std::string>& path) {
  if (path && *path != "-") {
    file_ = std::make_unique<io::AtomicFile>(*path);
    name_ = *path;
  }
}

bool OutputTarget::open_failed() const {
  if (!file_ || file_->ok()) return false;
  print_error(file_->error());
  return true;
}

int OutputTarget::fd() const { return file_ ? file_->fd() : STDOUT_FILENO; }

int OutputTarget::finish(io::OutputSink& sink, bool complete, int status) {
  sink.flush();
  if (sink.failed()) {
    if (sink.pipe_closed() && !file_) return status;
    print_error("cannot write " + name_ + ": " + std::strerror(sink.write_errno()));
    return kFileError;
  }
  if (file_ && complete && !file_->commit()) {
    print_error(file_->error());
    return kFileError;
  }
  return status;
}

}  // namespace iglic::cli
