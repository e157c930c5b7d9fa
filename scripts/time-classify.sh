#!/usr/bin/env bash
# Times the whole process `iglic classify --input - --format csv` on ROWS random CSV rows
# (default 1,000,000) and reports the median wall time, rows per second and peak memory.
# With IGLIC_PEER=path/to/iglic_peer.py it times that numpy script on the same rows in the
# same run, for a side-by-side figure; PEER_PYTHON is the Python with numpy (default
# /usr/bin/python3). Needs hyperfine (apt-get install hyperfine).
# Usage: scripts/time-classify.sh [ROWS]
set -euo pipefail
cd "$(dirname "$0")/.."
rows=${1:-1000000}
command -v hyperfine > /dev/null || { echo "needs hyperfine: apt-get install hyperfine" >&2; exit 1; }

cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j "$(nproc)" --target iglic > /dev/null
iglic=$PWD/build/release/iglic

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scripts/random-grasps.sh "$rows" > "$work/in.csv"
# The numpy script names the tg_ratio column rho_g.
sed '1s/tg_ratio/rho_g/' "$work/in.csv" > "$work/peer.csv"

commands=("$iglic classify --input - --input-format csv --format csv < $work/in.csv > /dev/null")
names=(iglic)
if [ -n "${IGLIC_PEER:-}" ]; then
  commands+=("${PEER_PYTHON:-/usr/bin/python3} $IGLIC_PEER classify $work/peer.csv > /dev/null")
  names+=(numpy)
fi
args=()
for i in "${!commands[@]}"; do args+=(-n "${names[$i]}" "${commands[$i]}"); done
hyperfine --warmup 1 --runs 7 --export-json "$work/times.json" "${args[@]}"

peak() { /usr/bin/time -f '%M' bash -c "$1" 2>&1 >/dev/null | tail -1; }
python3 - "$work/times.json" "$rows" <<'PY'
import json, sys
times = json.load(open(sys.argv[1]))["results"]; rows = int(sys.argv[2])
for t in times:
    print(f"{t['command']:>6}: median {t['median']:.3f} s, {rows / t['median'] / 1e6:.2f} M rows/s")
if len(times) == 2:
    print(f"ratio numpy/iglic: {times[1]['median'] / times[0]['median']:.1f}x")
PY
for i in "${!commands[@]}"; do
  echo "${names[$i]} peak RSS: $(peak "${commands[$i]}") KB"
done
