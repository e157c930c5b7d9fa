#include "iglic/core/wrench.h"

#include <cmath>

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

Eigen::MatrixXd null_space_basis(const Eigen::Matrix<double, 3, Eigen::Dynamic>& wrench) {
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
