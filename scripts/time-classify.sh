#!/usr/bin/env bash
# Times the whole process `iglic classify` on ROWS random grasps (default 1,000,000, from
# scripts/random-grasps.sh) as CSV, as JSON Lines and as a {"grasps": [...]} document, on
# every core and on one thread (--threads 1), in one hyperfine run, median of RUNS
# (default 5), input from a file and output to /dev/null; with each job's peak memory and
# its ratio to what it is compared with:
#   the floor     bench/classify_limit.cc, the least a program does to write the same
#                 CSV bytes (std::to_chars and iglic's digits, one thread and all cores)
#   before        IGLIC_BEFORE=path/to/an/earlier/iglic, the same jobs
#   numpy         IGLIC_PEER=path/to/iglic_peer.py, the yardstick's classify of the CSV
# Usage: [IGLIC_BEFORE=...] [IGLIC_PEER=...] scripts/time-classify.sh [ROWS [RUNS]]
set -euo pipefail
cd "$(dirname "$0")/.."
rows=${1:-1000000}
runs=${2:-5}
timing_cmake_options=(-DIGLIC_BUILD_BENCHMARKS=ON)
# shellcheck source=scripts/timing-common.sh
source scripts/timing-common.sh
timing_setup iglic_classify_limit
limit=$PWD/build/release/bench/iglic_classify_limit
timing_rows=$rows

scripts/random-grasps.sh "$rows" > "$work/in.csv"
python3 - "$work" <<'PY'
import csv, json, sys
work = sys.argv[1]
with open(f"{work}/in.csv") as rows, open(f"{work}/in.jsonl", "w") as lines, \
        open(f"{work}/in.json", "w") as document:
    document.write('{"grasps": [\n')
    for i, row in enumerate(csv.DictReader(rows)):
        record = json.dumps({key: float(value) for key, value in row.items()})
        lines.write(record + "\n")
        document.write(("" if i == 0 else ",\n") + record)
    document.write("\n]}\n")
PY
# The numpy script names the tg_ratio column rho_g.
sed '1s/tg_ratio/rho_g/' "$work/in.csv" > "$work/peer.csv"
echo "input: $rows rows: CSV $(wc -c < "$work/in.csv") bytes, JSON Lines $(wc -c < "$work/in.jsonl"), JSON $(wc -c < "$work/in.json")"

add "limit to_chars 1 thread" "$limit --to-chars $work/in.csv"
add "limit 1 thread" "$limit $work/in.csv" "limit to_chars 1 thread"
add "limit all cores" "$limit --threads $(nproc) $work/in.csv" "limit 1 thread"
for format in csv jsonl json; do
  add "iglic $format 1 thread" "$iglic classify --input $work/in.$format --threads 1 -o /dev/null" \
    "$([ "$format" = csv ] && echo "limit 1 thread")"
  add "iglic $format" "$iglic classify --input $work/in.$format -o /dev/null" \
    "$([ "$format" = csv ] && echo "limit all cores" || echo "iglic csv")"
  if [ -n "$before" ]; then
    add "before $format" "$before classify --input $work/in.$format -o /dev/null" "iglic $format"
  fi
done
if [ -n "${IGLIC_PEER:-}" ]; then
  add "numpy csv" "$peer_python $IGLIC_PEER classify $work/peer.csv" "iglic csv"
fi
echo "(ratio: the job's median over the named job's; the floor's all-cores run reads while it waits)"
run_timings "$runs"
