#pragma once
// What the Initial Grasp Liftability Chart of J. C. Trinkle and R. P. Paul (IEEE Trans.
// Robotics and Automation, 1989) shows, as plain data for a drawing layer to draw: the
// curves C (15) of core/chart_geometry.h with their labels and where those may sit, the
// ticks and axis titles, the grasps' markers and their own curves, region B4 shaded, the
// grasps outside the chart, and the counts for the legend. This layer decides what is on
// the figure (how many markers carry names, when grasps' curves are left off); the render
// layer decides only how it looks. Nothing here knows about pixels, fonts or files.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "iglic/core/chart_geometry.h"
#include "iglic/core/liftability.h"
#include "iglic/core/outcome.h"

namespace iglic::figure {

/// The curve family drawn when nothing else is asked for (the paper's Fig. 4 and more).
inline constexpr std::array<double, 9> kDefaultRatios{-2, -1, -0.6, -0.3, 0, 0.3, 0.6, 1, 2};

/// Inside-chart grasps up to which each marker carries its name.
inline constexpr std::size_t kMaxLabelledMarkers = 30;
/// Inside-chart grasps up to which markers are drawn small but whole (MarkerDensity::many);
/// beyond, they are dots.
inline constexpr std::size_t kMaxSmallMarkers = 2000;
/// Distinct ratios among the grasps up to which each grasp's own curve C is drawn.
inline constexpr std::size_t kMaxGraspCurves = 6;
/// A name longer than this many characters is shown cut to it, ending in an ellipsis: a
/// figure has no room for more, and placing a label costs time that grows with its length.
inline constexpr std::size_t kLongestShownName = 200;
/// Grasps outside the chart named in the chart's note; the rest are counted.
inline constexpr std::size_t kMaxListedSlides = 8;

/// A chart edge that a curve can lie along, too close to it to be seen apart from it.
enum class ChartEdge { none, bottom, top };

/// Within this of an edge all across (radians of psi1, about 1% of the chart's height: a
/// few pixels on any page), a curve cannot be seen apart from the edge.
inline constexpr double kEdgeHuggingDistance = 0.03;

/// A curve C of the chart with what it takes to label it.
struct ChartCurve {
  double ratio{};                      ///< t2/t3.
  std::vector<ChartPoint> points{};    ///< From sample_curve.
  /// "r = −0.6" (UTF-8, with a real minus sign); for the diagonal "r = 0 (diagonal)", then
  /// the shorter "r = 0": the first that fits is drawn.
  std::vector<std::string> labels{};
  /// Where a label may sit on the curve, best first; a drawing layer takes the first one
  /// at which the label is legible and does without a label if there is none.
  std::vector<ChartPoint> label_anchors{};
  /// The edge the curve lies along all across (large |r|: C tends to the bottom edge as
  /// r grows, to the top as r falls), for a note; none for a curve that can be seen.
  ChartEdge along_edge{ChartEdge::none};
};

/// A tick mark on an axis and its label.
struct ChartTick {
  double position{};    ///< Radians along the axis.
  std::string label{};  ///< "−π/4", "3π/2", or "−45°" (UTF-8).
};

/// How a grasp's marker is drawn: crowded charts get smaller markers.
enum class MarkerDensity {
  few,    ///< Up to kMaxLabelledMarkers: full-size markers with names.
  many,   ///< Up to kMaxSmallMarkers: smaller markers, no names.
  crowd,  ///< More: dots.
};

/// One grasp inside the chart.
struct ChartMarker {
  ChartPoint at{};
  Outcome outcome{Outcome::jam};
  std::string name{};  ///< Only filled in when the chart labels its markers.
};

/// The cells across and up the chart's square in which a crowd's grasps are kept when
/// nothing else is asked: finer than the pixels of a default page's plot, so that a dot
/// drawn at its cell's centre is within a fraction of a pixel of its grasp.
inline constexpr std::size_t kDefaultCrowdGridCells = 1200;

/// The grasps of a crowd (MarkerDensity::crowd) as the chart keeps them: not one by one,
/// which for millions of grasps would take more memory than the picture, but as which
/// outcomes have a grasp in each cell of a grid over the chart's square. Its memory is the
/// same for a thousand grasps as for a billion. Column 0 is at kChartPsi2Min, row 0 at
/// kChartPsi1Min.
class CrowdGrid {
 public:
  /// Precondition: cells > 0.
  explicit CrowdGrid(std::size_t cells);
  /// Records a grasp of `outcome` at `at`; a point on or past the chart's edge goes in the
  /// cell at that edge.
  void add(ChartPoint at, Outcome outcome);
  std::size_t cells() const { return cells_; }
  /// Bit outcome_index(o) is set when a grasp of outcome o lies in the cell.
  std::uint8_t outcomes_in(std::size_t column, std::size_t row) const {
    return outcomes_[row * cells_ + column];
  }
  /// Bit outcome_index(o) is set when any cell holds a grasp of outcome o.
  std::uint8_t outcomes() const { return present_; }
  /// The point at the centre of a cell, where its dots are drawn.
  ChartPoint centre(std::size_t column, std::size_t row) const;

