#!/usr/bin/env bash
# Writes N deterministic random grasps as CSV (psi1,psi2,ratio,tg_ratio, 17 significant
# digits) to standard output: angles over the chart and a 0.1 rad margin outside it, ratios
# in [-2.5, 2.5], tg_ratio in (-0.999, -0.001]. The weight's ratio t_g/t3 must lie strictly
# between -1 and 0 (docs/model.md, inequality (7): the weight passes between the supports),
# and awk's rand() lies in [0, 1), so it is mapped into the open interval with a margin
# rather than negated, which would write -0 whenever rand() gives 0.
# With RATIO every grasp has that ratio instead (a chart that shades B4 needs one ratio);
# the angles and tg_ratio are the same rows as without it.
# The inputs of the timing scripts and of the examples' pipelines.
# Usage: scripts/random-grasps.sh N [RATIO]
set -euo pipefail
awk -v n="${1:?usage: random-grasps.sh N [RATIO]}" -v fixed_ratio="${2:-}" 'BEGIN {
  srand(1); pi = atan2(0, -1)
  print "psi1,psi2,ratio,tg_ratio"
  for (i = 0; i < n; i++) {
    psi1 = pi/2 - 0.1 + rand()*(pi + 0.2)
    psi2 = -pi/2 - 0.1 + rand()*(pi + 0.2)
    ratio = -2.5 + 5*rand()
    if (fixed_ratio != "") ratio = fixed_ratio + 0
    printf "%.17g,%.17g,%.17g,%.17g\n", psi1, psi2, ratio, -0.001 - 0.998*rand()
  }
}'
