#!/usr/bin/env bash
# Times a CSV batch serially and sharded by GNU parallel on two cores (README, "Many cores,
# many machines"): `iglic classify` on ROWS random CSV rows (default 1,000,000) from a file,
# output to /dev/null, as one run on one thread (--threads 1), as one run on its own
# threads (one per core), and on one thread per shard through `parallel --pipe` (1 MB and
# 10 MB shards) and `parallel --pipepart` (10 MB shards), RUNS runs each (default 5),
# interleaved. Reports the median wall time and the speedup over the one-thread run.
# Usage: scripts/time-parallel.sh [ROWS] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
rows=${1:-1000000}
runs=${2:-5}
command -v parallel > /dev/null || { echo "needs GNU parallel: apt-get install parallel" >&2; exit 1; }
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j "$(nproc)" --target iglic > /dev/null
iglic=$PWD/build/release/iglic
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scripts/random-grasps.sh "$rows" > "$work/in.csv"
shard="$iglic classify --input - --input-format csv --threads 1 \$([ {#} = 1 ] || echo --no-header)"

python3 - "$runs" \
  "serial|$iglic classify --input - --input-format csv --threads 1 < $work/in.csv > /dev/null" \
  "own threads|$iglic classify --input - --input-format csv < $work/in.csv > /dev/null" \
  "--pipe -j2|parallel --pipe --keep-order --header : -j2 '$shard' < $work/in.csv > /dev/null" \
  "--pipe --block 10M -j2|parallel --pipe --keep-order --header : --block 10M -j2 '$shard' < $work/in.csv > /dev/null" \
  "--pipepart --block 10M -j2|parallel --pipepart -a $work/in.csv --keep-order --header : --block 10M -j2 '$shard' > /dev/null" \
  <<'PY'
import statistics, subprocess, sys, time
runs = int(sys.argv[1])
jobs = [argument.split("|", 1) for argument in sys.argv[2:]]
times = {name: [] for name, _ in jobs}
for _ in range(runs):
    for name, command in jobs:
        start = time.perf_counter()
        subprocess.run(["bash", "-c", command], check=True)
        times[name].append(time.perf_counter() - start)
serial = statistics.median(times[jobs[0][0]])
for name, _ in jobs:
    median = statistics.median(times[name])
    print(f"{name:>26}: median {median:.3f} s, speedup {serial / median:.2f}x")
PY
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