 private:
  std::size_t cells_;
  std::vector<std::uint8_t> outcomes_;
  std::uint8_t present_{};
};

/// Counts the grasps that lie at exactly the same point as another, as a crowd's note says,
/// without keeping the points: a set of 64-bit fingerprints of the points seen, which grows
/// with the distinct points up to kMostPoints and then stops taking new ones, so that the
/// count is exact (but for two points sharing a fingerprint, about one chance in 10^7 for a
/// million points) up to that many distinct points and a lower bound beyond.
class CoincidentPoints {
 public:
  /// The distinct points that are told apart; later new points are not remembered.
  static constexpr std::size_t kMostPoints = std::size_t{3} << 18;
  void add(ChartPoint at);
  /// Grasps at the same point as at least one other, each of them counted.
  std::size_t count() const { return count_; }
  /// False once some point went unremembered: count() may then be short.
  bool exact() const { return exact_; }

 private:
  void grow();
  std::vector<std::uint64_t> slots_;  ///< Fingerprint with its low bit set once seen twice.
  std::size_t filled_{};
  std::size_t count_{};
  bool exact_{true};
};

/// A grasp's own curve C, drawn dashed in the colour of its grasps' outcome.
struct GraspCurve {
  ChartCurve curve{};
  /// The outcome shared by every grasp with this ratio; empty when they differ.
  std::optional<Outcome> outcome{};
};

/// A grasp outside the chart (outcome slide), for the chart's note.
struct SlideEntry {
  std::string name{};
  std::string position{};  ///< "ψ1 = 1.047, ψ2 = 0" in the chart's units.
};

/// Region B4 for one ratio, shaded: the part of the chart below C.
struct ShadedRegion {
  double ratio{};
  std::vector<ChartPoint> polygon{};  ///< C left to right, then the bottom corners.
  bool b3_holds{};  ///< Contact 3 can break everywhere in the chart (r > 0), else nowhere.
};

/// Everything a drawing layer needs to draw one chart.
struct Chart {
  std::string title{};
  bool degrees{};  ///< Tick labels in degrees rather than fractions of pi.
  std::vector<ChartTick> psi2_ticks{};
  std::vector<ChartTick> psi1_ticks{};
  std::string psi2_title{};
  std::string psi1_title{};
  std::vector<ChartCurve> family{};
  std::optional<ShadedRegion> shaded{};
  std::vector<GraspCurve> grasp_curves{};
  /// True when the inside grasps have more than kMaxGraspCurves distinct ratios, too many
  /// to draw each grasp's curve C.
  bool grasp_curves_omitted{};
  /// In input order; empty for a crowd, whose grasps are in `crowd` instead.
  std::vector<ChartMarker> markers{};
  MarkerDensity density{MarkerDensity::few};
  /// For a crowd: which outcomes lie where, and the grasps at exactly the same point as
  /// another (one dot shows them all), a lower bound where coincident_exact is false.
  std::optional<CrowdGrid> crowd{};
  std::size_t coincident_count{};
  bool coincident_exact{true};
  std::size_t inside_count{};  ///< Grasps inside the chart.
  bool labelled_markers{};
  std::vector<SlideEntry> slides{};  ///< The first kMaxListedSlides, in input order.
  std::size_t slide_count{};
  PerOutcome<std::size_t> outcome_counts{};  ///< Indexed by outcome_index.
  std::size_t grasp_count{};
};

/// What to draw besides the grasps.
struct ChartOptions {
  std::string title{};
  std::vector<double> ratios{kDefaultRatios.begin(), kDefaultRatios.end()};
  bool degrees{};
  /// Shade B4 for this ratio (and say whether B3 holds).
  std::optional<double> shaded_ratio{};
  /// Significant digits of the ratios in the curves' labels; 0 for the shortest form that
  /// reads back exactly, right for ratios typed in, too long for ratios computed from an
  /// object's geometry ("r = −0.7499999999999999").
  int label_digits{0};
};

/// Builds a chart grasp by grasp, so a long input is never held as a whole. What is drawn
/// besides the grasps (ChartOptions) is given at the end, since a JSON document says it
/// only once it has been read.
class ChartBuilder {
 public:
  /// A crowd's grasps go in a grid of `crowd_grid_cells` across and up (CrowdGrid): a
  /// drawing layer asks for as many as its plot has pixels, or more.
  explicit ChartBuilder(std::size_t crowd_grid_cells = kDefaultCrowdGridCells)
      : crowd_grid_cells_(crowd_grid_cells) {}

