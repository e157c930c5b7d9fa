#include "iglic/figure/object_diagram.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <map>
#include <utility>

#include "iglic/core/angles.h"
#include "iglic/core/number_format.h"
#include "iglic/core/tolerance.h"
#include "object_diagram_geometry.h"

namespace iglic::figure {
namespace {

// Forces and lengths in sentences and labels: three significant digits, as the core's
// sentences quote numbers.
constexpr int kLabelDigits = 3;

// "finger 0 (a) and ..." as a sentence of a note: capitalised, with a full stop.
std::string as_sentence(std::string text) {
  if (!text.empty() && text.front() >= 'a' && text.front() <= 'z') {
    text.front() = static_cast<char>(text.front() - 'a' + 'A');
  }
  if (!text.empty() && text.back() != '.') text += '.';
  return text;
}

double length_of(const Arrow& arrow) {
  return std::hypot(arrow.tip.x - arrow.tail.x, arrow.tip.y - arrow.tail.y);
}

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

// Builds one diagram: the parts every diagram has, then those of two or of more fingers.
class DiagramBuilder {
 public:
  DiagramBuilder(const PlacedObject& object, const std::vector<ContactWarning>& warnings,
                 const ObjectDiagramOptions& options)
      : object_(object), warnings_(warnings), options_(options),
        size_(bounding_size(object.polygon)) {
    diagram_.title = options.title.value_or(object.name);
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
      finger_names_.push_back(finger_label(i, finger.name));
    }
  }

  ObjectDiagram build(const TwoFingerAnalysis& analysis) && {
    if (const auto* grasp = std::get_if<TwoFingerGrasp>(&analysis)) {
      add_two_finger_grasp(*grasp);
    } else {
      add_sliding(std::get<FingersDoNotOppose>(analysis));
    }
    return std::move(*this).finish();
  }

  ObjectDiagram build(const MultiFingerAnalysis& analysis) && {
    add_multi_finger(analysis);
    return std::move(*this).finish();
  }

