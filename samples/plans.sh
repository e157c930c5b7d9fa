#!/usr/bin/env bash
# Plans for the sample objects: the best two-finger grasps of each for every mode of
# liftoff, the three-finger grasps that lift the chamfered sample clear, and the
# liftability map of the U-shaped object, whose best grasps keep out of its notch.
# Usage: samples/plans.sh IGLIC OUT_DIRECTORY
set -euo pipefail
iglic=$1
out=$2
here=$(dirname "$0")
mkdir -p "$out"
for want in break3 break4 lift; do
  "$iglic" plan "$here/objects.json" --want "$want" --format text -o "$out/plans-$want.txt"
done
"$iglic" plan "$here/objects.jsonl" --want lift-clear --fingers 3 --format text \
  -o "$out/plans-lift-clear.txt"
"$iglic" plan "$here/u-shape.json" --want lift --format text --map "$out/u-shape-map.png" \
  -o "$out/u-shape-plan.txt"
