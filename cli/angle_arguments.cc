#include "angle_arguments.h"

#include <algorithm>

namespace iglic::cli {

std::vector<std::string> join_negative_values(int argc, const char* const* argv,
                                              std::span<const std::string_view> options) {
  std::vector<std::string> arguments;
  for (int i = 0; i < argc; ++i) {
    const std::string_view argument = argv[i];
    if (i > 0 && argument == "--") {
      // What follows "--" is operands only, each kept as it was written.
      arguments.insert(arguments.end(), argv + i, argv + argc);
      break;
    }
    const bool takes_value =
        std::find(options.begin(), options.end(), argument) != options.end();
    if (i > 0 && takes_value && i + 1 < argc && argv[i + 1][0] == '-' && argv[i + 1][1] != '-') {
      arguments.push_back(std::string(argument) + "=" + argv[i + 1]);
      ++i;
    } else {
      arguments.emplace_back(argument);
    }
  }
  return arguments;
}

}  // namespace iglic::cli
