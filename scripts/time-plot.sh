#!/usr/bin/env bash
# Times whole-process chart drawing, median of several runs (hyperfine), on this machine:
#   iglic chart                      the bare chart (the default family), PNG and SVG
#   iglic plot, 10 grasps            PNG and SVG
#   iglic plot, 100,000 grasps       PNG
# and, for a side-by-side figure in the same run, the matplotlib yardstick
# `iglic_peer.py plot` (PNG and SVG) when IGLIC_PEER names it, and its gnuplot script
# (iglic_chart.gp beside it, or IGLIC_PEER_GNUPLOT) when gnuplot is installed.
# PEER_PYTHON is the Python with numpy and matplotlib (default /usr/bin/python3).
# Needs hyperfine (apt-get install hyperfine).
# Usage: [IGLIC_PEER=path/to/iglic_peer.py] scripts/time-plot.sh [RUNS]   (default 15)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-15}
command -v hyperfine > /dev/null || { echo "needs hyperfine: apt-get install hyperfine" >&2; exit 1; }

cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j "$(nproc)" --target iglic > /dev/null
iglic=$PWD/build/release/iglic

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scripts/random-grasps.sh 10 > "$work/g10.csv"
scripts/random-grasps.sh 100000 > "$work/g100k.csv"

names=() commands=()
add() { names+=("$1"); commands+=("$2"); }
add "iglic chart png" "$iglic chart -o $work/chart.png"
add "iglic chart svg" "$iglic chart -o $work/chart.svg"
add "iglic plot 10 png" "$iglic plot $work/g10.csv -o $work/p10.png"
add "iglic plot 10 svg" "$iglic plot $work/g10.csv -o $work/p10.svg"
add "iglic plot 100k png" "$iglic plot $work/g100k.csv -o $work/p100k.png"
if [ -n "${IGLIC_PEER:-}" ]; then
  python=${PEER_PYTHON:-/usr/bin/python3}
  add "matplotlib png" "$python $IGLIC_PEER plot $work/peer.png"
  add "matplotlib svg" "$python $IGLIC_PEER plot $work/peer.svg"
  gnuplot_script=${IGLIC_PEER_GNUPLOT:-$(dirname "$IGLIC_PEER")/iglic_chart.gp}
  if command -v gnuplot > /dev/null && [ -f "$gnuplot_script" ]; then
    add "gnuplot png" "gnuplot -e \"out='$work/gp.png'\" $gnuplot_script"
  else
    echo "(gnuplot or its script not found: not timed)"
  fi
fi

args=()
for i in "${!commands[@]}"; do args+=(-n "${names[$i]}" "${commands[$i]}"); done
hyperfine -N --warmup 2 --runs "$runs" --export-json "$work/times.json" "${args[@]}" > /dev/null

python3 - "$work/times.json" <<'PY'
import json, sys
times = json.load(open(sys.argv[1]))["results"]
print(f"{'job':<22}{'median':>10}{'min':>10}{'max':>10}")
for t in times:
    print(f"{t['command']:<22}{t['median'] * 1e3:>8.1f}ms{t['min'] * 1e3:>8.1f}ms{t['max'] * 1e3:>8.1f}ms")
PY
