// The grasp diagram in a mirror (figure/object_diagram.h): mirroring an object swaps its
// support contacts 3 and 4 (docs/model.md), so the diagram of the mirror image must say the
// mirrored motion, and every drawn roll must lift the contact that breaks.

#include "iglic/figure/object_diagram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <variant>

#include "figure/diagram_fixtures.h"
#include "iglic/core/angles.h"

namespace iglic::figure {
namespace {

using test::diagram_of;

// The object seen in a mirror, x -> -x: vertices, weight and finger points mirrored, given
// normals turned to pi - psi. The vertex order is kept, so the boundary turns the other way
// and every edge keeps its index and fraction.
ObjectDescription mirrored(ObjectDescription object) {
  for (PlanarPoint& v : object.polygon.vertices) v.x = -v.x;
  if (object.centre_of_gravity) object.centre_of_gravity->x = -object.centre_of_gravity->x;
  for (FingerDescription& finger : object.fingers) {
    if (auto* point = std::get_if<PlanarPoint>(&finger.where)) point->x = -point->x;
    if (finger.normal_angle) finger.normal_angle = kPi - *finger.normal_angle;
  }
  return object;
}

// The contact that squeezing breaks moves up under the drawn rotation about the one that
// stays: the velocity of a point r turning at rate w (counter-clockwise positive) about the
// pivot p is w (-(r - p)_y, (r - p)_x), so its upward part is w (r_x - p_x). This derives the
// sense from the mechanics, independently of the captions' words.
bool broken_contact_rises(const ObjectDiagram& diagram) {
  const RotationArrow& rotation = diagram.motion.rotations.at(0);
  const SupportContact& broken =
      diagram.contacts[0].fate == ContactFate::breaks ? diagram.contacts[0] : diagram.contacts[1];
  const double rate = rotation.clockwise ? -1.0 : 1.0;
  return rate * (broken.point.x - rotation.pivot.x) > 0;
}

// A mirrored object gives the mirrored diagram (docs/model.md, "From an object to the
// chart": mirroring swaps break3 and break4): P1 (Fig. 6) rolls counter-clockwise about
// contact 3, its mirror image clockwise about contact 4, and P2 (Fig. 8) the other way
// round; in every case the contact that breaks is the one the drawn rotation lifts.
TEST(ObjectDiagram, MirroredObjectsGiveMirroredCaptions) {
  const std::string about_3 = "contact 4 breaks: rolls counter-clockwise about contact 3";
  const std::string about_4 = "contact 3 breaks: rolls clockwise about contact 4";
  struct Case {
    ObjectDescription object;
    std::string caption;
    std::string mirrored_caption;
  };
  for (const Case& one : {Case{test::paper_p1(), about_3, about_4},
                          Case{test::paper_p2(), about_4, about_3}}) {
    const ObjectDiagram diagram = diagram_of(one.object);
    const ObjectDiagram mirror = diagram_of(mirrored(one.object));
    EXPECT_EQ(diagram.motion.caption, one.caption) << one.object.name;
    EXPECT_EQ(mirror.motion.caption, one.mirrored_caption) << one.object.name;
    EXPECT_TRUE(broken_contact_rises(diagram)) << one.object.name;
    EXPECT_TRUE(broken_contact_rises(mirror)) << one.object.name;
    // The pivot of the mirror image is the mirror of the other support contact.
    const double width = diagram.contacts[1].point.x - diagram.contacts[0].point.x;
    EXPECT_NEAR(mirror.contacts[1].point.x - mirror.contacts[0].point.x, width, 1e-12);
    EXPECT_NE(diagram.motion.rotations.at(0).clockwise, mirror.motion.rotations.at(0).clockwise);
  }
}

// On random objects, two fingers and three, the mirror image's caption is the mirrored
// outcome's, a three-finger answer trades contact 3 for contact 4, and a drawn roll always
// lifts the contact that breaks.
TEST(ObjectDiagram, MirroringSwapsContactsOnRandomObjects) {
  const auto swapped = [](std::string caption) {
    std::string out;
    for (const char c : caption) out += c == '3' ? '4' : c == '4' ? '3' : c;
    const auto replace = [&](const std::string& a, const std::string& b) {
      const std::size_t at = out.find(a);
      if (at != std::string::npos) out.replace(at, a.size(), b);
    };
    if (out.find("counter-clockwise") != std::string::npos) {
      replace("counter-clockwise", "clockwise");
    } else {
      replace("clockwise", "counter-clockwise");
    }
    return out;
  };
  std::mt19937_64 random(11);
  int compared = 0;
  for (int attempt = 0; attempt < 400 && compared < 120; ++attempt) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(6, 16)(random);
    const std::size_t fingers = attempt % 2 == 0 ? 2 : 3;
    const ObjectDescription object{"random", test::random_resting_polygon(random, n), {}, {},
                                   test::random_fingers(random, n, fingers)};
    const auto placed = test::place(object);
    const auto placed_mirror = test::place(mirrored(object));
    if (!placed || !placed_mirror) continue;
    const ObjectDiagram diagram = diagram_of(*placed);
    const ObjectDiagram mirror = diagram_of(*placed_mirror);
    // Outcomes on a boundary within the tolerance may fall either way in the mirror.
    if (diagram.motion.outcome == Outcome::break3or4) continue;
    ++compared;
    EXPECT_EQ(mirror.motion.caption, swapped(diagram.motion.caption)) << attempt;
    if (diagram.multi_finger && mirror.multi_finger) {
      EXPECT_EQ(mirror.multi_finger->can_break3, diagram.multi_finger->can_break4) << attempt;
      EXPECT_EQ(mirror.multi_finger->can_break4, diagram.multi_finger->can_break3) << attempt;
    }
    if (diagram.motion.rotations.size() == 1) {
      EXPECT_TRUE(broken_contact_rises(diagram)) << attempt;
    }
  }
  EXPECT_GE(compared, 100);
}

}  // namespace
}  // namespace iglic::figure
