#include "iglic/io/number_text.h"

#include "iglic/core/number_format.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <numbers>

namespace iglic::io {
namespace {

constexpr double kPi = std::numbers::pi;

double angle(std::string_view text) {
  const ParsedNumber parsed = parse_angle(text);
  EXPECT_EQ(parsed.error, NumberTextError::none) << text;
  return parsed.value;
}

// Every form the classify contract lists, each the double a user would compute.
TEST(ParseAngle, AcceptsRadiansDegreesAndMultiplesOfPi) {
  EXPECT_EQ(angle("1.5"), 1.5);
  EXPECT_EQ(angle("-0.785"), -0.785);
  EXPECT_EQ(angle("1e-3"), 1e-3);
  EXPECT_EQ(angle("pi"), kPi);
  EXPECT_EQ(angle("-pi/4"), -kPi / 4);
  EXPECT_EQ(angle("7pi/6"), 7 * kPi / 6);
  EXPECT_EQ(angle("7*pi/6"), 7 * kPi / 6);
  EXPECT_EQ(angle("0.5pi"), 0.5 * kPi);
  EXPECT_EQ(angle("+pi/2"), kPi / 2);
  EXPECT_EQ(angle("180deg"), kPi);
  EXPECT_EQ(angle("-45deg"), -45 * (kPi / 180));
  EXPECT_EQ(angle("\xCF\x80/3"), kPi / 3);    // the Greek letter
  EXPECT_EQ(angle("90\xC2\xB0"), kPi / 2);    // the degree sign
  EXPECT_EQ(angle("  2pi  "), 2 * kPi);       // spaces around, as in a padded CSV cell
}

// The forms refused, and why.
TEST(ParseAngle, RefusesMalformedText) {
  for (const std::string_view text :
       {"", "abc", "pi pi", "pipi", "--1", "+-1", "1.5e", "nan", "inf", "-infinity", "NaN",
        "0x10", "pi/", "pi/-2", "deg", "1deg2", "1 deg", "7/6pi", "2**pi", "1,5", "pi*2"}) {
    EXPECT_EQ(parse_angle(text).error, NumberTextError::malformed) << '"' << text << '"';
  }
  EXPECT_EQ(parse_angle("pi/0").error, NumberTextError::division_by_zero);
  EXPECT_EQ(parse_angle("1e400").error, NumberTextError::out_of_range);
  EXPECT_EQ(parse_angle("1e308pi").error, NumberTextError::out_of_range);
}

// A number too small for a double reads as the nearest one, as JSON numbers do.
TEST(ParseNumber, UnderflowReadsAsTheNearestDouble) {
  EXPECT_EQ(parse_number("1e-400").error, NumberTextError::none);
  EXPECT_EQ(parse_number("1e-400").value, 0.0);
  EXPECT_EQ(parse_number("-3e-324").value, -5e-324);
  EXPECT_EQ(parse_angle("1e-400pi").value, 0.0);
}

// Denormal numbers are finite numbers, and are accepted.
TEST(ParseNumber, AcceptsDenormalsAndRefusesAngleSyntax) {
  EXPECT_EQ(parse_number("1e-310").value, 1e-310);
  EXPECT_EQ(parse_number("-0.75").value, -0.75);
  EXPECT_EQ(parse_number("pi").error, NumberTextError::malformed);
  EXPECT_EQ(parse_number("45deg").error, NumberTextError::malformed);
}

// The message quotes the text and, for angles, shows the accepted forms.
TEST(DescribeNumberError, QuotesTheTextAndShowsTheForms) {
  EXPECT_EQ(describe_number_error("abc", NumberTextError::malformed, true),
            "\"abc\" is not an angle (write radians as -0.785, degrees as -45deg, or a multiple "
            "of pi as -pi/4)");
  EXPECT_EQ(describe_number_error("x", NumberTextError::malformed, false),
            "\"x\" is not a number");
  EXPECT_EQ(describe_number_error("\x01\xff", NumberTextError::malformed, false),
            "\"\\x01\\xff\" is not a number");
}

// Numbers go out as the shortest text that reads back to the same double.
TEST(AppendNumber, RoundTripsExactly) {
  for (const double value : {kPi, -kPi / 4, 0.1, 1e-310, 11.656854249492383, -0.0, 1e300}) {
    std::string text;
    append_number(text, value);
    const ParsedNumber parsed = parse_number(text);
    EXPECT_EQ(parsed.value, value) << text;
    EXPECT_EQ(std::signbit(parsed.value), std::signbit(value));
  }
  std::string text;
  append_number(text, 0.7);
  EXPECT_EQ(text, "0.7");
}

// Whole numbers take a shortcut; it writes what std::to_chars' shortest form writes, for
// every whole number up to 10^5 in size and either side of that bound, and for -0.
TEST(AppendNumber, WholeNumbersAsTheShortestForm) {
  const auto shortest = [](double value) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
  };
  for (int i = -100010; i <= 100010; ++i) {
    std::string text;
    append_number(text, i);
    ASSERT_EQ(text, shortest(i));
  }
  for (const double value : {-0.0, 0.0, 99999.5, -99999.5, 1e5, 1e6, 0.5, -1.5}) {
    std::string text;
    append_number(text, value);
    EXPECT_EQ(text, shortest(value));
  }
}

}  // namespace
}  // namespace iglic::io
