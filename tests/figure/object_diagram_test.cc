// The grasp diagram as a figure (figure/object_diagram.h): forces where the mechanics puts
// them and as large as it says, the captions of the outcomes, the paper's two objects
// (Figs. 6 and 8), three fingers with the exact answer's forces (Fig. 10), the chart panel,
// and a window that holds everything drawn.

#include "iglic/figure/object_diagram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "figure/diagram_fixtures.h"
#include "iglic/core/angles.h"
#include "iglic/core/number_format.h"

namespace iglic::figure {
namespace {

using test::diagram_of;

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// The paper's worked examples are quoted to six decimals (docs/model.md).
constexpr double kPaperDigits = 1e-6;

double length_of(const Arrow& arrow) {
  return std::hypot(arrow.tip.x - arrow.tail.x, arrow.tip.y - arrow.tail.y);
}
double angle_between(double a, double b) {
  return std::abs(normalize_to_minus_pi_pi(a - b));
}
bool has_note(const ObjectDiagram& diagram, const std::string& start) {
  return std::any_of(diagram.notes.begin(), diagram.notes.end(),
                     [&](const std::string& note) { return note.rfind(start, 0) == 0; });
}
const DiagramLabel* label(const ObjectDiagram& diagram, const std::string& text) {
  const auto found = std::find_if(diagram.labels.begin(), diagram.labels.end(),
                                  [&](const DiagramLabel& l) { return l.text == text; });
  return found == diagram.labels.end() ? nullptr : &*found;
}

// The diagrams of every object these tests use.
std::vector<ObjectDiagram> sample_diagrams() {
  const ObjectDescription sliding = test::sliding_block();
  std::vector<ObjectDiagram> diagrams{
      diagram_of(test::paper_p1()),     diagram_of(test::paper_p2()),
      diagram_of(test::rectangle()),    diagram_of(test::trapezoid()),
      diagram_of(test::undercut(false)), diagram_of(test::undercut(true)),
      diagram_of(sliding)};
  // Random objects, two and three fingers (seeded: the same objects every run).
  std::mt19937_64 random(7);
  while (diagrams.size() < 200) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(6, 20)(random);
    const std::size_t fingers = diagrams.size() % 2 == 0 ? 2 : 3;
    const ObjectDescription object{"random", test::random_resting_polygon(random, n), {}, {},
                                   test::random_fingers(random, n, fingers)};
    if (const auto placed = test::place(object)) diagrams.push_back(diagram_of(*placed));
  }
  return diagrams;
}

// Every finger's arrow points along its inward normal with one end at its contact: from
// the contact into the object, or, where that would cover G, the weight or another arrow,
// from outside (above the support, out of the object) with its head at the contact; on the
// paper's objects, three fingers and random objects alike.
TEST(ObjectDiagram, ForceArrowsMeetTheContactsAlongTheInwardNormals) {
  for (const ObjectDiagram& diagram : sample_diagrams()) {
    for (const DiagramFinger& finger : diagram.fingers) {
      if (!finger.force) continue;
      const PlanarPoint at = finger.pushes_from_outside ? finger.force->tip : finger.force->tail;
      EXPECT_EQ(at.x, finger.contact.x);
      EXPECT_EQ(at.y, finger.contact.y);
      const double direction = std::atan2(finger.force->tip.y - finger.force->tail.y,
                                          finger.force->tip.x - finger.force->tail.x);
      EXPECT_LT(angle_between(direction, finger.normal_angle), 64 * kEpsilon);
      if (finger.pushes_from_outside) {
        EXPECT_GE(finger.force->tail.y, diagram.support_height - 1e-9 * length_of(*finger.force));
      }
    }
  }
  // P1 and P2 keep the paper's arrows, from the contacts inward.
  for (const ObjectDescription& paper : {test::paper_p1(), test::paper_p2()}) {
    for (const DiagramFinger& finger : diagram_of(paper).fingers) {
      EXPECT_FALSE(finger.pushes_from_outside) << paper.name;
    }
  }
}

// A finger pushing down from the top through G (a jam whose q is far off) is drawn from
// above, its head at its contact, so that it covers neither G nor the weight; the finger
// pushing level from the side keeps its arrow inside.
TEST(ObjectDiagram, ForceArrowsKeepOffGAndTheWeight) {
  const ObjectDescription object{"q-far",
                                 {{{0, 0}, {4, 0}, {4, 1}, {0, 1.001}}},
                                 std::nullopt,
                                 std::nullopt,
                                 {{EdgePosition{2, 0.5}, "", std::nullopt},
                                  {EdgePosition{3, 0.5}, "", std::nullopt}}};
  const ObjectDiagram diagram = diagram_of(object);
  const double size = std::hypot(4.0, 1.001);
  for (const DiagramFinger& finger : diagram.fingers) {
    ASSERT_TRUE(finger.force);
    const Arrow& arrow = *finger.force;
    // Distance from G to the arrow, sampled finely.
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 1000; ++i) {
      const double t = i / 1000.0;
      const double x = arrow.tail.x + t * (arrow.tip.x - arrow.tail.x);
      const double y = arrow.tail.y + t * (arrow.tip.y - arrow.tail.y);
      nearest = std::min(nearest, std::hypot(x - diagram.centre_of_gravity.x,
                                             y - diagram.centre_of_gravity.y));
    }
    EXPECT_GE(nearest, kArrowClearance * size) << finger.index;
  }
  EXPECT_TRUE(diagram.fingers[0].pushes_from_outside);  // the top edge's, pushing down
  EXPECT_FALSE(diagram.fingers[1].pushes_from_outside);
}

