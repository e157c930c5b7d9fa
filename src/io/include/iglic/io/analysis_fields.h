#pragma once
// The fields of analyze's records, one table for every writer: the CSV header and rows,
// JSON Lines and JSON records, and the error rows all follow it, so that a new field is
// one new entry. Classify's fields come first, with their names and values taken from
// classify's own table (iglic/io/record_fields.h), so the two commands cannot drift apart.
// docs/objects.md documents every field with its unit.

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string_view>

#include "iglic/core/object_analysis.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/io/record_fields.h"

namespace iglic::io {

/// What a field holds, and so how each format writes it.
enum class AnalysisFieldKind {
  number,    ///< A number; a JSON number, a CSV cell.
  text,      ///< Text (or, for a finger named by its index, a number).
  boolean,   ///< true or false.
  point,     ///< [x, y] in JSON; columns `<name>_x` and `<name>_y` in CSV.
  forces,    ///< A ForceWitness: {"finger_forces": [...], "c3": ..., "c4": ...} in JSON;
             ///< columns `<name>_finger_forces` (`;` between forces), `_c3`, `_c4` in CSV.
  pairs,     ///< The paper rule's pairs: [{"fingers": [a, b], "outcome": ...}, ...] in
             ///< JSON; `a+b:outcome` joined by `;` in one CSV cell.
  warnings,  ///< The contact warnings: a list of sentences in JSON; joined by `; ` in CSV.
};

/// A field's value in one written record.
struct AnalysisValue {
  enum class Kind { unknown, number, text, boolean, point, forces, pairs, warnings };
  Kind kind{Kind::unknown};
  double number{};
  std::string_view text{};  ///< Valid as long as the analysis it was taken from.
  bool boolean{};
  PlanarPoint point{};
  const ForceWitness* forces{};
  const ObjectAnalysis* analysis{};  ///< For pairs and warnings.
};

/// One field of analyze's records.
struct AnalysisField {
  std::string_view name{};  ///< As JSON keys spell it (CSV columns of a point add _x, _y).
  AnalysisFieldKind kind{AnalysisFieldKind::number};
  /// The value in the row of an analysed object.
  AnalysisValue (*value)(const ObjectAnalysis& analysis){};
  /// The value in the row of an object that could not be read or placed.
  AnalysisValue (*error_row_value)(const RecordError& error){};
};

namespace analysis_values {

constexpr AnalysisValue unknown(const RecordError&) { return {}; }
AnalysisValue error_name(const RecordError& error);
AnalysisValue error_outcome(const RecordError& error);

AnalysisValue name(const ObjectAnalysis& analysis);
/// The index of classify's field `field_name` in kRecordFields; a compile error if none.
consteval std::size_t classify_field(std::string_view field_name) {
  for (std::size_t i = 0; i < kRecordFields.size(); ++i) {
    if (kRecordFields[i].name == field_name) return i;
  }
  throw std::logic_error("no such classify field");
}
/// Classify's value of field `index` for the grasp on the chart; unknown where none.
AnalysisValue classify_value(const ObjectAnalysis& analysis, std::size_t index);
template <std::size_t index>
AnalysisValue classify(const ObjectAnalysis& analysis) {
  return classify_value(analysis, index);
}
AnalysisValue outcome(const ObjectAnalysis& analysis);
AnalysisValue finger1(const ObjectAnalysis& analysis);
AnalysisValue finger2(const ObjectAnalysis& analysis);
AnalysisValue contact3(const ObjectAnalysis& analysis);
AnalysisValue contact4(const ObjectAnalysis& analysis);
AnalysisValue cg(const ObjectAnalysis& analysis);
AnalysisValue q(const ObjectAnalysis& analysis);
AnalysisValue t2(const ObjectAnalysis& analysis);
AnalysisValue t3(const ObjectAnalysis& analysis);
AnalysisValue t_g(const ObjectAnalysis& analysis);
AnalysisValue warnings(const ObjectAnalysis& analysis);
AnalysisValue can_break3(const ObjectAnalysis& analysis);
AnalysisValue break3_witness(const ObjectAnalysis& analysis);
AnalysisValue can_break4(const ObjectAnalysis& analysis);
AnalysisValue break4_witness(const ObjectAnalysis& analysis);
AnalysisValue can_lift_clear(const ObjectAnalysis& analysis);
AnalysisValue lift_clear_witness(const ObjectAnalysis& analysis);
AnalysisValue paper_rule_pairs(const ObjectAnalysis& analysis);
AnalysisValue paper_rule_break3(const ObjectAnalysis& analysis);
AnalysisValue paper_rule_break4(const ObjectAnalysis& analysis);
AnalysisValue paper_rule_lift_clear(const ObjectAnalysis& analysis);
AnalysisValue paper_rule_agrees(const ObjectAnalysis& analysis);
AnalysisValue margin_arc(const ObjectAnalysis& analysis);
AnalysisValue margin_arc_finger(const ObjectAnalysis& analysis);

}  // namespace analysis_values

/// Classify's field `index` of kRecordFields, as analyze writes it.
template <std::size_t index>
inline constexpr AnalysisField kClassifyField{kRecordFields[index].name, AnalysisFieldKind::number,
                                              analysis_values::classify<index>,
                                              analysis_values::unknown};

/// The fields in the order every format writes them: the object's name, classify's
/// fields, the two fingers on the chart, the geometry in the input's length unit, the
/// warnings, for three fingers or more the exact answers and the paper's rule, and last
/// the margins (classify's two, then the slide along the boundary). A row
/// of an object that could not be analysed adds kErrorField after them, as classify's do.
inline constexpr std::array<AnalysisField, 36> kAnalysisFields = [] {
  namespace v = analysis_values;
  using K = AnalysisFieldKind;
  return std::array<AnalysisField, 36>{{
      {"name", K::text, v::name, v::error_name},
      kClassifyField<v::classify_field("psi1")>,
      kClassifyField<v::classify_field("psi2")>,
      kClassifyField<v::classify_field("ratio")>,
      kClassifyField<v::classify_field("tg_ratio")>,
      {"outcome", K::text, v::outcome, v::error_outcome},
      kClassifyField<v::classify_field("n21")>,
      kClassifyField<v::classify_field("n23")>,
      kClassifyField<v::classify_field("n24")>,
      kClassifyField<v::classify_field("c2_star")>,
      kClassifyField<v::classify_field("c1_star")>,
      {"finger1", K::text, v::finger1, v::unknown},
      {"finger2", K::text, v::finger2, v::unknown},
      {"contact3", K::point, v::contact3, v::unknown},
      {"contact4", K::point, v::contact4, v::unknown},
      {"cg", K::point, v::cg, v::unknown},
      {"q", K::point, v::q, v::unknown},
      {"t2", K::number, v::t2, v::unknown},
      {"t3", K::number, v::t3, v::unknown},
      {"t_g", K::number, v::t_g, v::unknown},
      {"warnings", K::warnings, v::warnings, v::unknown},
      {"can_break3", K::boolean, v::can_break3, v::unknown},
      {"break3_witness", K::forces, v::break3_witness, v::unknown},
      {"can_break4", K::boolean, v::can_break4, v::unknown},
      {"break4_witness", K::forces, v::break4_witness, v::unknown},
      {"can_lift_clear", K::boolean, v::can_lift_clear, v::unknown},
      {"lift_clear_witness", K::forces, v::lift_clear_witness, v::unknown},
      {"paper_rule_pairs", K::pairs, v::paper_rule_pairs, v::unknown},
      {"paper_rule_break3", K::boolean, v::paper_rule_break3, v::unknown},
      {"paper_rule_break4", K::boolean, v::paper_rule_break4, v::unknown},
      {"paper_rule_lift_clear", K::boolean, v::paper_rule_lift_clear, v::unknown},
      {"paper_rule_agrees", K::boolean, v::paper_rule_agrees, v::unknown},
      kClassifyField<v::classify_field("margin_angle")>,
      kClassifyField<v::classify_field("margin_ratio")>,
      {"margin_arc", K::number, v::margin_arc, v::unknown},
      {"margin_arc_finger", K::text, v::margin_arc_finger, v::unknown},
  }};
}();

}  // namespace iglic::io
