#include "iglic/io/number_text.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include "iglic/core/angles.h"
#include "iglic/io/text_quote.h"

namespace iglic::io {
namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

bool starts_with_digit_or_point(std::string_view text) {
  return !text.empty() && ((text.front() >= '0' && text.front() <= '9') || text.front() == '.');
}

// An unsigned decimal at the start of `text`; advances past it. from_chars alone would also
// take "inf", "nan" and hexadecimal-looking prefixes, which are not ours to accept.
NumberTextError take_unsigned_decimal(std::string_view& text, double& value) {
  if (!starts_with_digit_or_point(text)) return NumberTextError::malformed;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value,
                                            std::chars_format::general);
  if (error == std::errc::result_out_of_range) {
    // from_chars refuses underflow (1e-400) as it refuses overflow. A number too small for
    // a double is the nearest double, 0 or a denormal, as the JSON reader takes it too; only
    // overflow is an error. strtod rounds the same token the C way (the "C" locale: iglic
    // never sets another).
    const std::string token(text.data(), end);
    value = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(value)) return NumberTextError::out_of_range;
  } else if (error != std::errc{}) {
    return NumberTextError::malformed;
  }
  text.remove_prefix(static_cast<std::size_t>(end - text.data()));
  return NumberTextError::none;
}

bool take_sign(std::string_view& text) {
  if (!text.empty() && (text.front() == '-' || text.front() == '+')) {
    const bool negative = text.front() == '-';
    text.remove_prefix(1);
    return negative;
  }
  return false;
}

bool take_prefix(std::string_view& text, std::string_view prefix) {
  if (!text.starts_with(prefix)) return false;
  text.remove_prefix(prefix.size());
  return true;
}

bool take_pi(std::string_view& text) {
  return take_prefix(text, "pi") || take_prefix(text, "\xCF\x80");  // U+03C0
}

ParsedNumber finite_or_error(double value) {
  if (!std::isfinite(value)) return {0.0, NumberTextError::out_of_range};
  return {value, NumberTextError::none};
}

}  // namespace

ParsedNumber parse_number(std::string_view text) {
  text = trim(text);
  const bool negative = take_sign(text);
  double magnitude = 0.0;
  if (const NumberTextError error = take_unsigned_decimal(text, magnitude);
      error != NumberTextError::none) {
    return {0.0, error};
  }
  if (!text.empty()) return {0.0, NumberTextError::malformed};
  return finite_or_error(negative ? -magnitude : magnitude);
}

ParsedNumber parse_angle(std::string_view text) {
  text = trim(text);
  const bool negative = take_sign(text);
  double coefficient = 1.0;
  if (!take_pi(text)) {
    if (const NumberTextError error = take_unsigned_decimal(text, coefficient);
        error != NumberTextError::none) {
      return {0.0, error};
    }
    if (text.empty()) return finite_or_error(negative ? -coefficient : coefficient);
    if (take_prefix(text, "deg") || take_prefix(text, "\xC2\xB0")) {  // U+00B0
      if (!text.empty()) return {0.0, NumberTextError::malformed};
      const double radians = coefficient * (kPi / 180.0);
      return finite_or_error(negative ? -radians : radians);
    }
    take_prefix(text, "*");
    if (!take_pi(text)) return {0.0, NumberTextError::malformed};
  }
  double divisor = 1.0;
  if (take_prefix(text, "/")) {
    if (const NumberTextError error = take_unsigned_decimal(text, divisor);
        error != NumberTextError::none) {
      return {0.0, error};
    }
    if (divisor == 0.0) return {0.0, NumberTextError::division_by_zero};
  }
  if (!text.empty()) return {0.0, NumberTextError::malformed};
  // Multiply before dividing so that 7pi/6 and pi/4 equal the doubles 7 * pi / 6 and
  // pi / 4 that a C or Python user would compute.
  const double radians = coefficient * kPi / divisor;
  return finite_or_error(negative ? -radians : radians);
}

std::string describe_number_error(std::string_view text, NumberTextError error, bool angle) {
  std::string message = quote_for_message(text);
  message += ' ';
  switch (error) {
    case NumberTextError::out_of_range:
      message.append("is out of the range of a finite double");
      break;
    case NumberTextError::division_by_zero:
      message.append("divides by zero");
      break;
    case NumberTextError::malformed:
    case NumberTextError::none:
      if (angle) {
        message.append(
            "is not an angle (write radians as -0.785, degrees as -45deg, or a multiple of pi "
            "as -pi/4)");
      } else {
        message.append("is not a number");
      }
      break;
  }
  return message;
}

}  // namespace iglic::io
