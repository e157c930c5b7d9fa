#!/usr/bin/env bash
# Checks that iglic's results do not depend on the build type: every given iglic binary
# must produce the same bytes (standard output, standard error and exit status) on the
# samples, on the bad-input corpus and on a generated grid of grasps that includes the
# chart's boundaries, in every output format.
#
# Usage: scripts/check-build-determinism.sh IGLIC_BINARY IGLIC_BINARY...
#        scripts/check-build-determinism.sh
# Without arguments it builds Debug, Release and sanitizer binaries under build/determinism/
# first. scripts/test.sh passes its Release and sanitizer binaries, which costs seconds.
set -euo pipefail
cd "$(dirname "$0")/.."

binaries=("$@")
if [ ${#binaries[@]} -eq 0 ]; then
  for type in Debug Release Sanitize; do
    directory=build/determinism/$(echo "$type" | tr '[:upper:]' '[:lower:]')
    options=(-DCMAKE_BUILD_TYPE="$type" -DIGLIC_BUILD_TESTS=OFF)
    [ "$type" = Sanitize ] && options=(-DCMAKE_BUILD_TYPE=Debug -DIGLIC_SANITIZE=ON
                                       -DIGLIC_BUILD_TESTS=OFF)
    cmake -S . -B "$directory" "${options[@]}" > /dev/null
    cmake --build "$directory" -j "$(nproc)" --target iglic > /dev/null
    binaries+=("$directory/iglic")
  done
fi
if [ ${#binaries[@]} -lt 2 ]; then
  echo "check-build-determinism: give at least two binaries to compare" >&2
  exit 1
fi

for binary in "${binaries[@]}"; do
  [ -x "$binary" ] || { echo "check-build-determinism: no binary $binary" >&2; exit 1; }
done

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# A grid of grasps: angles across and on the chart's edges (written as pi fractions and as
# decimals), ratios of both signs and zero, tg_ratio unknown, equal-force and otherwise.
awk 'BEGIN {
  print "name,psi1,psi2,ratio,tg_ratio"
  split("pi/2 3pi/4 pi 7pi/6 5pi/4 3pi/2 1.6 2.0 2.5 3.0 3.3 3.9 4.5 -pi/2", psi1, " ")
  split("-pi/2 -pi/4 0 pi/6 pi/4 pi/2 -1.4 -0.9 -0.3 0.2 0.7 1.2 1.5 3pi/2", psi2, " ")
  split("-3 -1 -0.75 -0.2 0 1e-17 0.2 0.5 0.7 1 3", ratio, " ")
  split("_ -0.5 -0.2 -0.8 -1e-9", tg, " ")
  n = 0
  for (a in psi1) for (b in psi2) for (c in ratio) for (d in tg) {
    t = tg[d] == "_" ? "" : tg[d]
    printf "g%d,%s,%s,%s,%s\n", n++, psi1[a], psi2[b], ratio[c], t
  }
}' > "$scratch/grid.csv"

# Writes what `binary` says about everything into one file per run; prints nothing.
run_all() {
  local binary=$1 out=$2
  mkdir -p "$out"
  local k=0
  run() {
    k=$((k + 1))
    "$binary" "$@" > "$out/$k.out" 2> "$out/$k.err" && echo 0 > "$out/$k.status" ||
      echo $? > "$out/$k.status"
  }
  for input in samples/* "$scratch/grid.csv"; do
    for format in csv jsonl json; do run classify --input "$input" --format "$format"; done
  done
  for input in tests/bad_inputs/*; do run classify --input "$input" --keep-going; done
  run classify --psi1 pi --psi2 -pi/4 --ratio -0.75 --tg-ratio -0.5
  run classify --psi1 3pi/4 --psi2 0 --ratio 0.5 --tg-ratio -0.5 --format json
  # The grid's output fed back as input: numbers must survive the round trip identically.
  "$binary" classify --input "$scratch/grid.csv" > "$scratch/round-trip.csv"
  run classify --input "$scratch/round-trip.csv"
}

reference=""
for index in "${!binaries[@]}"; do
  run_all "${binaries[$index]}" "$scratch/$index"
  if [ -z "$reference" ]; then
    reference=$index
  elif ! diff -r "$scratch/$reference" "$scratch/$index" > "$scratch/diff"; then
    echo "check-build-determinism: ${binaries[$index]} differs from ${binaries[$reference]}:" >&2
    head -n 20 "$scratch/diff" >&2
    exit 1
  fi
done
runs=$(find "$scratch/$reference" -name '*.status' | wc -l)
grid=$(($(wc -l < "$scratch/grid.csv") - 1))
echo "check-build-determinism: ${#binaries[@]} binaries agree byte for byte on $runs runs" \
     "($grid generated grasps)"
