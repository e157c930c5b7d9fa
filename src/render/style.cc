#include "style.h"

namespace iglic::render {

Rgb outcome_colour(Outcome outcome) {
  switch (outcome) {
    case Outcome::jam: return hex(0x009E73);        // bluish green
    case Outcome::break3: return hex(0x0072B2);     // blue
    case Outcome::break4: return hex(0xD55E00);     // vermillion
    case Outcome::break34: return hex(0xCC79A7);    // reddish purple
    case Outcome::break3or4: return hex(0xE69F00);  // orange
    case Outcome::slide: return kBlack;
  }
  return kBlack;
}

Shape outcome_shape(Outcome outcome) {
  switch (outcome) {
    case Outcome::jam: return Shape::square;
    case Outcome::break3: return Shape::triangle_left;
    case Outcome::break4: return Shape::triangle_right;
    case Outcome::break34: return Shape::diamond;
    case Outcome::break3or4: return Shape::circle;
    case Outcome::slide: return Shape::cross;
  }
  return Shape::circle;
}

std::string_view outcome_description(Outcome outcome) {
  switch (outcome) {
    case Outcome::jam: return "jams on the support";
    case Outcome::break3: return "contact 3 (left) breaks";
    case Outcome::break4: return "contact 4 (right) breaks";
    case Outcome::break34: return "both break at once";
    case Outcome::break3or4: return "in B3 and B4, t_g unknown";
    case Outcome::slide: return "outside the chart: slides";
  }
  return "";
}

}  // namespace iglic::render
