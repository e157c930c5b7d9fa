#include "iglic/io/plan_writer.h"

#include <algorithm>
#include <string>
#include <vector>

#include "iglic/core/chart_margins.h"
#include "iglic/core/number_format.h"
#include "text_escapes.h"

namespace iglic::io {
namespace {

// What one planned grasp reports, from analyze's answer for it.
struct GraspValues {
  std::vector<const PlacedFinger*> fingers{};
  std::optional<Outcome> outcome{};  ///< Two fingers.
  std::optional<double> margin_angle{};
  std::optional<double> margin_ratio{};
  std::optional<double> margin_arc{};
  std::optional<std::size_t> margin_arc_finger{};
  std::optional<double> c2_star{};
  std::optional<double> c1_star{};
  std::vector<double> forces{};  ///< Three fingers: the forces that lift it clear.
  std::optional<double> least_force{};
  std::optional<double> total_force{};
  std::vector<std::string> warnings{};
};

GraspValues values_of(const PlannedGrasp& grasp) {
  const ObjectAnalysis& analysis = grasp.analysis;
  GraspValues values;
  for (const PlacedFinger& finger : analysis.object.fingers) values.fingers.push_back(&finger);
  if (analysis.two_fingers) {
    values.outcome = outcome_of(*analysis.two_fingers);
    if (const TwoFingerGrasp* chart = chart_grasp(analysis)) {
      if (const auto margin = angle_margin(chart->configuration, chart->result)) {
        values.margin_angle = margin->radius;
      }
      if (const auto margin = ratio_margin(chart->configuration, chart->result)) {
        values.margin_ratio = margin->change;
      }
      values.c2_star = chart->result.c2_star;
      values.c1_star = chart->result.c1_star;
    }
    if (analysis.arc_margin) {
      values.margin_arc = analysis.arc_margin->distance;
      values.margin_arc_finger = analysis.arc_margin->finger;
    }
  } else if (analysis.fingers && analysis.fingers->exact.can_lift_clear) {
    values.forces = analysis.fingers->exact.can_lift_clear->finger_forces;
    double least = values.forces.front();
    double total = 0.0;
    for (const double force : values.forces) {
      least = std::min(least, force);
      total += force;
    }
    values.least_force = least;
    values.total_force = total;
  }
  for (const ContactWarning& warning : analysis.warnings) values.warnings.push_back(describe(warning));
  return values;
}

void append_optional(std::string& out, const std::optional<double>& value, std::string_view none) {
  if (value) {
    append_number(out, *value);
  } else {
    out.append(none);
  }
}

std::string joined(const std::vector<std::string>& parts, std::string_view separator) {
  std::string text;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) text.append(separator);
    text.append(parts[i]);
  }
  return text;
}

