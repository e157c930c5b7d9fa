#!/usr/bin/env bash
# Writes N deterministic random grasps as CSV (psi1,psi2,ratio,tg_ratio, 17 significant
# digits) to standard output: angles over the chart and a 0.1 rad margin outside it, ratios
# in [-2.5, 2.5], tg_ratio in (-0.999, -0.001]. The weight's ratio t_g/t3 must lie strictly
# between -1 and 0 (docs/model.md, inequality (7): the weight passes between the supports),
# and awk's rand() lies in [0, 1), so it is mapped into the open interval with a margin
# rather than negated, which would write -0 whenever rand() gives 0.
# The inputs of the timing scripts and of the examples' pipelines.
# Usage: scripts/random-grasps.sh N
set -euo pipefail
awk -v n="${1:?usage: random-grasps.sh N}" 'BEGIN {
  srand(1); pi = atan2(0, -1)
  print "psi1,psi2,ratio,tg_ratio"
  for (i = 0; i < n; i++)
    printf "%.17g,%.17g,%.17g,%.17g\n", pi/2 - 0.1 + rand()*(pi + 0.2),
      -pi/2 - 0.1 + rand()*(pi + 0.2), -2.5 + 5*rand(), -0.001 - 0.998*rand()
}'
