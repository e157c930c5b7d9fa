#include "iglic/figure/chart_figure.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "iglic/core/number_format.h"

namespace iglic::figure {
namespace {

constexpr std::string_view kMinus = "\u2212";  // U+2212 MINUS SIGN

// `text` with each ASCII hyphen-minus replaced by a real minus sign.
std::string with_minus_signs(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '-') {
      out += kMinus;
    } else {
      out += c;
    }
  }
  return out;
}

// The shortest decimal that reads back as `value`, or `significant` digits if given, with
// a real minus sign; 0 (also -0) as "0".
std::string number_text(double value, int significant = 0) {
  if (value == 0.0) return "0";
  std::string digits;
  if (significant > 0) {
    append_rounded_number(digits, value, significant);
  } else {
    append_number(digits, value);
  }
  return with_minus_signs(digits);
}

// Label anchors for curve r, best first. The family fans out from the middle of the chart,
// so curves above the diagonal (r < 0) are furthest apart on the left and those below it
// (r > 0) on the right; the diagonal is labelled just right of the centre.
std::vector<ChartPoint> label_anchors(double ratio) {
  static constexpr std::array<double, 13> kOffsets{0.95, 0.75, 1.15, 0.55, 1.3,  0.35, 0.15,
                                                   -0.15, -0.35, -0.55, -0.75, -0.95, -1.15};
  const double side = ratio < 0.0 ? -1.0 : 1.0;
  std::vector<ChartPoint> anchors;
  for (const double offset : kOffsets) {
    const double psi2 = ratio == 0.0 ? 0.5 * offset : side * offset;
    anchors.push_back({psi2, curve_psi1(psi2, ratio)});
  }
  return anchors;
}

// The edge that every point of `points` lies within kEdgeHuggingDistance of, if any.
ChartEdge edge_hugged(const std::vector<ChartPoint>& points) {
  const auto within = [&](double edge) {
    return std::all_of(points.begin(), points.end(), [&](const ChartPoint& point) {
      return std::abs(point.psi1 - edge) <= kEdgeHuggingDistance;
    });
  };
  if (within(kChartPsi1Min)) return ChartEdge::bottom;
  if (within(kChartPsi1Max)) return ChartEdge::top;
  return ChartEdge::none;
}

ChartCurve make_curve(double ratio, int digits) {
  std::vector<std::string> labels;
  if (ratio == 0.0) labels.push_back("r = 0 (diagonal)");
  labels.push_back(curve_label(ratio, digits));
  std::vector<ChartPoint> points = sample_curve(ratio);
  const ChartEdge edge = edge_hugged(points);
  return ChartCurve{ratio, std::move(points), std::move(labels), label_anchors(ratio), edge};
}

std::string angle_text(double radians, bool degrees) {
  return degrees ? number_text(radians * 180.0 / kPi, 4) + "\u00b0" : number_text(radians, 4);
}

}  // namespace

namespace {

// The length of the valid UTF-8 sequence that starts `text`, 0 if it is not one (a stray
// continuation byte, an overlong form, a surrogate, past U+10FFFF, or cut short).
std::size_t utf8_sequence_length(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80U) return 1;
  std::size_t length = 0;
  char32_t code = 0;
  if ((lead & 0xE0U) == 0xC0U) {
    length = 2;
    code = lead & 0x1FU;
  } else if ((lead & 0xF0U) == 0xE0U) {
    length = 3;
    code = lead & 0x0FU;
  } else if ((lead & 0xF8U) == 0xF0U) {
    length = 4;
    code = lead & 0x07U;
  } else {
    return 0;
  }
  if (text.size() < length) return 0;
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(i) & 0xC0U) != 0x80U) return 0;
    code = (code << 6) | (byte(i) & 0x3FU);
  }
  static constexpr std::array<char32_t, 5> kSmallest{0, 0, 0x80, 0x800, 0x10000};
  if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
    return 0;
  }
  return length;
}

