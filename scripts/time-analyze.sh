#!/usr/bin/env bash
# Times the whole process `iglic analyze - --input-format jsonl --format jsonl` on OBJECTS
# random 8-vertex objects (default 1,000,000, from scripts/random-objects.sh) and reports
# its wall time, CPU time and peak memory (/usr/bin/time -v). Further arguments go to
# analyze, such as --threads 1 for the one-thread path (default: one thread per core).
# Usage: scripts/time-analyze.sh [OBJECTS [ANALYZE OPTIONS...]]
set -euo pipefail
cd "$(dirname "$0")/.."
objects=${1:-1000000}
shift || true
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j "$(nproc)" --target iglic > /dev/null

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scripts/random-objects.sh "$objects" > "$work/objects.jsonl"
echo "input: $objects objects, $(wc -c < "$work/objects.jsonl") bytes"
/usr/bin/time -v build/release/iglic analyze - --input-format jsonl --format jsonl "$@" \
  < "$work/objects.jsonl" 2> "$work/time.txt" | wc -l | sed 's/^/output lines: /'
grep -E 'Elapsed|User time|System time|Maximum resident|Exit status' "$work/time.txt"
