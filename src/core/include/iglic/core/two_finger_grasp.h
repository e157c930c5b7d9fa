#pragma once
// From a placed object with two fingers to the chart (docs/model.md, "From an object to
// the chart"). Finger 1 is the finger whose inward normal points toward -x (region S,
// cos psi1 < 0), finger 2 the one toward +x (region S'), both decided with the boundary
// tolerance of core/tolerance.h; where no labelling does that, the object slides. The
// summing point q is where finger 1's line of action meets the vertical through contact
// 4. The moment arms about q, t2 = (p2 - q) x n2, t3 = x3 - x4 and t_g = x4 - x_g, come
// from moment_arm, and the null-space coefficients n21, n23, n24 of Eq. (3) from the
// null space of the wrench matrix W of Eq. (1); the outcome is classify()'s for psi1,
// psi2, t2/t3 and t_g/t3.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>

#include "iglic/core/liftability.h"
#include "iglic/core/object.h"
#include "iglic/core/wrench.h"

namespace iglic {

/// The grasp of two fingers that oppose each other along x, in the paper's terms.
struct TwoFingerGrasp {
  std::size_t finger_1{};  ///< Index in PlacedObject::fingers of the finger in region S.
  std::size_t finger_2{};  ///< Index of the finger in region S'.
  PlanarPoint contact_3{};
  PlanarPoint contact_4{};
  PlanarPoint centre_of_gravity{};
  PlanarPoint summing_point{};  ///< q, length units.
  double t2{};   ///< Finger 2's moment arm about q, length units.
  double t3{};   ///< Contact 3's, x3 - x4 < 0.
  double t_g{};  ///< The weight's, x4 - x_g.
  /// Eq. (3)'s coefficients, c1, c3 and c4 per unit of c2, from the null space of W.
  double n21{};
  double n23{};
  double n24{};
  GraspConfiguration configuration{};  ///< psi1, psi2, t2/t3 and t_g/t3.
  LiftabilityResult result{};          ///< classify(configuration).
};

/// Where a finger touches and the direction it pushes: all the chart needs of it.
struct FingerContact {
  PlanarPoint point{};    ///< Length units.
  double normal_angle{};  ///< psi, the inward normal's direction, radians.
};

/// What the support and the weight give the chart: contacts 3 and 4 and the centre of
/// gravity, in the support's frame.
struct SupportedWeight {
  PlanarPoint contact_3{};
  PlanarPoint contact_4{};
  PlanarPoint centre_of_gravity{};
};

/// Two fingers labelled for the chart, with the moment arms about q in closed form.
struct ChartLabelling {
  std::size_t finger_1{};  ///< 0 or 1: which of the two contacts is in region S.
  std::size_t finger_2{};
  PlanarPoint summing_point{};  ///< q, length units.
  double t2{};
  double t3{};
  double t_g{};
  GraspConfiguration configuration{};  ///< psi1, psi2, t2/t3 and t_g/t3.
};

/// The chart's labelling and configuration of two finger contacts, by the closed forms
/// of docs/model.md ("From an object to the chart"), without the null space that
/// analyze_two_fingers adds: empty where the fingers do not oppose along x. The weight
/// must pass strictly between the support contacts (7) for the configuration to be valid.
std::optional<ChartLabelling> label_for_chart(const std::array<FingerContact, 2>& fingers,
                                              const SupportedWeight& support);

/// Which way a finger pushes along x: its inward normal's cos, with the boundary tolerance.
enum class HorizontalPush { toward_minus_x, neither, toward_plus_x };

/// The push of a finger whose inward normal has direction `normal_angle`, radians.
HorizontalPush horizontal_push(double normal_angle);

/// Two fingers that do not push against each other along x: neither labelling puts one
/// in region S and the other in S', so no squeeze holds the object on the frictionless
/// support, and it slides.
struct FingersDoNotOppose {
  std::array<std::size_t, 2> fingers{};  ///< Indices in PlacedObject::fingers, as asked.
  std::array<std::string, 2> names{};
  std::array<HorizontalPush, 2> pushes{};
};

/// The two-finger answer: a grasp on the chart, or the reason the object slides.
using TwoFingerAnalysis = std::variant<TwoFingerGrasp, FingersDoNotOppose>;

/// The grasp of fingers `a` and `b` of `object`. Precondition: a != b, both are indices of
/// object.fingers, and `object` came from place_object.
TwoFingerAnalysis analyze_two_fingers(const PlacedObject& object, std::size_t a, std::size_t b);

/// The outcome: classify's for a grasp, `slide` where the fingers do not oppose.
Outcome outcome_of(const TwoFingerAnalysis& analysis);

/// Why the object slides, in one plain sentence.
std::string describe(const FingersDoNotOppose& reason);

}  // namespace iglic