  /// Classifies `grasp` and adds it. Precondition: grasp_configuration_error(grasp) is
  /// empty. A name that is empty or only white space reads as "grasp N" (N counting from 1
  /// in input order); a longer one than kLongestShownName characters is cut to it.
  void add_grasp(const std::string& name, const GraspConfiguration& grasp);
  /// As add_grasp(name, grasp), but an empty name reads as "grasp `number`": for a caller
  /// that numbers grasps otherwise (among records, bad ones too), without making that
  /// name for each of a million grasps that the chart does not name.
  void add_grasp(const std::string& name, const GraspConfiguration& grasp, std::size_t number);

  /// The distinct ratios of the grasps inside the chart so far, in order of appearance;
  /// only the first kMaxGraspCurves + 1 are kept.
  const std::vector<double>& grasp_ratios() const { return ratios_seen_; }

  /// The chart of everything added, with `options`. Precondition: finite ratios.
  Chart finish(const ChartOptions& options) &&;

 private:
  struct Slide {
    std::string name{};
    double psi1{};
    double psi2{};
  };
  // Past kMaxSmallMarkers inside grasps the markers so far go into the crowd's grid, and
  // every later one straight there.
  void add_to_crowd(const ChartMarker& marker);
  // `number` 0 for none: an empty name is then numbered by grasp_count.
  void add_numbered(const std::string& name, const GraspConfiguration& grasp,
                    std::size_t number);
  std::size_t crowd_grid_cells_;
  Chart chart_;
  CoincidentPoints coincident_;
  std::vector<Slide> slides_;
  std::vector<double> ratios_seen_;
  std::vector<std::optional<Outcome>> ratio_outcomes_;
  std::vector<std::string> ratio_names_;  ///< The one grasp with that ratio, else empty.
};

/// `text` as a figure shows it, every character visible: a run of line breaks, tabs and
/// other white-space control characters becomes one space, any other control character
/// (C0, DEL, C1) is written as an escape such as "\x07" or "\u009b", and a byte that is not
/// part of valid UTF-8 becomes U+FFFD. A font has no glyph for any of these, so drawn as
/// they are they would show as missing-glyph boxes, or not at all. Names, titles and
/// anything else typed by a user pass through here before a figure holds them.
std::string printable_text(std::string_view text);

/// The label of a curve: "r = −0.6", "r = 0"; with `significant_digits` > 0 the ratio
/// rounded to that many.
std::string curve_label(double ratio, int significant_digits = 0);

/// An angle as a tick label: a multiple of pi/4 as "−π/4", "3π/2", "0", or degrees "−45°".
/// Precondition: `radians` is a multiple of pi/4 within rounding.
std::string tick_label(double radians, bool degrees);

}  // namespace iglic::figure
