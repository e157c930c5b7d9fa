// Grasps of several fingers (core/finger_feasibility.h): the exact answers against a
// dense search over finger force ratios, their witnesses against equilibrium, two fingers
// against the chart, and the paper's rule beside them.

#include "iglic/core/finger_feasibility.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "core/object_fixtures.h"
#include "iglic/core/angles.h"
#include "iglic/core/polygon.h"

namespace iglic {
namespace {

// A witness holds equilibrium to 1e-9 mg (moments in units of the object's size), as the
// two-finger liftoff forces do.
constexpr double kResidual = 1e-9;
// Grasps this close to n23 = 0 or n24 = 0 are skipped where two computations are compared:
// a million times the boundary band, so neither rounding nor the bands decide them.
constexpr double kBoundaryMargin = 1e-6;

// A contact's wrench about the origin, moment in units of `size`, written out here
// independently of the core's wrench matrix.
Eigen::Vector3d wrench_of(PlanarPoint at, double angle, double size) {
  const double nx = std::cos(angle);
  const double ny = std::sin(angle);
  return {nx, ny, (at.x * ny - at.y * nx) / size};
}

struct Wrenches {
  std::vector<Eigen::Vector3d> fingers;
  Eigen::Vector3d support_3;
  Eigen::Vector3d support_4;
  Eigen::Vector3d weight;  // of mg
};

Wrenches wrenches_of(const PlacedObject& object) {
  const double size = bounding_size(object.polygon);
  Wrenches w;
  for (const PlacedFinger& f : object.fingers) w.fingers.push_back(wrench_of(f.point, f.normal_angle, size));
  w.support_3 = wrench_of(object.contact_3, kHalfPi, size);
  w.support_4 = wrench_of(object.contact_4, kHalfPi, size);
  w.weight = wrench_of(object.centre_of_gravity, -kHalfPi, size);
  return w;
}

// The witness is a solution of (1)-(2): non-negative forces in equilibrium.
void expect_equilibrium(const Wrenches& w, const ForceWitness& witness) {
  Eigen::Vector3d residual = w.weight + witness.contact_3 * w.support_3 + witness.contact_4 * w.support_4;
  EXPECT_GE(witness.contact_3, 0.0);
  EXPECT_GE(witness.contact_4, 0.0);
  for (std::size_t i = 0; i < w.fingers.size(); ++i) {
    EXPECT_GE(witness.finger_forces[i], 0.0);
    residual += witness.finger_forces[i] * w.fingers[i];
  }
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), kResidual * (1 + witness.contact_3 + witness.contact_4));
}

// The dense search over finger force ratios (three fingers). Support forces are vertical,
// so the fingers balance along x alone: the ratios a (on the simplex, sum 1) with
// sum a_i cos psi_i = 0 form a segment between two of its edges. At each of many ratios on
// it, finger forces s a with the support forces (c3, c4) leave two equations, y-force and
// moment: contact 3 can break where the solution with c3 = 0 has s > 0 and c4 > 0 (and the
// mirror), and the fingers lift the object clear where the solution with c4 = 0 has s > 0
// and c3 = 0, found as a change of sign of c3 between neighbouring ratios.
struct DenseSearch {
  bool breaks3{};
  bool breaks4{};
  bool lifts_clear{};
};

DenseSearch dense_search(const Wrenches& w, std::size_t steps) {
  // The segment's ends: where the x-balance line crosses the simplex's edges.
  std::vector<Eigen::Vector3d> ends;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      const double ki = w.fingers[i](0), kj = w.fingers[j](0);
      if ((ki < 0) == (kj < 0)) continue;
      Eigen::Vector3d a = Eigen::Vector3d::Zero();
      a(static_cast<Eigen::Index>(i)) = kj / (kj - ki);
      a(static_cast<Eigen::Index>(j)) = -ki / (kj - ki);
      ends.push_back(a);
    }
  }
  DenseSearch found;
  if (ends.size() != 2) return found;  // all fingers push one way along x: nothing lifts
  // Solves the y-force and moment rows for finger forces s a and one support force c,
  // the other support at zero: returns (s, c).
  const auto solve = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& support) {
    const Eigen::Vector3d fingers = a(0) * w.fingers[0] + a(1) * w.fingers[1] + a(2) * w.fingers[2];
    // Cramer's rule on the 2 by 2 system: cheap enough for millions of steps in a Debug
    // build, where a general Eigen solve is not. A singular system has no solution here.
    const double determinant = fingers(1) * support(2) - support(1) * fingers(2);
    if (determinant == 0.0) return Eigen::Vector2d(-1.0, -1.0);
    const double b1 = -w.weight(1);
    const double b2 = -w.weight(2);
    return Eigen::Vector2d((b1 * support(2) - support(1) * b2) / determinant,
                           (fingers(1) * b2 - b1 * fingers(2)) / determinant);
  };
  std::optional<double> previous_c3;
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = double(k) / double(steps);
    const Eigen::Vector3d a = (1 - t) * ends[0] + t * ends[1];
    const Eigen::Vector2d without_3 = solve(a, w.support_4);
    if (without_3(0) > 0 && without_3(1) > 0) found.breaks3 = true;
    const Eigen::Vector2d without_4 = solve(a, w.support_3);
    if (without_4(0) > 0 && without_4(1) > 0) found.breaks4 = true;
    if (without_4(0) > 0) {
      if (previous_c3 && (*previous_c3 > 0) != (without_4(1) > 0)) found.lifts_clear = true;
      previous_c3 = without_4(1);
    } else {
      previous_c3.reset();
    }
  }
  return found;
}

