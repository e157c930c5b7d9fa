#include "style.h"

#include <cmath>

namespace iglic::render {

double lightness(const Rgb& colour) {
  // sRGB to linear light, its luminance Y (ITU-R BT.709 primaries), then CIE 1976 L*.
  const auto linear = [](double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  const double y = 0.2126 * linear(colour.red) + 0.7152 * linear(colour.green) +
                   0.0722 * linear(colour.blue);
  return y > 216.0 / 24389.0 ? 116.0 * std::cbrt(y) - 16.0 : y * 24389.0 / 27.0;
}

Rgb outcome_colour(Outcome outcome) {
  switch (outcome) {
    case Outcome::jam: return hex(0x7FD4B0);        // bluish green, lightened
    case Outcome::break3: return hex(0x004B85);     // blue, darkened
    case Outcome::break4: return hex(0xD55E00);     // vermillion
    case Outcome::break34: return hex(0xCC79A7);    // reddish purple
    case Outcome::break3or4: return hex(0xE69F00);  // orange
    case Outcome::slide: return kBlack;
  }
  return kBlack;
}

Rgb outcome_line_colour(Outcome outcome) {
  return outcome == Outcome::jam ? hex(0x009E73) : outcome_colour(outcome);
}

Rgb map_cell_colour(Outcome outcome) {
  return outcome == Outcome::slide ? kMapSlide : outcome_colour(outcome);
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
