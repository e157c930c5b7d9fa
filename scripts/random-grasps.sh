#!/usr/bin/env bash
# Writes N deterministic random grasps as CSV (psi1,psi2,ratio,tg_ratio, 17 significant
# digits) to standard output: angles over the chart and a 0.1 rad margin outside it, ratios
# in [-2.5, 2.5), tg_ratio in (-0.999, -0.001]. The weight's ratio t_g/t3 must lie strictly
# between -1 and 0 (docs/model.md, inequality (7): the weight passes between the supports),
# and awk's rand() lies in [0, 1), so it is mapped into the open interval with a margin
# rather than negated, which would write -0 whenever rand() gives 0.
# With RATIO every grasp has that ratio instead (a chart that shades B4 needs one ratio);
# the angles and tg_ratio are the same rows as without it.
# The inputs of the timing scripts and of the examples' pipelines.
# Usage: scripts/random-grasps.sh N [RATIO]
set -euo pipefail
# awk would take any text: a count of "x" compares as a string and never ends the loop, and
# a ratio of "abc" becomes 0. So both are checked here, as numbers that awk reads alike.
refuse() {
  echo "random-grasps.sh: $1" >&2
  echo "usage: scripts/random-grasps.sh N [RATIO] (N a whole number, RATIO a number)" >&2
  exit 1
}
[ $# -ge 1 ] && [ $# -le 2 ] || refuse "give a count N and at most a RATIO"
[[ $1 =~ ^[0-9]+$ ]] || refuse "N: \"$1\" is not a whole number"
if [ $# -eq 2 ] && ! [[ $2 =~ ^[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?$ ]]; then
  refuse "RATIO: \"$2\" is not a number"
fi
awk -v n="$1" -v fixed_ratio="${2:-}" 'BEGIN {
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
