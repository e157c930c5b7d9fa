// Position errors by Monte Carlo (core/position_errors.h): without errors every sample is
// the nominal grasp; where the probability of an outcome has a closed form, the estimate's
// 95% Wilson interval holds it; the interval and the percentiles are the textbook ones;
// and a sample's result depends on its seed, object and index alone.

#include "iglic/core/position_errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/object_fixtures.h"
#include "iglic/core/object.h"
#include "iglic/core/two_finger_grasp.h"

namespace iglic {
namespace {

constexpr std::uint64_t kSamples = 100000;

PlacedObject placed(const ObjectDescription& description) {
  return std::get<PlacedObject>(place_object(description));
}

// The 3 by 2 block of the fixtures, weight at its centre, with finger 1 on the right side
// (edge 1, which runs up from (3, 0)) at height `right_height` and finger 2 on the left side
// (edge 3, which runs down from (0, 2)) at height `left_height`.
PlacedObject block_with_fingers_at(double right_height, double left_height) {
  ObjectDescription block = test::rectangle();
  block.fingers[0].where = EdgePosition{1, right_height / 2.0};
  block.fingers[1].where = EdgePosition{3, (2.0 - left_height) / 2.0};
  return placed(block);
}

double standard_normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

SampleTally tally_of(const PositionErrorSampler& sampler, std::uint64_t samples) {
  SampleTally tally;
  tally_samples(sampler, 0, samples, tally);
  return tally;
}

// The estimate's 95% Wilson interval for `outcome` holds `probability`.
void expect_interval_holds(const SampleTally& tally, SampleOutcome outcome, double probability) {
  const ProportionInterval interval =
      wilson_interval(tally.counts[sample_outcome_index(outcome)], tally.samples());
  EXPECT_LE(interval.low, probability) << sample_outcome_name(outcome);
  EXPECT_GE(interval.high, probability) << sample_outcome_name(outcome);
}

// With every sigma 0 each sample is the grasp as placed: analyze's outcome, and for a lift
// analyze's c2* to the bit, for each kind of outcome among the fixtures.
TEST(PositionErrors, WithoutErrorsEverySampleIsNominal) {
  for (const ObjectDescription& description :
       {test::rectangle(), test::sliding_block(), test::trapezoid(), test::paper_p1(),
        test::paper_p2()}) {
    SCOPED_TRACE(description.name);
    const PlacedObject object = placed(description);
    const TwoFingerAnalysis nominal = analyze_two_fingers(object, 0, 1);
    const PositionErrorSampler sampler(object, {}, 7, 0);
    EXPECT_EQ(sampler.nominal_outcome(), outcome_of(nominal));
    const SampleTally tally = tally_of(sampler, 2000);
    EXPECT_EQ(tally.counts[sample_outcome_index(sample_outcome_of(outcome_of(nominal)))], 2000U);
    if (const auto* grasp = std::get_if<TwoFingerGrasp>(&nominal); grasp && grasp->result.c2_star) {
      ASSERT_EQ(tally.lifting_c2_star.size(), 2000U);
      for (const double c2_star : tally.lifting_c2_star) EXPECT_EQ(c2_star, *grasp->result.c2_star);
    } else {
      EXPECT_TRUE(tally.lifting_c2_star.empty());
    }
  }
}

// Angle errors only, fingers on the block's vertical sides: finger 1 at (3, h1) lies on the
// vertical through contact 4, so q = p1 whatever its normal. With psi1 = pi + e1,
// psi2 = e2 and d = (h2 - h1) / 3, Eq. (5) gives n23 = -t2/t3 = -(sin e2 + d cos e2) and
// Eq. (6) n24 = cos e2 (d + tan e1): contact 3 cannot break where e2 <= -atan d, contact 4
// where e1 >= -atan d, two straight lines across the chart. So
// P(jam) = Phi(-atan(d) / A) Phi(atan(d) / A).
TEST(PositionErrors, AngleErrorsJamWithTheClosedFormProbability) {
  const PositionErrorSampler sampler(block_with_fingers_at(0.5, 0.8), {0.0, 0.1, 0.0}, 11, 0);
  EXPECT_EQ(sampler.nominal_outcome(), Outcome::break3);
  const double boundary = std::atan(0.1);
  const SampleTally tally = tally_of(sampler, kSamples);
  expect_interval_holds(tally, SampleOutcome::jam,
                        standard_normal_cdf(-boundary / 0.1) * standard_normal_cdf(boundary / 0.1));
  EXPECT_EQ(tally.counts[sample_outcome_index(SampleOutcome::invalid)], 0U);
}

// Position errors only, the fingers far from the corners: they stay on their sides, with
// their normals, and d = (h2 - h1 - (x1 + x2)) / 3 after displacements x1 (up the right
// side) and x2 (down the left): contact 3 breaks where d > 0 and contact 4 where d < 0
// (n23 = -d, n24 = d), so P(break3) = Phi((h2 - h1) / (sqrt 2 S)).
TEST(PositionErrors, PositionErrorsAlongStraightSidesBreakWithTheClosedFormProbability) {
  const PositionErrorSampler sampler(block_with_fingers_at(0.9, 1.1), {0.1, 0.0, 0.0}, 12, 0);
  const SampleTally tally = tally_of(sampler, kSamples);
  const double p_break3 = standard_normal_cdf(0.2 / (std::sqrt(2.0) * 0.1));
  expect_interval_holds(tally, SampleOutcome::break3, p_break3);
  expect_interval_holds(tally, SampleOutcome::break4, 1.0 - p_break3);
}

// A finger that slides past the top corner lands on the top edge, whose normal points
// straight down: no finger then pushes toward -x, and the object slides. P(slide) is the
// chance that the right finger, 0.1 below the corner, moves up by more than 0.1.
TEST(PositionErrors, CrossingAVertexTurnsTheNormalAndTheObjectSlides) {
  const PositionErrorSampler sampler(block_with_fingers_at(1.9, 1.0), {0.1, 0.0, 0.0}, 13, 0);
  const SampleTally tally = tally_of(sampler, kSamples);
  expect_interval_holds(tally, SampleOutcome::slide, standard_normal_cdf(-1.0));
}

// A finger that slides down onto the vertex resting on the support is invalid: P(invalid)
// is the chance that the right finger, 0.1 above the bottom corner, moves down by more.
TEST(PositionErrors, SlidingOntoTheSupportIsInvalid) {
  const PositionErrorSampler sampler(block_with_fingers_at(0.1, 1.0), {0.1, 0.0, 0.0}, 14, 0);
  const SampleTally tally = tally_of(sampler, kSamples);
  expect_interval_holds(tally, SampleOutcome::invalid, standard_normal_cdf(-1.0));
}

// The weight 1.5 from either support contact: a sample is invalid where its x leaves
// (0, 3), inequality (7), with probability 2 Phi(-1.5 / C); the rest keep the nominal
// outcome, which the weight does not change here (only contact 3 can break).
TEST(PositionErrors, WeightLeavingTheSupportIsInvalid) {
  const PositionErrorSampler sampler(block_with_fingers_at(0.5, 0.8), {0.0, 0.0, 1.0}, 15, 0);
  const SampleTally tally = tally_of(sampler, kSamples);
  expect_interval_holds(tally, SampleOutcome::invalid, 2.0 * standard_normal_cdf(-1.5));
  EXPECT_EQ(tally.counts[sample_outcome_index(SampleOutcome::break3)] +
                tally.counts[sample_outcome_index(SampleOutcome::invalid)],
            kSamples);
}

// Wilson intervals computed by hand for n = 10 (z^2 = 3.841459): 0 of 10 gives
// [0, z^2 / (n + z^2)] = [0, 0.277533]; 5 of 10 gives 0.5 -+ 0.263407; 10 of 10 gives
// [n / (n + z^2), 1] = [0.722467, 1].
TEST(WilsonInterval, MatchesHandComputedValues) {
  constexpr double kSixDigits = 5e-7;
  const ProportionInterval none = wilson_interval(0, 10);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.277533, kSixDigits);
  const ProportionInterval half = wilson_interval(5, 10);
  EXPECT_NEAR(half.low, 0.236593, kSixDigits);
  EXPECT_NEAR(half.high, 0.763407, kSixDigits);
  const ProportionInterval all = wilson_interval(10, 10);
  EXPECT_NEAR(all.low, 0.722467, kSixDigits);
  EXPECT_EQ(all.high, 1.0);
}

// Nearest rank: of 1..20 the 5th percentile is the 1st smallest, the median the 10th, the
// 95th percentile the 19th; one value is every percentile; no values, none.
TEST(NearestRankPercentile, TakesTheCeilingRank) {
  std::vector<double> values;
  for (int i = 20; i >= 1; --i) values.push_back(i);
  EXPECT_EQ(nearest_rank_percentile(values, 5.0), 1.0);
  EXPECT_EQ(nearest_rank_percentile(values, 50.0), 10.0);
  EXPECT_EQ(nearest_rank_percentile(values, 95.0), 19.0);
  EXPECT_EQ(nearest_rank_percentile(values, 100.0), 20.0);
  std::vector<double> one{4.5};
  EXPECT_EQ(nearest_rank_percentile(one, 5.0), 4.5);
  std::vector<double> none;
  EXPECT_FALSE(nearest_rank_percentile(none, 50.0));
}

// Tallies of blocks appended in order are the tally of the whole, whatever the block
// sizes: what lets threads split the samples.
TEST(PositionErrors, AnyBlockSplitGivesTheSameTally) {
  const PositionErrorSampler sampler(placed(test::paper_p2()), {0.05, 0.05, 0.05}, 3, 2);
  const SampleTally whole = tally_of(sampler, 10000);
  for (const std::uint64_t block : {1U, 7U, 1000U, 4096U}) {
    SCOPED_TRACE(block);
    SampleTally joined;
    SampleTally part;
    for (std::uint64_t first = 0; first < 10000; first += block) {
      tally_samples(sampler, first, std::min<std::uint64_t>(block, 10000 - first), part);
      joined.append(part);
    }
    EXPECT_EQ(joined.counts, whole.counts);
    EXPECT_EQ(joined.lifting_c2_star, whole.lifting_c2_star);
  }
}

// A sample is a function of the seed, the object's index and its own index: the same
// three give the same result, and another seed or object index gives other draws.
TEST(PositionErrors, SamplesDependOnSeedObjectAndIndexAlone) {
  const PlacedObject object = placed(test::paper_p2());
  const PositionErrorModel model{0.05, 0.05, 0.05};
  const PositionErrorSampler sampler(object, model, 3, 0);
  const PositionErrorSampler again(object, model, 3, 0);
  EXPECT_EQ(sampler.sample(12345).c2_star, again.sample(12345).c2_star);
  const SampleTally tally = tally_of(sampler, 1000);
  EXPECT_EQ(tally_of(again, 1000).lifting_c2_star, tally.lifting_c2_star);
  EXPECT_NE(tally_of(PositionErrorSampler(object, model, 4, 0), 1000).lifting_c2_star,
            tally.lifting_c2_star);
  EXPECT_NE(tally_of(PositionErrorSampler(object, model, 3, 1), 1000).lifting_c2_star,
            tally.lifting_c2_star);
}

// The estimate: shares of all samples summing to 1, each inside its interval, and the
// percentiles of the lifting samples in order.
TEST(PositionErrors, EstimateSharesAndPercentiles) {
  const PositionErrorSampler sampler(placed(test::paper_p1()), {0.05, 0.02, 0.05}, 5, 0);
  SampleTally tally = tally_of(sampler, 20000);
  const RobustnessEstimate estimate = estimate_robustness(tally);
  EXPECT_EQ(estimate.samples, 20000U);
  double total = 0;
  for (const OutcomeShare& share : estimate.outcomes) {
    total += share.share;
    EXPECT_LE(share.interval.low, share.share);
    EXPECT_GE(share.interval.high, share.share);
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  ASSERT_TRUE(estimate.c2_star_p5 && estimate.c2_star_p50 && estimate.c2_star_p95);
  EXPECT_LE(*estimate.c2_star_p5, *estimate.c2_star_p50);
  EXPECT_LE(*estimate.c2_star_p50, *estimate.c2_star_p95);
  // The percentiles are the sorted values' entries at their nearest ranks.
  std::vector<double> sorted = tally_of(sampler, 20000).lifting_c2_star;
  std::sort(sorted.begin(), sorted.end());
  const auto at_rank = [&sorted](double p) {
    return sorted[static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size()) / 100)) - 1];
  };
  EXPECT_EQ(*estimate.c2_star_p5, at_rank(5));
  EXPECT_EQ(*estimate.c2_star_p50, at_rank(50));
  EXPECT_EQ(*estimate.c2_star_p95, at_rank(95));
}

// No lifting sample, no percentiles: the block with its fingers level jams, and without
// errors every sample does.
TEST(PositionErrors, NoLiftingSampleLeavesThePercentilesEmpty) {
  SampleTally tally = tally_of(PositionErrorSampler(block_with_fingers_at(1.0, 1.0), {}, 1, 0), 100);
  const RobustnessEstimate estimate = estimate_robustness(tally);
  EXPECT_EQ(estimate.outcomes[sample_outcome_index(SampleOutcome::jam)].count, 100U);
  EXPECT_FALSE(estimate.c2_star_p5 || estimate.c2_star_p50 || estimate.c2_star_p95);
}

}  // namespace
}  // namespace iglic
