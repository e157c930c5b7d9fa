#include "iglic/core/wrench.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "iglic/core/angles.h"
#include "iglic/core/liftability.h"

namespace iglic {
namespace {

// Closed forms and numerical linear algebra agree to many digits away from the boundaries;
// this allows for the conditioning of W when cos psi1 is small (about 1e-3 at the least
// below, so errors grow to about 1e3 times machine epsilon).
constexpr double kAgreement = 1e-9;

struct RandomGrasps {
  std::mt19937_64 random{2026};
  // Uniform over the chart's interior and a margin outside it, so that every region (slide,
  // jam, B3, B4, both) is drawn many times.
  GraspConfiguration next() {
    std::uniform_real_distribution<double> psi1(kHalfPi - 0.3, 3 * kHalfPi + 0.3);
    std::uniform_real_distribution<double> psi2(-kHalfPi - 0.3, kHalfPi + 0.3);
    std::uniform_real_distribution<double> ratio(-2.5, 2.5);
    std::uniform_real_distribution<double> tg_ratio(-0.95, -0.05);
    return {psi1(random), psi2(random), ratio(random), tg_ratio(random)};
  }
};

// The independent computation: the force magnitudes c1, c3, c4 that hold W c = -w for a
// given finger-2 force c2, solved directly from equilibrium (1) by LU decomposition.
Eigen::Vector4d equilibrium_with_c2(const GraspConfiguration& grasp, double c2) {
  const auto contacts = two_finger_contacts(grasp);
  const Eigen::Matrix<double, 3, Eigen::Dynamic> wrench = wrench_matrix(contacts);
  const Eigen::Vector3d weight = gravity_wrench(-*grasp.tg_ratio);  // t_g = rho_g t3, t3 = -1
  // Unknowns c1, c3, c4; c2 moves to the right-hand side.
  Eigen::Matrix3d a;
  a << wrench.col(0), wrench.col(2), wrench.col(3);
  const Eigen::Vector3d b = -weight - c2 * wrench.col(1);
  const Eigen::Vector3d x = a.fullPivLu().solve(b);
  return {x(0), c2, x(1), x(2)};
}

// The null space of W, computed by SVD, is the line of Eq. (3): [n21, 1, n23, n24].
TEST(NullSpace, MatchesTheClosedFormsOnRandomGrasps) {
  RandomGrasps grasps;
  int compared = 0;
  for (int i = 0; i < 10000; ++i) {
    const GraspConfiguration grasp = grasps.next();
    const LiftabilityResult result = classify(grasp);
    if (!result.n21 || std::abs(std::cos(grasp.psi1)) < 1e-3) continue;
    const auto contacts = two_finger_contacts(grasp);
    const Eigen::MatrixXd basis = null_space_basis(wrench_matrix(contacts));
    ASSERT_EQ(basis.cols(), 1);
    const Eigen::Vector4d null_vector = basis.col(0) / basis(1, 0);
    const double scale = 1.0 + null_vector.cwiseAbs().maxCoeff();
    EXPECT_NEAR(null_vector(0), *result.n21, kAgreement * scale);
    EXPECT_NEAR(null_vector(2), result.n23, kAgreement * scale);
    EXPECT_NEAR(null_vector(3), *result.n24, kAgreement * scale);
    ++compared;
  }
  EXPECT_GT(compared, 9000);
}

// The closed form for four contacts (the cofactor vector) spans the same line as the SVD,
// to rounding, on random grasps and on random 3 x 4 matrices, and leaves a matrix of lower
// rank to the SVD.
TEST(NullSpace, ClosedFormAgreesWithTheSvd) {
  RandomGrasps grasps;
  std::mt19937_64 random(34);
  std::uniform_real_distribution<double> entry(-2.0, 2.0);
  for (int i = 0; i < 10000; ++i) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> w(3, 4);
    if (i % 2 == 0) {
      w = wrench_matrix(two_finger_contacts(grasps.next()));
    } else {
      for (Eigen::Index k = 0; k < w.size(); ++k) w(k) = entry(random);
    }
    const Eigen::MatrixXd closed = null_space_basis(w);
    const Eigen::MatrixXd svd = null_space_basis_by_svd(w);
    ASSERT_EQ(closed.cols(), svd.cols());
    if (closed.cols() != 1) continue;
    EXPECT_NEAR(closed.col(0).norm(), 1.0, 4 * std::numeric_limits<double>::epsilon());
    // The same unit vector up to its sign: |n . m| = 1.
    const double size = w.norm();
    EXPECT_NEAR(std::abs(closed.col(0).dot(svd.col(0))), 1.0, 1e-12) << w;
    EXPECT_LT((w * closed).norm(), 64 * std::numeric_limits<double>::epsilon() * size) << w;
  }
  Eigen::Matrix<double, 3, Eigen::Dynamic> rank_two(3, 4);
  rank_two << 1, 0, 1, 2,
              0, 1, 1, 3,
              1, 1, 2, 5;
  EXPECT_EQ(null_space_basis(rank_two).cols(), 2);
}

// Eq. (3)-(4): before the fingers push (c2 = 0) the support carries the weight as c30, c40.
TEST(DirectSolve, SupportForcesAtRestAreC30AndC40) {
  const GraspConfiguration grasp{kPi, -kPi / 4, -0.75, -0.3};
  const Eigen::Vector4d forces = equilibrium_with_c2(grasp, 0.0);
  EXPECT_NEAR(forces(0), 0.0, 1e-15);
  EXPECT_NEAR(forces(2), 0.3, 1e-15);   // c30 = -rho_g mg
  EXPECT_NEAR(forces(3), 0.7, 1e-15);   // c40 = (1 + rho_g) mg
}

// The outcome and c2* of the closed forms agree with a direct solve of equilibrium (1)-(2):
// at c2* the breaking contact's force is zero and every other force is non-negative; just
// before it every force is positive; for jam, no squeeze drives a support force to zero.
TEST(DirectSolve, AgreesWithClosedFormsOnRandomGrasps) {
  RandomGrasps grasps;
  PerOutcome<int> seen{};
  for (int i = 0; i < 10000; ++i) {
    const GraspConfiguration grasp = grasps.next();
    const LiftabilityResult result = classify(grasp);
    ++seen[outcome_index(result.outcome)];
    if (result.outcome == Outcome::slide) {
      // With one finger in the wrong half-plane, the x-balance (9) needs c1 < 0 when
      // c2 > 0: no squeeze with both fingers pushing holds the object. (With both fingers in
      // the wrong halves the labels 1 and 2 are merely swapped; the chart calls that slide
      // too, as it is outside regions S and S'.)
      const bool one_wrong_half = (std::cos(result.psi1) > 0) == (std::cos(result.psi2) > 0);
      if (!result.n21 || !one_wrong_half || std::abs(std::cos(result.psi1)) < 1e-6 ||
          std::abs(std::cos(result.psi2)) < 1e-6) {
        continue;
      }
      const Eigen::Vector4d forces = equilibrium_with_c2(grasp, 1.0);
      EXPECT_LT(forces(0), 0.0) << "slide grasp " << i << " balances with c1 >= 0";
      continue;
    }
    if (std::abs(std::cos(result.psi1)) < 1e-3) continue;
    const Eigen::Vector4d unit = equilibrium_with_c2(grasp, 1.0) - equilibrium_with_c2(grasp, 0.0);
    if (result.outcome == Outcome::jam) {
      EXPECT_GE(unit(2), -kAgreement);
      EXPECT_GE(unit(3), -kAgreement);
      continue;
    }
    const double c2_star = *result.c2_star;
    const Eigen::Vector4d at_liftoff = equilibrium_with_c2(grasp, c2_star);
    const double tolerance = kAgreement * (1.0 + c2_star * (1.0 + unit.cwiseAbs().maxCoeff()));
    EXPECT_GE(at_liftoff.minCoeff(), -tolerance);
    EXPECT_NEAR(at_liftoff(0), *result.c1_star, tolerance);
    if (result.outcome == Outcome::break3 || result.outcome == Outcome::break34) {
      EXPECT_NEAR(at_liftoff(2), 0.0, tolerance);
    }
    if (result.outcome == Outcome::break4 || result.outcome == Outcome::break34) {
      EXPECT_NEAR(at_liftoff(3), 0.0, tolerance);
    }
    const Eigen::Vector4d before = equilibrium_with_c2(grasp, 0.999 * c2_star);
    EXPECT_GT(before.minCoeff(), 0.0);
  }
  for (const Outcome outcome : {Outcome::slide, Outcome::jam, Outcome::break3, Outcome::break4}) {
    EXPECT_GT(seen[outcome_index(outcome)], 500) << outcome_name(outcome);
  }
}

// The moment arm is (p - q) x d: for the support's upward normal it is x_p - x_q, so
// t3 = x3 - x4 < 0 with contact 3 to the left of q (docs/model.md, conventions).
TEST(MomentArm, FollowsTheCrossProductConvention) {
  const PlanarPoint q{2.0, 5.0};
  EXPECT_DOUBLE_EQ(moment_arm({-1.0, 0.0}, kHalfPi, q), -3.0);
  EXPECT_NEAR(moment_arm({2.0, 0.0}, kHalfPi, q), 0.0, 1e-15);
  // The weight's arm: (g - q) x (0, -1) = x_q - x_g.
  EXPECT_NEAR(moment_arm({1.5, 1.0}, -kHalfPi, q), 0.5, 1e-15);
}

// A wrench matrix with a repeated column has a two-dimensional null space, as a
// three-finger grasp does.
TEST(NullSpace, HasOneDimensionPerExtraContact) {
  const std::array<PlanarContact, 5> contacts = {
      {{kPi, 0.0}, {0.3, 0.4}, {kHalfPi, -1.0}, {kHalfPi, 0.0}, {2.8, 0.7}}};
  const Eigen::Matrix<double, 3, Eigen::Dynamic> wrench = wrench_matrix(contacts);
  const Eigen::MatrixXd basis = null_space_basis(wrench);
  ASSERT_EQ(basis.cols(), 2);
  EXPECT_LT((wrench * basis).norm(), 1e-14);
}

}  // namespace
}  // namespace iglic
