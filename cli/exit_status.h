#pragma once
// iglic's exit statuses, the same for every subcommand (README, "Exit status").

namespace iglic::cli {

enum ExitStatus : int {
  kSuccess = 0,
  kUsageError = 1,    ///< The command line is wrong (unknown option, missing value, ...).
  kBadInputData = 2,  ///< A grasp value or an input record is not valid.
  kFileError = 3,     ///< A file cannot be read or written.
  kInternalError = 70,  ///< A bug in iglic (EX_SOFTWARE); please report it.
};

/// The statuses as every --help ends with them.
inline constexpr const char* kExitStatusHelp =
    "Exit status: 0 success, 1 usage error, 2 bad input data, 3 a file cannot be read or "
    "written.";

}  // namespace iglic::cli