// A finger pushing straight up out of a notch in the base, toward G, with another pushing
// down from the top (they slide: directions only): its arrow is drawn in the notch from
// outside, shortened to end above the support, rather than over G and the weight.
TEST(ObjectDiagram, ArrowOutOfANotchIsShortenedAboveTheSupport) {
  const ObjectDescription notched{"top-bottom-notch",
                                  {{{0, 0}, {1, 0}, {1, 0.5}, {2, 0.5}, {2, 0}, {3, 0}, {3, 2},
                                    {0, 2}}},
                                  std::nullopt,
                                  std::nullopt,
                                  {{EdgePosition{2, 0.5}, "", std::nullopt},
                                   {EdgePosition{6, 0.5}, "", std::nullopt}}};
  const ObjectDiagram diagram = diagram_of(notched);
  const DiagramFinger& up = diagram.fingers[0];
  ASSERT_TRUE(up.force);
  EXPECT_FALSE(up.force_size);
  EXPECT_TRUE(up.pushes_from_outside);
  EXPECT_GE(up.force->tail.y, diagram.support_height - 1e-12);
  EXPECT_GE(length_of(*up.force), kShortestForceArrow * std::hypot(3.0, 2.0));
  EXPECT_LT(up.force->tip.y, diagram.centre_of_gravity.y);
}

// A rod 0.5 wide and 100 high needs only 0.0125 mg of each finger: the arrows' scale follows
// the fingers, so that they are long enough to see (the weight is then not to scale, and a
// note says so), and they are drawn from outside, since from the contact inward they would
// run out of the rod's far side.
TEST(ObjectDiagram, TinyFingerForcesStayVisible) {
  const ObjectDescription rod{"tall",
                              {{{0, 0}, {0.5, 0}, {0.5, 100}, {0, 100}}},
                              std::nullopt,
                              std::nullopt,
                              {{EdgePosition{1, 0.3}, "", std::nullopt},
                               {EdgePosition{3, 0.5}, "", std::nullopt}}};
  const ObjectDiagram diagram = diagram_of(rod);
  const double size = std::hypot(0.5, 100.0);
  for (const DiagramFinger& finger : diagram.fingers) {
    ASSERT_TRUE(finger.force && finger.force_size);
    EXPECT_LT(*finger.force_size, 0.1);
    EXPECT_GE(length_of(*finger.force), kShortestForceArrow * size);
    EXPECT_TRUE(finger.pushes_from_outside);
  }
  EXPECT_TRUE(diagram.finger_forces_to_scale);
  EXPECT_FALSE(diagram.weight_to_scale);
  EXPECT_TRUE(has_note(diagram, "The weight mg is not drawn to the forces' scale"));
}

