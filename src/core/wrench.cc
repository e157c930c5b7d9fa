#include "iglic/core/wrench.h"

#include <cmath>
#include <optional>

#include <Eigen/SVD>

#include "iglic/core/angles.h"
#include "iglic/core/tolerance.h"

namespace iglic {

double moment_arm(PlanarPoint point, double normal_angle, PlanarPoint summing_point) {
  const double dx = point.x - summing_point.x;
  const double dy = point.y - summing_point.y;
  return dx * std::sin(normal_angle) - dy * std::cos(normal_angle);
}

Eigen::Matrix<double, 3, Eigen::Dynamic> wrench_matrix(std::span<const PlanarContact> contacts) {
  Eigen::Matrix<double, 3, Eigen::Dynamic> wrench(3, static_cast<Eigen::Index>(contacts.size()));
  for (Eigen::Index i = 0; i < wrench.cols(); ++i) {
    const PlanarContact& contact = contacts[static_cast<std::size_t>(i)];
    wrench.col(i) << std::cos(contact.normal_angle), std::sin(contact.normal_angle),
        contact.moment_arm;
  }
  return wrench;
}

Eigen::Vector3d gravity_wrench(double weight_moment_arm) {
  return {0.0, -1.0, weight_moment_arm};
}

// The null space of a 3 x 4 W of full rank: the cofactor vector, entry i = (-1)^i times the
// determinant of W without column i (expanding det [r; W] along a row r shows that
// W n = 0), of unit length. Its length is the product of W's singular values
// (Cauchy-Binet), s1 s2 s3 <= s1 F^2 with F = |W|_Frobenius >= s1, so where
// |n| > kBoundaryTolerance F^3, s3 / s1 > kBoundaryTolerance and the SVD would give rank
// 3 too. Empty where that test fails, for the SVD to decide.
std::optional<Eigen::Vector4d> full_rank_null_vector(const Eigen::Matrix<double, 3, 4>& w) {
  // det [a b c] = a . (b x c)
  const auto minor = [&w](int a, int b, int c) {
    return w(0, a) * (w(1, b) * w(2, c) - w(2, b) * w(1, c)) -
           w(1, a) * (w(0, b) * w(2, c) - w(2, b) * w(0, c)) +
           w(2, a) * (w(0, b) * w(1, c) - w(1, b) * w(0, c));
  };
  const Eigen::Vector4d cofactors{minor(1, 2, 3), -minor(0, 2, 3), minor(0, 1, 3), -minor(0, 1, 2)};
  const double length = cofactors.norm();
  const double frobenius = w.norm();
  if (!(length > kBoundaryTolerance * frobenius * frobenius * frobenius)) return std::nullopt;
  return Eigen::Vector4d(cofactors / length);
}

Eigen::Matrix<double, 3, 4> four_contact_wrench_matrix(std::span<const PlanarContact, 4> contacts) {
  Eigen::Matrix<double, 3, 4> wrench;
  for (Eigen::Index i = 0; i < 4; ++i) {
    const PlanarContact& contact = contacts[static_cast<std::size_t>(i)];
    wrench.col(i) << std::cos(contact.normal_angle), std::sin(contact.normal_angle),
        contact.moment_arm;
  }
  return wrench;
}

Eigen::MatrixXd null_space_basis(const Eigen::Matrix<double, 3, Eigen::Dynamic>& wrench) {
  if (wrench.cols() == 4) {
    if (const auto vector = full_rank_null_vector(wrench)) return *vector;
  }
  return null_space_basis_by_svd(wrench);
}

Eigen::MatrixXd null_space_basis_by_svd(const Eigen::Matrix<double, 3, Eigen::Dynamic>& wrench) {
  // The right singular vectors of W beyond its rank span its null space.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(wrench, Eigen::ComputeFullV);
  const Eigen::VectorXd& singular = svd.singularValues();
  const double largest = singular.size() > 0 ? singular(0) : 0.0;
  Eigen::Index rank = 0;
  while (rank < singular.size() &&
         singular(rank) > kBoundaryTolerance * largest) {
    ++rank;
  }
  return svd.matrixV().rightCols(wrench.cols() - rank);
}

std::array<PlanarContact, 4> two_finger_contacts(const GraspConfiguration& grasp) {
  constexpr double t3 = -1.0;
  return {{{grasp.psi1, 0.0},
           {grasp.psi2, grasp.ratio * t3},
           {kHalfPi, t3},
           {kHalfPi, 0.0}}};
}

}  // namespace iglic
