#pragma once
// The paper's flow chart (Fig. 5, steps 1-7) walked with one grasp's numbers, so that a
// reader sees why the answer is what it is.

#include <string>
#include <string_view>

#include "iglic/core/liftability.h"
#include "iglic/core/object_analysis.h"
#include "iglic/io/grasp_reader.h"

namespace iglic::io {

/// Several lines of text ending in a newline: the steps, then what the margins mean (how
/// far P lies from the nearest change, and how far t2/t3 may change), then `more_margins`
/// (whole lines, such as the margin along an object's boundary); the last line is
/// `outcome: <name>`.
std::string explain_classification(const GraspInput& input, const LiftabilityResult& result,
                                   std::string_view more_margins = {});

/// What the grasp does, as the end of a sentence: "jam", "break contact 4 (right)",
/// "slide away", ... ("makes the grasp ...").
std::string_view outcome_verb(Outcome outcome);

/// An object's analysis walked through: the support and the centre of gravity (7), the
/// fingers, q and the moment arms, the warnings, and then, with two fingers, Fig. 5 as
/// explain_classification walks it, or, with three fingers or more, the exact answers and
/// the paper's rule. Ends in a newline; with two fingers the last line is
/// `outcome: <name>`.
std::string explain_object_analysis(const ObjectAnalysis& analysis);

}  // namespace iglic::io
