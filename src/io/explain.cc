#include "iglic/io/explain.h"

#include "iglic/core/chart_margins.h"
#include "iglic/core/number_format.h"

namespace iglic::io {
namespace {

// Numbers for people: seven significant digits, one more than the paper's tables.
std::string number(double value) {
  std::string text;
  append_rounded_number(text, value, 7);
  return text;
}

std::string optional_number(const std::optional<double>& value) {
  return value ? number(*value) : std::string("undefined");
}

// The boundary of the chart that a margin names, as a reader knows it.
std::string boundary_words(const AngleMargin& margin) {
  switch (margin.boundary) {
    case ChartBoundary::left_edge: return "the chart's left edge (psi2 = -pi/2)";
    case ChartBoundary::right_edge: return "the chart's right edge (psi2 = pi/2)";
    case ChartBoundary::bottom_edge: return "the chart's bottom edge (psi1 = pi/2)";
    case ChartBoundary::top_edge: return "the chart's top edge (psi1 = 3pi/2)";
    case ChartBoundary::curve_c: return "C";
    case ChartBoundary::trade_curve:
      return "the curve where break3 and break4 trade places (C for -t2/t_g = " +
             number(margin.curve_ratio) + ")";
  }
  return "";
}

// "margin: P lies 0.0606 rad below C at its psi2, 0.0439 rad from its nearest point
// (margin_angle); across C the grasp would jam."
std::string angle_margin_words(const AngleMargin& margin, const LiftabilityResult& result) {
  if (margin.radius == 0.0) {
    return "margin: P lies on " + boundary_words(margin) +
           ", so the smallest change of psi1 or psi2 changes the outcome (margin_angle 0).\n";
  }
  std::string text = "margin: P lies ";
  const bool curve =
      margin.boundary == ChartBoundary::curve_c || margin.boundary == ChartBoundary::trade_curve;
  if (curve) {
    const double height = curve_psi1_on_chart(result.psi2, margin.curve_ratio);
    text += number(std::abs(result.psi1 - height)) + " rad " + (margin.above ? "above " : "below ") +
            boundary_words(margin) + " at its psi2, " + number(margin.radius) +
            " rad from its nearest point (margin_angle); across ";
    text += margin.boundary == ChartBoundary::curve_c ? "C" : "it";
  } else {
    text += number(margin.radius) + " rad from " + boundary_words(margin) +
            ", its nearest change (margin_angle); across it";
  }
  text += " the grasp would ";
  text += outcome_verb(margin.beyond);
  return text + ".\n";
}

// "margin: t2/t3 may change by 0.0429 (margin_ratio): at t2/t3 = -0.7071 the grasp would jam."
std::string ratio_margin_words(const RatioMargin& margin) {
  if (margin.change == 0.0) {
    return "margin: the smallest change of t2/t3 changes the outcome (margin_ratio 0).\n";
  }
  std::string text = "margin: t2/t3 may change by " + number(margin.change) +
                     " with the angles held (margin_ratio); at t2/t3 = " + number(margin.ratio) +
                     " the grasp would ";
  text += outcome_verb(margin.beyond);
  return text + ".\n";
}

}  // namespace

std::string_view outcome_verb(Outcome outcome) {
  switch (outcome) {
    case Outcome::slide: return "slide away";
    case Outcome::jam: return "jam";
    case Outcome::break3: return "break contact 3 (left)";
    case Outcome::break4: return "break contact 4 (right)";
    case Outcome::break34: return "break both support contacts at once";
    case Outcome::break3or4: return "break contact 3 or 4";
  }
  return "";
}

std::string explain_classification(const GraspInput& input, const LiftabilityResult& result,
                                   std::string_view more_margins) {
  const GraspConfiguration& grasp = input.grasp;
  const double ratio = grasp.ratio;
  std::string text;
  text += "grasp";
  if (input.name) text += " " + *input.name;
  text += ": psi1 = " + number(result.psi1) + ", psi2 = " + number(result.psi2) +
          " rad, t2/t3 = " + number(ratio);
  text += grasp.tg_ratio ? ", t_g/t3 = " + number(*grasp.tg_ratio) : ", t_g/t3 not given";
  text += "\n";

  // Step 1.
  text += "1. Curve C for t2/t3 = " + number(ratio) +
          ": psi1 = pi + atan((sin psi2 - t2/t3) / cos psi2)";
  if (const std::optional<double> curve = curve_psi1_in_region(result.psi2, ratio)) {
    text += "; at psi2 = " + number(result.psi2) + " it is at psi1 = " + number(*curve) + ".\n";
  } else {
    text += "; it is not defined at psi2 = " + number(result.psi2) +
            ", outside region S'.\n";
  }

  // Step 2.
  text += "2. n23 = -t2/t3 = " + number(result.n23) + ": ";
  if (contact_3_can_break(ratio)) {
    text += "t2/t3 > 0, so C lies below the diagonal and contact 3 (left) can break wherever "
            "P is on the chart (B3).\n";
  } else {
    text += "t2/t3 is not positive, so C does not lie below the diagonal and contact 3 (left) "
            "cannot break (not in B3).\n";
  }

  // Steps 3 and 4.
  text += "3. P = (psi2, psi1) = (" + number(result.psi2) + ", " + number(result.psi1) + ").\n";
  if (result.outcome == Outcome::slide) {
    text += "4. P lies outside the chart (it needs psi1 in (pi/2, 3pi/2) and psi2 in (-pi/2, "
            "pi/2)): finger 1 must push toward -x and finger 2 toward +x for their pushes to "
            "balance along the frictionless support, so squeezing slides the object away. (With "
            "both fingers on the other sides, name them the other way round: finger 1 is the "
            "one pushing toward -x, and t2/t3 changes with the labels.)\n";
    text.append(more_margins);
    text += "outcome: slide\n";
    return text;
  }
  text += "4. P lies inside the chart: the fingers balance each other along the support "
          "(n21 = -cos psi2 / cos psi1 = " + optional_number(result.n21) + ").\n";

  // Step 5.
  text += "5. n24 = t2/t3 + sin(psi1 - psi2) / cos psi1 = " + optional_number(result.n24) + ": ";
  if (result.in_b4) {
    text += "P lies below C, so contact 4 (right) can break (in B4).\n";
  } else {
    text += "P does not lie below C, so contact 4 (right) cannot break (not in B4).\n";
  }

  // Steps 6 and 7.
  switch (result.outcome) {
    case Outcome::jam:
      text += "6. P is in neither B3 nor B4.\n";
      text += "7. Neither support contact can break: squeezing presses the object onto the "
              "support and jams the fingers.\n";
      break;
    case Outcome::break3:
    case Outcome::break4:
    case Outcome::break34:
      if (result.in_b3 && result.in_b4) {
        text += "6. P lies below C, which lies below the diagonal: in B3 and B4; the contact "
                "needing the smaller squeeze breaks (Eq. 8): contact 3 at c2 = " +
                optional_number(result.c2_breaking_3) + " mg, contact 4 at c2 = " +
                optional_number(result.c2_breaking_4) + " mg.\n";
      } else {
        text += "6. P is not in both B3 and B4, so only the contact of step ";
        text += result.in_b3 ? "2" : "5";
        text += " can break.\n";
      }
      if (result.outcome == Outcome::break3) {
        text += "7. Contact 3 (left) breaks: the object rolls clockwise about contact 4.\n";
      } else if (result.outcome == Outcome::break4) {
        text += "7. Contact 4 (right) breaks: the object rolls counter-clockwise about "
                "contact 3.\n";
      } else {
        text += "7. Both support contacts break at once: the object lifts off the support.\n";
      }
      break;
    case Outcome::break3or4:
      text += "6. P lies below C, which lies below the diagonal: in B3 and B4. Which contact "
              "breaks first depends on t_g/t3 (Eq. 8), which was not given (tg_ratio).\n";
      break;
    case Outcome::slide:
      break;
  }
  if (result.c2_star && result.c1_star) {
    text += "liftoff begins at c2* = " + number(*result.c2_star) + " mg, c1* = " +
            number(*result.c1_star) + " mg.\n";
  }
  if (const std::optional<AngleMargin> margin = angle_margin(grasp, result)) {
    text += angle_margin_words(*margin, result);
  }
  if (const std::optional<RatioMargin> margin = ratio_margin(grasp, result)) {
    text += ratio_margin_words(*margin);
  }
  text.append(more_margins);
  text += "outcome: ";
  text += outcome_name(result.outcome);
  text += "\n";
  return text;
}

}  // namespace iglic::io