// Finger 2 pushing nearly straight up (85 degrees) on a 4 by 2 block needs c2* = 0.504 mg,
// finger 1 pushing level only c1* = 0.0439 mg: c1*'s arrow, too short to see on the
// forces' scale, is drawn kShortestForceArrow long, c2*'s stays to scale, and the diagram
// says that not every finger force is to scale.
TEST(ObjectDiagram, FingerForceTooSmallToSeeGetsTheShortestArrow) {
  const ObjectDescription block{"skew",
                                {{{0, 0}, {4, 0}, {4, 2}, {0, 2}}},
                                std::nullopt,
                                std::nullopt,
                                {{EdgePosition{1, 0.6}, "", std::nullopt},
                                 {EdgePosition{3, 0.5}, "", 85 * kPi / 180}}};
  const ObjectDiagram diagram = diagram_of(block);
  const double size = std::hypot(4.0, 2.0);
  const DiagramFinger& small = diagram.fingers[0];
  const DiagramFinger& large = diagram.fingers[1];
  ASSERT_TRUE(small.force && large.force && small.force_size && large.force_size);
  EXPECT_LT(*small.force_size / *large.force_size, 0.1);
  EXPECT_NEAR(length_of(*small.force), kShortestForceArrow * size, 1e-12 * size);
  EXPECT_NEAR(length_of(*large.force) / length_of(diagram.weight), *large.force_size,
              1e-12);
  EXPECT_FALSE(diagram.finger_forces_to_scale);
  EXPECT_TRUE(has_note(diagram, "Finger forces too small to see are drawn longer than to scale"));
}

// A plate 100 wide and 0.5 high has no room for a weight arrow above the support: it still
// gets one long enough to see, reaching below the support, and the window holds it.
TEST(ObjectDiagram, FlatObjectStillHasAWeightArrow) {
  const ObjectDescription plate{"flat",
                                {{{0, 0}, {100, 0}, {100, 0.5}, {0, 0.5}}},
                                std::nullopt,
                                std::nullopt,
                                {{EdgePosition{1, 0.3}, "", std::nullopt},
                                 {EdgePosition{3, 0.5}, "", std::nullopt}}};
  const ObjectDiagram diagram = diagram_of(plate);
  const double size = std::hypot(100.0, 0.5);
  EXPECT_GE(length_of(diagram.weight), kShortestWeightArrow * size);
  EXPECT_LT(diagram.weight.tip.y, diagram.weight.tail.y);
  EXPECT_LE(diagram.window.y_min, diagram.weight.tip.y);
}

// The rolling arc keeps clear of the fingers' lines of action: three fingers on a 4 by 2
// block, one just above contact 3 pushing level, where contact 4 breaks; the arc about
// contact 3 goes around that finger's line rather than being squashed under it, and is
// still long enough to see.
TEST(ObjectDiagram, RotationArcKeepsOffTheLinesOfAction) {
  const ObjectDescription block{"three-b4",
                                {{{0, 0}, {4, 0}, {4, 2}, {0, 2}}},
                                std::nullopt,
                                std::nullopt,
                                {{EdgePosition{1, 0.8}, "", std::nullopt},
                                 {EdgePosition{3, 0.8}, "", std::nullopt},
                                 {EdgePosition{2, 0.9}, "", std::nullopt}}};
  const ObjectDiagram diagram = diagram_of(block);
  ASSERT_EQ(diagram.motion.rotations.size(), 1u);
  const RotationArrow& arc = diagram.motion.rotations.front();
  ASSERT_EQ(arc.pivot.x, 0.0);
  const double size = std::hypot(4.0, 2.0);
  EXPECT_GE(std::abs(arc.to_angle - arc.from_angle) * arc.radius, 0.1 * size);
  for (int i = 0; i <= 32; ++i) {
    const double angle = arc.from_angle + (arc.to_angle - arc.from_angle) * i / 32.0;
    const PlanarPoint p{arc.pivot.x + arc.radius * std::cos(angle),
                        arc.pivot.y + arc.radius * std::sin(angle)};
    for (const DiagramFinger& finger : diagram.fingers) {
      const double across = std::abs(std::cos(finger.normal_angle) * (p.y - finger.contact.y) -
                                     std::sin(finger.normal_angle) * (p.x - finger.contact.x));
      EXPECT_GE(across, 0.02 * size) << "finger " << finger.index << " at " << angle;
    }
  }
}

