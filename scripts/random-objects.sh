#!/usr/bin/env bash
# Writes N deterministic random objects as JSON Lines to standard output, the input of the
# analyze benchmark: 8 vertices each, a base from (-1, 0) to (1, 0) on the support and six
# vertices around (0, 1) at angles from -15 to 195 degrees and radii in [0.9, 1.3], so that
# every polygon is simple (star-shaped about (0, 1)) and counter-clockwise; two fingers,
# on the right side (edge 2) and the left (edge 6), at random fractions in [0.1, 0.9].
# Coordinates have six decimals, as measured geometry would.
# Usage: scripts/random-objects.sh N
set -euo pipefail
awk -v n="${1:?usage: random-objects.sh N}" 'BEGIN {
  srand(1); pi = atan2(0, -1)
  for (i = 0; i < n; i++) {
    line = sprintf("{\"name\":\"o%d\",\"polygon\":[[-1,0],[1,0]", i)
    for (k = 0; k < 6; k++) {
      a = (-15 + 42 * k) * pi / 180; r = 0.9 + 0.4 * rand()
      line = line sprintf(",[%.6f,%.6f]", r * cos(a), 1 + r * sin(a))
    }
    printf "%s],\"fingers\":[{\"edge\":2,\"at\":%.6f},{\"edge\":6,\"at\":%.6f}]}\n", line,
      0.1 + 0.8 * rand(), 0.1 + 0.8 * rand()
  }
}'