// The fingers alone hold the object when F c = -w has c >= 0: three fingers, one solve.
bool fingers_alone_hold(const Wrenches& w) {
  Eigen::Matrix3d f;
  f << w.fingers[0], w.fingers[1], w.fingers[2];
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(f);
  return lu.isInvertible() && lu.solve(-w.weight).minCoeff() > 0.0;
}

// Random three-finger objects: the exact answers agree with the dense search (and, for
// lifting clear, with solving the three fingers' equations alone, F c = -w), and every witness holds
// equilibrium with non-negative forces, the zero contacts at zero.
TEST(FingerFeasibility, AgreesWithADenseSearchOnThreeFingers) {
  std::mt19937_64 random(3);
  int compared = 0;
  int break3 = 0, break4 = 0, clear = 0, neither = 0;
  while (compared < 300) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(8, 16)(random);
    const ObjectDescription object{"random", test::random_resting_polygon(random, n), {}, {},
                                   test::random_fingers(random, n, 3)};
    const auto placed = test::place(object);
    if (!placed) continue;
    const Wrenches w = wrenches_of(*placed);
    const FingerFeasibility exact = finger_feasibility(*placed);
    const DenseSearch dense = dense_search(w, 20000);
    ++compared;
    SCOPED_TRACE(compared);
    EXPECT_EQ(exact.can_break3.has_value(), dense.breaks3);
    EXPECT_EQ(exact.can_break4.has_value(), dense.breaks4);
    EXPECT_EQ(exact.can_lift_clear.has_value(), dense.lifts_clear);
    EXPECT_EQ(exact.can_lift_clear.has_value(), fingers_alone_hold(w));
    if (exact.can_break3) {
      expect_equilibrium(w, *exact.can_break3);
      EXPECT_EQ(exact.can_break3->contact_3, 0.0);
      EXPECT_GT(exact.can_break3->contact_4, 0.0);
      ++break3;
    }
    if (exact.can_break4) {
      expect_equilibrium(w, *exact.can_break4);
      EXPECT_EQ(exact.can_break4->contact_4, 0.0);
      EXPECT_GT(exact.can_break4->contact_3, 0.0);
      ++break4;
    }
    if (exact.can_lift_clear) {
      expect_equilibrium(w, *exact.can_lift_clear);
      ++clear;
    }
    if (!exact.can_break3 && !exact.can_break4 && !exact.can_lift_clear) ++neither;
  }
  EXPECT_GT(break3, 20);
  EXPECT_GT(break4, 20);
  EXPECT_GT(clear, 5);
  EXPECT_GT(neither, 20);
}

// A pure squeeze (W d = 0, d >= 0) can press a contact harder without end: on a 4 by 2
// block, two fingers pushing up at 60 degrees from either side hold the weight alone (every
// vertex solution has c3 = c4 = 0), and a third pushing straight down at the top-right
// corner, over contact 4, with contact 4 pushing back, is such a squeeze. So contact 3 can
// break (c3 = 0, c4 > 0) only along the ray, and the witness adds it until c4 = mg.
TEST(FingerFeasibility, APureSqueezeCanPressAContact) {
  const ObjectDescription block{"block",
                                {{{0, 0}, {4, 0}, {4, 2}, {0, 2}}},
                                PlanarPoint{2, 1},
                                {},
                                {{PlanarPoint{4, 2}, "down", -kHalfPi},
                                 {PlanarPoint{0, 1}, "left", kPi / 3},
                                 {PlanarPoint{4, 1}, "right", 2 * kPi / 3}}};
  const PlacedObject object = *test::place(block);
  const FingerFeasibility exact = finger_feasibility(object);
  ASSERT_TRUE(exact.can_lift_clear);
  ASSERT_TRUE(exact.can_break3);
  EXPECT_FALSE(exact.can_break4);
  EXPECT_NEAR(exact.can_break3->contact_4, 1.0, kResidual);
  EXPECT_NEAR(exact.can_break3->finger_forces[0], 1.0, kResidual);
  const double up = 1.0 / (2 * std::sin(kPi / 3));  // each side finger's share of mg
  EXPECT_NEAR(exact.can_break3->finger_forces[1], up, kResidual);
  expect_equilibrium(wrenches_of(object), *exact.can_break3);
}

