#pragma once
// Numbers from text, independent of the locale (iglic/core/number_format.h writes them).
// Input accepts plain decimal numbers, and for angles the forms users write by hand:
// radians (-0.785), degrees (-45deg) and multiples of pi (-pi/4, 7pi/6, 7*pi/6, 0.5pi).

#include <string>
#include <string_view>

namespace iglic::io {

/// Why a text is not the number asked for.
enum class NumberTextError {
  none,
  malformed,         ///< Not of the accepted syntax.
  out_of_range,      ///< A number too large for a double (one too small reads as 0).
  division_by_zero,  ///< A multiple of pi divided by zero.
};

struct ParsedNumber {
  double value{};
  NumberTextError error{NumberTextError::none};
};

/// A plain decimal number: optional sign, digits, optional fraction and exponent. Spaces
/// and tabs around it are ignored. NaN and infinities are refused.
ParsedNumber parse_number(std::string_view text);

/// An angle in radians from radians, degrees (suffix `deg` or the degree sign) or a
/// multiple of pi (`pi` or the Greek letter, optionally times a number before it, written
/// with or without `*`, optionally divided by a number after it).
ParsedNumber parse_angle(std::string_view text);

/// A one-line explanation of why `text` was refused, quoting it:
/// `"abc" is not an angle (write radians as -0.785, degrees as -45deg, or pi as -pi/4)`.
std::string describe_number_error(std::string_view text, NumberTextError error, bool angle);

}  // namespace iglic::io
