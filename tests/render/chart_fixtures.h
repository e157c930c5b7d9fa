#pragma once
// Charts the renderer's tests draw.

#include <optional>
#include <string>
#include <utility>

#include "iglic/core/angles.h"
#include "iglic/figure/chart_figure.h"

namespace iglic::render {

/// The paper's worked examples (16) and (17), a level grasp, one outside the chart and one
/// without tg_ratio: markers, grasps' curves and a note, under `title`.
inline figure::Chart paper_grasps_chart(const std::string& title = "The paper's grasps") {
  figure::ChartBuilder builder;
  builder.add_grasp("P1 (16)", {kPi, -0.25 * kPi, -0.75, -0.5});
  builder.add_grasp("P2 (17)", {7 * kPi / 6, 0.25 * kPi, 0.7, -0.5});
  builder.add_grasp("level", {kPi, 0.0, 0.0, -0.5});
  builder.add_grasp("outside", {kPi / 3, 0.0, 0.5, -0.5});
  builder.add_grasp("both", {0.75 * kPi, 0.0, 0.5, std::nullopt});
  figure::ChartOptions options;
  options.title = title;
  return std::move(builder).finish(options);
}

}  // namespace iglic::render
