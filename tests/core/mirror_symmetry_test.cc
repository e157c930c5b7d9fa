// Mirror symmetry of the liftability model. Reflecting a grasp in a vertical line (x -> -x)
// changes nothing physical, but it changes every label of the paper's set-up: the finger
// pushing toward -x (finger 1) is now the other finger, the left support contact (3) is now
// the right one (4), and the summing point q, the moment arms and so psi1, psi2, t2/t3 and
// t_g/t3 all change (docs/model.md, conventions). The model must give the mirrored answer:
// break3 and break4 trade places, and the two fingers' liftoff forces trade places.
//
// Each grasp is built here from geometry (finger points and normals, the support contacts
// and the centre of gravity), independently of any grasp-from-geometry code of iglic's.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "iglic/core/angles.h"
#include "iglic/core/liftability.h"
#include "iglic/core/outcome.h"
#include "iglic/core/wrench.h"

namespace iglic {
namespace {

// A planar two-finger grasp of an object resting on the support y = 0.
struct GraspGeometry {
  PlanarPoint finger_1{};
  double normal_1{};  // inward normal angle, radians
  PlanarPoint finger_2{};
  double normal_2{};
  double support_3{};  // x of the left support contact
  double support_4{};  // x of the right one
  PlanarPoint centre_of_gravity{};
};

// The configuration of docs/model.md: moments about q, where finger 1's line of action
// meets the vertical through contact 4. Precondition: cos(normal_1) is not zero.
GraspConfiguration configuration_of(const GraspGeometry& g) {
  const double along = (g.support_4 - g.finger_1.x) / std::cos(g.normal_1);
  const PlanarPoint q{g.support_4, g.finger_1.y + along * std::sin(g.normal_1)};
  const double t2 = moment_arm(g.finger_2, g.normal_2, q);
  const double t3 = moment_arm({g.support_3, 0.0}, kHalfPi, q);
  const double tg = moment_arm(g.centre_of_gravity, -kHalfPi, q);
  return {g.normal_1, g.normal_2, t2 / t3, tg / t3};
}

PlanarPoint mirrored(PlanarPoint p) { return {-p.x, p.y}; }

// The grasp reflected in the line x = 0, relabelled as the paper labels it: the fingers
// trade numbers, and so do the support contacts.
GraspGeometry mirror(const GraspGeometry& g) {
  return {mirrored(g.finger_2), kPi - g.normal_2, mirrored(g.finger_1), kPi - g.normal_1,
          -g.support_4,         -g.support_3,     mirrored(g.centre_of_gravity)};
}

Outcome mirrored(Outcome outcome) {
  switch (outcome) {
    case Outcome::break3: return Outcome::break4;
    case Outcome::break4: return Outcome::break3;
    default: return outcome;
  }
}

// True when a decision of classify lies so near its boundary that rounding in the two
// different computations could decide it differently; such grasps prove nothing here.
bool near_a_boundary(const LiftabilityResult& r) {
  constexpr double kMargin = 1e-7;
  if (std::abs(std::cos(r.psi1)) < kMargin || std::abs(std::cos(r.psi2)) < kMargin) return true;
  if (std::abs(r.n23) < kMargin || (r.n24 && std::abs(*r.n24) < kMargin)) return true;
  if (r.c2_breaking_3 && r.c2_breaking_4) {
    const double difference = std::abs(*r.c2_breaking_3 - *r.c2_breaking_4);
    if (difference < 1e-6 * std::max(*r.c2_breaking_3, *r.c2_breaking_4)) return true;
  }
  return false;
}

// A random grasp: fingers anywhere above the support pushing in any direction (so every
// outcome occurs, slide included), supports anywhere, the weight between them.
GraspGeometry random_grasp(std::mt19937_64& random) {
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::uniform_real_distribution<double> height(0.1, 4.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> share(0.05, 0.95);
  GraspGeometry g;
  g.finger_1 = {coordinate(random), height(random)};
  g.normal_1 = angle(random);
  g.finger_2 = {coordinate(random), height(random)};
  g.normal_2 = angle(random);
  const double a = coordinate(random);
  const double b = coordinate(random);
  g.support_3 = std::min(a, b);
  g.support_4 = std::max(a, b) + 0.05;
  g.centre_of_gravity = {g.support_3 + share(random) * (g.support_4 - g.support_3),
                         height(random)};
  return g;
}

// The mirrored grasp has the mirrored outcome, with the fingers' liftoff forces traded and
// n21 inverted (finger 1's force per unit of finger 2's becomes finger 2's per unit of 1's).
TEST(MirrorSymmetry, SwapsTheSupportContactsAndTheFingers) {
  std::mt19937_64 random(20261213);
  PerOutcome<int> seen{};
  for (int i = 0; i < 20000; ++i) {
    const GraspGeometry grasp = random_grasp(random);
    if (std::abs(std::cos(grasp.normal_1)) < 1e-3 || std::abs(std::cos(grasp.normal_2)) < 1e-3) {
      continue;  // q, or the mirror's q, is not defined
    }
    for (const bool tg_known : {true, false}) {
      GraspConfiguration original = configuration_of(grasp);
      GraspConfiguration reflected = configuration_of(mirror(grasp));
      if (!tg_known) original.tg_ratio = reflected.tg_ratio = std::nullopt;
      ASSERT_FALSE(grasp_configuration_error(original));
      ASSERT_FALSE(grasp_configuration_error(reflected));
      const LiftabilityResult a = classify(original);
      const LiftabilityResult b = classify(reflected);
      if (near_a_boundary(a) || near_a_boundary(b)) continue;
      ++seen[outcome_index(a.outcome)];
      ASSERT_EQ(b.outcome, mirrored(a.outcome))
          << "grasp " << i << ": " << outcome_name(a.outcome) << " mirrored as "
          << outcome_name(b.outcome);
      if (a.n21 && b.n21 && a.outcome != Outcome::slide) {
        EXPECT_NEAR(*b.n21 * *a.n21, 1.0, 1e-9) << "grasp " << i;
      }
      ASSERT_EQ(a.c2_star.has_value(), b.c2_star.has_value()) << "grasp " << i;
      if (a.c2_star) {
        EXPECT_NEAR(*b.c2_star, *a.c1_star, 1e-9 * (1.0 + *a.c1_star)) << "grasp " << i;
        EXPECT_NEAR(*b.c1_star, *a.c2_star, 1e-9 * (1.0 + *a.c2_star)) << "grasp " << i;
      }
    }
  }
  // Every outcome the geometry can produce was met often enough to mean something.
  for (const Outcome outcome : kAllOutcomes) {
    if (outcome == Outcome::break34) continue;  // a boundary: skipped above by design
    EXPECT_GT(seen[outcome_index(outcome)], 200) << outcome_name(outcome);
  }
}

// The rectangle of Fig. 1 squeezed level from both sides, off-centre weight: mirrored
// exactly, with the contact that breaks on the mirrored side.
TEST(MirrorSymmetry, WorkedRectangle) {
  // Finger 1 on the right side pushing left and down, finger 2 on the left pushing right.
  const GraspGeometry grasp{{3.0, 1.5}, kPi + 0.3, {0.0, 0.5}, 0.0, 0.0, 3.0, {1.0, 1.0}};
  const LiftabilityResult a = classify(configuration_of(grasp));
  const LiftabilityResult b = classify(configuration_of(mirror(grasp)));
  ASSERT_TRUE(lifts(a.outcome)) << outcome_name(a.outcome);
  EXPECT_EQ(b.outcome, mirrored(a.outcome));
  ASSERT_TRUE(a.c2_star && b.c2_star);
  EXPECT_NEAR(*b.c2_star, *a.c1_star, 1e-12);
  EXPECT_NEAR(*b.c1_star, *a.c2_star, 1e-12);
}

}  // namespace
}  // namespace iglic