// The code point of a valid sequence of `length` bytes starting `text`.
char32_t code_point(std::string_view text, std::size_t length) {
  if (length == 1) return static_cast<unsigned char>(text[0]);
  char32_t code = static_cast<unsigned char>(text[0]) & (0x7FU >> length);
  for (std::size_t i = 1; i < length; ++i) {
    code = (code << 6) | (static_cast<unsigned char>(text[i]) & 0x3FU);
  }
  return code;
}

bool is_white_space_control(char32_t code) {
  return code == '\t' || code == '\n' || code == '\v' || code == '\f' || code == '\r' ||
         code == 0x85;  // NEXT LINE
}

bool is_control(char32_t code) { return code < 0x20 || (code >= 0x7F && code <= 0x9F); }

}  // namespace

std::string printable_text(std::string_view text) {
  static constexpr char kHexDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  bool in_white_space = false;
  while (!text.empty()) {
    const std::size_t length = utf8_sequence_length(text);
    if (length == 0) {
      out += "\uFFFD";  // REPLACEMENT CHARACTER
      in_white_space = false;
      text.remove_prefix(1);
      continue;
    }
    const char32_t code = code_point(text, length);
    if (is_white_space_control(code)) {
      if (!in_white_space) out += ' ';
      in_white_space = true;
    } else if (is_control(code)) {
      out += code < 0x80 ? "\\x" : "\\u00";
      out += kHexDigits[(code >> 4) & 0xFU];
      out += kHexDigits[code & 0xFU];
      in_white_space = false;
    } else {
      out.append(text.substr(0, length));
      in_white_space = false;
    }
    text.remove_prefix(length);
  }
  return out;
}

std::string curve_label(double ratio, int significant_digits) {
  return "r = " + number_text(ratio, significant_digits);
}

std::string tick_label(double radians, bool degrees) {
  const long quarters = std::lround(radians / (0.25 * kPi));
  if (degrees) return number_text(static_cast<double>(quarters) * 45.0) + "\u00b0";
  if (quarters == 0) return "0";
  long numerator = std::labs(quarters);
  long denominator = 4;
  while (numerator % 2 == 0 && denominator > 1) {
    numerator /= 2;
    denominator /= 2;
  }
  std::string text(quarters < 0 ? kMinus : "");
  if (numerator != 1) text += std::to_string(numerator);
  text += "\u03c0";  // GREEK SMALL LETTER PI
  if (denominator != 1) {
    text += '/';
    text += std::to_string(denominator);
  }
  return text;
}

CrowdGrid::CrowdGrid(std::size_t cells) : cells_(cells), outcomes_(cells * cells, 0) {
  assert(cells > 0);
}

void CrowdGrid::add(ChartPoint at, Outcome outcome) {
  // Truncation is floor for what is not negative, and far cheaper for millions of grasps.
  const auto cell_of = [&](double value, double low, double high) {
    const double cell = (value - low) / (high - low) * static_cast<double>(cells_);
    if (!(cell > 0.0)) return std::size_t{0};
    return std::min(static_cast<std::size_t>(std::min(cell, 1e18)), cells_ - 1);
  };
  const std::size_t column = cell_of(at.psi2, kChartPsi2Min, kChartPsi2Max);
  const std::size_t row = cell_of(at.psi1, kChartPsi1Min, kChartPsi1Max);
  const auto bit = static_cast<std::uint8_t>(1U << outcome_index(outcome));
  outcomes_[row * cells_ + column] |= bit;
  present_ |= bit;
}

ChartPoint CrowdGrid::centre(std::size_t column, std::size_t row) const {
  const auto at = [&](std::size_t cell, double low, double high) {
    return low + (static_cast<double>(cell) + 0.5) / static_cast<double>(cells_) * (high - low);
  };
  return {at(column, kChartPsi2Min, kChartPsi2Max), at(row, kChartPsi1Min, kChartPsi1Max)};
}

namespace {

// A point's fingerprint: its coordinates' bits (-0 as 0, which compares equal) mixed by
// SplitMix64's finaliser, the low bit cleared for CoincidentPoints's mark and never 0,
// which marks an empty slot.
std::uint64_t fingerprint(ChartPoint at) {
  const auto bits = [](double value) { return std::bit_cast<std::uint64_t>(value + 0.0); };
  const auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  const std::uint64_t print = mix(mix(bits(at.psi2)) ^ bits(at.psi1)) & ~std::uint64_t{1};
  return print == 0 ? 2 : print;
}

}  // namespace

