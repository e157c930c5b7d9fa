#pragma once
// The general equilibrium path of the liftability model: the wrench matrix W of
// equation (1), W c = -w, built from any set of frictionless planar contacts, and its null
// space computed numerically (Trinkle and Paul 1989; docs/model.md).
//
// Column i of W is the unit wrench of contact i about the summing point q: the inward
// normal (cos psi_i, sin psi_i) and its moment arm t_i = (p_i - q) x n_i. For the two-finger
// grasp the closed forms of core/liftability.h follow from this matrix; grasps computed
// from object geometry and three-finger grasps use it directly.

#include <array>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "iglic/core/liftability.h"

namespace iglic {

/// One frictionless contact as W sees it.
struct PlanarContact {
  double normal_angle{};  ///< Direction of the inward unit normal, radians.
  double moment_arm{};    ///< (p - q) x n about the summing point q, in length units.
};

/// A planar point, in length units.
struct PlanarPoint {
  double x{};
  double y{};
};

/// Moment arm of a unit force along the direction `normal_angle` applied at `point`,
/// taken about `summing_point`: (p - q) x d (docs/model.md, conventions).
double moment_arm(PlanarPoint point, double normal_angle, PlanarPoint summing_point);

/// The wrench matrix of Eq. (1): one column (n_x, n_y, t) per contact.
Eigen::Matrix<double, 3, Eigen::Dynamic> wrench_matrix(std::span<const PlanarContact> contacts);

/// The wrench matrix of four contacts, fixed in size, for the two-finger grasp.
Eigen::Matrix<double, 3, 4> four_contact_wrench_matrix(std::span<const PlanarContact, 4> contacts);

/// The external wrench w of Eq. (1) for the object's weight, in units of mg: force
/// (0, -1) whose moment arm about q is `weight_moment_arm` (t_g, in the same length units
/// as the contacts' moment arms).
Eigen::Vector3d gravity_wrench(double weight_moment_arm);

/// An orthonormal basis of the null space of W, one column per dimension. Singular values
/// at most kBoundaryTolerance times the largest count as zero. Four contacts of full rank,
/// the two-finger grasp's W, take the closed form, the cofactor vector (its sign is
/// either); any other W, or one near rank-deficient, null_space_basis_by_svd.
Eigen::MatrixXd null_space_basis(const Eigen::Matrix<double, 3, Eigen::Dynamic>& wrench);

/// The null space of a 3 x 4 W of full rank in closed form: the cofactor vector (entry i
/// is (-1)^i det of W without column i), of unit length. Empty where its length does not
/// prove the rank (|n| > kBoundaryTolerance |W|_F^3), for the SVD to decide.
std::optional<Eigen::Vector4d> full_rank_null_vector(const Eigen::Matrix<double, 3, 4>& wrench);

/// null_space_basis by a full singular value decomposition, whatever W: the independent
/// check of the closed form.
Eigen::MatrixXd null_space_basis_by_svd(const Eigen::Matrix<double, 3, Eigen::Dynamic>& wrench);

/// The four contacts of a two-finger grasp in the units the ratio form uses, |t3| = 1:
/// finger 1 (t1 = 0), finger 2 (t2 = ratio * t3), support contact 3 (t3 = -1) and support
/// contact 4 (t4 = 0), both pushing up.
std::array<PlanarContact, 4> two_finger_contacts(const GraspConfiguration& grasp);

}  // namespace iglic
