#pragma once
// Angle conventions of the IGLIC (docs/model.md, "Conventions"): psi_i is the
// direction of contact i's inward unit normal, counter-clockwise from +x, meaningful modulo
// 2 pi. The chart shows finger 1 (region S) as psi1 in [0, 2pi) and finger 2 (region S')
// as psi2 in (-pi, pi], so both regions are intervals without a wrap-around.

#include <numbers>

namespace iglic {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kHalfPi = 0.5 * std::numbers::pi;

/// The angle reduced to [0, 2pi). Precondition: `radians` is finite.
double normalize_to_zero_two_pi(double radians);

/// The angle reduced to (-pi, pi]. Precondition: `radians` is finite.
double normalize_to_minus_pi_pi(double radians);

}  // namespace iglic