// The arrows of P1 (16) and P2 (17) are as long as the liftoff forces of Eq. (8), c1* and
// c2*, on one scale, and say their sizes as the paper computes them.
TEST(ObjectDiagram, ForceArrowsAreProportionalToTheLiftoffForces) {
  struct Paper {
    ObjectDescription object;
    double c1_star;
    double c2_star;
  };
  for (const Paper& paper : {Paper{test::paper_p1(), 8.242641, 11.656854},
                             Paper{test::paper_p2(), 0.583212, 0.714286}}) {
    const ObjectDiagram diagram = diagram_of(paper.object);
    // The fixtures list finger 1 (region S) first.
    const DiagramFinger& one = diagram.fingers[0];
    const DiagramFinger& two = diagram.fingers[1];
    ASSERT_TRUE(one.force && two.force && one.force_size && two.force_size);
    EXPECT_NEAR(*one.force_size, paper.c1_star, kPaperDigits);
    EXPECT_NEAR(*two.force_size, paper.c2_star, kPaperDigits);
    EXPECT_NEAR(length_of(*one.force) / length_of(*two.force), *one.force_size / *two.force_size,
                16 * kEpsilon);
    const double longest = std::max(length_of(*one.force), length_of(*two.force));
    EXPECT_LE(longest, kLongestForceArrow * bounding_size(diagram.polygon) * (1 + kEpsilon));
    EXPECT_NE(label(diagram, "c\u2081* = " + rounded_number(paper.c1_star, 3) + " mg"), nullptr);
    EXPECT_NE(label(diagram, "c\u2082* = " + rounded_number(paper.c2_star, 3) + " mg"), nullptr);
  }
}

// Each outcome has its caption, worded as the outcome's motion.
TEST(MotionCaption, EachOutcomeHasItsCaption) {
  EXPECT_EQ(motion_caption(Outcome::break3), "contact 3 breaks: rolls clockwise about contact 4");
  EXPECT_EQ(motion_caption(Outcome::break4),
            "contact 4 breaks: rolls counter-clockwise about contact 3");
  EXPECT_EQ(motion_caption(Outcome::break34),
            "contacts 3 and 4 break at once: lifts clear of the support");
  EXPECT_EQ(motion_caption(Outcome::break3or4), "contact 3 or 4 breaks (t_g unknown)");
  EXPECT_EQ(motion_caption(Outcome::jam), "jams: squeezing presses it onto the support");
  EXPECT_EQ(motion_caption(Outcome::slide), "slides: the fingers do not oppose along the support");
}

// P1 (Fig. 6) breaks contact 4 and rolls counter-clockwise about contact 3; P2 (Fig. 8)
// breaks contact 3 and rolls clockwise about contact 4: caption, fates and arrow agree.
TEST(ObjectDiagram, PaperObjectsRollAsThePaperSays) {
  struct Paper {
    ObjectDescription object;
    Outcome outcome;
    std::string caption;
    std::size_t stays;  // 0 for contact 3, 1 for contact 4
  };
  for (const Paper& paper :
       {Paper{test::paper_p1(), Outcome::break4,
              "contact 4 breaks: rolls counter-clockwise about contact 3", 0},
        Paper{test::paper_p2(), Outcome::break3,
              "contact 3 breaks: rolls clockwise about contact 4", 1}}) {
    const ObjectDiagram diagram = diagram_of(paper.object);
    EXPECT_EQ(diagram.motion.outcome, paper.outcome);
    EXPECT_EQ(diagram.motion.caption, paper.caption);
    EXPECT_EQ(diagram.contacts[paper.stays].fate, ContactFate::stays);
    EXPECT_EQ(diagram.contacts[1 - paper.stays].fate, ContactFate::breaks);
    ASSERT_EQ(diagram.motion.rotations.size(), 1U);
    const RotationArrow& rotation = diagram.motion.rotations[0];
    EXPECT_EQ(rotation.pivot.x, diagram.contacts[paper.stays].point.x);
    // Counter-clockwise about contact 3, clockwise about contact 4.
    EXPECT_EQ(rotation.clockwise, paper.stays == 1);
    EXPECT_EQ(rotation.to_angle > rotation.from_angle, paper.stays == 0);
  }
}

// q is where finger 1's line of action meets the vertical through contact 4: for P1 the
// contact of finger 1 itself, q = (4, 3 sqrt 2) (the fixture's design).
TEST(ObjectDiagram, SummingPointOfP1IsFinger1sContact) {
  const ObjectDiagram p1 = diagram_of(test::paper_p1());
  ASSERT_TRUE(p1.summing_point);
  EXPECT_NEAR(p1.summing_point->x, 4.0, 8 * kEpsilon);
  EXPECT_NEAR(p1.summing_point->y, 3 * std::sqrt(2.0), 8 * kEpsilon);
  ASSERT_TRUE(p1.summing_vertical);
  EXPECT_EQ(p1.summing_vertical->start.x, p1.contacts[1].point.x);
  EXPECT_NE(label(p1, "q"), nullptr);
}

