#pragma once
// Output files that are never half-written: the data goes to a temporary file beside the
// target, which replaces the target by rename(2) only once it is complete. A run that fails
// or is interrupted (SIGINT, SIGTERM, SIGHUP) leaves an existing target as it was and
// removes its temporary file. A target that exists and is not a regular file (a device
// such as /dev/null, a FIFO) cannot be replaced that way and is written to directly; a
// symbolic link keeps pointing where it did, at the replaced file, and a replaced file
// keeps its permissions.

#include <string>

namespace iglic::io {

class AtomicFile {
 public:
  /// Creates the temporary file for `target_path`. Check ok() (and error()) after.
  explicit AtomicFile(std::string target_path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  bool ok() const { return fd_ >= 0; }
  /// The descriptor to write to.
  int fd() const { return fd_; }
  /// Why creating, writing or committing failed: `cannot write chart.png: No such file...`.
  const std::string& error() const { return error_; }

  /// Flushes to disk and renames over the target. Returns false (see error()) on failure.
  bool commit();

 private:
  std::string target_path_;    // as given, for messages
  std::string replaced_path_;  // the file renamed over: the target, or where its link points
  std::string temporary_path_;
  int fd_{-1};
  std::string error_;
};

/// Makes SIGINT, SIGTERM and SIGHUP remove the temporary file of a live AtomicFile before
/// the process ends with the signal's usual status. Call once, early in main.
void remove_temporary_files_on_signals();

}  // namespace iglic::io
