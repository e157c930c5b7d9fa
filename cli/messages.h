#pragma once
// Messages to standard error, in the one form every subcommand uses: "iglic: ..." and
// "iglic: warning: ...", one line each.

#include <string_view>

namespace iglic::cli {

void print_error(std::string_view message);
void print_warning(std::string_view message);

}  // namespace iglic::cli
