#pragma once
// The paper's flow chart (Fig. 5, steps 1-7) walked with one grasp's numbers, so that a
// reader sees why the answer is what it is.

#include <string>

#include "iglic/core/liftability.h"
#include "iglic/io/grasp_reader.h"

namespace iglic::io {

/// Several lines of text ending in a newline; the last one is `outcome: <name>`.
std::string explain_classification(const GraspInput& input, const LiftabilityResult& result);

}  // namespace iglic::io
