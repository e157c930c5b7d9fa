#!/usr/bin/env bash
# Times whole-process chart drawing on this machine, in one hyperfine run, median of RUNS
# (default 9), with each job's peak memory and its ratio to what it is compared with:
#   iglic chart                   the bare chart (the default family), PNG and SVG
#   iglic plot, 10 grasps         PNG and SVG
#   iglic plot, 100,000 grasps    PNG, SVG and PDF (a crowd)
#   iglic plot, 1,000,000 grasps  PNG
# and, in the same run:
#   before      IGLIC_BEFORE=path/to/an/earlier/iglic, the same jobs
#   matplotlib  IGLIC_PEER=path/to/iglic_peer.py, the yardstick's chart (PNG and SVG), and
#   gnuplot     its gnuplot script (iglic_chart.gp beside it, or IGLIC_PEER_GNUPLOT) where
#               gnuplot is installed
# The outputs' sizes are listed after the table.
# Usage: [IGLIC_BEFORE=...] [IGLIC_PEER=...] scripts/time-plot.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-9}
# shellcheck source=scripts/timing-common.sh
source scripts/timing-common.sh
timing_setup

scripts/random-grasps.sh 10 > "$work/g10.csv"
scripts/random-grasps.sh 100000 > "$work/g100k.csv"
scripts/random-grasps.sh 1000000 > "$work/g1m.csv"

jobs=("chart png|chart -o OUT.png" "chart svg|chart -o OUT.svg"
      "plot 10 png|plot $work/g10.csv -o OUT.png" "plot 10 svg|plot $work/g10.csv -o OUT.svg"
      "plot 100k png|plot $work/g100k.csv -o OUT.png" "plot 100k svg|plot $work/g100k.csv -o OUT.svg"
      "plot 100k pdf|plot $work/g100k.csv -o OUT.pdf" "plot 1M png|plot $work/g1m.csv -o OUT.png")
for job in "${jobs[@]}"; do
  name=${job%%|*} arguments=${job#*|} file=${name// /-}
  add "iglic $name" "$iglic ${arguments//OUT/$work/$file}"
  if [ -n "$before" ]; then
    add "before $name" "$before ${arguments//OUT/$work/before-$file}" "iglic $name"
  fi
done
if [ -n "${IGLIC_PEER:-}" ]; then
  add "matplotlib png" "$peer_python $IGLIC_PEER plot $work/peer.png" "iglic chart png"
  add "matplotlib svg" "$peer_python $IGLIC_PEER plot $work/peer.svg" "iglic chart svg"
  gnuplot_script=${IGLIC_PEER_GNUPLOT:-$(dirname "$IGLIC_PEER")/iglic_chart.gp}
  if command -v gnuplot > /dev/null && [ -f "$gnuplot_script" ]; then
    add "gnuplot png" "gnuplot -e \"out='$work/gp.png'\" $gnuplot_script" "iglic chart png"
  else
    echo "(gnuplot or its script not found: not timed)"
  fi
fi
echo "(ratio: the job's median over the named job's)"
run_timings "$runs"
echo "output sizes:"
(cd "$work" && ls -l -- *.png *.svg *.pdf 2>/dev/null | awk '{printf "  %-24s %10d bytes\n", $9, $5}')
