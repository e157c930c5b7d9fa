#pragma once
// Numbers as text, independent of the locale: the one place where iglic turns a double
// into digits, for data files, messages and figures alike. The shortest form is
// std::to_chars's, byte for byte (found with Dragonbox where the build has fmt).

#include <string>

namespace iglic {

/// Appends the shortest decimal form of a finite `value` that reads back as the same double
/// (-0 prints as "-0"), so data round-trips exactly.
void append_number(std::string& out, double value);

/// Appends `value` with at most `significant_digits` significant digits, for text meant
/// to be read by people.
void append_rounded_number(std::string& out, double value, int significant_digits);

/// `value` as append_rounded_number writes it, for sentences that quote numbers.
std::string rounded_number(double value, int significant_digits);

}  // namespace iglic
