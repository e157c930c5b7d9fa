#!/usr/bin/env bash
# The paper's Fig. 3: the curve C (15) for t2/t3 = -0.6, with region B4 (contact 4 can
# break) shaded below it. Usage: samples/fig3.sh IGLIC OUT   (OUT: .png, .svg or .pdf)
set -euo pipefail
exec "$1" chart --ratio -0.6 --shade \
  --title "Fig. 3: the curve C for t2/t3 = −0.6 and region B4 below it" -o "$2"
