#include "iglic/core/angles.h"

#include <cassert>
#include <cmath>

namespace iglic {

double normalize_to_zero_two_pi(double radians) {
  assert(std::isfinite(radians));
  // fmod is exact, so an angle already in range comes back unchanged to the last bit.
  double reduced = std::fmod(radians, kTwoPi);
  if (reduced < 0.0) reduced += kTwoPi;
  // -1e-17 + 2pi rounds to 2pi itself, which is outside the half-open interval.
  if (reduced >= kTwoPi) reduced = 0.0;
  return reduced + 0.0;  // -0 (from -0 or -2pi) is the angle 0, and prints as 0
}

double normalize_to_minus_pi_pi(double radians) {
  assert(std::isfinite(radians));
  // remainder is exact and lands in [-pi, pi]; the closed end -pi is the same angle as pi.
  double reduced = std::remainder(radians, kTwoPi);
  if (reduced <= -kPi) reduced += kTwoPi;
  return reduced + 0.0;  // -0 is the angle 0, and prints as 0
}

}  // namespace iglic