void CoincidentPoints::add(ChartPoint at) {
  if (slots_.empty()) slots_.assign(4096, 0);
  const std::uint64_t print = fingerprint(at);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t slot = (print >> 1) & mask;; slot = (slot + 1) & mask) {
    std::uint64_t& held = slots_[slot];
    if (held == 0) {
      if (filled_ >= kMostPoints) {
        exact_ = false;
        return;
      }
      held = print;
      ++filled_;
      // Kept at most three quarters full, so that a look-up ends soon.
      if (4 * filled_ > 3 * slots_.size()) grow();
      return;
    }
    if ((held & ~std::uint64_t{1}) != print) continue;
    // The second grasp at a point counts the first too.
    count_ += (held & 1U) != 0 ? 1 : 2;
    held |= 1U;
    return;
  }
}

void CoincidentPoints::grow() {
  // Four times as large each time: every growth puts each point in again and touches new
  // memory, which for a million points took longer than the look-ups themselves.
  std::vector<std::uint64_t> old(4 * slots_.size(), 0);
  old.swap(slots_);
  const std::size_t mask = slots_.size() - 1;
  for (const std::uint64_t held : old) {
    if (held == 0) continue;
    std::size_t slot = (held >> 1) & mask;
    while (slots_[slot] != 0) slot = (slot + 1) & mask;
    slots_[slot] = held;
  }
}

namespace {

// A grasp's name as the chart shows it: printable, without white space at either end, and
// at most kLongestShownName characters; empty if nothing is left.
std::string shown_grasp_name(const std::string& name) {
  std::string shown = printable_text(name);
  const std::size_t first = shown.find_first_not_of(' ');
  if (first == std::string::npos) return {};
  shown = shown.substr(first, shown.find_last_not_of(' ') - first + 1);
  std::size_t characters = 0;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    if ((static_cast<unsigned char>(shown[i]) & 0xC0U) == 0x80U) continue;  // continuation
    if (characters++ == kLongestShownName) {
      shown.resize(i);
      shown += "\u2026";
      break;
    }
  }
  return shown;
}

ShadedRegion b4_region(double ratio) {
  // B3 does not depend on the angles (12)-(13).
  return ShadedRegion{ratio, b4_polygon(ratio), contact_3_can_break(ratio)};
}

}  // namespace

void ChartBuilder::add_grasp(const std::string& name, const GraspConfiguration& grasp) {
  add_numbered(name, grasp, 0);
}

void ChartBuilder::add_grasp(const std::string& name, const GraspConfiguration& grasp,
                             std::size_t number) {
  add_numbered(name, grasp, number);
}

void ChartBuilder::add_numbered(const std::string& name, const GraspConfiguration& grasp,
                                std::size_t number) {
  ++chart_.grasp_count;
  const LiftabilityResult result = classify(grasp);
  ++chart_.outcome_counts[outcome_index(result.outcome)];
  // Made only where the chart may show it: for a crowd, making it for every grasp would
  // take longer than classifying it.
  const auto shown_name = [&] {
    if (name.empty() && number != 0) return "grasp " + std::to_string(number);
    std::string shown = shown_grasp_name(name);
    return shown.empty() ? "grasp " + std::to_string(chart_.grasp_count) : shown;
  };
  if (result.outcome == Outcome::slide) {
    if (slides_.size() < kMaxListedSlides) {
      slides_.push_back({shown_name(), result.psi1, result.psi2});
    }
    ++chart_.slide_count;
    return;
  }
  // Inside the chart, psi1 is in (pi/2, 3pi/2) and psi2 in (-pi/2, pi/2) as classify
  // reduced them (10)-(11).
  ChartMarker marker{{result.psi2, result.psi1}, result.outcome, {}};
  ++chart_.inside_count;
  if (chart_.crowd) {
    add_to_crowd(marker);
  } else {
    if (chart_.markers.size() < kMaxLabelledMarkers) marker.name = shown_name();
    chart_.markers.push_back(std::move(marker));
    if (chart_.markers.size() > kMaxSmallMarkers) {
      chart_.crowd.emplace(crowd_grid_cells_);
      for (const ChartMarker& kept : chart_.markers) add_to_crowd(kept);
      std::vector<ChartMarker>().swap(chart_.markers);  // its memory too
    }
  }

  // Past kMaxGraspCurves + 1 distinct ratios no curve is drawn: stop looking.
  if (ratios_seen_.size() > kMaxGraspCurves) return;
  const auto seen = std::find(ratios_seen_.begin(), ratios_seen_.end(), grasp.ratio);
  if (seen == ratios_seen_.end()) {
    ratios_seen_.push_back(grasp.ratio);
    ratio_outcomes_.push_back(result.outcome);
    ratio_names_.push_back(shown_name());
  } else {
    const auto index = static_cast<std::size_t>(seen - ratios_seen_.begin());
    auto& outcome = ratio_outcomes_[index];
    if (outcome != result.outcome) outcome.reset();
    ratio_names_[index].clear();  // shared by several grasps: the curve is the ratio's
  }
}

