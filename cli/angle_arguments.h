#pragma once
// Negative values for options. "--psi2 -pi/4" would read to CLI11 as the option --psi2
// followed by the short option -p; iglic joins such pairs into "--psi2=-pi/4" first, for the
// options whose values may start with a minus sign.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace iglic::cli {

/// argv with each `OPTION VALUE` pair, where OPTION is one of `options` and VALUE starts
/// with '-', joined into `OPTION=VALUE`, up to a "--", after which every argument is an
/// operand and kept as it is. argv[0] is kept as it is.
std::vector<std::string> join_negative_values(int argc, const char* const* argv,
                                              std::span<const std::string_view> options);

}  // namespace iglic::cli
