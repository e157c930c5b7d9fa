#pragma once
// Sensitivity of a two-finger grasp to position errors (the paper's Section III: prefer
// grasps whose outcome survives small errors in where the fingers touch and where the
// weight acts), estimated by Monte Carlo. Each sample perturbs the placed object:
//   - each finger slides along the boundary by an independent normal displacement of
//     standard deviation `finger_position` (arc length, core/boundary_path.h); a finger
//     that crosses a vertex lands on the next edge and takes its inward normal;
//   - each finger's normal then turns by an independent normal angle of standard deviation
//     `normal_angle` (a surface-normal error). A turned normal that points out of the
//     object is still a push along that direction, and is classified as such;
//   - the centre of gravity moves by an isotropic two-dimensional normal of standard
//     deviation `centre_of_gravity` per axis.
// A sample whose finger slides onto (or across) the part of the boundary resting on the
// support, or whose weight leaves the span between contacts 3 and 4 (7), is `invalid`.
// Every other sample is labelled for the chart in closed form (two_finger_grasp.h,
// label_for_chart; fingers that do not oppose along x slide) and classified by (3)-(8).
//
// Determinism: sample i of object j with seed K draws its six normal deviates from its
// own counter-based stream, SplitMix64 seeded with a hash of (K, j, i), turned into
// uniform doubles and then normal deviates by the Box-Muller transform, in a fixed order
// (finger 0 and 1 displacements, finger 0 and 1 angles, centre of gravity x and y), drawn
// whatever the sigmas. So a sample's result depends on (K, j, i) alone, not on which
// thread computes it or in which order, and the standard library's distributions, whose
// algorithms are implementation-defined, are not used. (The transform uses std::log,
// std::sqrt, std::cos and std::sin, and the chart's closed forms use the C library's
// trigonometry as everywhere in iglic: builds against the same C library agree.)
//
// Estimates: the share of each outcome among all samples, with the Wilson score interval
// at 95% (z = 1.959963984540054, the 0.975 quantile of the standard normal); and c2*, the
// finger-2 force at which liftoff begins (8) in units of mg, at the 5th, 50th and 95th
// percentiles over the lifting samples (break3, break4, break34), by nearest rank: the
// p-th percentile of n values is the ceil(p n / 100)-th smallest.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "iglic/core/boundary_path.h"
#include "iglic/core/object.h"
#include "iglic/core/outcome.h"
#include "iglic/core/two_finger_grasp.h"

namespace iglic {

/// The standard deviations of the errors (see the file comment). Each finite and >= 0.
struct PositionErrorModel {
  double finger_position{};    ///< S: along the boundary, length units (arc length).
  double normal_angle{};       ///< A: of each finger's normal, radians.
  double centre_of_gravity{};  ///< C: of each coordinate of the weight's point, length units.
};

/// The outcomes a sample can have: the chart's (break3or4 cannot occur, the weight being
/// known) and `invalid`.
enum class SampleOutcome { slide, jam, break3, break4, break34, invalid };

inline constexpr std::array kAllSampleOutcomes{SampleOutcome::slide,  SampleOutcome::jam,
                                               SampleOutcome::break3, SampleOutcome::break4,
                                               SampleOutcome::break34, SampleOutcome::invalid};
inline constexpr std::size_t kSampleOutcomeCount = kAllSampleOutcomes.size();

constexpr std::size_t sample_outcome_index(SampleOutcome outcome) {
  return static_cast<std::size_t>(outcome);
}

/// A value per sample outcome, indexed by sample_outcome_index.
template <class T>
using PerSampleOutcome = std::array<T, kSampleOutcomeCount>;

/// `slide`, `jam`, `break3`, `break4`, `break34` as outcome_name spells them, and `invalid`.
std::string_view sample_outcome_name(SampleOutcome outcome);

/// The sample outcome of a chart outcome. Precondition: not break3or4.
SampleOutcome sample_outcome_of(Outcome outcome);

/// What one sample gave.
struct SampleResult {
  SampleOutcome outcome{SampleOutcome::invalid};
  /// c2* (8), units of mg, for a lifting outcome.
  std::optional<double> c2_star{};
};

/// The samples of one placed two-finger object: sample(i) perturbs it with the i-th
/// draws of its stream and classifies it. Immutable once made, so threads share it.
class PositionErrorSampler {
 public:
  /// Preconditions: `object` came from place_object and has exactly two fingers; every
  /// sigma of `model` is finite and >= 0. `object_index` tells the object's stream from
  /// the other objects' of a run with the same seed.
  PositionErrorSampler(const PlacedObject& object, const PositionErrorModel& model,
                       std::uint64_t seed, std::uint64_t object_index);

  /// Sample `index`: a pure function of the object, the model, the seed, the object's
  /// index and `index`.
  SampleResult sample(std::uint64_t index) const;

  /// The outcome without errors, as analyze reports it (analyze_two_fingers).
  Outcome nominal_outcome() const { return nominal_outcome_; }

 private:
  BoundaryPath path_;
  std::array<PlacedFinger, 2> fingers_{};
  std::array<double, 2> finger_arc_lengths_{};
  SupportedWeight support_{};
  double reach_{};
  PositionErrorModel model_{};
  std::uint64_t stream_key_{};
  Outcome nominal_outcome_{Outcome::slide};
};

/// Counts of sample outcomes and the lifting samples' c2* values, in sample order.
struct SampleTally {
  PerSampleOutcome<std::uint64_t> counts{};
  std::vector<double> lifting_c2_star{};  ///< Units of mg.

  std::uint64_t samples() const;
  void add(const SampleResult& result);
  /// Appends `later`, the tally of the samples that follow this one's.
  void append(const SampleTally& later);
};

/// The tally of samples first .. first + count - 1, appended to `tally` (cleared first),
/// so that a worker can keep its buffer from block to block.
void tally_samples(const PositionErrorSampler& sampler, std::uint64_t first, std::uint64_t count,
                   SampleTally& tally);

/// The critical value of the 95% Wilson interval: the 0.975 quantile of the standard normal.
inline constexpr double kWilsonZ95 = 1.959963984540054;

/// A proportion's 95% Wilson score interval, [low, high] within [0, 1].
struct ProportionInterval {
  double low{};
  double high{};
};

/// The Wilson score interval of `successes` out of `trials` at z = kWilsonZ95:
/// (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), with p = successes/trials;
/// low is exactly 0 where successes is 0 and high exactly 1 where it is `trials`.
/// Precondition: 0 <= successes <= trials, trials > 0.
ProportionInterval wilson_interval(std::uint64_t successes, std::uint64_t trials);

/// The p-th percentile of `values` by nearest rank (the ceil(p n / 100)-th smallest, the
/// smallest for p = 0); empty where there are no values. Reorders `values`.
/// Precondition: 0 <= percentile <= 100.
std::optional<double> nearest_rank_percentile(std::vector<double>& values, double percentile);

/// One outcome's part of the samples.
struct OutcomeShare {
  std::uint64_t count{};
  double share{};  ///< count / samples.
  ProportionInterval interval{};
};

/// What the samples of one object say.
struct RobustnessEstimate {
  std::uint64_t samples{};
  PerSampleOutcome<OutcomeShare> outcomes{};
  /// c2* over the lifting samples, units of mg; empty where no sample lifts.
  std::optional<double> c2_star_p5{};
  std::optional<double> c2_star_p50{};
  std::optional<double> c2_star_p95{};
};

/// The estimate from a tally of at least one sample. Reorders tally.lifting_c2_star.
RobustnessEstimate estimate_robustness(SampleTally& tally);

}  // namespace iglic
