#pragma once
// How iglic's figures look, as values: the palette, a colour and a marker shape for each
// outcome, the order in which a legend lists outcomes, the font and its sizes, and the line
// widths. Every painter takes its looks from here, so that figures drawn side by side agree.
// Sizes are in page units (pixels for PNG, points for SVG and PDF).

#include <algorithm>
#include <array>
#include <string_view>

#include "iglic/core/outcome.h"

namespace iglic::render {

/// A colour, each channel in [0, 1].
struct Rgb {
  double red{};
  double green{};
  double blue{};
};

/// The colour written 0xRRGGBB.
constexpr Rgb hex(unsigned value) {
  return {((value >> 16) & 0xffU) / 255.0, ((value >> 8) & 0xffU) / 255.0,
          (value & 0xffU) / 255.0};
}

// ---- the palette ------------------------------------------------------------------------
inline constexpr Rgb kBlack = hex(0x000000);
inline constexpr Rgb kWhite = hex(0xffffff);
inline constexpr Rgb kText = hex(0x1a1a1a);
/// Secondary text: a legend entry's description, a note.
inline constexpr Rgb kQuietText = hex(0x555555);
inline constexpr Rgb kGrid = hex(0xe4e4e4);
/// A curve shared by grasps of different outcomes.
inline constexpr Rgb kMixedOutcomes = hex(0x444444);
/// The outline of a filled marker.
inline constexpr Rgb kMarkerOutline = hex(0x202020);
/// Curves that are the figure's subject; the distinguished one (the chart's diagonal) is
/// kBlack.
inline constexpr Rgb kCurve = hex(0x4a4a4a);
/// Curves stepping back behind data drawn over them, their distinguished one, and their
/// labels.
inline constexpr Rgb kCurveBehindData = hex(0x9c9c9c);
inline constexpr Rgb kDistinguishedCurveBehindData = hex(0x7a7a7a);
inline constexpr Rgb kCurveLabelBehindData = hex(0x6a6a6a);
/// Opacity of a region's shading, in its outcome's colour.
inline constexpr double kShadeAlpha = 0.17;
/// Opacity of the white halo that keeps a line legible over a crowd of markers.
inline constexpr double kHaloAlpha = 0.8;
/// The white halo along a label's glyph outlines (its whole width, half of it outside the
/// glyphs) and its opacity: enough to read the text where a line crosses it, translucent
/// so that what lies under it still shows.
inline constexpr double kLabelHaloWidth = 2.4;
inline constexpr double kLabelHaloAlpha = 0.6;

// ---- outcomes ---------------------------------------------------------------------------
/// The marker shapes. Contact 3 is the left support contact and contact 4 the right one,
/// so their triangles point to the side that lifts.
enum class Shape { square, triangle_left, triangle_right, diamond, circle, cross };

/// The outcome's colour: the hues of Okabe and Ito's colour-blind-safe palette, with its
/// bluish green lightened and its blue darkened so that jam (lightest), break4 and break3
/// (darkest) also differ in lightness by at least kLightnessStep, and tell apart in
/// greyscale even as dots. break34 and break3or4 lie in lightness between break4 and jam;
/// each outcome also has its own shape (outcome_shape), which carries them in greyscale
/// wherever markers are drawn whole.
Rgb outcome_colour(Outcome outcome);
/// The outcome's colour for lines and text (a grasp's curve C and its label, the motion's
/// hollow arrow): outcome_colour, but jam's the palette's own bluish green, since the
/// lightened one that tells jam's markers apart in greyscale is too pale to read as a thin
/// line or as text on white.
Rgb outcome_line_colour(Outcome outcome);
/// The outcome's marker shape, different for every outcome.
Shape outcome_shape(Outcome outcome);
/// A legend's few words on what the outcome means on the chart.
std::string_view outcome_description(Outcome outcome);

/// The colour's CIE lightness L*, 0 (black) to 100 (white), as a greyscale print shows it.
double lightness(const Rgb& colour);
/// CIE L* (0 black to 100 white) at least this apart for jam, break4 and break3, and
/// between the lightest of them and the white page.
inline constexpr double kLightnessStep = 20;

/// The order in which legends list outcomes (and crowds of markers are drawn): jams first,
/// then the breaks, sliding last.
inline constexpr std::array<Outcome, kOutcomeCount> kLegendOrder{
    Outcome::jam,     Outcome::break3,    Outcome::break4,
    Outcome::break34, Outcome::break3or4, Outcome::slide};
static_assert(std::is_permutation(kLegendOrder.begin(), kLegendOrder.end(),
                                  kAllOutcomes.begin(), kAllOutcomes.end()),
              "the legend lists every outcome exactly once");

/// Slide on the liftability map: a pale grey rather than black. On the chart slide is a few
/// crosses; on the map it is most of the grid, the ground the regions that lift or jam
/// stand on, and in black it would bury them, the vertex lines and the markers. It is
/// lighter than jam, the lightest outcome's colour, by at least kMapSlideLightnessStep, so
/// that the two stay apart in greyscale.
inline constexpr Rgb kMapSlide = hex(0xF4F4F4);
inline constexpr double kMapSlideLightnessStep = 15;
/// A cell's colour on the liftability map (and its boundary's band): outcome_colour, but
/// kMapSlide for slide.
Rgb map_cell_colour(Outcome outcome);

// ---- text -------------------------------------------------------------------------------
/// The one typeface, drawn as glyph outlines into SVG and PDF.
inline constexpr const char* kFont = "DejaVu Sans";
inline constexpr double kTickFont = 12;
inline constexpr double kAxisFont = 13;
inline constexpr double kTitleFont = 14;
/// The names of markers and curves, inside the plot.
inline constexpr double kLabelFont = 11;
inline constexpr double kLegendFont = 11;
/// A legend entry's description and the legend's notes.
inline constexpr double kLegendDescriptionFont = 10;

// ---- the chart's page ------------------------------------------------------------------
/// The page the chart is laid out for. A larger page draws all of it larger, text, lines
/// and markers alike; a smaller one draws it smaller, but text no smaller than
/// kSmallestChartTextScale of its size, with the layout adapting instead.
inline constexpr double kNominalChartWidth = 800;
inline constexpr double kNominalChartHeight = 600;
/// 12 px tick labels become 9 px, about the smallest that stays legible on screen.
inline constexpr double kSmallestChartTextScale = 0.75;
/// The gap between the frame and its tick labels, and between those and the axis title
/// across; the upward axis title's baseline keeps kPsi1TitleGap from its tick labels.
inline constexpr double kTickLabelGap = 8;
inline constexpr double kAxisTitleGap = 4;
inline constexpr double kPsi1TitleGap = 10;
/// Neighbouring tick labels keep at least this apart; closer, every second one is left
/// off (its tick stays).
inline constexpr double kTickLabelSpacing = 8;
/// The title: the distance between its baselines when it takes two lines, and how small
/// a long title may get before it is cut after a word.
inline constexpr double kTitleLineHeight = 17;
inline constexpr double kSmallestTitleFont = 10;
/// The legend beside the plot: its share of the page's width, between these widths; a
/// column narrower than kNarrowestDescribedLegend shows its entries' names only.
inline constexpr double kLegendShare = 0.27;
inline constexpr double kNarrowestLegend = 90;
inline constexpr double kWidestLegend = 250;
inline constexpr double kNarrowestDescribedLegend = 150;
/// The legend goes below the plot when that leaves the plot this much larger (a portrait
/// page), its sections side by side with this much between them.
inline constexpr double kBelowLegendGain = 1.1;
inline constexpr double kLegendColumnSpacing = 12;
/// The plot's side is never less than this.
inline constexpr double kSmallestPlot = 40;

// ---- lines ------------------------------------------------------------------------------
/// The plot's frame and its ticks.
inline constexpr double kFrameLineWidth = 1.0;
inline constexpr double kGridLineWidth = 0.8;
/// Curves that are the figure's subject, the same stepping back behind data, and what the
/// distinguished one (the chart's diagonal) adds to either.
inline constexpr double kCurveLineWidth = 1.3;
inline constexpr double kCurveLineWidthBehindData = 1.0;
inline constexpr double kDistinguishedCurveExtraWidth = 0.3;
/// A dashed curve of the data (a grasp's own curve), and its dash pattern.
inline constexpr double kDataCurveLineWidth = 1.7;
inline constexpr std::array<double, 2> kDataCurveDashes{6.0, 4.0};
/// A legend's sample of a dashed curve: shorter dashes for its short line.
inline constexpr std::array<double, 2> kLegendDashes{5.0, 3.0};
/// The white halos under a solid and under a dashed curve over a crowd of markers.
inline constexpr double kHaloLineWidth = 4.0;
inline constexpr double kDataCurveHaloLineWidth = 4.5;
/// The outline of a full-size and of a small marker (dots have none).
inline constexpr double kMarkerOutlineWidth = 0.9;
inline constexpr double kSmallMarkerOutlineWidth = 0.5;
/// The outline of a legend's swatch of shading.
inline constexpr double kSwatchOutlineWidth = 0.6;

// ---- arrows -----------------------------------------------------------------------------
/// How an arrow is drawn: its shaft's width, its head's length and width, the white halo
/// that keeps it legible where it crosses other lines (0 for none), and whether it is
/// hollow: outlined in its colour and white inside, so that it reads apart from solid
/// arrows without its colour.
struct ArrowStyle {
  double line_width{};
  double head_length{};
  double head_width{};
  double halo_width{};
  bool hollow{};
};
/// The outline of a hollow arrow.
inline constexpr double kHollowArrowOutline = 1.6;

// ---- the grasp diagram ------------------------------------------------------------------
/// The object, its outline, and the support with its hatching below.
inline constexpr Rgb kObjectFill = hex(0xECECEC);
inline constexpr Rgb kObjectOutline = hex(0x1a1a1a);
inline constexpr double kObjectOutlineWidth = 1.8;
inline constexpr double kSupportLineWidth = 1.8;
inline constexpr Rgb kSupportHatch = hex(0x8a8a8a);
inline constexpr double kSupportHatchWidth = 0.9;
/// The hatching's spacing and depth below the support line.
inline constexpr double kSupportHatchStep = 8.0;
inline constexpr double kSupportHatchDepth = 8.0;
/// Forces: the fingers' and the weight, drawn alike and told apart by where they start.
inline constexpr Rgb kForce = hex(0x1a1a1a);
inline constexpr ArrowStyle kForceArrow{2.4, 12.0, 9.0, 2.0};
/// Lines of action, dashed, and the vertical through contact 4 that finds q, dotted.
inline constexpr Rgb kLineOfAction = hex(0x6e6e6e);
inline constexpr double kLineOfActionWidth = 1.0;
inline constexpr std::array<double, 2> kLineOfActionDashes{6.0, 4.0};
inline constexpr std::array<double, 2> kSummingVerticalDashes{1.5, 3.0};
/// The motion squeezing starts: hollow, in its outcome's colour; dashed where it may not
/// happen.
inline constexpr ArrowStyle kMotionArrow{6.5, 17.0, 17.0, 2.0, true};
inline constexpr std::array<double, 2> kUncertainMotionDashes{7.0, 4.0};
/// The ring around a finger's contact that a warning names: Okabe and Ito's orange, dotted,
/// so that its shape and not only its colour sets it apart; its dots are long enough to
/// show in greyscale, where that orange is a light grey.
inline constexpr Rgb kWarning = hex(0xE69F00);
inline constexpr double kWarningRingWidth = 2.0;
inline constexpr std::array<double, 2> kWarningRingDashes{2.5, 2.0};
/// Marker radii: a support contact (filled where it stays, hollow where it breaks), a
/// finger's contact, the ring around a contact with a warning, G's quartered disc, q.
inline constexpr double kSupportContactRadius = 5.0;
inline constexpr double kFingerContactRadius = 3.8;
inline constexpr double kWarningRingRadius = 8.0;
inline constexpr double kCentreOfGravityRadius = 6.5;
inline constexpr double kSummingPointSize = 4.5;
inline constexpr double kDiagramMarkerOutlineWidth = 1.4;
/// Text: names on the diagram, forces' sizes, the caption and the notes under it.
inline constexpr double kDiagramNameFont = 12;
inline constexpr double kDiagramForceFont = 11;
inline constexpr double kCaptionFont = 13;
inline constexpr double kNoteFont = 11;
/// Room kept around the object's drawing for its labels, page units: at least this, and at
/// the sides half the widest name, up to kMostSidePadding of the width there is.
inline constexpr double kDiagramPadding = 26;
inline constexpr double kMostSidePadding = 0.22;
/// The page the diagram is laid out for: a larger page draws all of it larger, text and
/// lines too, rather than the same text smaller beside a larger object.
inline constexpr double kNominalDiagramWidth = 800;
inline constexpr double kNominalDiagramHeight = 600;
/// Names keep this much more than their padding from each other, so that two never read
/// as one.
inline constexpr double kLabelSpacing = 6;
/// The chart panel: its share of the page's width, between these widths.
inline constexpr double kPanelShare = 1.0 / 3.0;
inline constexpr double kNarrowestPanel = 120;
inline constexpr double kWidestPanel = 420;
/// The panel's tick labels and its markers.
inline constexpr double kPanelTickFont = 10;
inline constexpr double kPanelMarkerSize = 5.0;

}  // namespace iglic::render