void ChartBuilder::add_to_crowd(const ChartMarker& marker) {
  chart_.crowd->add(marker.at, marker.outcome);
  coincident_.add(marker.at);
}

Chart ChartBuilder::finish(const ChartOptions& options) && {
  chart_.title = printable_text(options.title);
  chart_.degrees = options.degrees;
  for (int quarter = -2; quarter <= 2; ++quarter) {
    const double psi2 = quarter * 0.25 * kPi;
    chart_.psi2_ticks.push_back({psi2, tick_label(psi2, options.degrees)});
    const double psi1 = kPi + psi2;
    chart_.psi1_ticks.push_back({psi1, tick_label(psi1, options.degrees)});
  }
  chart_.psi2_title = "\u03c8\u2082  (finger 2, region S\u2032)";
  chart_.psi1_title = "\u03c8\u2081  (finger 1, region S)";
  // A ratio given twice is one curve.
  for (const double ratio : options.ratios) {
    const bool seen = std::any_of(chart_.family.begin(), chart_.family.end(),
                                  [&](const ChartCurve& curve) { return curve.ratio == ratio; });
    if (!seen) chart_.family.push_back(make_curve(ratio, options.label_digits));
  }
  if (options.shaded_ratio) chart_.shaded = b4_region(*options.shaded_ratio);
  for (const Slide& slide : slides_) {
    chart_.slides.push_back(
        {slide.name, "\u03c8\u2081 = " + angle_text(slide.psi1, options.degrees) +
                         ", \u03c8\u2082 = " + angle_text(slide.psi2, options.degrees)});
  }

  const std::size_t inside = chart_.inside_count;
  chart_.coincident_count = coincident_.count();
  chart_.coincident_exact = coincident_.exact();
  chart_.density = inside <= kMaxLabelledMarkers ? MarkerDensity::few
                   : inside <= kMaxSmallMarkers   ? MarkerDensity::many
                                                 : MarkerDensity::crowd;
  chart_.labelled_markers = inside <= kMaxLabelledMarkers;
  if (!chart_.labelled_markers) {
    for (ChartMarker& marker : chart_.markers) marker.name.clear();
  }
  if (ratios_seen_.size() <= kMaxGraspCurves) {
    for (std::size_t i = 0; i < ratios_seen_.size(); ++i) {
      ChartCurve curve = make_curve(ratios_seen_[i], options.label_digits);
      // The paper names a grasp's curve after it (C1 for P1, Fig. 7): where one named grasp
      // has this ratio, say so, falling back to the ratio alone where that does not fit.
      if (chart_.labelled_markers && !ratio_names_[i].empty()) {
        curve.labels.insert(curve.labels.begin(),
                            "C of " + ratio_names_[i] + ", " +
                                curve_label(ratios_seen_[i], options.label_digits));
      }
      chart_.grasp_curves.push_back({std::move(curve), ratio_outcomes_[i]});
    }
  } else {
    chart_.grasp_curves_omitted = true;
  }
  return std::move(chart_);
}

}  // namespace iglic::figure
