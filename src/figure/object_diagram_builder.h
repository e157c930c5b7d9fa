#pragma once
// The grasp diagram's builder (figure/object_diagram.h) as its two parts share it: what the
// diagram shows for two fingers or for more, in object_diagram.cc, and how it is laid out
// in the object's plane (the forces' lengths, the arrows kept clear, the labels and the
// window), in object_diagram_layout.cc.

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "iglic/core/contact_warnings.h"
#include "iglic/core/finger_feasibility.h"
#include "iglic/core/object.h"
#include "iglic/core/outcome.h"
#include "iglic/core/two_finger_grasp.h"
#include "iglic/figure/chart_figure.h"
#include "iglic/figure/object_diagram.h"

namespace iglic::figure {

// Forces and lengths in sentences and labels: three significant digits, as the core's
// sentences quote numbers.
inline constexpr int kLabelDigits = 3;

// "finger 0 (a) and ..." as a sentence of a note: capitalised, with a full stop.
std::string as_sentence(std::string text);

// Builds one diagram: the parts every diagram has, then those of two or of more fingers.
class DiagramBuilder {
 public:
  DiagramBuilder(const PlacedObject& object, const std::vector<ContactWarning>& warnings,
                 const ObjectDiagramOptions& options);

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
  // ---- what it shows (object_diagram.cc) --------------------------------------------
  // Two fingers.
  void add_two_finger_grasp(const TwoFingerGrasp& grasp);

  void add_sliding(const FingersDoNotOppose& reason);

  void name_role(std::size_t finger, int number);
  void name_plainly(std::size_t finger);

  void set_fates(bool breaks_3, bool breaks_4);

  // The arrows of a two-finger outcome, or of the witness drawn for more fingers.
  void add_motion_of(Outcome outcome);

  // Three or more fingers.
  void add_multi_finger(const MultiFingerAnalysis& analysis);

  // The chart panel.
  void add_chart(const std::function<void(ChartBuilder&)>& add_grasps);

  // The warning's sentence with its finger named as the diagram names it: the core names
  // it by its index in the object, where two fingers are named by their roles here.
  std::string named_as_drawn(const ContactWarning& warning) const;

  // ---- the layout (object_diagram_layout.cc) ---------------------------------------
  // Finger forces where known (zero where the witness has none) and the weight, on one
  // scale: the largest as long as kLongestForceArrow, shorter where the weight would then
  // reach the support. Where the fingers' forces are so much smaller than the weight that
  // the largest would be too short to see, the scale follows the fingers instead. A weight
  // too short (or too long) to draw on that scale gets a length of its own, and a finger
  // force still too short to see is drawn kShortestForceArrow long; a note says which.
  void set_forces(const std::vector<std::optional<double>>& forces);

  // The weight's length where it is not drawn to a scale: kWeightArrow, less where G is too
  // close to the support for that; but where even kShortestWeightArrow has no room above
  // the support (a flat object), kWeightArrow all the same, reaching below the support, past
  // which the window extends.
  double unscaled_weight() const;

  void set_unknown_forces();

  void set_weight(double length);

  // A finger's arrow runs from its contact into the object; where that would cover G, the
  // weight or another finger's arrow, or run out of the object (a thin object, a
  // concavity), it is drawn outside instead, pointing the same way with its head at the
  // contact, unless it would then reach below the support or into the object.
  void keep_arrows_clear();

  ObjectDiagram finish() &&;

  // Beside its arrow, on the side away from the other fingers: two arrows that face each
  // other across a gap would otherwise both put their sizes in it, where each reads as the
  // other's.
  double force_label_direction(const DiagramFinger& finger) const;

  void set_window();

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

}  // namespace iglic::figure
