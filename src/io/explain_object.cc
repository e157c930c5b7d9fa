#include <string>

#include "iglic/core/number_format.h"
#include "iglic/io/explain.h"

namespace iglic::io {
namespace {

// Numbers for people, as explain_classification writes them.
std::string number(double value) {
  std::string text;
  append_rounded_number(text, value, 7);
  return text;
}

std::string point(const PlanarPoint& p) {
  std::string text = "(";
  text.append(number(p.x)).append(", ").append(number(p.y)).append(")");
  return text;
}

std::string finger_words(const PlacedObject& object, std::size_t index) {
  return finger_label(index, object.fingers[index].name);
}

// "at (3, 0.5) on edge 1, inward normal 3.141593 rad".
std::string contact_words(const PlacedFinger& finger) {
  std::string text = "at " + point(finger.point);
  text += finger.vertex ? " at vertex " + std::to_string(*finger.vertex)
                        : " on edge " + std::to_string(finger.edge);
  text += ", inward normal " + number(finger.normal_angle) + " rad";
  if (finger.normal_given) text += " (from normal_deg)";
  return text;
}

std::string witness_words(const ForceWitness& witness) {
  std::string text = "finger forces (";
  for (std::size_t i = 0; i < witness.finger_forces.size(); ++i) {
    if (i > 0) text += ", ";
    text += number(witness.finger_forces[i]);
  }
  return text + ") mg, c3 = " + number(witness.contact_3) + " mg, c4 = " +
         number(witness.contact_4) + " mg";
}

std::string answer_words(std::string_view question, const std::optional<ForceWitness>& answer) {
  std::string text = "  ";
  text.append(question);
  return text + (answer ? ": yes, with " + witness_words(*answer) : ": no") + "\n";
}

std::string yes_no(bool value) { return value ? "yes" : "no"; }

// "margin: moving finger 0 (thumb) 0.2 along the boundary toward vertex 2 makes the grasp
// jam (margin_arc), at (2, 0.5) on edge 1."
std::string arc_margin_words(const ObjectAnalysis& analysis) {
  if (!analysis.arc_margin) {
    return "margin: sliding a finger the least bit along the boundary changes the outcome "
           "(margin_arc empty).\n";
  }
  const ArcMargin& margin = *analysis.arc_margin;
  std::string text = "margin: moving " + finger_words(analysis.object, margin.finger) + " " +
                     number(margin.distance) + " along the boundary toward vertex " +
                     std::to_string(margin.toward_vertex);
  if (margin.beyond) {
    text.append(" makes the grasp ").append(outcome_verb(*margin.beyond));
  } else {
    text += " brings it to the part of the boundary resting on the support";
  }
  return text + " (margin_arc), at " + point(margin.where.point) + " on edge " +
         std::to_string(margin.where.edge) + ".\n";
}

void explain_two_fingers(std::string& text, const ObjectAnalysis& analysis) {
  const PlacedObject& object = analysis.object;
  if (const auto* reason = std::get_if<FingersDoNotOppose>(&*analysis.two_fingers)) {
    text += "Regions: finger 1 must push toward -x (region S) and finger 2 toward +x (region "
            "S'), but " + describe(*reason) + ".\n";
    text += arc_margin_words(analysis);
    text += "outcome: slide\n";
    return;
  }
  const TwoFingerGrasp& grasp = std::get<TwoFingerGrasp>(*analysis.two_fingers);
  text += "The chart's finger 1 (region S, pushing toward -x) is the input's " +
          finger_words(object, grasp.finger_1) + ", its finger 2 (region S') the input's " +
          finger_words(object, grasp.finger_2) + ".\n";
  text += "q = " + point(grasp.summing_point) +
          ": where finger 1's line of action meets the vertical through contact 4.\n";
  text += "Moment arms about q: t2 = (p2 - q) x n2 = " + number(grasp.t2) +
          ", t3 = x3 - x4 = " + number(grasp.t3) + ", t_g = x4 - x_g = " + number(grasp.t_g) +
          "; t2/t3 = " + number(grasp.configuration.ratio) + ", t_g/t3 = " +
          number(*grasp.configuration.tg_ratio) + ".\n";
  const GraspInput input{object.name.empty() ? std::nullopt : std::optional(object.name),
                         grasp.configuration};
  text += explain_classification(input, grasp.result, arc_margin_words(analysis));
}

void explain_more_fingers(std::string& text, const ObjectAnalysis& analysis) {
  const MultiFingerAnalysis& fingers = *analysis.fingers;
  const PlacedObject& object = analysis.object;
  text += "Exact answers, from equilibrium (1) with every force >= 0 (2):\n";
  text += answer_words("can break contact 3 (c3 = 0, c4 > 0)", fingers.exact.can_break3);
  text += answer_words("can break contact 4 (c4 = 0, c3 > 0)", fingers.exact.can_break4);
  text += answer_words("can lift clear (c3 = c4 = 0)", fingers.exact.can_lift_clear);
  text += "The paper's rule (Section III), each pair of fingers on the chart:\n";
  for (const FingerPair& pair : fingers.rule.pairs) {
    text += "  " + finger_words(object, pair.first) + " and " +
            finger_words(object, pair.second) + ": " +
            std::string(outcome_name(outcome_of(pair.analysis))) + "\n";
  }
  text += "  so it breaks 3: " + yes_no(fingers.rule.breaks3) + ", breaks 4: " +
          yes_no(fingers.rule.breaks4) + ", lifts clear: " + yes_no(fingers.rule.lifts_clear) +
          "\n";
  const bool agrees = fingers.rule_agrees_on_break3 && fingers.rule_agrees_on_break4 &&
                      fingers.rule_agrees_on_lift_clear;
  text += "The paper's rule " + std::string(agrees ? "agrees" : "does not agree") +
          " with the exact answers.\n";
}

}  // namespace

std::string explain_object_analysis(const ObjectAnalysis& analysis) {
  const PlacedObject& object = analysis.object;
  std::string text = "object";
  if (!object.name.empty()) text += " " + object.name;
  text += ": " + std::to_string(object.polygon.vertices.size()) + " vertices, " +
          std::to_string(object.fingers.size()) + " fingers\n";
  if (object.turned_by != 0) {
    text += "Turned by " + number(object.turned_by) + " rad about " + point(object.turned_about) +
            " to rest on the given edge.\n";
  }
  text += "Support: y = " + number(object.support_height) + "; contact 3 (left) at " +
          point(object.contact_3) + ", contact 4 (right) at " + point(object.contact_4) + ".\n";
  text += "Centre of gravity " + point(object.centre_of_gravity) +
          ": its line of action passes between contacts 3 and 4 (7), so the object rests.\n";
  for (std::size_t i = 0; i < object.fingers.size(); ++i) {
    text += finger_words(object, i) + " " + contact_words(object.fingers[i]) + ".\n";
  }
  for (const ContactWarning& warning : analysis.warnings) {
    text += "warning: " + describe(warning) + ".\n";
  }
  if (analysis.two_fingers) {
    explain_two_fingers(text, analysis);
  } else {
    explain_more_fingers(text, analysis);
  }
  return text;
}

}  // namespace iglic::io
