#pragma once
// What squeezing does to a grasp: the answer of the Initial Grasp Liftability Chart
// (docs/model.md, Fig. 5). An outcome is a value, not an error; every layer that counts,
// lists, colours or names outcomes iterates kAllOutcomes instead of spelling them out.

#include <array>
#include <cstddef>
#include <string_view>

namespace iglic {

/// What squeezing does to the object: the answer the chart gives.
enum class Outcome {
  slide,      ///< P outside the chart: no squeeze balances the fingers along the support.
  jam,        ///< n23 >= 0 and n24 >= 0: squeezing presses the object onto the support.
  break3,     ///< Contact 3 (left) breaks; the object rolls clockwise about contact 4.
  break4,     ///< Contact 4 (right) breaks; the object rolls counter-clockwise about 3.
  break34,    ///< Both break at once: in B3 and B4 with equal liftoff forces.
  break3or4,  ///< In B3 and B4, but tg_ratio is unknown, so which breaks first is too.
};

/// Every outcome, in declaration order: kAllOutcomes[i] has index i (outcome_index).
inline constexpr std::array kAllOutcomes{Outcome::slide,  Outcome::jam,     Outcome::break3,
                                         Outcome::break4, Outcome::break34, Outcome::break3or4};
inline constexpr std::size_t kOutcomeCount = kAllOutcomes.size();

/// The outcome's position in kAllOutcomes, for arrays indexed by outcome.
constexpr std::size_t outcome_index(Outcome outcome) {
  return static_cast<std::size_t>(outcome);
}

static_assert([] {
  for (std::size_t i = 0; i < kOutcomeCount; ++i) {
    if (outcome_index(kAllOutcomes[i]) != i) return false;
  }
  return true;
}(), "kAllOutcomes lists the outcomes in declaration order");

/// A count (or any value) per outcome, indexed by outcome_index.
template <class T>
using PerOutcome = std::array<T, kOutcomeCount>;

/// The outcome's name as iglic prints it everywhere (`slide`, `jam`, `break3`, ...).
std::string_view outcome_name(Outcome outcome);

/// True for the outcomes in which a support contact breaks (the object lifts).
constexpr bool lifts(Outcome outcome) {
  return outcome == Outcome::break3 || outcome == Outcome::break4 ||
         outcome == Outcome::break34 || outcome == Outcome::break3or4;
}

}  // namespace iglic
