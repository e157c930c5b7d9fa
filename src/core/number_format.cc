#include "iglic/core/number_format.h"

#include <array>
#include <cassert>
#include <charconv>
#include <system_error>

namespace iglic {

void append_number(std::string& out, double value) {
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
