#include "iglic/io/analysis_fields.h"

namespace iglic::io::analysis_values {
namespace {

AnalysisValue number(double value) {
  AnalysisValue out;
  out.kind = AnalysisValue::Kind::number;
  out.number = value;
  return out;
}

AnalysisValue text(std::string_view value) {
  AnalysisValue out;
  out.kind = AnalysisValue::Kind::text;
  out.text = value;
  return out;
}

AnalysisValue boolean(bool value) {
  AnalysisValue out;
  out.kind = AnalysisValue::Kind::boolean;
  out.boolean = value;
  return out;
}

AnalysisValue point(const PlanarPoint& value) {
  AnalysisValue out;
  out.kind = AnalysisValue::Kind::point;
  out.point = value;
  return out;
}

AnalysisValue of_analysis(AnalysisValue::Kind kind, const ObjectAnalysis& analysis) {
  AnalysisValue out;
  out.kind = kind;
  out.analysis = &analysis;
  return out;
}

// A finger by its name, or by its index from 0 where the input names none.
AnalysisValue finger(const ObjectAnalysis& analysis, std::size_t index) {
  const std::string& name = analysis.object.fingers[index].name;
  return name.empty() ? number(static_cast<double>(index)) : text(name);
}

AnalysisValue witness(const ObjectAnalysis& analysis,
                      const std::optional<ForceWitness> FingerFeasibility::*answer) {
  if (!analysis.fingers) return {};
  const std::optional<ForceWitness>& found = analysis.fingers->exact.*answer;
  if (!found) return {};
  AnalysisValue out;
  out.kind = AnalysisValue::Kind::forces;
  out.forces = &*found;
  return out;
}

AnalysisValue feasible(const ObjectAnalysis& analysis,
                       const std::optional<ForceWitness> FingerFeasibility::*answer) {
  if (!analysis.fingers) return {};
  return boolean((analysis.fingers->exact.*answer).has_value());
}

AnalysisValue rule(const ObjectAnalysis& analysis, bool PaperRule::*answer) {
  if (!analysis.fingers) return {};
  return boolean(analysis.fingers->rule.*answer);
}

}  // namespace

AnalysisValue error_name(const RecordError& error) {
  return error.name ? text(*error.name) : AnalysisValue{};
}

AnalysisValue error_outcome(const RecordError&) { return text(kErrorOutcome); }

AnalysisValue name(const ObjectAnalysis& analysis) {
  return analysis.object.name.empty() ? AnalysisValue{} : text(analysis.object.name);
}

AnalysisValue classify_value(const ObjectAnalysis& analysis, std::size_t index) {
  const TwoFingerGrasp* grasp = chart_grasp(analysis);
  if (grasp == nullptr) {
    // tg_ratio = t_g / t3 depends on the support and the weight alone, so every placed
    // object has it, as it has t3 and t_g; the other fields need a grasp on the chart.
    if (index != classify_field("tg_ratio")) return {};
    const PlacedObject& object = analysis.object;
    return number((object.contact_4.x - object.centre_of_gravity.x) /
                  (object.contact_3.x - object.contact_4.x));
  }
  const GraspInput input{std::nullopt, grasp->configuration};
  const FieldValue value = kRecordFields[index].value(input, grasp->result);
  switch (value.kind) {
    case FieldValue::Kind::unknown: return {};
    case FieldValue::Kind::number: return number(value.number);
    case FieldValue::Kind::text: return text(value.text);
  }
  return {};
}

// Classify's outcome on the chart; slide where the fingers do not oppose; empty with three
// fingers or more, whose answers are the exact ones below.
AnalysisValue outcome(const ObjectAnalysis& analysis) {
  if (!analysis.two_fingers) return text("");
  return text(outcome_name(outcome_of(*analysis.two_fingers)));
}

AnalysisValue finger1(const ObjectAnalysis& analysis) {
  const TwoFingerGrasp* grasp = chart_grasp(analysis);
  return grasp ? finger(analysis, grasp->finger_1) : AnalysisValue{};
}

AnalysisValue finger2(const ObjectAnalysis& analysis) {
  const TwoFingerGrasp* grasp = chart_grasp(analysis);
  return grasp ? finger(analysis, grasp->finger_2) : AnalysisValue{};
}

AnalysisValue contact3(const ObjectAnalysis& analysis) {
  return point(analysis.object.contact_3);
}

AnalysisValue contact4(const ObjectAnalysis& analysis) {
  return point(analysis.object.contact_4);
}

AnalysisValue cg(const ObjectAnalysis& analysis) {
  return point(analysis.object.centre_of_gravity);
}

AnalysisValue q(const ObjectAnalysis& analysis) {
  const TwoFingerGrasp* grasp = chart_grasp(analysis);
  return grasp ? point(grasp->summing_point) : AnalysisValue{};
}

AnalysisValue t2(const ObjectAnalysis& analysis) {
  const TwoFingerGrasp* grasp = chart_grasp(analysis);
  return grasp ? number(grasp->t2) : AnalysisValue{};
}

// t3 and t_g do not depend on finger 1 (moment arms about any point on the vertical
// through contact 4): every placed object has them.
AnalysisValue t3(const ObjectAnalysis& analysis) {
  const TwoFingerGrasp* grasp = chart_grasp(analysis);
  if (grasp) return number(grasp->t3);
  return number(analysis.object.contact_3.x - analysis.object.contact_4.x);
}

AnalysisValue t_g(const ObjectAnalysis& analysis) {
  const TwoFingerGrasp* grasp = chart_grasp(analysis);
  if (grasp) return number(grasp->t_g);
  return number(analysis.object.contact_4.x - analysis.object.centre_of_gravity.x);
}

AnalysisValue warnings(const ObjectAnalysis& analysis) {
  return of_analysis(AnalysisValue::Kind::warnings, analysis);
}

AnalysisValue can_break3(const ObjectAnalysis& analysis) {
  return feasible(analysis, &FingerFeasibility::can_break3);
}
AnalysisValue break3_witness(const ObjectAnalysis& analysis) {
  return witness(analysis, &FingerFeasibility::can_break3);
}
AnalysisValue can_break4(const ObjectAnalysis& analysis) {
  return feasible(analysis, &FingerFeasibility::can_break4);
}
AnalysisValue break4_witness(const ObjectAnalysis& analysis) {
  return witness(analysis, &FingerFeasibility::can_break4);
}
AnalysisValue can_lift_clear(const ObjectAnalysis& analysis) {
  return feasible(analysis, &FingerFeasibility::can_lift_clear);
}
AnalysisValue lift_clear_witness(const ObjectAnalysis& analysis) {
  return witness(analysis, &FingerFeasibility::can_lift_clear);
}

AnalysisValue paper_rule_pairs(const ObjectAnalysis& analysis) {
  if (!analysis.fingers) return {};
  return of_analysis(AnalysisValue::Kind::pairs, analysis);
}
AnalysisValue paper_rule_break3(const ObjectAnalysis& analysis) {
  return rule(analysis, &PaperRule::breaks3);
}
AnalysisValue paper_rule_break4(const ObjectAnalysis& analysis) {
  return rule(analysis, &PaperRule::breaks4);
}
AnalysisValue paper_rule_lift_clear(const ObjectAnalysis& analysis) {
  return rule(analysis, &PaperRule::lifts_clear);
}

// The rule agrees when it gives the exact answer to all three questions.
AnalysisValue paper_rule_agrees(const ObjectAnalysis& analysis) {
  if (!analysis.fingers) return {};
  const MultiFingerAnalysis& fingers = *analysis.fingers;
  return boolean(fingers.rule_agrees_on_break3 && fingers.rule_agrees_on_break4 &&
                 fingers.rule_agrees_on_lift_clear);
}

// The slide of one finger along the boundary that changes the outcome, and which finger
// slides (as finger1 and finger2 name fingers); unknown where none is found.
AnalysisValue margin_arc(const ObjectAnalysis& analysis) {
  return analysis.arc_margin ? number(analysis.arc_margin->distance) : AnalysisValue{};
}

AnalysisValue margin_arc_finger(const ObjectAnalysis& analysis) {
  return analysis.arc_margin ? finger(analysis, analysis.arc_margin->finger) : AnalysisValue{};
}

}  // namespace iglic::io::analysis_values