// The window holds every point drawn, and every line of action runs inside it from edge to
// edge above the support.
TEST(ObjectDiagram, WindowHoldsEveryElement) {
  for (const ObjectDiagram& d : sample_diagrams()) {
    const DiagramBounds& w = d.window;
    const double slack = 1e-12 * (w.x_max - w.x_min);
    const auto inside = [&](PlanarPoint p) {
      return p.x >= w.x_min - slack && p.x <= w.x_max + slack && p.y >= w.y_min - slack &&
             p.y <= w.y_max + slack;
    };
    for (const PlanarPoint& v : d.polygon.vertices) EXPECT_TRUE(inside(v));
    EXPECT_TRUE(inside({d.support_x_min, d.support_height}));
    EXPECT_TRUE(inside({d.support_x_max, d.support_height}));
    EXPECT_TRUE(inside(d.weight.tip));
    for (const DiagramFinger& finger : d.fingers) {
      if (finger.force) {
        EXPECT_TRUE(inside(finger.force->tip));
      }
      EXPECT_TRUE(inside(finger.line_of_action.start));
      EXPECT_TRUE(inside(finger.line_of_action.end));
      EXPECT_GE(std::min(finger.line_of_action.start.y, finger.line_of_action.end.y),
                d.support_height - slack);
    }
    if (d.summing_point) {
      EXPECT_TRUE(inside(*d.summing_point));
    }
    for (const RotationArrow& r : d.motion.rotations) {
      for (int i = 0; i <= 8; ++i) {
        const double a = r.from_angle + (r.to_angle - r.from_angle) * i / 8.0;
        EXPECT_TRUE(inside({r.pivot.x + r.radius * std::cos(a), r.pivot.y + r.radius * std::sin(a)}));
      }
    }
    if (d.motion.translation) {
      EXPECT_TRUE(inside(d.motion.translation->tail));
      EXPECT_TRUE(inside(d.motion.translation->tip));
    }
    for (const DiagramLabel& l : d.labels) EXPECT_TRUE(inside(l.anchor)) << l.text;
  }
}

// The weight points straight down from G; on P2 it is drawn to the fingers' scale (mg is
// larger than c1* and c2*, so it takes the longest arrow), on P1 not (mg is a twelfth of
// c2*), and a note says so.
TEST(ObjectDiagram, WeightPointsDownAndSaysWhetherItIsToScale) {
  const ObjectDiagram p2 = diagram_of(test::paper_p2());
  EXPECT_EQ(p2.weight.tail.x, p2.centre_of_gravity.x);
  EXPECT_EQ(p2.weight.tail.y, p2.centre_of_gravity.y);
  EXPECT_EQ(p2.weight.tip.x, p2.weight.tail.x);
  EXPECT_LT(p2.weight.tip.y, p2.weight.tail.y);
  EXPECT_GT(p2.weight.tip.y, p2.support_height);
  EXPECT_TRUE(p2.weight_to_scale);
  EXPECT_NEAR(length_of(p2.weight) / length_of(*p2.fingers[1].force),
              1.0 / *p2.fingers[1].force_size, 16 * kEpsilon);
  EXPECT_FALSE(has_note(p2, "The weight"));

  const ObjectDiagram p1 = diagram_of(test::paper_p1());
  EXPECT_FALSE(p1.weight_to_scale);
  EXPECT_TRUE(has_note(p1, "The weight mg is not drawn to the forces' scale"));
}

// A grasp that jams has no liftoff force: its arrows are all one unit length, carry no
// size, and a note says they show directions only.
TEST(ObjectDiagram, JammedGraspDrawsDirectionsOnly) {
  const ObjectDiagram trapezoid = diagram_of(test::trapezoid());
  EXPECT_EQ(trapezoid.motion.caption, "jams: squeezing presses it onto the support");
  EXPECT_TRUE(trapezoid.motion.rotations.empty());
  EXPECT_FALSE(trapezoid.motion.translation);
  const double unit = kUnitForceArrow * bounding_size(trapezoid.polygon);
  for (const DiagramFinger& finger : trapezoid.fingers) {
    ASSERT_TRUE(finger.force);
    EXPECT_NEAR(length_of(*finger.force), unit, 16 * kEpsilon * unit);
    EXPECT_FALSE(finger.force_size);
  }
  EXPECT_TRUE(has_note(trapezoid, "The finger arrows show directions only"));
  EXPECT_EQ(trapezoid.contacts[0].fate, ContactFate::stays);
  EXPECT_EQ(trapezoid.contacts[1].fate, ContactFate::stays);
}

