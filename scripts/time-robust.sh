#!/usr/bin/env bash
# Times the whole process `iglic robust` on one object with SAMPLES samples (default
# 10,000,000): the sample block (samples/objects-block.json) and the paper's example (17)
# (from samples/objects.jsonl), each on one thread (--threads 1) and on every core, in one
# hyperfine run, median of RUNS (default 5), output to /dev/null; prints each job's
# median wall time and the samples per second it makes.
# Usage: scripts/time-robust.sh [SAMPLES [RUNS]]
set -euo pipefail
cd "$(dirname "$0")/.."
samples=${1:-10000000}
runs=${2:-5}
command -v hyperfine > /dev/null || { echo "needs hyperfine: apt-get install hyperfine" >&2; exit 1; }
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j "$(nproc)" --target iglic > /dev/null
iglic=$PWD/build/release/iglic
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grep '"paper-example-17"' samples/objects.jsonl > "$work/paper-example-17.jsonl"

errors="--sigma-pos 0.05 --sigma-angle 0.02 --sigma-cg 0.05 --samples $samples --format jsonl -q"
args=()
for input in samples/objects-block.json "$work/paper-example-17.jsonl"; do
  name=$(basename "$input" | sed 's/\.jsonl\{0,1\}$//')
  args+=(-n "$name, 1 thread" "$iglic robust $input $errors --threads 1")
  args+=(-n "$name, $(nproc) threads" "$iglic robust $input $errors")
done
hyperfine -N --warmup 1 --runs "$runs" --export-json "$work/times.json" --output null "${args[@]}" \
  > /dev/null
python3 - "$work/times.json" "$samples" <<'PY'
import json, sys
times = json.load(open(sys.argv[1]))["results"]
samples = int(sys.argv[2])
width = max(len(t["command"]) for t in times) + 2
print(f"{'job':<{width}}{'median':>10}{'min':>10}{'max':>10}{'M samples/s':>13}")
for t in times:
    print(f"{t['command']:<{width}}{t['median']:>9.3f}s{t['min']:>9.3f}s{t['max']:>9.3f}s"
          f"{samples / t['median'] / 1e6:>13.2f}")
PY
