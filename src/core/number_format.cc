#include "iglic/core/number_format.h"

#include <array>
#include <cassert>
#include <charconv>
#include <system_error>

namespace iglic {

void append_number(std::string& out, double value) {
  // A whole number below 10^5 in size is its digits: the shortest form, since the
  // exponent form takes at least 5 characters and a tie goes to the fixed form. Much of
  // what analyze writes is such numbers (the support contacts of a resting object), and
  // the integer conversion is several times cheaper. Zero goes the general way, for -0.
  constexpr double kLargestDigitsOnly = 99999.0;
  if (value != 0.0 && value >= -kLargestDigitsOnly && value <= kLargestDigitsOnly) {
    const auto whole = static_cast<int>(value);
    if (static_cast<double>(whole) == value) {
      std::array<char, 8> digits{};
      const auto result = std::to_chars(digits.data(), digits.data() + digits.size(), whole);
      out.append(digits.data(), result.ptr);
      return;
    }
  }
  std::array<char, 32> buffer{};  // the longest shortest form, -2.2250738585072014e-308, is 24
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  assert(result.ec == std::errc());
  out.append(buffer.data(), result.ptr);
}

void append_rounded_number(std::string& out, double value, int significant_digits) {
  std::array<char, 48> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, significant_digits);
  assert(result.ec == std::errc());
  out.append(buffer.data(), result.ptr);
}

std::string rounded_number(double value, int significant_digits) {
  std::string text;
  append_rounded_number(text, value, significant_digits);
  return text;
}

}  // namespace iglic
