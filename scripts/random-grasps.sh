#!/usr/bin/env bash
# Writes N deterministic random grasps as CSV (psi1,psi2,ratio,tg_ratio, 17 significant
# digits) to standard output: angles over the chart and a 0.1 rad margin outside it, ratios
# in [-2.5, 2.5], tg_ratio in (-1, 0]. The inputs of the timing scripts.
# Usage: scripts/random-grasps.sh N
set -euo pipefail
awk -v n="${1:?usage: random-grasps.sh N}" 'BEGIN {
  srand(1); pi = atan2(0, -1)
  print "psi1,psi2,ratio,tg_ratio"
  for (i = 0; i < n; i++)
    printf "%.17g,%.17g,%.17g,%.17g\n", pi/2 - 0.1 + rand()*(pi + 0.2),
      -pi/2 - 0.1 + rand()*(pi + 0.2), -2.5 + 5*rand(), -rand()
}'