// Fingers that both push toward -x slide the object toward -x; the notes say why, and the
// chart panel has no P.
TEST(ObjectDiagram, SlidingSaysWhyAndHasNoPointOnTheChart) {
  const ObjectDiagram diagram = diagram_of(test::sliding_block());
  EXPECT_EQ(diagram.motion.outcome, Outcome::slide);
  EXPECT_EQ(diagram.motion.caption, "slides: the fingers do not oppose along the support");
  EXPECT_TRUE(has_note(diagram, "Finger 0 (right) and finger 1 (top) both push toward -x"));
  ASSERT_TRUE(diagram.motion.translation);
  EXPECT_LT(diagram.motion.translation->tip.x, diagram.motion.translation->tail.x);
  EXPECT_LT(diagram.motion.translation->tail.x, 0.0);  // beside the block's left side
  ASSERT_TRUE(diagram.chart);
  EXPECT_TRUE(diagram.chart->markers.empty());
  EXPECT_FALSE(diagram.chart_note.empty());
  EXPECT_FALSE(diagram.summing_point);
}

// Two fingers whose lines of action meet over G break both contacts at once (Fig. 9): the
// caption says so, both contacts break, and the motion is straight up above the object.
TEST(ObjectDiagram, BothContactsBreakingLiftsStraightUp) {
  const ObjectDiagram diagram = diagram_of(test::undercut(false));
  EXPECT_EQ(diagram.motion.outcome, Outcome::break34);
  EXPECT_EQ(diagram.motion.caption, "contacts 3 and 4 break at once: lifts clear of the support");
  EXPECT_EQ(diagram.contacts[0].fate, ContactFate::breaks);
  EXPECT_EQ(diagram.contacts[1].fate, ContactFate::breaks);
  ASSERT_TRUE(diagram.motion.translation);
  EXPECT_EQ(diagram.motion.translation->tail.x, diagram.motion.translation->tip.x);
  EXPECT_GT(diagram.motion.translation->tip.y, diagram.motion.translation->tail.y);
  EXPECT_GT(diagram.motion.translation->tail.y, 3.0);  // above the plate's top
  EXPECT_TRUE(diagram.motion.rotations.empty());
}

// Three fingers (Fig. 10) draw the exact answer's witness: the forces that lift the plate
// clear hold its weight on their own (they sum to mg upward), a finger without force has
// no arrow, and the answer names all three questions.
TEST(ObjectDiagram, ThreeFingersDrawTheWitnessForces) {
  const PlacedObject object = *test::place(test::undercut(true));
  const ObjectDiagram diagram = test::diagram_of(object);
  ASSERT_TRUE(diagram.multi_finger);
  const MultiFingerAnswer& answer = *diagram.multi_finger;
  EXPECT_TRUE(answer.can_lift_clear);
  EXPECT_EQ(answer.drawn, DrawnWitness::lift_clear);
  EXPECT_EQ(answer.answer, "contact 3 cannot break; contact 4 can break; the fingers can lift "
                           "it clear");
  EXPECT_EQ(diagram.motion.caption, "lifts clear: the forces shown break both support contacts");
  const ForceWitness witness = *finger_feasibility(object).can_lift_clear;
  double up = 0;
  double across = 0;
  for (const DiagramFinger& finger : diagram.fingers) {
    ASSERT_TRUE(finger.force_size);
    EXPECT_NEAR(*finger.force_size, witness.finger_forces[finger.index], 1e-12);
    EXPECT_EQ(finger.force.has_value(), *finger.force_size > 0);
    up += *finger.force_size * std::sin(finger.normal_angle);
    across += *finger.force_size * std::cos(finger.normal_angle);
  }
  EXPECT_NEAR(up, 1.0, 1e-9);
  EXPECT_NEAR(across, 0.0, 1e-9);
  EXPECT_NE(label(diagram, "finger 2 (middle)"), nullptr);
  EXPECT_NE(label(diagram, "0 mg"), nullptr);
  EXPECT_FALSE(diagram.summing_point);
  // The panel shows the pairs that oppose: (0, 1) and (0, 2); (1, 2) push the same way.
  ASSERT_TRUE(diagram.chart);
  EXPECT_EQ(diagram.chart->markers.size(), 2U);
  EXPECT_EQ(diagram.chart_note, "Pairs that do not oppose have no P: P(1,2).");
}

