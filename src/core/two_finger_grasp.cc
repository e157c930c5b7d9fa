#include "iglic/core/two_finger_grasp.h"

#include <cassert>
#include <cmath>

#include "iglic/core/angles.h"
#include "iglic/core/tolerance.h"

namespace iglic {
namespace {

std::string direction_words(HorizontalPush push) {
  switch (push) {
    case HorizontalPush::toward_minus_x: return "toward -x";
    case HorizontalPush::toward_plus_x: return "toward +x";
    case HorizontalPush::neither: return "straight up or down";
  }
  assert(false && "unknown HorizontalPush");
  return "";
}

}  // namespace

HorizontalPush horizontal_push(double normal_angle) {
  // Regions S (10) and S' (11): cos psi is at most 1 in size, so that is its scale.
  switch (sign_with_tolerance(std::cos(normal_angle), 1.0)) {
    case -1: return HorizontalPush::toward_minus_x;
    case 1: return HorizontalPush::toward_plus_x;
    default: return HorizontalPush::neither;
  }
}

std::optional<ChartLabelling> label_for_chart(const std::array<FingerContact, 2>& fingers,
                                              const SupportedWeight& support) {
  const HorizontalPush push_a = horizontal_push(fingers[0].normal_angle);
  const HorizontalPush push_b = horizontal_push(fingers[1].normal_angle);
  ChartLabelling labelling;
  if (push_a == HorizontalPush::toward_minus_x && push_b == HorizontalPush::toward_plus_x) {
    labelling.finger_1 = 0;
    labelling.finger_2 = 1;
  } else if (push_b == HorizontalPush::toward_minus_x && push_a == HorizontalPush::toward_plus_x) {
    labelling.finger_1 = 1;
    labelling.finger_2 = 0;
  } else {
    return std::nullopt;
  }
  const FingerContact& finger_1 = fingers[labelling.finger_1];
  const FingerContact& finger_2 = fingers[labelling.finger_2];
  const double psi1 = finger_1.normal_angle;
  const double psi2 = finger_2.normal_angle;
  // q = p1 + lambda n1 on the vertical through contact 4 (docs/model.md, conventions).
  const double lambda = (support.contact_4.x - finger_1.point.x) / std::cos(psi1);
  labelling.summing_point = {support.contact_4.x, finger_1.point.y + lambda * std::sin(psi1)};
  const PlanarPoint q = labelling.summing_point;
  // + 0.0 turns a negative zero (a finger level with q) into zero, as a reader expects.
  labelling.t2 = moment_arm(finger_2.point, psi2, q) + 0.0;
  // The support's normals and the weight are exactly vertical, so their moment arms are
  // differences of x alone: t3 = x3 - x4 and t_g = x4 - x_g (q lies on x = x4). Through
  // moment_arm, cos(pi/2) = 6e-17 times the height of q would put them an ulp off.
  labelling.t3 = support.contact_3.x - q.x;
  labelling.t_g = q.x - support.centre_of_gravity.x;
  // + 0.0 as for t2: t2 = 0 over t3 < 0 would give a ratio of -0.
  labelling.configuration = {psi1, psi2, labelling.t2 / labelling.t3 + 0.0,
                             labelling.t_g / labelling.t3};
  return labelling;
}

TwoFingerAnalysis analyze_two_fingers(const PlacedObject& object, std::size_t a, std::size_t b) {
  assert(a != b && a < object.fingers.size() && b < object.fingers.size());
  const PlacedFinger& finger_a = object.fingers[a];
  const PlacedFinger& finger_b = object.fingers[b];
  const std::optional<ChartLabelling> labelling = label_for_chart(
      {{{finger_a.point, finger_a.normal_angle}, {finger_b.point, finger_b.normal_angle}}},
      {object.contact_3, object.contact_4, object.centre_of_gravity});
  if (!labelling) {
    return FingersDoNotOppose{{a, b},
                              {finger_a.name, finger_b.name},
                              {horizontal_push(finger_a.normal_angle), horizontal_push(finger_b.normal_angle)}};
  }
  TwoFingerGrasp grasp;
  grasp.finger_1 = labelling->finger_1 == 0 ? a : b;
  grasp.finger_2 = labelling->finger_2 == 0 ? a : b;
  const PlacedFinger& finger_1 = object.fingers[grasp.finger_1];
  const double psi1 = finger_1.normal_angle;
  const double psi2 = object.fingers[grasp.finger_2].normal_angle;
  grasp.contact_3 = object.contact_3;
  grasp.contact_4 = object.contact_4;
  grasp.centre_of_gravity = object.centre_of_gravity;
  grasp.summing_point = labelling->summing_point;
  const PlanarPoint q = grasp.summing_point;
  grasp.t2 = labelling->t2;
  grasp.t3 = labelling->t3;
  grasp.t_g = labelling->t_g;

  // Eq. (1): W about q, moment arms in units of |t3| so that its rows have like sizes
  // (which leaves the null space as it is). t1 and t4 are zero but for rounding.
  const double unit = std::abs(grasp.t3);
  const std::array<PlanarContact, 4> contacts{{
      {psi1, moment_arm(finger_1.point, psi1, q) / unit},
      {psi2, grasp.t2 / unit},
      {kHalfPi, grasp.t3 / unit},
      {kHalfPi, moment_arm(object.contact_4, kHalfPi, q) / unit},
  }};
  // With cos psi1 != 0 and t3 != 0, fingers 1 and the support span the plane's wrenches,
  // so W has rank 3 and the null space is the line of Eq. (3): in closed form, or by the
  // SVD where W is too near a lower rank for the closed form to tell.
  const Eigen::Matrix<double, 3, 4> wrench = four_contact_wrench_matrix(contacts);
  Eigen::Vector4d null_vector;
  if (const auto closed = full_rank_null_vector(wrench)) {
    null_vector = *closed;
  } else {
    const Eigen::MatrixXd basis = null_space_basis_by_svd(wrench);
    assert(basis.cols() == 1);
    null_vector = basis.col(0);
  }
  const Eigen::Vector4d direction = null_vector / null_vector(1);  // scaled to c2 = 1
  grasp.n21 = direction(0);
  grasp.n23 = direction(2);
  grasp.n24 = direction(3);

  grasp.configuration = labelling->configuration;
  assert(!grasp_configuration_error(grasp.configuration));
  grasp.result = classify(grasp.configuration);
  return grasp;
}

Outcome outcome_of(const TwoFingerAnalysis& analysis) {
  if (const auto* grasp = std::get_if<TwoFingerGrasp>(&analysis)) return grasp->result.outcome;
  return Outcome::slide;
}

std::string describe(const FingersDoNotOppose& reason) {
  const std::string first = finger_label(reason.fingers[0], reason.names[0]);
  const std::string second = finger_label(reason.fingers[1], reason.names[1]);
  std::string text;
  if (reason.pushes[0] == HorizontalPush::neither && reason.pushes[1] == HorizontalPush::neither) {
    // Nothing pushes sideways, so nothing pushes the object away either; but nothing can
    // hold it along the support, which is the chart's edge (psi = +-pi/2) and counts as slide.
    return first + " and " + second +
           " both push straight up or down, so no squeeze can hold the object along the "
           "frictionless support: the grasp lies on the chart's edge, which counts as slide";
  }
  if (reason.pushes[0] == reason.pushes[1]) {
    text = first + " and " + second + " both push " + direction_words(reason.pushes[0]);
  } else {
    text = first + " pushes " + direction_words(reason.pushes[0]) + " and " + second +
           " pushes " + direction_words(reason.pushes[1]);
  }
  return text + ", so nothing balances them along the frictionless support: the object slides";
}

}  // namespace iglic
