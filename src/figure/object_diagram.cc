#include "iglic/figure/object_diagram.h"

#include <algorithm>
#include <cassert>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "iglic/core/number_format.h"
#include "iglic/core/tolerance.h"
#include "object_diagram_builder.h"
#include "object_diagram_geometry.h"

namespace iglic::figure {
namespace {

std::string contact_answer(int contact, bool can_break) {
  return "contact " + std::to_string(contact) + (can_break ? " can break" : " cannot break");
}

double total(const std::vector<double>& forces) {
  double sum = 0;
  for (const double force : forces) sum += force;
  return sum;
}

// Whether squeezing pushes an object whose two fingers do not oppose toward +x: the side
// both push toward, or that one pushes toward while the other pushes neither way; empty
// where neither pushes along the support.
std::optional<bool> slides_toward_plus_x(const FingersDoNotOppose& reason) {
  int sum = 0;
  for (const HorizontalPush push : reason.pushes) {
    if (push == HorizontalPush::toward_plus_x) ++sum;
    if (push == HorizontalPush::toward_minus_x) --sum;
  }
  if (sum == 0) return std::nullopt;
  return sum > 0;
}

}  // namespace

std::string as_sentence(std::string text) {
  if (!text.empty() && text.front() >= 'a' && text.front() <= 'z') {
    text.front() = static_cast<char>(text.front() - 'a' + 'A');
  }
  if (!text.empty() && text.back() != '.') text += '.';
  return text;
}

DiagramBuilder::DiagramBuilder(const PlacedObject& object,
                               const std::vector<ContactWarning>& warnings,
                               const ObjectDiagramOptions& options)
    : object_(object), warnings_(warnings), options_(options),
      size_(bounding_size(object.polygon)) {
  diagram_.title = printable_text(options.title.value_or(object.name));
  diagram_.polygon = object.polygon;
  diagram_.support_height = object.support_height;
  diagram_.contacts = {SupportContact{object.contact_3, 3, ContactFate::stays},
                       SupportContact{object.contact_4, 4, ContactFate::stays}};
  diagram_.centre_of_gravity = object.centre_of_gravity;
  for (std::size_t i = 0; i < object.fingers.size(); ++i) {
    const PlacedFinger& finger = object.fingers[i];
    DiagramFinger drawn;
    drawn.index = i;
    drawn.contact = finger.point;
    drawn.normal_angle = finger.normal_angle;
    drawn.warned = std::any_of(warnings.begin(), warnings.end(), [&](const ContactWarning& w) {
      return std::visit([&](const auto& warning) { return warning.finger == i; }, w);
    });
    diagram_.fingers.push_back(drawn);
    finger_names_.push_back(printable_text(finger_label(i, finger.name)));
  }
}

void DiagramBuilder::add_two_finger_grasp(const TwoFingerGrasp& grasp) {
  const LiftabilityResult& result = grasp.result;
  name_role(grasp.finger_1, 1);
  name_role(grasp.finger_2, 2);
  diagram_.motion.outcome = result.outcome;
  diagram_.motion.caption = motion_caption(result.outcome);
  set_fates(result.outcome == Outcome::break3 || result.outcome == Outcome::break34,
            result.outcome == Outcome::break4 || result.outcome == Outcome::break34);
  if (result.outcome == Outcome::break3or4) {
    diagram_.contacts[0].fate = ContactFate::may_break;
    diagram_.contacts[1].fate = ContactFate::may_break;
  }
  add_motion_of(result.outcome);
  if (result.c1_star && result.c2_star) {
    std::vector<std::optional<double>> forces(object_.fingers.size());
    forces[grasp.finger_1] = *result.c1_star;
    forces[grasp.finger_2] = *result.c2_star;
    force_texts_[grasp.finger_1] = "c\u2081* = ";
    force_texts_[grasp.finger_2] = "c\u2082* = ";
    set_forces(forces);
  } else {
    set_unknown_forces();
  }
  if (result.outcome == Outcome::slide) {
    motion_notes_.push_back("P = (\u03c8\u2082, \u03c8\u2081) lies on the chart's edge.");
  }

  const PlanarPoint q = grasp.summing_point;
  const double far = kFarthestSummingPoint * size_;
  const DiagramBounds box = bounds_of(object_.polygon);
  if (q.x >= box.x_min - far && q.x <= box.x_max + far && q.y >= box.y_min - far &&
      q.y <= box.y_max + far) {
    diagram_.summing_point = q;
    diagram_.summing_vertical = Segment{grasp.contact_4, q};
  } else {
    const double height = q.y - object_.support_height;
    layout_notes_.push_back("q lies off the diagram, on the vertical through contact 4, " +
                            rounded_number(std::abs(height), kLabelDigits) +
                            (height > 0 ? " above" : " below") + " the support.");
  }
  add_chart([&](ChartBuilder& chart) { chart.add_grasp("P", grasp.configuration); });
}

void DiagramBuilder::add_sliding(const FingersDoNotOppose& reason) {
  for (std::size_t i = 0; i < object_.fingers.size(); ++i) name_plainly(i);
  diagram_.motion.outcome = Outcome::slide;
  diagram_.motion.caption = motion_caption(Outcome::slide);
  motion_notes_.push_back(as_sentence(describe(reason)));
  if (const std::optional<bool> toward_plus_x = slides_toward_plus_x(reason)) {
    diagram_.motion.translation = slide_arrow(object_, *toward_plus_x, size_);
  }
  set_unknown_forces();
  add_chart({});
  diagram_.chart_note = "The fingers do not oppose: the grasp has no P on the chart.";
}

void DiagramBuilder::name_role(std::size_t finger, int number) {
  const std::string role = "finger " + std::to_string(number);
  const std::string& name = object_.fingers[finger].name;
  finger_names_[finger] =
      name.empty() || name == role ? role : printable_text(role + " (" + name + ")");
}

void DiagramBuilder::name_plainly(std::size_t finger) {
  finger_names_[finger] = printable_text(finger_label(finger, object_.fingers[finger].name));
}

void DiagramBuilder::set_fates(bool breaks_3, bool breaks_4) {
  diagram_.contacts[0].fate = breaks_3 ? ContactFate::breaks : ContactFate::stays;
  diagram_.contacts[1].fate = breaks_4 ? ContactFate::breaks : ContactFate::stays;
}

void DiagramBuilder::add_motion_of(Outcome outcome) {
  PredictedMotion& motion = diagram_.motion;
  switch (outcome) {
    case Outcome::break3: motion.rotations.push_back(rotation_about(object_, 4, size_)); break;
    case Outcome::break4: motion.rotations.push_back(rotation_about(object_, 3, size_)); break;
    case Outcome::break3or4:
      motion.rotations.push_back(rotation_about(object_, 4, size_));
      motion.rotations.push_back(rotation_about(object_, 3, size_));
      break;
    case Outcome::break34: motion.translation = lift_arrow(object_, size_); break;
    case Outcome::jam:
    case Outcome::slide: break;
  }
}

void DiagramBuilder::add_multi_finger(const MultiFingerAnalysis& analysis) {
  for (std::size_t i = 0; i < object_.fingers.size(); ++i) name_plainly(i);
  const FingerFeasibility& exact = analysis.exact;
  MultiFingerAnswer answer{exact.can_break3.has_value(), exact.can_break4.has_value(),
                           exact.can_lift_clear.has_value(), DrawnWitness::none, ""};
  const ForceWitness* witness = nullptr;
  if (exact.can_lift_clear) {
    answer.drawn = DrawnWitness::lift_clear;
    witness = &*exact.can_lift_clear;
  } else if (exact.can_break3 &&
             (!exact.can_break4 || total(exact.can_break3->finger_forces) <=
                                       total(exact.can_break4->finger_forces))) {
    answer.drawn = DrawnWitness::break3;
    witness = &*exact.can_break3;
  } else if (exact.can_break4) {
    answer.drawn = DrawnWitness::break4;
    witness = &*exact.can_break4;
  }
  answer.answer = contact_answer(3, answer.can_break3) + "; " +
                  contact_answer(4, answer.can_break4) + "; the fingers " +
                  (answer.can_lift_clear ? "can" : "cannot") + " lift it clear";

  PredictedMotion& motion = diagram_.motion;
  switch (answer.drawn) {
    case DrawnWitness::lift_clear:
      motion.outcome = Outcome::break34;
      motion.caption = "lifts clear: the forces shown break both support contacts";
      break;
    case DrawnWitness::break3:
      motion.outcome = Outcome::break3;
      motion.caption = "contact 3 breaks with the forces shown: rolls clockwise about contact 4";
      break;
    case DrawnWitness::break4:
      motion.outcome = Outcome::break4;
      motion.caption =
          "contact 4 breaks with the forces shown: rolls counter-clockwise about contact 3";
      break;
    case DrawnWitness::none:
      // As a two-finger grasp that jams: no squeeze lifts either contact.
      motion.outcome = Outcome::jam;
      motion.caption = "jams: neither support contact can break, whatever the finger forces";
      break;
  }
  if (motion.outcome) add_motion_of(*motion.outcome);
  if (witness) {
    set_fates(answer.drawn != DrawnWitness::break4, answer.drawn != DrawnWitness::break3);
    const double largest = std::max(
        {1.0, witness->contact_3, witness->contact_4,
         *std::max_element(witness->finger_forces.begin(), witness->finger_forces.end())});
    std::vector<std::optional<double>> forces;
    for (const double force : witness->finger_forces) {
      // The witness's own zero band (core/finger_feasibility.h).
      forces.push_back(force <= kBoundaryTolerance * largest ? 0.0 : force);
    }
    set_forces(forces);
  } else {
    set_unknown_forces();
  }
  if (!analysis.rule_agrees_on_lift_clear) {
    motion_notes_.push_back(analysis.rule.lifts_clear
                                ? "The paper's rule (pairs on the chart) says the fingers "
                                  "lift it clear; no finger forces do."
                                : "The paper's rule (pairs on the chart) misses that the "
                                  "fingers can lift it clear.");
  }
  diagram_.multi_finger = std::move(answer);

  std::string without_p;
  add_chart([&](ChartBuilder& chart) {
    for (const FingerPair& pair : analysis.rule.pairs) {
      const std::string name =
          "P(" + std::to_string(pair.first) + "," + std::to_string(pair.second) + ")";
      if (const auto* grasp = std::get_if<TwoFingerGrasp>(&pair.analysis)) {
        chart.add_grasp(name, grasp->configuration);
      } else {
        without_p += (without_p.empty() ? "" : ", ") + name;
      }
    }
  });
  if (!without_p.empty()) {
    diagram_.chart_note = "Pairs that do not oppose have no P: " + without_p + ".";
  }
}

void DiagramBuilder::add_chart(const std::function<void(ChartBuilder&)>& add_grasps) {
  if (!options_.chart_panel) return;
  ChartBuilder chart;
  if (add_grasps) add_grasps(chart);
  ChartOptions chart_options;
  chart_options.ratios = {0.0};  // the diagonal, which P and C are read against
  chart_options.label_digits = kLabelDigits;
  diagram_.chart = std::move(chart).finish(chart_options);
}

std::string DiagramBuilder::named_as_drawn(const ContactWarning& warning) const {
  std::string text = describe(warning);
  const std::size_t finger = std::visit([](const auto& w) { return w.finger; }, warning);
  const std::string core_name = finger_label(finger, object_.fingers[finger].name);
  if (text.rfind(core_name, 0) == 0) text.replace(0, core_name.size(), finger_names_[finger]);
  return text;
}

std::string motion_caption(Outcome outcome) {
  switch (outcome) {
    case Outcome::break3: return "contact 3 breaks: rolls clockwise about contact 4";
    case Outcome::break4: return "contact 4 breaks: rolls counter-clockwise about contact 3";
    case Outcome::break34: return "contacts 3 and 4 break at once: lifts clear of the support";
    case Outcome::break3or4: return "contact 3 or 4 breaks (t_g unknown)";
    case Outcome::jam: return "jams: squeezing presses it onto the support";
    case Outcome::slide: return "slides: the fingers do not oppose along the support";
  }
  assert(false && "unknown Outcome");
  return "";
}

GraspAnalysis analyze_grasp(const PlacedObject& object) {
  assert(object.fingers.size() >= kMinFingers);
  if (object.fingers.size() == 2) return analyze_two_fingers(object, 0, 1);
  return analyze_fingers(object);
}

ObjectDiagram object_diagram(const PlacedObject& object, const GraspAnalysis& analysis,
                             const std::vector<ContactWarning>& warnings,
                             const ObjectDiagramOptions& options) {
  return std::visit(
      [&](const auto& answer) { return DiagramBuilder(object, warnings, options).build(answer); },
      analysis);
}

}  // namespace iglic::figure
