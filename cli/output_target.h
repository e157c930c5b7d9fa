#pragma once
// Where a subcommand's output goes, and the one policy for finishing it: standard output
// ("-" or no path), or a file replaced only once the run is complete (io/atomic_file.h).
// A reader that closes the pipe early (`| head`) has all it wanted: the run ends quietly
// with the status it had. Any other write error (a full disk, a file-size limit) is exit
// status 3 and leaves an existing file as it was.

#include <memory>
#include <optional>
#include <string>

#include "iglic/io/atomic_file.h"
#include "iglic/io/streams.h"

namespace iglic::cli {

class OutputTarget {
 public:
  /// Standard output for no path or "-", else the temporary file for `path`: check
  /// open_failed() before any input is read, so an unwritable directory is reported first.
  explicit OutputTarget(const std::optional<std::string>& path);

  /// True (after printing why) when the file could not be created.
  bool open_failed() const;
  /// The descriptor to write to.
  int fd() const;

  /// Flushes `sink`, which writes to fd(), and, if the run is `complete`, puts the file in
  /// place. Returns the exit status to end with: `status`, or kFileError if writing or
  /// committing failed (after printing why).
  int finish(io::OutputSink& sink, bool complete, int status);

 private:
  std::unique_ptr<io::AtomicFile> file_;
  std::string name_{"standard output"};
};

}  // namespace iglic::cli
