#include "iglic/core/number_format.h"

#include <array>
#include <bit>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <system_error>

#if IGLIC_DRAGONBOX
#include <fmt/format.h>
#endif

namespace iglic {

namespace {

#if IGLIC_DRAGONBOX
// "00" to "99", for writing digits two at a time.
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> pairs{};
  for (std::size_t i = 0; i < 100; ++i) {
    pairs[2 * i] = static_cast<char>('0' + i / 10);
    pairs[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return pairs;
}();

// 10^0 to 10^19, for counting digits.
constexpr std::array<std::uint64_t, 20> kPowersOfTen = [] {
  std::array<std::uint64_t, 20> powers{};
  std::uint64_t power = 1;
  for (std::uint64_t& entry : powers) {
    entry = power;
    power *= 10;
  }
  return powers;
}();

// The number of decimal digits of `value`, at least 1: from its bit length (1233/4096 is
// just above log10(2)), without a loop.
int digit_count(std::uint64_t value) {
  const int bits = 64 - std::countl_zero(value | 1);
  const int guess = (bits * 1233) >> 12;  // the digits of 2^bits - 1, or one fewer
  return guess + (value >= kPowersOfTen[static_cast<std::size_t>(guess)] ? 1 : 0);
}

// Writes the digits of `value` in front of `end`, four at a time and in 32 bits: a
// shortest significand has up to 17 digits, and dividing it down by 100 in 64 bits, as
// std::to_chars for integers does, is a chain of as many multiplications, which costs as
// much again as finding the digits.
void write_digits(char* end, std::uint64_t value) {
  const auto write_four = [](char* at, std::uint32_t four) {  // four < 10000, all four
    std::memcpy(at, kDigitPairs.data() + 2 * (four / 100), 2);
    std::memcpy(at + 2, kDigitPairs.data() + 2 * (four % 100), 2);
  };
  while (value >= 100'000'000) {
    const auto eight = static_cast<std::uint32_t>(value % 100'000'000);
    value /= 100'000'000;
    end -= 8;
    write_four(end, eight / 10000);
    write_four(end + 4, eight % 10000);
  }
  auto rest = static_cast<std::uint32_t>(value);
  while (rest >= 100) {
    end -= 2;
    std::memcpy(end, kDigitPairs.data() + 2 * (rest % 100), 2);
    rest /= 100;
  }
  if (rest >= 10) {
    std::memcpy(end - 2, kDigitPairs.data() + 2 * rest, 2);
  } else {
    *(end - 1) = static_cast<char>('0' + rest);
  }
}

// The shortest digits that read back as `value`, by Dragonbox (fmt's), laid out exactly as
// std::to_chars lays out its shortest form: fixed notation or scientific, whichever is
// shorter, a tie going to fixed; the exponent signed and of at least two digits. Dragonbox
// and std::to_chars find the same digits (both give the shortest correctly rounded
// decimal, the nearest where several are as short); Dragonbox takes about two thirds of the
// instructions, and formatting numbers is most of what a batch run does. The test
// NumberFormat.DragonboxLayoutIsToCharsLayout checks the bytes against std::to_chars.
char* write_shortest(char* out, double value) {
  if (value == 0.0) {
    if (std::signbit(value)) *out++ = '-';
    *out++ = '0';
    return out;
  }
  // Not a number and the infinities (in messages, never in data) are std::to_chars's.
  if (!std::isfinite(value)) return std::to_chars(out, out + 32, value).ptr;
  const auto decimal = fmt::detail::dragonbox::to_decimal(value);
  std::array<char, 20> digits;  // NOLINT: written before it is read
  const int count = digit_count(decimal.significand);
  write_digits(digits.data() + count, decimal.significand);
  const int exponent = decimal.exponent;  // value = digits x 10^exponent
  const int scientific_exponent = exponent + count - 1;
  const int exponent_digits = std::abs(scientific_exponent) >= 100 ? 3 : 2;
  const int scientific_length = count + (count > 1 ? 1 : 0) + 2 + exponent_digits;
  const int fixed_length = exponent >= 0           ? count + exponent
                           : count + exponent > 0 ? count + 1
                                                  : 2 - exponent;
  const bool fixed = fixed_length <= scientific_length;
  if (fixed && exponent > 0) {
    // A whole number whose shortest digits end before the point, 123456789012345680000
    // say: std::to_chars writes its exact value, 123456789012345683968, as printf's %.0f
    // would. Rare (whole numbers of 6 to 22 digits with trailing zeros), so left to it.
    return std::to_chars(out, out + 32, value).ptr;
  }
  if (value < 0) *out++ = '-';
  if (fixed) {
    if (exponent == 0) {
      std::memcpy(out, digits.data(), static_cast<std::size_t>(count));
      return out + count;
    }
    const int whole = count + exponent;  // digits before the point
    if (whole > 0) {
      std::memcpy(out, digits.data(), static_cast<std::size_t>(whole));
      out += whole;
      *out++ = '.';
      std::memcpy(out, digits.data() + whole, static_cast<std::size_t>(count - whole));
      return out + (count - whole);
    }
    *out++ = '0';
    *out++ = '.';
    std::memset(out, '0', static_cast<std::size_t>(-whole));
    out += -whole;
    std::memcpy(out, digits.data(), static_cast<std::size_t>(count));
    return out + count;
  }
  *out++ = digits[0];
  if (count > 1) {
    *out++ = '.';
    std::memcpy(out, digits.data() + 1, static_cast<std::size_t>(count - 1));
    out += count - 1;
  }
  *out++ = 'e';
  *out++ = scientific_exponent < 0 ? '-' : '+';
  const int magnitude = std::abs(scientific_exponent);
  if (magnitude >= 100) *out++ = static_cast<char>('0' + magnitude / 100);
  *out++ = static_cast<char>('0' + magnitude / 10 % 10);
  *out++ = static_cast<char>('0' + magnitude % 10);
  return out;
}
#else
char* write_shortest(char* out, double value) {
  const auto result = std::to_chars(out, out + 32, value);
  assert(result.ec == std::errc());
  return result.ptr;
}
#endif

}  // namespace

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
  // Written in place: the longest shortest form, -2.2250738585072014e-308, is 24 bytes.
  const std::size_t size = out.size();
  out.resize(size + 32);
  char* const end = write_shortest(out.data() + size, value);
  out.resize(static_cast<std::size_t>(end - out.data()));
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