// Where the paper's rule judges three fingers wrongly (they all push horizontally), the
// diagram draws the exact answer and a note says what the rule claimed.
TEST(ObjectDiagram, ThreeFingersNoteWhereThePaperRuleDisagrees) {
  ObjectDescription block = test::rectangle();
  block.fingers = {{EdgePosition{1, 0.75}, "right"},
                   {EdgePosition{3, 0.75}, "left"},
                   {EdgePosition{3, 0.1}, "high left"}};
  const ObjectDiagram diagram = diagram_of(block);
  ASSERT_TRUE(diagram.multi_finger);
  EXPECT_FALSE(diagram.multi_finger->can_lift_clear);
  EXPECT_NE(diagram.multi_finger->drawn, DrawnWitness::none);
  EXPECT_TRUE(has_note(diagram, "The paper's rule (pairs on the chart) says the fingers lift it"));
}

// The chart panel holds P1's point P = (psi2, psi1) = (-pi/4, pi) and its curve C for
// t2/t3 = -0.75 over the diagonal, labelled with the ratio rounded; it can be turned off.
TEST(ObjectDiagram, ChartPanelShowsPAndItsCurve) {
  const ObjectDiagram p1 = diagram_of(test::paper_p1());
  ASSERT_TRUE(p1.chart);
  ASSERT_EQ(p1.chart->markers.size(), 1U);
  EXPECT_NEAR(p1.chart->markers[0].at.psi2, -0.25 * kPi, 8 * kEpsilon);
  EXPECT_NEAR(p1.chart->markers[0].at.psi1, kPi, 8 * kEpsilon);
  EXPECT_EQ(p1.chart->markers[0].outcome, Outcome::break4);
  ASSERT_EQ(p1.chart->grasp_curves.size(), 1U);
  EXPECT_NEAR(p1.chart->grasp_curves[0].curve.ratio, -0.75, 8 * kEpsilon);
  EXPECT_EQ(p1.chart->grasp_curves[0].curve.labels.front(), "C of P, r = \u22120.75");
  ASSERT_EQ(p1.chart->family.size(), 1U);
  EXPECT_EQ(p1.chart->family[0].ratio, 0.0);

  ObjectDiagramOptions off;
  off.chart_panel = false;
  EXPECT_FALSE(diagram_of(test::paper_p1(), off).chart);
}

// Two fingers are named by the paper's numbers, 1 for region S, with their names where
// they add one; more fingers by their index; the support contacts, G and q by their letters.
TEST(ObjectDiagram, LabelsNameEveryPoint) {
  const ObjectDiagram block = diagram_of(test::rectangle());
  for (const char* text : {"finger 1 (right)", "finger 2 (left)", "3", "4", "G", "q", "mg"}) {
    EXPECT_NE(label(block, text), nullptr) << text;
  }
  const ObjectDiagram p2 = diagram_of(test::paper_p2());
  EXPECT_NE(label(p2, "finger 1"), nullptr);  // the name "finger 1" adds nothing
  const DiagramLabel& three = *label(block, "3");
  EXPECT_EQ(three.anchor.x, block.contacts[0].point.x);
  const ObjectDiagram three_fingers = diagram_of(test::undercut(true));
  EXPECT_NE(label(three_fingers, "finger 0 (thumb)"), nullptr);
}

// A contact warning marks its finger and becomes a note, worded as the core words it but
// naming the finger as the diagram does: by its role with two fingers, by its index with
// more.
TEST(ObjectDiagram, ContactWarningsMarkTheFingerAndBecomeNotes) {
  ObjectDescription block = test::rectangle();
  block.fingers[0].where = EdgePosition{1, 0.98};  // near the top-right corner
  const ObjectDiagram diagram = diagram_of(block);
  EXPECT_TRUE(diagram.fingers[0].warned);
  EXPECT_FALSE(diagram.fingers[1].warned);
  EXPECT_TRUE(has_note(diagram, "Finger 1 (right) is 0.04 from vertex 2 (0.02 of its edge)"));

  block.fingers.push_back({EdgePosition{3, 0.5}, "low left", std::nullopt});
  EXPECT_TRUE(has_note(diagram_of(block), "Finger 0 (right) is 0.04 from vertex 2"));
}

// The title is the object's name unless one is given; an empty one means none.
TEST(ObjectDiagram, TitleIsTheObjectsNameUnlessGiven) {
  EXPECT_EQ(diagram_of(test::paper_p1()).title, "paper-P1");
  ObjectDiagramOptions options;
  options.title = "Fig. 6";
  EXPECT_EQ(diagram_of(test::paper_p1(), options).title, "Fig. 6");
  options.title = "";
  EXPECT_EQ(diagram_of(test::paper_p1(), options).title, "");
}

