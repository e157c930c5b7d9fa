// From an object to the chart (core/two_finger_grasp.h): q, the moment arms and ratios by
// hand for a rectangle and a trapezoid, the paper's worked examples (16) and (17) as
// objects, the null space of W against the closed forms, and invariants on random objects.

#include "iglic/core/two_finger_grasp.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>

#include "core/object_fixtures.h"
#include "iglic/core/angles.h"
#include "iglic/core/polygon.h"

namespace iglic {
namespace {

// Hand-made objects: a few operations on small numbers, a few ulps.
constexpr double kExact = 32 * std::numeric_limits<double>::epsilon();
// docs/model.md's worked examples are quoted to six decimals.
constexpr double kPaperDigits = 1e-6;
// Two computations of one grasp from different arithmetic (a moved, turned or reversed
// object; closed forms against an SVD) agree to this, relative to the sizes involved; the
// random grasps below keep away from boundaries by far more (see near_a_boundary).
constexpr double kAgreement = 1e-9;

TwoFingerGrasp grasp_of(const ObjectDescription& object) {
  const auto placed = test::place(object);
  if (!placed) {
    ADD_FAILURE() << describe(std::get<ObjectError>(place_object(object)));
    return {};
  }
  const TwoFingerAnalysis analysis = analyze_two_fingers(*placed, 0, 1);
  if (!std::holds_alternative<TwoFingerGrasp>(analysis)) {
    ADD_FAILURE() << describe(std::get<FingersDoNotOppose>(analysis));
    return {};
  }
  return std::get<TwoFingerGrasp>(analysis);
}

// The block squeezed level from both sides at different heights: q = p1 = (3, 1.5);
// t2 = (p2 - q) x (1, 0) = 1, t3 = 0 - 3, t_g = 3 - 1.5; n24 = -1/3 + sin(pi)/cos(pi).
TEST(TwoFingerGrasp, HandComputedRectangle) {
  const TwoFingerGrasp grasp = grasp_of(test::rectangle());
  EXPECT_EQ(grasp.finger_1, 0U);
  EXPECT_EQ(grasp.finger_2, 1U);
  EXPECT_NEAR(grasp.summing_point.x, 3.0, kExact);
  EXPECT_NEAR(grasp.summing_point.y, 1.5, kExact);
  EXPECT_NEAR(grasp.t2, 1.0, kExact);
  EXPECT_NEAR(grasp.t3, -3.0, kExact);
  EXPECT_NEAR(grasp.t_g, 1.5, kExact);
  EXPECT_NEAR(grasp.configuration.ratio, -1.0 / 3.0, kExact);
  EXPECT_NEAR(*grasp.configuration.tg_ratio, -0.5, kExact);
  EXPECT_NEAR(grasp.n21, 1.0, kExact);
  EXPECT_NEAR(grasp.n23, 1.0 / 3.0, kExact);
  EXPECT_NEAR(grasp.n24, -1.0 / 3.0, kExact);
  EXPECT_EQ(grasp.result.outcome, Outcome::break4);
  EXPECT_NEAR(*grasp.result.c2_star, 1.5, kExact);  // -c40/n24 = 0.5 / (1/3)
}

// Fingers level with each other give t2 = 0 and a ratio of 0, never -0: a reader of
// "-0" would look for a meaning it does not have.
TEST(TwoFingerGrasp, LevelFingersGiveAPositiveZeroArm) {
  ObjectDescription block = test::rectangle();
  block.fingers = {{EdgePosition{1, 0.5}, "", std::nullopt},
                   {EdgePosition{3, 0.5}, "", std::nullopt}};
  const TwoFingerGrasp grasp = grasp_of(block);
  EXPECT_EQ(grasp.t2, 0.0);
  EXPECT_FALSE(std::signbit(grasp.t2));
  EXPECT_FALSE(std::signbit(grasp.configuration.ratio));
}

// The trapezoid at the middles of its slanted sides: n1 = (-2, -1)/sqrt 5 from (3.5, 1)
// meets x = 4 at q = (4, 1.25); n2 = (2, -1)/sqrt 5 at (0.5, 1) gives t2 = 4/sqrt 5; with
// t3 = -4 the ratio is -1/sqrt 5, and the symmetric squeeze jams.
TEST(TwoFingerGrasp, HandComputedTrapezoid) {
  const TwoFingerGrasp grasp = grasp_of(test::trapezoid());
  EXPECT_NEAR(grasp.summing_point.x, 4.0, kExact);
  EXPECT_NEAR(grasp.summing_point.y, 1.25, kExact);
  EXPECT_NEAR(grasp.t2, 4.0 / std::sqrt(5.0), kExact);
  EXPECT_NEAR(grasp.t3, -4.0, kExact);
  EXPECT_NEAR(grasp.t_g, 2.0, kExact);
  EXPECT_NEAR(grasp.configuration.ratio, -1.0 / std::sqrt(5.0), kExact);
  EXPECT_NEAR(grasp.configuration.psi1, kPi + std::atan(0.5) - kTwoPi, kExact);
  EXPECT_NEAR(grasp.configuration.psi2, -std::atan(0.5), kExact);
  EXPECT_EQ(grasp.result.outcome, Outcome::jam);
}

// Example (16), Fig. 6, P1 as an object: the paper's configuration and its outcome.
TEST(TwoFingerGrasp, PaperExample16AsAnObject) {
  const TwoFingerGrasp grasp = grasp_of(test::paper_p1());
  EXPECT_NEAR(grasp.result.psi1, kPi, kExact);
  EXPECT_NEAR(grasp.result.psi2, -kPi / 4, kExact);
  EXPECT_NEAR(grasp.configuration.ratio, -0.75, kExact);
  EXPECT_NEAR(*grasp.configuration.tg_ratio, -0.5, kExact);
  EXPECT_EQ(grasp.result.outcome, Outcome::break4);
  EXPECT_NEAR(*grasp.result.n24, -0.042893, kPaperDigits);
  EXPECT_NEAR(*grasp.result.c2_star, 11.656854, kPaperDigits);
  EXPECT_NEAR(*grasp.result.c1_star, 8.242641, kPaperDigits);
}

// Example (17), Fig. 8, P2 as an object.
TEST(TwoFingerGrasp, PaperExample17AsAnObject) {
  const TwoFingerGrasp grasp = grasp_of(test::paper_p2());
  EXPECT_NEAR(grasp.result.psi1, 7 * kPi / 6, kExact);
  EXPECT_NEAR(grasp.result.psi2, kPi / 4, kExact);
  EXPECT_NEAR(grasp.configuration.ratio, 0.7, kExact);
  EXPECT_NEAR(*grasp.configuration.tg_ratio, -0.5, kExact);
  EXPECT_EQ(grasp.result.outcome, Outcome::break3);
  EXPECT_NEAR(*grasp.result.n24, 0.401142, kPaperDigits);
  EXPECT_NEAR(*grasp.result.c2_star, 0.714286, kPaperDigits);
  EXPECT_NEAR(*grasp.result.c1_star, 0.583212, kPaperDigits);
}

// Two fingers both on the right side push toward -x together; a finger on top pushes
// straight down: neither pair opposes along x, so the object slides, and says why.
TEST(TwoFingerGrasp, FingersThatDoNotOpposeSlide) {
  ObjectDescription block = test::rectangle();
  block.fingers = {{EdgePosition{1, 0.3}, "a"}, {EdgePosition{1, 0.6}}, {EdgePosition{2, 0.5}}};
  const PlacedObject object = *test::place(block);
  const TwoFingerAnalysis same_side = analyze_two_fingers(object, 0, 1);
  ASSERT_TRUE(std::holds_alternative<FingersDoNotOppose>(same_side));
  EXPECT_EQ(outcome_of(same_side), Outcome::slide);
  EXPECT_EQ(describe(std::get<FingersDoNotOppose>(same_side)),
            "finger 0 (a) and finger 1 both push toward -x, so nothing balances them along the "
            "frictionless support: the object slides");
  const TwoFingerAnalysis vertical = analyze_two_fingers(object, 0, 2);
  ASSERT_TRUE(std::holds_alternative<FingersDoNotOppose>(vertical));
  EXPECT_EQ(std::get<FingersDoNotOppose>(vertical).pushes[1], HorizontalPush::neither);
}

// True near a decision boundary of classify, where two computations of the same grasp
// could decide differently; such grasps prove nothing about invariance.
bool near_a_boundary(const LiftabilityResult& r) {
  constexpr double kMargin = 1e-6;
  if (std::abs(std::cos(r.psi1)) < kMargin || std::abs(std::cos(r.psi2)) < kMargin) return true;
  if (std::abs(r.n23) < kMargin || (r.n24 && std::abs(*r.n24) < kMargin)) return true;
  if (r.c2_breaking_3 && r.c2_breaking_4 &&
      std::abs(*r.c2_breaking_3 - *r.c2_breaking_4) <
          1e-5 * std::max(*r.c2_breaking_3, *r.c2_breaking_4)) {
    return true;
  }
  return false;
}

struct RandomObjects {
  std::mt19937_64 random{2027};
  // A random resting object with two fingers that oppose, away from every boundary.
  std::pair<ObjectDescription, TwoFingerGrasp> next() {
    while (true) {
      const std::size_t n = std::uniform_int_distribution<std::size_t>(8, 40)(random);
      ObjectDescription object{"random", test::random_resting_polygon(random, n), {}, {},
                               test::random_fingers(random, n, 2)};
      const auto placed = test::place(object);
      if (!placed) continue;
      const TwoFingerAnalysis analysis = analyze_two_fingers(*placed, 0, 1);
      const auto* grasp = std::get_if<TwoFingerGrasp>(&analysis);
      if (!grasp || near_a_boundary(grasp->result)) continue;
      return {object, *grasp};
    }
  }
};

ObjectDescription transformed(ObjectDescription object, double scale, PlanarPoint shift,
                              bool mirror) {
  for (PlanarPoint& p : object.polygon.vertices) {
    p = {(mirror ? -p.x : p.x) * scale + shift.x, p.y * scale + shift.y};
  }
  return object;
}

// The vertices in the other order; edge i becomes edge n - 2 - i (mod n), run backwards.
ObjectDescription reversed(ObjectDescription object) {
  const std::size_t n = object.polygon.vertices.size();
  std::reverse(object.polygon.vertices.begin(), object.polygon.vertices.end());
  for (FingerDescription& finger : object.fingers) {
    auto& on_edge = std::get<EdgePosition>(finger.where);
    on_edge = {(2 * n - 2 - on_edge.edge) % n, 1.0 - on_edge.at};
  }
  return object;
}

void expect_same_grasp(const TwoFingerGrasp& a, const TwoFingerGrasp& b) {
  EXPECT_EQ(a.finger_1, b.finger_1);
  EXPECT_EQ(a.result.outcome, b.result.outcome);
  EXPECT_NEAR(a.result.psi1, b.result.psi1, kAgreement);
  EXPECT_NEAR(a.result.psi2, b.result.psi2, kAgreement);
  EXPECT_NEAR(a.configuration.ratio, b.configuration.ratio,
              kAgreement * (1 + std::abs(a.configuration.ratio)));
  EXPECT_NEAR(*a.configuration.tg_ratio, *b.configuration.tg_ratio, kAgreement);
}

Outcome mirrored(Outcome outcome) {
  if (outcome == Outcome::break3) return Outcome::break4;
  if (outcome == Outcome::break4) return Outcome::break3;
  return outcome;
}

// Translation changes nothing; uniform scaling keeps psi1, psi2, ratio and tg_ratio;
// reversing the vertex order (edges renumbered) changes nothing; mirroring left-right
// swaps the fingers' roles and break3 with break4, and the fingers' liftoff forces.
TEST(TwoFingerGrasp, InvariantsOnRandomObjects) {
  RandomObjects objects;
  PerOutcome<int> seen{};
  for (int i = 0; i < 2000; ++i) {
    const auto [object, grasp] = objects.next();
    ++seen[outcome_index(grasp.result.outcome)];
    SCOPED_TRACE(i);
    expect_same_grasp(grasp, grasp_of(transformed(object, 1.0, {123.25, -7.5}, false)));
    expect_same_grasp(grasp, grasp_of(transformed(object, 37.5, {0.0, 0.0}, false)));
    expect_same_grasp(grasp, grasp_of(reversed(object)));
    const TwoFingerGrasp mirror = grasp_of(transformed(object, 1.0, {0.0, 0.0}, true));
    EXPECT_EQ(mirror.finger_1, grasp.finger_2);
    EXPECT_EQ(mirror.result.outcome, mirrored(grasp.result.outcome));
    if (grasp.result.c2_star) {
      EXPECT_NEAR(*mirror.result.c2_star, *grasp.result.c1_star,
                  kAgreement * (1 + *grasp.result.c1_star));
    }
  }
  for (const Outcome outcome : {Outcome::jam, Outcome::break3, Outcome::break4}) {
    EXPECT_GT(seen[outcome_index(outcome)], 100) << outcome_name(outcome);
  }
}

// The null space of W, scaled to c2 = 1, is classify's closed forms (5)-(6).
TEST(TwoFingerGrasp, NullSpaceAgreesWithTheClosedForms) {
  RandomObjects objects;
  for (int i = 0; i < 2000; ++i) {
    const TwoFingerGrasp grasp = objects.next().second;
    const double scale = 1 + std::abs(grasp.n21) + std::abs(grasp.n24);
    EXPECT_NEAR(grasp.n21, *grasp.result.n21, kAgreement * scale);
    EXPECT_NEAR(grasp.n23, grasp.result.n23, kAgreement * scale);
    EXPECT_NEAR(grasp.n24, *grasp.result.n24, kAgreement * scale);
  }
}

// At c2* the forces of Eq. (3) hold equilibrium (1) to 1e-9 mg, with moments in units of
// the object's size, and none is negative beyond that.
TEST(TwoFingerGrasp, LiftoffForcesHoldEquilibrium) {
  constexpr double kResidual = 1e-9;
  RandomObjects objects;
  int lifting = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto [object, grasp] = objects.next();
    if (!grasp.result.c2_star || *grasp.result.c2_star > 1e3) continue;
    const PlacedObject placed = *test::place(object);
    const double size = bounding_size(placed.polygon);
    const double c2 = *grasp.result.c2_star;
    const double rho = *grasp.configuration.tg_ratio;
    const PlacedFinger& f1 = placed.fingers[grasp.finger_1];
    const PlacedFinger& f2 = placed.fingers[grasp.finger_2];
    struct Force {
      PlanarPoint at;
      double angle;
      double magnitude;
    };
    const Force forces[] = {{f1.point, f1.normal_angle, *grasp.result.c1_star},
                            {f2.point, f2.normal_angle, c2},
                            {placed.contact_3, kHalfPi, -rho + grasp.n23 * c2},
                            {placed.contact_4, kHalfPi, 1 + rho + grasp.n24 * c2},
                            {placed.centre_of_gravity, -kHalfPi, 1.0}};
    Eigen::Vector3d residual = Eigen::Vector3d::Zero();
    for (const Force& f : forces) {
      EXPECT_GE(f.magnitude, -kResidual);
      const double nx = std::cos(f.angle);
      const double ny = std::sin(f.angle);
      residual += f.magnitude * Eigen::Vector3d{nx, ny, (f.at.x * ny - f.at.y * nx) / size};
    }
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), kResidual) << i;
    ++lifting;
  }
  EXPECT_GT(lifting, 500);
}

}  // namespace
}  // namespace iglic
