#include "iglic/core/angles.h"

#include <gtest/gtest.h>

#include <cmath>

namespace iglic {
namespace {

// psi1 is reported in [0, 2pi): angles in range come back to the bit, others wrap.
TEST(NormalizeToZeroTwoPi, KeepsInRangeAnglesAndWrapsOthers) {
  EXPECT_EQ(normalize_to_zero_two_pi(kPi), kPi);
  EXPECT_EQ(normalize_to_zero_two_pi(0.0), 0.0);
  EXPECT_EQ(normalize_to_zero_two_pi(kTwoPi), 0.0);
  EXPECT_EQ(normalize_to_zero_two_pi(-kPi), kPi);
  EXPECT_NEAR(normalize_to_zero_two_pi(-kHalfPi), 3 * kHalfPi, 4e-16);
  EXPECT_NEAR(normalize_to_zero_two_pi(7 * kTwoPi + 1.0), 1.0, 1e-14);
}

// A tiny negative angle must not round up to 2pi, which is outside [0, 2pi).
TEST(NormalizeToZeroTwoPi, NeverReturnsTwoPi) {
  const double result = normalize_to_zero_two_pi(-1e-17);
  EXPECT_GE(result, 0.0);
  EXPECT_LT(result, kTwoPi);
}

// psi2 is reported in (-pi, pi]: -pi is the same direction as pi and reads as pi.
TEST(NormalizeToMinusPiPi, MapsMinusPiToPi) {
  EXPECT_EQ(normalize_to_minus_pi_pi(-kPi), kPi);
  EXPECT_EQ(normalize_to_minus_pi_pi(kPi), kPi);
  EXPECT_EQ(normalize_to_minus_pi_pi(-kPi / 4), -kPi / 4);
  EXPECT_NEAR(normalize_to_minus_pi_pi(kTwoPi - kPi / 4), -kPi / 4, 1e-15);
  EXPECT_NEAR(normalize_to_minus_pi_pi(3 * kHalfPi), -kHalfPi, 1e-15);
}

// Zero comes out as +0, never -0, so that it prints as "0" in every output format.
TEST(Normalize, ZeroIsPositive) {
  EXPECT_FALSE(std::signbit(normalize_to_zero_two_pi(-0.0)));
  EXPECT_FALSE(std::signbit(normalize_to_zero_two_pi(-kTwoPi)));
  EXPECT_FALSE(std::signbit(normalize_to_minus_pi_pi(-0.0)));
  EXPECT_FALSE(std::signbit(normalize_to_minus_pi_pi(-kTwoPi)));
}

}  // namespace
}  // namespace iglic