// With two fingers the exact answers are the chart's: break3 can break 3, break4 can
// break 4, and nothing else can break either (slide and jam).
TEST(FingerFeasibility, TwoFingersAgreeWithTheChart) {
  std::mt19937_64 random(2);
  PerOutcome<int> seen{};
  for (int i = 0; i < 2000; ++i) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(8, 30)(random);
    const ObjectDescription object{"random", test::random_resting_polygon(random, n), {}, {},
                                   test::random_fingers(random, n, 2)};
    const auto placed = test::place(object);
    if (!placed) continue;
    const TwoFingerAnalysis chart = analyze_two_fingers(*placed, 0, 1);
    if (const auto* grasp = std::get_if<TwoFingerGrasp>(&chart)) {
      const LiftabilityResult& r = grasp->result;
      // Away from the chart's boundaries, where the chart's boundary band and the exact
      // answer's zero band could decide differently.
      if (std::abs(r.n23) < kBoundaryMargin || (r.n24 && std::abs(*r.n24) < kBoundaryMargin)) {
        continue;
      }
    }
    const Outcome outcome = outcome_of(chart);
    ++seen[outcome_index(outcome)];
    const FingerFeasibility exact = finger_feasibility(*placed);
    EXPECT_EQ(exact.can_break3.has_value(), outcome == Outcome::break3) << outcome_name(outcome);
    EXPECT_EQ(exact.can_break4.has_value(), outcome == Outcome::break4) << outcome_name(outcome);
    EXPECT_FALSE(exact.can_lift_clear);
  }
  for (const Outcome outcome : {Outcome::slide, Outcome::jam, Outcome::break3, Outcome::break4}) {
    EXPECT_GT(seen[outcome_index(outcome)], 50) << outcome_name(outcome);
  }
}

// The paper's rule is right whenever it says a contact can break (a pair's liftoff, the
// other fingers at zero force, is a solution), and it judges every pair.
TEST(PaperRule, ABreakingPairMeansTheGraspCanBreak) {
  std::mt19937_64 random(10);
  int checked = 0;
  while (checked < 300) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(8, 16)(random);
    const std::size_t fingers = std::uniform_int_distribution<std::size_t>(3, 5)(random);
    const ObjectDescription object{"random", test::random_resting_polygon(random, n), {}, {},
                                   test::random_fingers(random, n, fingers)};
    const auto placed = test::place(object);
    if (!placed) continue;
    const MultiFingerAnalysis analysis = analyze_fingers(*placed);
    EXPECT_EQ(analysis.rule.pairs.size(), fingers * (fingers - 1) / 2);
    EXPECT_TRUE(!analysis.rule.breaks3 || analysis.exact.can_break3);
    EXPECT_TRUE(!analysis.rule.breaks4 || analysis.exact.can_break4);
    EXPECT_EQ(analysis.rule_agrees_on_lift_clear,
              analysis.rule.lifts_clear == analysis.exact.can_lift_clear.has_value());
    ++checked;
  }
}

// Fig. 10 judged by the rule alone can be wrong: on the block, the level pair breaks
// contact 4 and the right finger with a higher left one breaks contact 3, so the rule says
// the three lift it clear; but all three push horizontally, and no horizontal forces hold
// the weight without the support.
TEST(PaperRule, CanClaimLiftingClearWhereNoForcesDoIt) {
  ObjectDescription block = test::rectangle();
  block.fingers = {{EdgePosition{1, 0.75}, "right"},
                   {EdgePosition{3, 0.75}, "left"},
                   {EdgePosition{3, 0.1}, "high left"}};
  const MultiFingerAnalysis analysis = analyze_fingers(*test::place(block));
  ASSERT_EQ(analysis.rule.pairs.size(), 3U);
  EXPECT_EQ(outcome_of(analysis.rule.pairs[0].analysis), Outcome::break4);
  EXPECT_EQ(outcome_of(analysis.rule.pairs[1].analysis), Outcome::break3);
  EXPECT_TRUE(analysis.rule.lifts_clear);
  EXPECT_FALSE(analysis.exact.can_lift_clear);
  EXPECT_FALSE(analysis.rule_agrees_on_lift_clear);
  EXPECT_TRUE(analysis.exact.can_break3 && analysis.exact.can_break4);
}

}  // namespace
}  // namespace iglic
