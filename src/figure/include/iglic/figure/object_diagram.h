#pragma once
// What the grasp diagram of an object shows (the paper's Figs. 1, 6, 8 and 10), as plain data
// for a drawing layer to draw: the object resting on the support with contacts 3 and 4, its
// centre of gravity G with the weight, each finger's contact with its force along the
// inward normal and its line of action, the summing point q, the motion that squeezing
// starts, and, beside it, the grasp's point P and curve C on the chart (docs/model.md,
// "From an object to the chart" and "Three or more fingers"). Points are in the object's
// length units in the support's frame (x right, y up), angles in radians counter-clockwise
// from +x, forces in units of mg. This layer decides what is on the diagram and where in
// the object's plane; the render layer decides how it looks on the page.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "iglic/core/contact_warnings.h"
#include "iglic/core/finger_feasibility.h"
#include "iglic/core/object.h"
#include "iglic/core/outcome.h"
#include "iglic/core/polygon.h"
#include "iglic/core/two_finger_grasp.h"
#include "iglic/figure/chart_figure.h"

namespace iglic::figure {

// Sizes on the diagram, as fractions of the object's size (bounding_size, the diagonal of
// its bounding box), so that a diagram looks the same at any scale of the object.

/// The longest finger force arrow.
inline constexpr double kLongestForceArrow = 0.3;
/// A finger force arrow whose force is not known (a grasp that never lifts).
inline constexpr double kUnitForceArrow = 0.2;
/// The weight's arrow where it is not drawn to the fingers' scale; and the shortest arrow
/// that is worth drawing to scale.
inline constexpr double kWeightArrow = 0.15;
inline constexpr double kShortestWeightArrow = 0.06;
/// The shortest finger force arrow: a force smaller than that on the diagram's scale is drawn
/// this long, and the diagram says that it is not to scale.
inline constexpr double kShortestForceArrow = 0.06;
/// The most of the height of G above the support that a weight arrow drawn to scale takes,
/// so that its head stays clear of the support line.
inline constexpr double kWeightRoom = 0.85;
/// How close a finger's arrow drawn from its contact inward may come to G, the weight or
/// another finger's arrow before it is drawn from outside instead.
inline constexpr double kArrowClearance = 0.03;
/// The rotation arrow's radius about the contact that stays.
inline constexpr double kRotationRadius = 0.16;
/// How far the support line reaches beyond the object on either side.
inline constexpr double kSupportOverhang = 0.08;
/// The margin of the window around everything drawn.
inline constexpr double kWindowMargin = 0.04;
/// How far from the object's bounding box, in object sizes, q may lie and still be drawn;
/// a q farther away (finger 1 pushing nearly straight up or down) would shrink the object
/// to a speck, so the diagram says where it is instead.
inline constexpr double kFarthestSummingPoint = 1.0;

/// A straight arrow from `tail` to `tip`, length units.
struct Arrow {
  PlanarPoint tail{};
  PlanarPoint tip{};
};

/// An axis-aligned box in the object's plane, length units, y up.
struct DiagramBounds {
  double x_min{};
  double y_min{};
  double x_max{};
  double y_max{};
};

/// What a label names, which decides its font.
enum class LabelKind {
  name,   ///< A point of the diagram: a finger, a support contact, q, G.
  force,  ///< A force's size beside its arrow: "c₁* = 8.24 mg", "mg".
};

/// A name to be placed near the point it names.
struct DiagramLabel {
  std::string text{};
  PlanarPoint anchor{};  ///< The point it names, length units.
  /// Where to look first for room, radians counter-clockwise from +x: away from the object.
  double direction{};
  LabelKind kind{LabelKind::name};
  /// A shorter text to place where `text` finds no room: a finger's role or index without
  /// its name ("finger 1" for "finger 1 (thumb)"); empty where there is none.
  std::string short_text{};
  /// For a force's size: the arrow it sizes. A place nearer another force's arrow would
  /// name the wrong force.
  std::optional<Arrow> arrow{};
};

/// How a support contact fares when squeezing starts.
enum class ContactFate {
  stays,      ///< It keeps touching the support.
  breaks,     ///< Its force reaches zero: it lifts off.
  may_break,  ///< One of the two breaks, but which is not known (break3or4).
};

/// Contact 3 or 4, where the object touches the support.
struct SupportContact {
  PlanarPoint point{};
  int number{};  ///< 3 (left) or 4 (right).
  ContactFate fate{ContactFate::stays};
};

/// A finger on the object.
struct DiagramFinger {
  std::size_t index{};  ///< In PlacedObject::fingers.
  PlanarPoint contact{};
  double normal_angle{};  ///< psi, the inward normal's direction.
  /// The finger's force, from the contact along the inward normal, as long as the force
  /// (all forces of a diagram share one scale) or kUnitForceArrow where it is not known;
  /// empty where the force shown is zero. Where pushes_from_outside, the arrow lies
  /// outside the object and ends at the contact instead, pointing the same way.
  std::optional<Arrow> force{};
  /// The arrow is drawn from outside: from the contact inward it would have covered G, the
  /// weight or another finger's arrow, or run out of the object.
  bool pushes_from_outside{};
  /// The force's size, units of mg, where known: c1* or c2* (8) at liftoff for two
  /// fingers, the drawn witness's force for more.
  std::optional<double> force_size{};
  /// The line of action: the line through the contact along the normal, across the window
  /// above the support.
  Segment line_of_action{};
  bool warned{};  ///< A contact warning names this finger (see the diagram's notes).
};

/// A rotation arrow: the object turns about the support contact that stays.
struct RotationArrow {
  PlanarPoint pivot{};  ///< The contact it turns about.
  double radius{};      ///< Length units.
  /// The arc runs from `from_angle` to `to_angle`, radians counter-clockwise from +x about
  /// the pivot; the arrowhead is at `to_angle`, so to_angle < from_angle for clockwise.
  double from_angle{};
  double to_angle{};
  bool clockwise{};
};

/// The motion that squeezing starts, and the words for it.
struct PredictedMotion {
  /// The outcome whose colour and shape the motion is drawn in; for three or more fingers
  /// the drawn witness's (jam where no forces can break a support contact).
  std::optional<Outcome> outcome{};
  /// "contact 4 breaks: rolls counter-clockwise about contact 3".
  std::string caption{};
  /// One for a roll, two (each may happen) for break3or4, none otherwise.
  std::vector<RotationArrow> rotations{};
  /// Lifting clear (up, above the object) or sliding (along the support), where it does.
  std::optional<Arrow> translation{};
};

/// Which of the exact answers' forces a diagram of three or more fingers draws.
enum class DrawnWitness { none, lift_clear, break3, break4 };

/// The exact answer for three or more fingers (core/finger_feasibility.h).
struct MultiFingerAnswer {
  bool can_break3{};
  bool can_break4{};
  bool can_lift_clear{};
  /// The witness drawn: lifting clear where it can, else the contact that breaks with the
  /// smaller total finger force (contact 3 where they tie); none where neither can break.
  DrawnWitness drawn{DrawnWitness::none};
  /// "contact 3 can break; contact 4 can break; the fingers cannot lift it clear".
  std::string answer{};
};

/// Everything a drawing layer needs to draw one object's grasp.
struct ObjectDiagram {
  std::string title{};
  Polygon polygon{};  ///< As it rests, length units.
  double support_height{};
  /// The support line runs from support_x_min to support_x_max at support_height.
  double support_x_min{};
  double support_x_max{};
  std::array<SupportContact, 2> contacts{};  ///< Contact 3, then contact 4.
  PlanarPoint centre_of_gravity{};
  /// The weight, from G straight down.
  Arrow weight{};
  /// False where the weight is not drawn to the forces' scale: where it would be too short
  /// to see, or where the finger forces are not known.
  bool weight_to_scale{};
  /// False where a finger force too small to see is drawn kShortestForceArrow long rather
  /// than to scale (its size is in its label); true where there are no sizes.
  bool finger_forces_to_scale{true};
  std::vector<DiagramFinger> fingers{};  ///< In the object's order.
  /// q (two fingers): where finger 1's line of action meets the vertical through contact 4;
  /// empty where there is none or it lies farther than kFarthestSummingPoint.
  std::optional<PlanarPoint> summing_point{};
  /// The vertical through contact 4 from the support to q, where q is drawn.
  std::optional<Segment> summing_vertical{};
  /// Names to place: the fingers, "3", "4", "G", "q", then the forces' sizes, in the order
  /// they should get room.
  std::vector<DiagramLabel> labels{};
  PredictedMotion motion{};
  /// Three or more fingers only.
  std::optional<MultiFingerAnswer> multi_finger{};
  /// The chart panel: the grasp's P with its curve C (for more fingers, each opposing pair
  /// of fingers' P and C, as the paper's Section III judges them) over the diagonal;
  /// empty when the panel is turned off.
  std::optional<Chart> chart{};
  /// Why the panel has no P, where it has none ("the fingers do not oppose: no P").
  std::string chart_note{};
  /// Sentences under the caption: contact warnings, arrows not to scale, q off the page,
  /// why the object slides.
  std::vector<std::string> notes{};
  /// The part of the object's plane to draw: everything above (but the lines of action,
  /// which run across it) with a margin of kWindowMargin.
  DiagramBounds window{};
};

/// What is drawn besides the object.
struct ObjectDiagramOptions {
  /// The title; the object's name where not given ("" for none).
  std::optional<std::string> title{};
  bool chart_panel{true};
};

/// The analysis a diagram shows: the chart's answer for two fingers, the exact answers
/// (and the paper's rule) for more.
using GraspAnalysis = std::variant<TwoFingerAnalysis, MultiFingerAnalysis>;

/// analyze_two_fingers(object, 0, 1) for two fingers, analyze_fingers for more.
/// Precondition: `object` came from place_object.
GraspAnalysis analyze_grasp(const PlacedObject& object);

/// The diagram of `object` with `analysis` (analyze_grasp's, or the same computed by the
/// caller) and `warnings` (contact_warnings's). Precondition: both were computed for
/// `object`, which came from place_object.
ObjectDiagram object_diagram(const PlacedObject& object, const GraspAnalysis& analysis,
                             const std::vector<ContactWarning>& warnings,
                             const ObjectDiagramOptions& options = {});

/// The caption of a two-finger outcome: "contact 3 breaks: rolls clockwise about contact
/// 4", "jams: squeezing presses it onto the support", ...
std::string motion_caption(Outcome outcome);

}  // namespace iglic::figure
