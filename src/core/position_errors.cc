#include "iglic/core/position_errors.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "iglic/core/angles.h"
#include "iglic/core/liftability.h"

namespace iglic {
namespace {

constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;

// SplitMix64's output function (Steele, Lea and Flood, "Fast splittable pseudorandom
// number generators", OOPSLA 2014): a bijection of 64-bit words that scrambles every bit.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// A SplitMix64 stream from `state`: its k-th word is mix64(state + (k + 1) gamma), so any
// word of any sample's stream is computed without the ones before it.
class SampleStream {
 public:
  explicit SampleStream(std::uint64_t state) : state_(state) {}
  std::uint64_t next() {
    state_ += kGoldenGamma;
    return mix64(state_);
  }
  // 53 random bits as a double in (0, 1], whose logarithm is finite.
  double uniform_open_at_zero() { return static_cast<double>((next() >> 11) + 1) * 0x1.0p-53; }
  // 53 random bits as a double in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

struct NormalPair {
  double first{};
  double second{};
};

// Two independent standard normal deviates by the Box-Muller transform.
NormalPair standard_normal_pair(SampleStream& stream) {
  const double radius = std::sqrt(-2.0 * std::log(stream.uniform_open_at_zero()));
  const double turn = kTwoPi * stream.uniform();
  return {radius * std::cos(turn), radius * std::sin(turn)};
}

}  // namespace

std::string_view sample_outcome_name(SampleOutcome outcome) {
  switch (outcome) {
    case SampleOutcome::slide: return outcome_name(Outcome::slide);
    case SampleOutcome::jam: return outcome_name(Outcome::jam);
    case SampleOutcome::break3: return outcome_name(Outcome::break3);
    case SampleOutcome::break4: return outcome_name(Outcome::break4);
    case SampleOutcome::break34: return outcome_name(Outcome::break34);
    case SampleOutcome::invalid: return "invalid";
  }
  return "invalid";
}

SampleOutcome sample_outcome_of(Outcome outcome) {
  switch (outcome) {
    case Outcome::slide: return SampleOutcome::slide;
    case Outcome::jam: return SampleOutcome::jam;
    case Outcome::break3: return SampleOutcome::break3;
    case Outcome::break4: return SampleOutcome::break4;
    case Outcome::break34: return SampleOutcome::break34;
    case Outcome::break3or4: break;
  }
  assert(false && "a known weight decides break3 against break4");
  return SampleOutcome::invalid;
}

PositionErrorSampler::PositionErrorSampler(const PlacedObject& object,
                                           const PositionErrorModel& model, std::uint64_t seed,
                                           std::uint64_t object_index)
    : path_(object),
      support_{object.contact_3, object.contact_4, object.centre_of_gravity},
      reach_(object.reach),
      model_(model),
      stream_key_(mix64(mix64(seed + kGoldenGamma) + object_index)),
      nominal_outcome_(outcome_of(analyze_two_fingers(object, 0, 1))) {
  assert(object.fingers.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    fingers_[k] = object.fingers[k];
    fingers_[k].name.clear();  // not needed, and a sample copies nothing
    finger_arc_lengths_[k] = path_.arc_length(fingers_[k]);
  }
}

SampleResult PositionErrorSampler::sample(std::uint64_t index) const {
  SampleStream stream(mix64(stream_key_ + mix64(index)));
  // Every deviate is drawn whatever the sigmas, in a fixed order, so that sample i uses
  // the same draws under any model: a sigma of 0 leaves its quantity exactly as placed.
  const NormalPair displacement = standard_normal_pair(stream);
  const NormalPair turn = standard_normal_pair(stream);
  const NormalPair weight_shift = standard_normal_pair(stream);
  const std::array<double, 2> distances{model_.finger_position * displacement.first,
                                        model_.finger_position * displacement.second};
  const std::array<double, 2> turns{model_.normal_angle * turn.first,
                                    model_.normal_angle * turn.second};

  std::array<FingerContact, 2> contacts{};
  for (std::size_t k = 0; k < 2; ++k) {
    if (!path_.slide_stays_reachable(finger_arc_lengths_[k], distances[k])) return {};
    const BoundaryLocation landed = path_.slide(fingers_[k], distances[k]);
    contacts[k] = {landed.point, landed.normal_angle + turns[k]};
  }
  SupportedWeight support = support_;
  support.centre_of_gravity.x += model_.centre_of_gravity * weight_shift.first;
  support.centre_of_gravity.y += model_.centre_of_gravity * weight_shift.second;
  // Inequality (7) with place_object's margin: the weight strictly between contacts 3 and 4.
  const double weight_x = support.centre_of_gravity.x;
  if (!(weight_x - support.contact_3.x > reach_ && support.contact_4.x - weight_x > reach_)) {
    return {};
  }
  const std::optional<ChartLabelling> labelling = label_for_chart(contacts, support);
  if (!labelling) return {SampleOutcome::slide, std::nullopt};
  const LiftabilityResult result = classify(labelling->configuration);
  return {sample_outcome_of(result.outcome), result.c2_star};
}

std::uint64_t SampleTally::samples() const {
  std::uint64_t total = 0;
  for (const std::uint64_t count : counts) total += count;
  return total;
}

void SampleTally::add(const SampleResult& result) {
  ++counts[sample_outcome_index(result.outcome)];
  if (result.c2_star) lifting_c2_star.push_back(*result.c2_star);
}

void SampleTally::append(const SampleTally& later) {
  for (std::size_t i = 0; i < kSampleOutcomeCount; ++i) counts[i] += later.counts[i];
  lifting_c2_star.insert(lifting_c2_star.end(), later.lifting_c2_star.begin(),
                         later.lifting_c2_star.end());
}

void tally_samples(const PositionErrorSampler& sampler, std::uint64_t first, std::uint64_t count,
                   SampleTally& tally) {
  tally.counts = {};
  tally.lifting_c2_star.clear();
  for (std::uint64_t i = first; i < first + count; ++i) tally.add(sampler.sample(i));
}

ProportionInterval wilson_interval(std::uint64_t successes, std::uint64_t trials) {
  assert(trials > 0 && successes <= trials);
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = kWilsonZ95 * kWilsonZ95;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half_width =
      kWilsonZ95 * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  // At the ends the two terms are equal in exact arithmetic; rounding must not leave the
  // interval a hair off 0 or 1.
  const double low = successes == 0 ? 0.0 : std::max(0.0, centre - half_width);
  const double high = successes == trials ? 1.0 : std::min(1.0, centre + half_width);
  return {low, high};
}

namespace {

// The 0-based position of the p-th percentile's value among n > 0 sorted values.
std::size_t nearest_rank_position(std::size_t n, double percentile) {
  assert(percentile >= 0.0 && percentile <= 100.0 && n > 0);
  // p n is exact (n < 2^53); where it is not a multiple of 100 the quotient is at least
  // 0.01 from an integer, far beyond its rounding, so the ceiling is the exact rank.
  const auto rank =
      static_cast<std::size_t>(std::ceil(percentile * static_cast<double>(n) / 100.0));
  return rank == 0 ? 0 : std::min(rank, n) - 1;
}

}  // namespace

std::optional<double> nearest_rank_percentile(std::vector<double>& values, double percentile) {
  if (values.empty()) return std::nullopt;
  const std::size_t k = nearest_rank_position(values.size(), percentile);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

RobustnessEstimate estimate_robustness(SampleTally& tally) {
  RobustnessEstimate estimate;
  estimate.samples = tally.samples();
  assert(estimate.samples > 0);
  for (std::size_t i = 0; i < kSampleOutcomeCount; ++i) {
    OutcomeShare& share = estimate.outcomes[i];
    share.count = tally.counts[i];
    share.share = static_cast<double>(share.count) / static_cast<double>(estimate.samples);
    share.interval = wilson_interval(share.count, estimate.samples);
  }
  std::vector<double>& values = tally.lifting_c2_star;
  if (values.empty()) return estimate;
  // The median first; it leaves the smaller values before it and the larger after, so the
  // 5th and 95th percentiles are selected from one half each: two passes over the values
  // rather than three, on the one thread that joins the blocks.
  const auto at = [&values](std::size_t k) { return values.begin() + static_cast<std::ptrdiff_t>(k); };
  const std::size_t k50 = nearest_rank_position(values.size(), 50.0);
  const std::size_t k5 = nearest_rank_position(values.size(), 5.0);
  const std::size_t k95 = nearest_rank_position(values.size(), 95.0);
  std::nth_element(at(0), at(k50), values.end());
  if (k5 < k50) std::nth_element(at(0), at(k5), at(k50));
  if (k95 > k50) std::nth_element(at(k50 + 1), at(k95), values.end());
  estimate.c2_star_p5 = values[k5];
  estimate.c2_star_p50 = values[k50];
  estimate.c2_star_p95 = values[k95];
  return estimate;
}

}  // namespace iglic
