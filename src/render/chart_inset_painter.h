#pragma once
// The chart drawn small beside another figure (the grasp diagram's panel): the square of
// psi2 across and psi1 up with its ends and middle labelled, the family behind in grey,
// the grasps' own curves C dashed in their outcomes' colours, and their points P with the
// names that fit. No legend: the figure it sits beside explains it.

#include "canvas.h"
#include "iglic/figure/chart_figure.h"

namespace iglic::render {

/// Draws `chart` within `area` (page units): a heading, then the largest square that
/// leaves room for the tick labels and axis titles. Returns the box of everything drawn.
Box paint_chart_inset(Canvas& canvas, const figure::Chart& chart, const Box& area);

}  // namespace iglic::render