 private:
  // ---- two fingers ----------------------------------------------------------------
  void add_two_finger_grasp(const TwoFingerGrasp& grasp) {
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

  void add_sliding(const FingersDoNotOppose& reason) {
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

  void name_role(std::size_t finger, int number) {
    const std::string role = "finger " + std::to_string(number);
    const std::string& name = object_.fingers[finger].name;
    finger_names_[finger] = name.empty() || name == role ? role : role + " (" + name + ")";
  }
  void name_plainly(std::size_t finger) {
    finger_names_[finger] = finger_label(finger, object_.fingers[finger].name);
  }

  void set_fates(bool breaks_3, bool breaks_4) {
    diagram_.contacts[0].fate = breaks_3 ? ContactFate::breaks : ContactFate::stays;
    diagram_.contacts[1].fate = breaks_4 ? ContactFate::breaks : ContactFate::stays;
  }

  // The arrows of a two-finger outcome, or of the witness drawn for more fingers.
  void add_motion_of(Outcome outcome) {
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

  // ---- three or more fingers --------------------------------------------------------
  void add_multi_finger(const MultiFingerAnalysis& analysis) {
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

  // ---- forces -----------------------------------------------------------------------
  // Finger forces where known (zero where the witness has none) and the weight, on one
  // scale: the largest as long as kLongestForceArrow, shorter where the weight would then
  // reach the support. Where the fingers' forces are so much smaller than the weight that
  // the largest would be too short to see, the scale follows the fingers instead. A weight
  // too short (or too long) to draw on that scale gets a length of its own, and a finger
  // force still too short to see is drawn kShortestForceArrow long; a note says which.
  void set_forces(const std::vector<std::optional<double>>& forces) {
    double largest_finger = 0;
    for (const auto& force : forces) largest_finger = std::max(largest_finger, force.value_or(0));
    const double room = kWeightRoom * (object_.centre_of_gravity.y - object_.support_height);
    const double fingers_scale = kLongestForceArrow * size_ / std::max(largest_finger, 1.0);
    double scale = std::min(fingers_scale, room);
    if (largest_finger > 0 && largest_finger * scale < kShortestForceArrow * size_) {
      scale = kLongestForceArrow * size_ / largest_finger;
    }
    diagram_.weight_to_scale = scale >= kShortestWeightArrow * size_ && scale <= room;
    double weight = scale;
    if (!diagram_.weight_to_scale) {
      if (scale < kShortestWeightArrow * size_) scale = fingers_scale;
      weight = unscaled_weight();
      layout_notes_.push_back("The weight mg is not drawn to the forces' scale.");
    }
    set_weight(weight);
    bool lengthened = false;
    for (std::size_t i = 0; i < forces.size(); ++i) {
      DiagramFinger& finger = diagram_.fingers[i];
      finger.force_size = forces[i];
      if (!forces[i] || *forces[i] == 0.0) continue;
      double length = *forces[i] * scale;
      if (length < kShortestForceArrow * size_) {
        length = kShortestForceArrow * size_;
        lengthened = true;
      }
      finger.force = Arrow{finger.contact, along(finger.contact, finger.normal_angle, length)};
    }
    diagram_.finger_forces_to_scale = !lengthened;
    if (lengthened) {
      layout_notes_.push_back(
          "Finger forces too small to see are drawn longer than to scale; their sizes are "
          "beside them.");
    }
  }

  // The weight's length where it is not drawn to a scale: kWeightArrow, less where G is too
  // close to the support for that; but where even kShortestWeightArrow has no room above
  // the support (a flat object), kWeightArrow all the same, reaching below the support, past
  // which the window extends.
  double unscaled_weight() const {
    const double room = kWeightRoom * (object_.centre_of_gravity.y - object_.support_height);
    return room < kShortestWeightArrow * size_ ? kWeightArrow * size_
                                               : std::min(kWeightArrow * size_, room);
  }

  void set_unknown_forces() {
    set_weight(unscaled_weight());
    for (DiagramFinger& finger : diagram_.fingers) {
      finger.force = Arrow{finger.contact,
                           along(finger.contact, finger.normal_angle, kUnitForceArrow * size_)};
    }
    layout_notes_.push_back(
        "The finger arrows show directions only: this grasp has no liftoff force.");
  }

  void set_weight(double length) {
    const PlanarPoint g = object_.centre_of_gravity;
    diagram_.weight = Arrow{g, {g.x, g.y - length}};
  }

  // ---- the panel, the labels, the window --------------------------------------------
  void add_chart(const std::function<void(ChartBuilder&)>& add_grasps) {
    if (!options_.chart_panel) return;
    ChartBuilder chart;
    if (add_grasps) add_grasps(chart);
    ChartOptions chart_options;
    chart_options.ratios = {0.0};  // the diagonal, which P and C are read against
    chart_options.label_digits = kLabelDigits;
    diagram_.chart = std::move(chart).finish(chart_options);
  }

  // A finger's arrow runs from its contact into the object; where that would cover G, the
  // weight or another finger's arrow, or run out of the object (a thin object, a
  // concavity), it is drawn outside instead, pointing the same way with its head at the
  // contact, unless it would then reach below the support or into the object.
  void keep_arrows_clear() {
    const double near = kArrowClearance * size_;
    const PlanarPoint g = object_.centre_of_gravity;
    const double low = object_.support_height - kBoundaryTolerance * size_;
    for (DiagramFinger& finger : diagram_.fingers) {
      if (!finger.force) continue;
      const Arrow& inward = *finger.force;
      bool covers = distance_to_segment(g, inward.tail, inward.tip) < near ||
                    distance_between(inward, diagram_.weight) < near ||
                    !inside_polygon(object_.polygon, inward.tip);
      for (const DiagramFinger& other : diagram_.fingers) {
        if (other.index == finger.index || !other.force) continue;
        covers = covers || distance_between(inward, *other.force) < near;
      }
      if (!covers) continue;
      Arrow outside{{2 * inward.tail.x - inward.tip.x, 2 * inward.tail.y - inward.tip.y},
                    inward.tail};
      // An arrow that shows a direction only may be shortened to end above the support (a
      // finger pushing up out of a notch in the base), while it stays long enough to see.
      if (!finger.force_size && outside.tail.y < low && outside.tip.y > outside.tail.y) {
        const double share = (outside.tip.y - object_.support_height) /
                             (outside.tip.y - outside.tail.y);
        if (share * length_of(outside) >= kShortestForceArrow * size_) {
          outside.tail = {outside.tip.x + share * (outside.tail.x - outside.tip.x),
                          outside.tip.y + share * (outside.tail.y - outside.tip.y)};
        }
      }
      const PlanarPoint middle{0.5 * (outside.tail.x + outside.tip.x),
                               0.5 * (outside.tail.y + outside.tip.y)};
      if (outside.tail.y < low || inside_polygon(object_.polygon, outside.tail) ||
          inside_polygon(object_.polygon, middle)) {
        continue;
      }
      finger.force = outside;
      finger.pushes_from_outside = true;
    }
  }

  ObjectDiagram finish() && {
    keep_arrows_clear();
    std::vector<DiagramLabel>& labels = diagram_.labels;
    for (const DiagramFinger& finger : diagram_.fingers) {
      // "finger 1 (thumb)" may shorten to "finger 1", which the notes and the chart use.
      const std::string& name = finger_names_[finger.index];
      const std::size_t named = name.find(" (");
      labels.push_back({name, finger.contact, finger.normal_angle + kPi, LabelKind::name,
                        named == std::string::npos ? "" : name.substr(0, named)});
    }
    labels.push_back({"3", object_.contact_3, -0.75 * kPi, LabelKind::name});
    labels.push_back({"4", object_.contact_4, -0.25 * kPi, LabelKind::name});
    labels.push_back({"G", object_.centre_of_gravity, kPi, LabelKind::name});
    if (diagram_.summing_point) labels.push_back({"q", *diagram_.summing_point, kPi / 4});
    for (const DiagramFinger& finger : diagram_.fingers) {
      if (!finger.force_size) continue;
      const auto text = force_texts_.find(finger.index);
      const std::string prefix = text == force_texts_.end() ? "" : text->second;
      const PlanarPoint middle =
          finger.force ? PlanarPoint{0.5 * (finger.force->tail.x + finger.force->tip.x),
                                     0.5 * (finger.force->tail.y + finger.force->tip.y)}
                       : finger.contact;
      labels.push_back({prefix + rounded_number(*finger.force_size, kLabelDigits) + " mg", middle,
                        force_label_direction(finger), LabelKind::force, "", finger.force});
    }
    const Arrow& weight = diagram_.weight;
    labels.push_back({"mg", {weight.tail.x, 0.5 * (weight.tail.y + weight.tip.y)}, 0.0,
                      LabelKind::force, "", weight});

    for (std::string& note : motion_notes_) diagram_.notes.push_back(std::move(note));
    for (std::string& note : layout_notes_) diagram_.notes.push_back(std::move(note));
    for (const ContactWarning& warning : warnings_) {
      diagram_.notes.push_back(as_sentence(named_as_drawn(warning)));
    }
    set_window();
    return std::move(diagram_);
  }

  // Beside its arrow, on the side away from the other fingers: two arrows that face each
  // other across a gap would otherwise both put their sizes in it, where each reads as the
  // other's.
  double force_label_direction(const DiagramFinger& finger) const {
    double x = 0;
    double y = 0;
    for (const DiagramFinger& other : diagram_.fingers) {
      if (other.index == finger.index) continue;
      x += finger.contact.x - other.contact.x;
      y += finger.contact.y - other.contact.y;
    }
    const double left = finger.normal_angle + kHalfPi;
    const bool away = std::cos(left) * x + std::sin(left) * y >= 0;
    return away ? left : finger.normal_angle - kHalfPi;
  }

  // The warning's sentence with its finger named as the diagram names it: the core names
  // it by its index in the object, where two fingers are named by their roles here.
  std::string named_as_drawn(const ContactWarning& warning) const {
    std::string text = describe(warning);
    const std::size_t finger = std::visit([](const auto& w) { return w.finger; }, warning);
    const std::string core_name = finger_label(finger, object_.fingers[finger].name);
    if (text.rfind(core_name, 0) == 0) text.replace(0, core_name.size(), finger_names_[finger]);
    return text;
  }

  void set_window() {
    BoundsOf bounds;
    for (const PlanarPoint& v : object_.polygon.vertices) bounds.add(v);
    bounds.add(diagram_.weight);
    for (const DiagramFinger& finger : diagram_.fingers) {
      bounds.add(finger.contact);
      if (finger.force) bounds.add(*finger.force);
    }
    if (diagram_.summing_point) bounds.add(*diagram_.summing_point);
    for (const RotationArrow& rotation : diagram_.motion.rotations) bounds.add(rotation);
    if (diagram_.motion.translation) bounds.add(*diagram_.motion.translation);
    // The support reaches past the object and under whatever is drawn beside it.
    const DiagramBounds box = bounds_of(object_.polygon);
    diagram_.support_x_min = std::min(box.x_min - kSupportOverhang * size_, bounds.bounds().x_min);
    diagram_.support_x_max = std::max(box.x_max + kSupportOverhang * size_, bounds.bounds().x_max);
    bounds.add(PlanarPoint{diagram_.support_x_min, object_.support_height});
    bounds.add(PlanarPoint{diagram_.support_x_max, object_.support_height});
    const double margin = kWindowMargin * size_;
    const DiagramBounds& b = bounds.bounds();
    diagram_.window = {b.x_min - margin, b.y_min - margin, b.x_max + margin, b.y_max + margin};
    // Lines of action stop at the support: below it they would run through the ground.
    DiagramBounds above = diagram_.window;
    above.y_min = object_.support_height;
    for (DiagramFinger& finger : diagram_.fingers) {
      finger.line_of_action = line_across(finger.contact, finger.normal_angle, above);
    }
  }

  const PlacedObject& object_;
  const std::vector<ContactWarning>& warnings_;
  const ObjectDiagramOptions& options_;
  double size_;
  ObjectDiagram diagram_;
  std::vector<std::string> finger_names_;
  std::map<std::size_t, std::string> force_texts_;
  std::vector<std::string> motion_notes_;
  std::vector<std::string> layout_notes_;
};

}  // namespace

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