// One plan as a JSON object: the request, the counts, and the grasps best first.
std::string plan_json(std::string_view name, const PlanRequest& request, const GraspPlan& plan) {
  std::string out = "{\"name\":";
  if (name.empty()) {
    out += "null";
  } else {
    append_json_string(out, name);
  }
  out.append(",\"want\":\"").append(wanted_outcome_name(request.want)).append("\"");
  out.append(",\"fingers\":").append(std::to_string(request.fingers));
  out.append(",\"resolution\":").append(std::to_string(request.resolution));
  out.append(",\"rank\":\"").append(plan_ranking_name(request.rank)).append("\"");
  out.append(",\"combinations\":").append(std::to_string(plan.combinations));
  out.append(",\"candidates\":").append(std::to_string(plan.candidates));
  out += ",\"grasps\":[";
  for (std::size_t rank = 0; rank < plan.best.size(); ++rank) {
    const GraspValues v = values_of(plan.best[rank]);
    if (rank > 0) out += ',';
    out.append("{\"rank\":").append(std::to_string(rank + 1)).append(",\"fingers\":[");
    for (std::size_t k = 0; k < v.fingers.size(); ++k) {
      if (k > 0) out += ',';
      out.append("{\"edge\":").append(std::to_string(v.fingers[k]->edge)).append(",\"at\":");
      append_number(out, v.fingers[k]->at);
      out += '}';
    }
    out += "],\"points\":[";
    for (std::size_t k = 0; k < v.fingers.size(); ++k) {
      if (k > 0) out += ',';
      out += '[';
      append_number(out, v.fingers[k]->point.x);
      out += ',';
      append_number(out, v.fingers[k]->point.y);
      out += ']';
    }
    out += "],\"normals\":[";
    for (std::size_t k = 0; k < v.fingers.size(); ++k) {
      if (k > 0) out += ',';
      append_number(out, v.fingers[k]->normal_angle);
    }
    out += ']';
    if (request.fingers == 2) {
      out.append(",\"outcome\":\"").append(v.outcome ? outcome_name(*v.outcome) : "").append("\"");
      out += ",\"margin_angle\":";
      append_optional(out, v.margin_angle, "null");
      out += ",\"margin_ratio\":";
      append_optional(out, v.margin_ratio, "null");
      out += ",\"margin_arc\":";
      append_optional(out, v.margin_arc, "null");
      out += ",\"margin_arc_finger\":";
      out.append(v.margin_arc_finger ? std::to_string(*v.margin_arc_finger) : "null");
      out += ",\"c2_star\":";
      append_optional(out, v.c2_star, "null");
      out += ",\"c1_star\":";
      append_optional(out, v.c1_star, "null");
    } else {
      out += ",\"least_force\":";
      append_optional(out, v.least_force, "null");
      out += ",\"total_force\":";
      append_optional(out, v.total_force, "null");
      out += ",\"forces\":[";
      for (std::size_t k = 0; k < v.forces.size(); ++k) {
        if (k > 0) out += ',';
        append_number(out, v.forces[k]);
      }
      out += ']';
    }
    out += ",\"warnings\":[";
    for (std::size_t k = 0; k < v.warnings.size(); ++k) {
      if (k > 0) out += ',';
      append_json_string(out, v.warnings[k]);
    }
    out += "]}";
  }
  return out + "]}";
}

std::string error_json(const RecordError& error) {
  std::string out = "{\"name\":";
  if (error.name) {
    append_json_string(out, *error.name);
  } else {
    out += "null";
  }
  out += ",\"error\":";
  append_json_string(out, error.message);
  return out + "}";
}

class JsonLinesPlanWriter final : public PlanWriter {
 public:
  JsonLinesPlanWriter(OutputSink& sink, const PlanRequest& request) : sink_(sink), request_(request) {}
  void write(std::string_view name, const GraspPlan& plan) override {
    sink_.buffer().append(plan_json(name, request_, plan)).append("\n");
    sink_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    sink_.buffer().append(error_json(error)).append("\n");
    sink_.maybe_flush();
  }

 private:
  OutputSink& sink_;
  const PlanRequest& request_;
};

class JsonDocumentPlanWriter final : public PlanWriter {
 public:
  JsonDocumentPlanWriter(OutputSink& sink, const PlanRequest& request) : sink_(sink), request_(request) {}
  void begin() override { sink_.buffer().append("{\"plans\": [\n"); }
  void write(std::string_view name, const GraspPlan& plan) override {
    put(plan_json(name, request_, plan));
  }
  void write_error(const RecordError& error) override { put(error_json(error)); }
  void end() override { sink_.buffer().append(any_ ? "\n]}\n" : "]}\n"); }

 private:
  void put(const std::string& record) {
    if (any_) sink_.buffer().append(",\n");
    any_ = true;
    sink_.buffer().append(record);
    sink_.maybe_flush();
  }
  OutputSink& sink_;
  const PlanRequest& request_;
  bool any_{false};
};

