#!/usr/bin/env bash
# The paper's Fig. 4: the family of curves C (15) for several moment-arm ratios r = t2/t3;
# r = 0 is the diagonal, |r| > 1 turns back to the edge it starts from.
# Usage: samples/fig4.sh IGLIC OUT   (OUT: .png, .svg or .pdf)
set -euo pipefail
exec "$1" chart --ratios -2,-1,-0.6,0,0.6,1,2 \
  --title "Fig. 4: the curves C for seven ratios r = t2/t3" -o "$2"
