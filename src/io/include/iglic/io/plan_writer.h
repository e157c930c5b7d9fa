#pragma once
// Writers for iglic plan: the best grasps of each object, in text, CSV, JSON Lines (a plan
// a line) or a JSON document {"plans": [...]}. Each grasp carries everything needed to
// execute it: each finger as {"edge": i, "at": u}, so that analyze, given those fingers,
// reproduces the row, with its point and inward normal as the object rests; the outcome,
// the margins, c2* and c1* (three fingers: the forces with which they lift it clear); the
// warnings. Numbers are the shortest text that reads back to the same double.

#include <memory>
#include <optional>
#include <string_view>

#include "iglic/core/grasp_plan.h"
#include "iglic/io/grasp_reader.h"
#include "iglic/io/result_writer.h"
#include "iglic/io/streams.h"

namespace iglic::io {

/// `break3`, `break4`, `lift`, `lift-clear`: as --want spells them.
std::string_view wanted_outcome_name(WantedOutcome want);
std::optional<WantedOutcome> wanted_outcome_from_name(std::string_view name);
/// `margin`, `force`.
std::string_view plan_ranking_name(PlanRanking rank);

class PlanWriter {
 public:
  virtual ~PlanWriter() = default;
  /// Before the first plan (a CSV header, the opening of a JSON document).
  virtual void begin() {}
  virtual void write(std::string_view object_name, const GraspPlan& plan) = 0;
  /// An object that could not be read or placed: its name and message.
  virtual void write_error(const RecordError& error) = 0;
  /// After the last plan, also when the run stops early.
  virtual void end() {}
};

/// A writer of plans made with `request`, appending to `sink`. `error_column` adds the
/// CSV column `error` (used with --keep-going).
std::unique_ptr<PlanWriter> make_plan_writer(OutputFormat format, OutputSink& sink,
                                             const PlanRequest& request, bool error_column);

}  // namespace iglic::io
