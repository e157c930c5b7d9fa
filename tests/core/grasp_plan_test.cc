// Choosing grasps (core/grasp_plan.h): every grasp the plan reports is analyze's own answer
// for it, with the wanted outcome; the liftability map agrees with analyze; a finer sweep
// finds no margin more than a step larger; and the work split over threads changes nothing.

#include "iglic/core/grasp_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "iglic/core/angles.h"
#include "random_polygons.h"

namespace iglic {
namespace {

// The paper's example (16) object, a pentagon, and the U-shaped sample with its notch.
ObjectDescription pentagon() {
  return {"pentagon", {{{0, 0}, {4, 0}, {4, 5}, {2, 5}, {0, 3}}}, PlanarPoint{2, 2}, {}, {}};
}

ObjectDescription u_shape() {
  return {"u", {{{0, 0}, {4, 0}, {4, 3}, {3, 3}, {3, 1.5}, {1, 1.5}, {1, 3}, {0, 3}}}, {}, {}, {}};
}

// The three-finger sample: chamfers under both sides, whose normals push up.
ObjectDescription chamfered() {
  return {"chamfered", {{{1, 0}, {3, 0}, {4, 1}, {4, 2}, {0, 2}, {0, 1}}}, {}, {}, {}};
}

ObjectAnalysis analyzed(const ObjectDescription& description, const GraspPlan& plan,
                        const std::vector<std::size_t>& chosen) {
  ObjectDescription object = description;
  for (const std::size_t index : chosen) {
    const BoundaryLocation& where = plan.positions[index].where;
    object.fingers.push_back({EdgePosition{where.edge, where.at}, "", std::nullopt});
  }
  return analyze_object(std::get<PlacedObject>(place_object(object)));
}

// Every reported grasp, re-run through analyze from its {edge, at}, gives the wanted
// outcome, and its margin is the ranking's figure; the ranking runs largest first.
TEST(GraspPlan, ReportedGraspsAreAnalyzesOwn) {
  for (const WantedOutcome want : {WantedOutcome::break3, WantedOutcome::break4, WantedOutcome::lift}) {
    PlanRequest request;
    request.want = want;
    request.resolution = 60;
    request.top = 5;
    const GraspPlan plan = plan_grasps(pentagon(), request);
    ASSERT_FALSE(plan.best.empty());
    double previous = std::numeric_limits<double>::infinity();
    for (const PlannedGrasp& grasp : plan.best) {
      const ObjectAnalysis analysis = analyzed(pentagon(), plan, grasp.positions);
      const Outcome outcome = outcome_of(*analysis.two_fingers);
      EXPECT_TRUE(is_wanted(outcome, want)) << outcome_name(outcome);
      EXPECT_EQ(outcome, outcome_of(*grasp.analysis.two_fingers));
      ASSERT_TRUE(analysis.arc_margin);
      EXPECT_EQ(analysis.arc_margin->distance, grasp.score);
      if (!grasp.warned) {
        EXPECT_LE(grasp.score, previous);
        previous = grasp.score;
      }
    }
  }
}

// The map's outcome at any pair of positions is analyze's for fingers there.
TEST(GraspPlan, MapAgreesWithAnalyze) {
  PlanRequest request;
  request.resolution = 80;
  const GraspPlan plan = plan_grasps(u_shape(), request);
  ASSERT_TRUE(plan.map);
  std::mt19937_64 random{9};
  std::uniform_int_distribution<std::size_t> position(0, plan.positions.size() - 1);
  for (int sample = 0; sample < 300; ++sample) {
    const std::size_t i = position(random);
    const std::size_t j = position(random);
    if (i == j) continue;
    EXPECT_EQ(plan.map->at(i, j), outcome_of(*analyzed(u_shape(), plan, {i, j}).two_fingers))
        << i << ", " << j;
    EXPECT_EQ(plan.map->at(i, j), plan.map->at(j, i));
  }
}

// The best margin of a sweep is within one step of arc length of a sweep four times finer.
TEST(GraspPlan, AFinerSweepGainsLessThanAStep) {
  PlanRequest request;
  request.want = WantedOutcome::lift;
  request.near_vertex_fraction = 0.0;  // no warnings, so the first is the largest margin
  request.resolution = 50;
  const GraspPlan coarse = plan_grasps(pentagon(), request);
  request.resolution = 200;
  const GraspPlan fine = plan_grasps(pentagon(), request);
  const double perimeter = 4 + 5 + 2 + 2 * std::sqrt(2.0) + 3;
  const double step = (perimeter - 4) / 50;
  ASSERT_FALSE(coarse.best.empty());
  EXPECT_LE(fine.best[0].score - coarse.best[0].score, step);
  EXPECT_GE(fine.best[0].score, coarse.best[0].score - 1e-12);
}

// The U's best grasps stay out of its notch, as the paper advises (Fig. 12).
TEST(GraspPlan, BestGraspsAvoidTheConcavity) {
  PlanRequest request;
  request.resolution = 100;
  request.top = 10;
  const GraspPlan plan = plan_grasps(u_shape(), request);
  ASSERT_EQ(plan.best.size(), 10U);
  for (const PlannedGrasp& grasp : plan.best) {
    for (const std::size_t position : grasp.positions) {
      EXPECT_FALSE(plan.positions[position].in_concavity);
    }
    EXPECT_TRUE(grasp.analysis.warnings.empty());
  }
}

// --rank force: the least squeeze first, and that is analyze's c2*.
TEST(GraspPlan, RankingByForceTakesTheLeastSqueeze) {
  PlanRequest request;
  request.rank = PlanRanking::force;
  request.resolution = 60;
  const GraspPlan plan = plan_grasps(pentagon(), request);
  ASSERT_GE(plan.best.size(), 2U);
  EXPECT_LE(plan.best[0].score, plan.best[1].score);
  EXPECT_EQ(*chart_grasp(plan.best[0].analysis)->result.c2_star, plan.best[0].score);
}

// Three fingers that lift clear (the pentagon, with no edge facing down, has none):
// analyze confirms each, and its witness's least finger
// force is the ranking's figure, which the three equations fix.
TEST(GraspPlan, TriplesLiftClearAsAnalyzeSays) {
  PlanRequest request;
  request.fingers = 3;
  request.want = WantedOutcome::lift_clear;
  request.resolution = 24;
  const GraspPlan plan = plan_grasps(chamfered(), request);
  ASSERT_EQ(plan.best.size(), 5U);
  EXPECT_EQ(plan.combinations, 24U * 23 * 22 / 6);
  EXPECT_GT(plan.best[0].score, plan.best[4].score);
  EXPECT_TRUE(plan_grasps(pentagon(), request).best.empty());
  // --rank force: the least total force first; here the two chamfers hold it with
  // sqrt(2) mg between them, their normals at 45 degrees.
  request.rank = PlanRanking::force;
  const GraspPlan light = plan_grasps(chamfered(), request);
  ASSERT_GE(light.best.size(), 2U);
  EXPECT_LE(light.best[0].score, light.best[1].score);
  EXPECT_NEAR(light.best[0].score, std::sqrt(2.0), 1e-12);
  for (const PlannedGrasp& grasp : plan.best) {
    const ObjectAnalysis analysis = analyzed(chamfered(), plan, grasp.positions);
    ASSERT_TRUE(analysis.fingers && analysis.fingers->exact.can_lift_clear);
    const std::vector<double>& forces = analysis.fingers->exact.can_lift_clear->finger_forces;
    EXPECT_NEAR(*std::min_element(forces.begin(), forces.end()), grasp.score, 1e-9);
  }
}

// The map's bound prunes the search for margins without changing the ranking: the best
// five are the first five of the ranking of every candidate, on random objects, the U, and
// a table that rests on two feet (two reachable stretches).
TEST(GraspPlan, PruningKeepsTheExhaustiveRanking) {
  std::vector<ObjectDescription> objects{
      u_shape(), pentagon(),
      {"table", {{{0, 0}, {1, 0}, {1, 1}, {3, 1}, {3, 0}, {4, 0}, {4, 2}, {0, 2}}}, {}, {}, {}}};
  std::mt19937_64 random{31};
  for (int k = 0; k < 12; ++k) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(5, 30)(random);
    objects.push_back({"random", test::random_resting_polygon(random, n), {}, {}, {}});
  }
  for (const ObjectDescription& object : objects) {
    if (!std::holds_alternative<PlacedObject>(place_object(object, FingerPlacement::ignore))) continue;
    PlanRequest request;
    request.resolution = 50;
    request.top = 5;
    const GraspPlan pruned = plan_grasps(object, request);
    request.top = 2000;  // every candidate's margin
    const GraspPlan exhaustive = plan_grasps(object, request);
    ASSERT_EQ(pruned.candidates, exhaustive.candidates);
    ASSERT_LE(pruned.best.size(), exhaustive.best.size());
    for (std::size_t r = 0; r < pruned.best.size(); ++r) {
      EXPECT_EQ(pruned.best[r].positions, exhaustive.best[r].positions) << object.name << " " << r;
      EXPECT_EQ(pruned.best[r].score, exhaustive.best[r].score);
    }
  }
}

// One thread or three, the same plan.
TEST(GraspPlan, ThreadsChangeNothing) {
  PlanRequest request;
  request.resolution = 70;
  const GraspPlan one = plan_grasps(u_shape(), request, 1);
  const GraspPlan three = plan_grasps(u_shape(), request, 3);
  EXPECT_EQ(one.map->outcomes, three.map->outcomes);
  EXPECT_EQ(one.candidates, three.candidates);
  ASSERT_EQ(one.best.size(), three.best.size());
  for (std::size_t k = 0; k < one.best.size(); ++k) {
    EXPECT_EQ(one.best[k].positions, three.best[k].positions);
  }
}

}  // namespace
}  // namespace iglic
