#pragma once
// Objects for the grasp diagram's tests beside the core's (core/object_fixtures.h), and the
// diagram of an object as the coming command draws it: placed, analysed, warned about.

#include <optional>
#include <stdexcept>
#include <variant>

#include "core/object_fixtures.h"
#include "iglic/figure/object_diagram.h"

namespace iglic::test {

// A 5 by 3 plate standing on x in [1, 4] with both bottom corners cut back (undercut sides
// rising 1.5 from the support), symmetric about x = 2.5, weight at its area centroid. The
// fingers at the middles of the undercut sides push inward and up, their lines of action
// meeting over G, so squeezing breaks both support contacts at once (Fig. 9, break34);
// with a third finger on the right side, pushing level, the three can lift it clear
// (Fig. 10).
inline ObjectDescription undercut(bool third_finger) {
  ObjectDescription object{"undercut",
                           {{{1, 0}, {4, 0}, {5, 1.5}, {5, 3}, {0, 3}, {0, 1.5}}},
                           std::nullopt,
                           std::nullopt,
                           {{EdgePosition{5, 0.5}, "thumb", std::nullopt},
                            {EdgePosition{1, 0.5}, "index", std::nullopt}}};
  if (third_finger) object.fingers.push_back({EdgePosition{2, 0.6}, "middle", std::nullopt});
  return object;
}

// The diagram of a placed object with its own analysis and warnings.
inline figure::ObjectDiagram diagram_of(const PlacedObject& object,
                                        const figure::ObjectDiagramOptions& options = {}) {
  return figure::object_diagram(object, figure::analyze_grasp(object), contact_warnings(object),
                                options);
}

// The same from a description that place_object accepts.
inline figure::ObjectDiagram diagram_of(const ObjectDescription& description,
                                        const figure::ObjectDiagramOptions& options = {}) {
  // A fixture that cannot be placed is a mistake in the test: say which, rather than
  // read an empty optional.
  auto placed = place_object(description);
  if (const auto* error = std::get_if<ObjectError>(&placed)) {
    throw std::logic_error("fixture " + description.name + " cannot be placed: " + describe(*error));
  }
  return diagram_of(std::get<PlacedObject>(placed), options);
}

}  // namespace iglic::test