// One row per grasp: the object, the rank, each finger's edge, at, point and normal, then
// what the grasp does.
class CsvPlanWriter final : public PlanWriter {
 public:
  CsvPlanWriter(OutputSink& sink, const PlanRequest& request, bool error_column)
      : sink_(sink), request_(request), error_column_(error_column) {}
  void begin() override {
    std::string& out = sink_.buffer();
    out += "name,rank";
    for (std::size_t k = 1; k <= request_.fingers; ++k) {
      const std::string f = "finger" + std::to_string(k);
      out.append(",").append(f).append("_edge,").append(f).append("_at,").append(f).append("_x,");
      out.append(f).append("_y,").append(f).append("_normal");
    }
    if (request_.fingers == 2) {
      out += ",outcome,margin_angle,margin_ratio,margin_arc,margin_arc_finger,c2_star,c1_star";
    } else {
      out += ",least_force,total_force,forces";
    }
    out += ",warnings";
    if (error_column_) out += ",error";
    out += "\n";
  }
  void write(std::string_view name, const GraspPlan& plan) override {
    std::string& out = sink_.buffer();
    for (std::size_t rank = 0; rank < plan.best.size(); ++rank) {
      const GraspValues v = values_of(plan.best[rank]);
      append_csv_text(out, name);
      out.append(",").append(std::to_string(rank + 1));
      for (const PlacedFinger* finger : v.fingers) {
        out.append(",").append(std::to_string(finger->edge)).append(",");
        append_number(out, finger->at);
        out += ',';
        append_number(out, finger->point.x);
        out += ',';
        append_number(out, finger->point.y);
        out += ',';
        append_number(out, finger->normal_angle);
      }
      if (request_.fingers == 2) {
        out.append(",").append(v.outcome ? outcome_name(*v.outcome) : "").append(",");
        append_optional(out, v.margin_angle, "");
        out += ',';
        append_optional(out, v.margin_ratio, "");
        out += ',';
        append_optional(out, v.margin_arc, "");
        out += ',';
        if (v.margin_arc_finger) out.append(std::to_string(*v.margin_arc_finger));
        out += ',';
        append_optional(out, v.c2_star, "");
        out += ',';
        append_optional(out, v.c1_star, "");
      } else {
        out += ',';
        append_optional(out, v.least_force, "");
        out += ',';
        append_optional(out, v.total_force, "");
        out += ',';
        std::string forces;
        for (std::size_t k = 0; k < v.forces.size(); ++k) {
          if (k > 0) forces += ';';
          append_number(forces, v.forces[k]);
        }
        out.append(forces);
      }
      out += ',';
      append_csv_text(out, joined(v.warnings, "; "));
      if (error_column_) out += ',';
      out += '\n';
    }
    sink_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    std::string& out = sink_.buffer();
    if (error.name) append_csv_text(out, *error.name);
    // name, rank, five per finger, then the grasp's fields and the warnings: all empty.
    const std::size_t empty = 1 + 5 * request_.fingers + (request_.fingers == 2 ? 7 : 3) + 1;
    out.append(empty, ',');
    if (error_column_) {
      out += ',';
      append_csv_text(out, error.message);
    }
    out += '\n';
    sink_.maybe_flush();
  }

 private:
  OutputSink& sink_;
  const PlanRequest& request_;
  bool error_column_;
};

std::string number(double value) { return rounded_number(value, 7); }

