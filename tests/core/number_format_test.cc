#include "iglic/core/number_format.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace iglic {
namespace {

// What the data files promise: std::to_chars's shortest form, byte for byte.
std::string to_chars_shortest(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

std::string appended(double value) {
  std::string text;
  append_number(text, value);
  return text;
}

// The shortest digits may be found another way than std::to_chars's (Dragonbox, where the
// build has fmt), but they are laid out as std::to_chars lays them out: fixed or scientific,
// whichever is shorter, the exponent's sign and two digits at least. These are the cases
// where a layout goes wrong: every power of ten and its neighbours, where the notation
// switches; whole numbers past 2^53, whose fixed form has trailing zeros; the smallest and
// largest numbers of each kind, and those that are not finite (in messages); and many random bit patterns, which cover every exponent.
TEST(NumberFormat, DragonboxLayoutIsToCharsLayout) {
  std::vector<double> values = {0.0,
                                -0.0,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::lowest(),
                                std::numeric_limits<double>::epsilon(),
                                9007199254740992.0,
                                9007199254740993.0,
                                123456789012345680000.0,
                                1.5e16,
                                0.1,
                                0.7,
                                std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  for (int exponent = -325; exponent <= 309; ++exponent) {
    const double power = std::pow(10.0, exponent);
    for (const double value : {power, std::nextafter(power, 0.0),
                               std::nextafter(power, std::numeric_limits<double>::infinity()),
                               1.5 * power, 123456789.0 * power}) {
      if (std::isfinite(value)) values.push_back(value);
    }
  }
  for (double whole = 1e14; whole < 1e23; whole *= 3.7) values.push_back(std::round(whole));
  for (const double value : values) {
    ASSERT_EQ(appended(value), to_chars_shortest(value)) << to_chars_shortest(value);
    ASSERT_EQ(appended(-value), to_chars_shortest(-value)) << to_chars_shortest(-value);
  }

  std::mt19937_64 bits(20261221);
  int compared = 0;
  while (compared < 2'000'000) {
    const double value = std::bit_cast<double>(bits());
    ASSERT_EQ(appended(value), to_chars_shortest(value)) << to_chars_shortest(value);
    ++compared;
  }
  // Numbers as grasps have them: angles, ratios and forces of a few significant figures.
  std::uniform_real_distribution<double> everyday(-10.0, 10.0);
  for (int i = 0; i < 1'000'000; ++i) {
    const double value = everyday(bits);
    ASSERT_EQ(appended(value), to_chars_shortest(value)) << to_chars_shortest(value);
  }
}

}  // namespace
}  // namespace iglic