// A finger 1 that pushes nearly straight down puts q far above the object: the diagram
// leaves q off, rather than shrink the object to a speck, and says where it is.
TEST(ObjectDiagram, FarSummingPointIsLeftOffAndNoted) {
  ObjectDescription block = test::rectangle();
  block.fingers = {{PlanarPoint{1.5, 2.0}, "top", -kHalfPi - 0.05},
                   {EdgePosition{3, 0.5}, "left", std::nullopt}};
  const ObjectDiagram diagram = diagram_of(block);
  EXPECT_FALSE(diagram.summing_point);
  EXPECT_FALSE(diagram.summing_vertical);
  EXPECT_EQ(label(diagram, "q"), nullptr);
  EXPECT_TRUE(has_note(diagram, "q lies off the diagram, on the vertical through contact 4"));
  EXPECT_LT(diagram.window.y_max, 3.0);
}

// Three fingers that only press the object onto the support (level from both sides and
// straight down from the top) jam it as two fingers do: no finger forces break a support
// contact, the caption says so in a jam's words, both contacts stay and nothing moves.
TEST(ObjectDiagram, ThreeFingersThatCannotBreakAContactJam) {
  const ObjectDescription pressed{"pressed",
                                  {{{0, 0}, {4, 0}, {4, 2}, {0, 2}}},
                                  std::nullopt,
                                  std::nullopt,
                                  {{EdgePosition{1, 0.5}, "right", std::nullopt},
                                   {EdgePosition{3, 0.5}, "left", std::nullopt},
                                   {EdgePosition{2, 0.5}, "top", std::nullopt}}};
  const ObjectDiagram diagram = diagram_of(pressed);
  ASSERT_TRUE(diagram.multi_finger);
  EXPECT_FALSE(diagram.multi_finger->can_break3);
  EXPECT_FALSE(diagram.multi_finger->can_break4);
  EXPECT_EQ(diagram.multi_finger->drawn, DrawnWitness::none);
  EXPECT_EQ(diagram.motion.outcome, Outcome::jam);
  EXPECT_EQ(diagram.motion.caption,
            "jams: neither support contact can break, whatever the finger forces");
  EXPECT_TRUE(diagram.motion.rotations.empty());
  EXPECT_FALSE(diagram.motion.translation);
  for (const SupportContact& contact : diagram.contacts) {
    EXPECT_EQ(contact.fate, ContactFate::stays);
  }
}

// A force's size looks for room first beside its arrow on the side away from the other
// fingers, so that two arrows facing each other across a gap do not both label it.
TEST(ObjectDiagram, ForceSizesLookAwayFromTheOtherFingers) {
  for (const ObjectDiagram& diagram :
       {diagram_of(test::paper_p1()), diagram_of(test::rectangle())}) {
    for (const DiagramFinger& finger : diagram.fingers) {
      const auto is_its_size = [&](const DiagramLabel& l) {
        return l.kind == LabelKind::force && finger.force &&
               l.anchor.x == 0.5 * (finger.force->tail.x + finger.force->tip.x) &&
               l.anchor.y == 0.5 * (finger.force->tail.y + finger.force->tip.y);
      };
      const auto size = std::find_if(diagram.labels.begin(), diagram.labels.end(), is_its_size);
      ASSERT_NE(size, diagram.labels.end()) << diagram.title;
      const DiagramFinger& other = diagram.fingers[1 - finger.index];
      const double away = std::cos(size->direction) * (finger.contact.x - other.contact.x) +
                          std::sin(size->direction) * (finger.contact.y - other.contact.y);
      EXPECT_GT(away, 0) << diagram.title << ": finger " << finger.index;
      EXPECT_LT(angle_between(angle_between(size->direction, finger.normal_angle), kHalfPi),
                16 * kEpsilon);  // beside the arrow, not along it
    }
  }
}

// The object's and the fingers' names are shown as printable_text gives them, as on the
// chart: a line break in a name is a space, not a missing glyph.
TEST(ObjectDiagram, NamesArePrintable) {
  ObjectDescription block = test::rectangle();
  block.name = "block\nof wood";
  block.fingers[0].name = "right\thand";
  const ObjectDiagram diagram = diagram_of(block);
  EXPECT_EQ(diagram.title, "block of wood");
  EXPECT_NE(label(diagram, "finger 1 (right hand)"), nullptr);
}

}  // namespace
}  // namespace iglic::figure
