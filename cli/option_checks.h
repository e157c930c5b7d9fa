#pragma once
// Checks of option values as CLI11 validators, worded as iglic's other messages are: a
// refused value is quoted and the accepted ones named, numbers written as a person writes
// them ("200 to 10000"). None adds to the type name --help shows: each option's help text
// says what it accepts, from the same constants (range_text, choice_text).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace iglic::cli {

/// `items` as a sentence lists them: "a, b or c" for `last_joint` "or", "a and b" for "and".
std::string list_text(const std::vector<std::string>& items, std::string_view last_joint);

/// "png, svg or pdf".
std::string choice_text(const std::vector<std::string>& choices);

/// "200 to 10000".
std::string range_text(double smallest, double largest);

/// Accepts one of `choices`: `"gif" is not one of png, svg or pdf`.
CLI::Validator one_of(std::vector<std::string> choices);

/// Accepts a number, as iglic reads numbers (io/number_text.h), from `smallest` to
/// `largest`: `150 must be from 200 to 10000`.
CLI::Validator number_from(double smallest, double largest);

/// Accepts any finite number, as iglic reads numbers; the range is checked by the run.
CLI::Validator any_number();

/// Accepts a whole number from `smallest` to `largest`.
CLI::Validator whole_number_from(std::size_t smallest, std::size_t largest);

}  // namespace iglic::cli