// A plan for people: what was asked and found, then each grasp in a sentence or two.
class TextPlanWriter final : public PlanWriter {
 public:
  TextPlanWriter(OutputSink& sink, const PlanRequest& request) : sink_(sink), request_(request) {}
  void write(std::string_view name, const GraspPlan& plan) override {
    std::string& out = sink_.buffer();
    if (any_) out += '\n';
    any_ = true;
    out.append("plan");
    if (!name.empty()) out.append(" for ").append(name);
    out.append(": ").append(wanted_outcome_name(request_.want)).append(" with ");
    out.append(std::to_string(request_.fingers)).append(" fingers, ");
    out.append(std::to_string(request_.resolution)).append(" positions per finger (");
    out.append(std::to_string(plan.combinations))
        .append(request_.fingers == 2 ? " pairs), " : " triples), ");
    out.append(std::to_string(plan.candidates)).append(" of them wanted; ");
    if (request_.fingers == 3) {
      out += request_.rank == PlanRanking::force
                 ? "ranked by the total finger force, smallest first.\n"
                 : "ranked by the least finger force, largest first.\n";
    } else if (request_.rank == PlanRanking::force) {
      out += "ranked by c2*, smallest first.\n";
    } else {
      out += "ranked by margin_arc, largest first, warned grasps last.\n";
    }
    if (plan.best.empty()) out += "No grasp gives what was asked.\n";
    for (std::size_t rank = 0; rank < plan.best.size(); ++rank) {
      const GraspValues v = values_of(plan.best[rank]);
      out.append(std::to_string(rank + 1)).append(".");
      for (std::size_t k = 0; k < v.fingers.size(); ++k) {
        const PlacedFinger& finger = *v.fingers[k];
        out.append(k == 0 ? " " : "; ").append("finger ").append(std::to_string(k));
        out.append(" on edge ").append(std::to_string(finger.edge)).append(" at ");
        out.append(number(finger.at)).append(" (").append(number(finger.point.x)).append(", ");
        out.append(number(finger.point.y)).append("), normal ");
        out.append(number(finger.normal_angle)).append(" rad");
      }
      out += ".\n   ";
      if (request_.fingers == 2) {
        out.append(v.outcome ? outcome_name(*v.outcome) : "");
        if (v.margin_arc) {
          out.append("; margin_arc ").append(number(*v.margin_arc)).append(" (finger ");
          out.append(std::to_string(*v.margin_arc_finger)).append(")");
        } else {
          out.append("; no margin along the boundary");
        }
        if (v.margin_angle) out.append(", margin_angle ").append(number(*v.margin_angle)).append(" rad");
        if (v.margin_ratio) out.append(", margin_ratio ").append(number(*v.margin_ratio));
        if (v.c2_star && v.c1_star) {
          out.append("; c2* = ").append(number(*v.c2_star)).append(" mg, c1* = ");
          out.append(number(*v.c1_star)).append(" mg");
        }
      } else {
        out += "lifts clear with finger forces (";
        for (std::size_t k = 0; k < v.forces.size(); ++k) {
          if (k > 0) out += ", ";
          out.append(number(v.forces[k]));
        }
        out += ") mg";
      }
      out += ".\n";
      for (const std::string& warning : v.warnings) out.append("   warning: ").append(warning).append(".\n");
    }
    sink_.maybe_flush();
  }
  void write_error(const RecordError& error) override {
    std::string& out = sink_.buffer();
    if (any_) out += '\n';
    any_ = true;
    out.append("error: ").append(error.message).append("\n");
    sink_.maybe_flush();
  }

 private:
  OutputSink& sink_;
  const PlanRequest& request_;
  bool any_{false};
};

}  // namespace

std::string_view wanted_outcome_name(WantedOutcome want) {
  switch (want) {
    case WantedOutcome::break3: return "break3";
    case WantedOutcome::break4: return "break4";
    case WantedOutcome::lift: return "lift";
    case WantedOutcome::lift_clear: return "lift-clear";
  }
  return "";
}

std::optional<WantedOutcome> wanted_outcome_from_name(std::string_view name) {
  for (const WantedOutcome want : {WantedOutcome::break3, WantedOutcome::break4,
                                   WantedOutcome::lift, WantedOutcome::lift_clear}) {
    if (wanted_outcome_name(want) == name) return want;
  }
  return std::nullopt;
}

std::string_view plan_ranking_name(PlanRanking rank) {
  return rank == PlanRanking::margin ? "margin" : "force";
}

std::unique_ptr<PlanWriter> make_plan_writer(OutputFormat format, OutputSink& sink,
                                             const PlanRequest& request, bool error_column) {
  switch (format) {
    case OutputFormat::csv: return std::make_unique<CsvPlanWriter>(sink, request, error_column);
    case OutputFormat::jsonl: return std::make_unique<JsonLinesPlanWriter>(sink, request);
    case OutputFormat::json: return std::make_unique<JsonDocumentPlanWriter>(sink, request);
    case OutputFormat::text: return std::make_unique<TextPlanWriter>(sink, request);
  }
  return nullptr;
}

}  // namespace iglic::io
