// The grasp diagram's layout in the object's plane: the forces' lengths on one scale, the
// fingers' arrows kept clear of G, the weight and each other, the labels and notes, and
// the window that holds it all.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "iglic/core/angles.h"
#include "iglic/core/number_format.h"
#include "iglic/core/tolerance.h"
#include "object_diagram_builder.h"
#include "object_diagram_geometry.h"

namespace iglic::figure {
namespace {

double length_of(const Arrow& arrow) {
  return std::hypot(arrow.tip.x - arrow.tail.x, arrow.tip.y - arrow.tail.y);
}

}  // namespace

void DiagramBuilder::set_forces(const std::vector<std::optional<double>>& forces) {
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

double DiagramBuilder::unscaled_weight() const {
  const double room = kWeightRoom * (object_.centre_of_gravity.y - object_.support_height);
  return room < kShortestWeightArrow * size_ ? kWeightArrow * size_
                                             : std::min(kWeightArrow * size_, room);
}

void DiagramBuilder::set_unknown_forces() {
  set_weight(unscaled_weight());
  for (DiagramFinger& finger : diagram_.fingers) {
    finger.force = Arrow{finger.contact,
                         along(finger.contact, finger.normal_angle, kUnitForceArrow * size_)};
  }
  layout_notes_.push_back(
      "The finger arrows show directions only: this grasp has no liftoff force.");
}

void DiagramBuilder::set_weight(double length) {
  const PlanarPoint g = object_.centre_of_gravity;
  diagram_.weight = Arrow{g, {g.x, g.y - length}};
}

void DiagramBuilder::keep_arrows_clear() {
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

ObjectDiagram DiagramBuilder::finish() && {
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

  // A note may quote a name of the user's (a reason the fingers do not oppose names them).
  for (std::string& note : motion_notes_) diagram_.notes.push_back(printable_text(note));
  for (std::string& note : layout_notes_) diagram_.notes.push_back(std::move(note));
  for (const ContactWarning& warning : warnings_) {
    diagram_.notes.push_back(as_sentence(named_as_drawn(warning)));
  }
  set_window();
  return std::move(diagram_);
}

double DiagramBuilder::force_label_direction(const DiagramFinger& finger) const {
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

void DiagramBuilder::set_window() {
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

}  // namespace iglic::figure
