#!/usr/bin/env bash
# Records everything one iglic binary says about a fixed set of inputs, one file per run
# (N.args, N.out, N.err, N.status and, for the drawing commands, N.png, N.svg or N.pdf), so that two
# binaries, or one binary before and after a change, can be compared byte for byte.
#
# The set: every sample and every bad-input corpus file, classified in every output format
# and plotted; a generated grid of 10,780 grasps across and on the chart's boundaries; the
# paper's figures and the bare chart in PNG, SVG and PDF; the grid's output read back; and,
# after all of those so that their runs keep their numbers, the objects: the sample
# analysed in every format and plotted, and the object corpus (tests/bad_inputs/objects/);
# then the sample objects' grasp diagrams; last, robust on the sample objects.
#
# Usage: scripts/record-outputs.sh IGLIC_BINARY OUTPUT_DIRECTORY
# Used by scripts/check-build-determinism.sh and by the golden test (tests/golden/).
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 IGLIC_BINARY OUTPUT_DIRECTORY" >&2; exit 1; }
binary=$(realpath "$1")
out=$2
cd "$(dirname "$0")/.."
mkdir -p "$out"
out=$(realpath "$out")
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
  for (a = 1; a <= 14; a++) for (b = 1; b <= 14; b++) for (c = 1; c <= 11; c++)
    for (d = 1; d <= 5; d++) {
      t = tg[d] == "_" ? "" : tg[d]
      printf "g%d,%s,%s,%s,%s\n", n++, psi1[a], psi2[b], ratio[c], t
    }
}' > "$scratch/grid.csv"
head -n 201 "$scratch/grid.csv" > "$scratch/grid-200.csv"

k=0
# Runs iglic with the given arguments; "@IMAGE" in them stands for this run's
# image file without its extension.
run() {
  k=$((k + 1))
  local arguments=()
  for argument in "$@"; do
    arguments+=("${argument//@IMAGE/$out/$k}")
  done
  printf '%s\n' "$@" | sed "s|$scratch|GENERATED|" > "$out/$k.args"
  SOURCE_DATE_EPOCH= "$binary" "${arguments[@]}" > "$out/$k.out" 2> "$out/$k.err" < /dev/null &&
    echo 0 > "$out/$k.status" || echo $? > "$out/$k.status"
}

# Inputs are named relative to the source tree, as messages quote them.
for input in samples/*.csv samples/*.json "$scratch/grid.csv"; do
  case $input in samples/objects*.json) continue ;; esac  # objects: analysed below
  for format in csv jsonl json text; do run classify --input "$input" --format "$format"; done
done
for input in tests/bad_inputs/*; do
  [ -f "$input" ] || continue  # tests/bad_inputs/objects/: analysed below
  run classify --input "$input"
  run classify --input "$input" --keep-going
  run classify --input "$input" --keep-going --format jsonl
  run plot "$input" --keep-going -o @IMAGE.svg
done
run classify --psi1 pi --psi2 -pi/4 --ratio -0.75 --tg-ratio -0.5
run classify --psi1 3pi/4 --psi2 0 --ratio 0.5 --tg-ratio -0.5 --format json
run classify --psi1 7pi/6 --psi2 pi/4 --ratio 0.7
run classify --psi1 1 --psi2 0 --ratio 0.2 --tg-ratio 0 --format csv
run classify --psi1 x --psi2 0 --ratio 0.2
# The grid's output fed back as input: numbers must survive the round trip identically.
"$binary" classify --input "$scratch/grid.csv" > "$scratch/round-trip.csv"
run classify --input "$scratch/round-trip.csv"

for format in png svg pdf; do
  run chart -o "@IMAGE.$format"
  run chart --ratio -0.6 --shade --title "Fig. 3" -o "@IMAGE.$format"
  run chart --ratios -2,-1,-0.6,0,0.6,1,2 --degrees -o "@IMAGE.$format"
  run plot "samples/fig7.json" -o "@IMAGE.$format"
  run plot "samples/paper-grasps.json" -o "@IMAGE.$format"
done
run plot "samples/paper-grasps.csv" -o @IMAGE.png --width 400 --height 900 --scale 2
run plot "$scratch/grid-200.csv" -o @IMAGE.png
run plot "$scratch/grid.csv" -o @IMAGE.png
run plot "$scratch/grid.csv" -o @IMAGE.svg
run plot "samples/fig7.json" --shade -o @IMAGE.png
run plot "samples/fig7.json" -o @IMAGE.png --title ""

# Objects.
for format in jsonl json csv text; do run analyze samples/objects.json --format "$format"; done
run plot samples/objects.json -o @IMAGE.svg
for input in tests/bad_inputs/objects/*; do
  run analyze "$input" --format jsonl
  run analyze "$input" --keep-going --format csv
done

# Drawings, after the objects so that their runs keep their numbers: each sample object's
# grasp diagram, the paper's examples in every format, a tall page, no panel, and a bad
# object (its message and status; no image).
for object in block paper-example-16 paper-example-17 three-fingers-lift-clear \
    u-shape-concavity block-near-vertex; do
  run draw samples/objects.json --object "$object" -o @IMAGE.png
done
for format in svg pdf; do
  run draw samples/objects.json --object paper-example-16 -o "@IMAGE.$format"
  run draw samples/objects.json --object three-fingers-lift-clear -o "@IMAGE.$format"
done
run draw samples/objects.json --object paper-example-17 -o @IMAGE.png --width 400 --height 900
run draw samples/objects.json --object u-shape-concavity --no-chart -o @IMAGE.png
run draw samples/objects.json -o @IMAGE.png
run draw tests/bad_inputs/objects/zero-length-edge.json -o @IMAGE.png

# Position errors, last so that the runs before keep their numbers: the sample objects in
# every format (the three-finger object refused with --keep-going), without errors, and
# a bad object; every build must give the same samples for the same seed.
for format in jsonl json csv text; do
  run robust samples/objects.json --sigma-pos 0.05 --sigma-angle 0.02 --sigma-cg 0.05 \
    --samples 20000 --seed 7 --keep-going --format "$format"
done
run robust samples/objects-block.json --sigma-pos 0 --sigma-angle 0 --sigma-cg 0 --samples 1000 \
  --format text
run robust tests/bad_inputs/objects/mixed.jsonl --sigma-pos 0.01 --sigma-angle 0.01 \
  --sigma-cg 0.01 --samples 1000

# Plans, last so that the runs before keep their numbers: the sample objects for every
# wanted outcome and ranking in every format, three fingers, the U's map in PNG, SVG and
# PDF, and the refusals (a second object with --map; bad objects).
for format in jsonl json csv text; do
  run plan samples/objects.json --want lift --resolution 80 --format "$format"
done
for want in break3 break4; do
  run plan samples/objects.json --want "$want" --resolution 80 --rank force --format jsonl
done
run plan samples/objects.jsonl --want lift-clear --fingers 3 --resolution 20 --format jsonl
for format in png svg pdf; do
  run plan samples/u-shape.json --want lift --resolution 120 --map "@IMAGE.$format"
done
run plan samples/objects.json --want lift --resolution 20 --map @IMAGE.png
run plan tests/bad_inputs/objects/mixed.jsonl --want lift --resolution 20 --keep-going
