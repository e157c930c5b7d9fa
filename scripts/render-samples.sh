#!/usr/bin/env bash
# Regenerates the sample figures: the paper's Fig. 3, Fig. 4 and Fig. 7, the chart of
# samples/paper-grasps.json, and the grasp diagram of each object of samples/objects.json,
# as PNG (the README's) and, with --all-formats, SVG and PDF too.
# Usage: scripts/render-samples.sh [--all-formats] [DIRECTORY]   (default docs/figures)
set -euo pipefail
cd "$(dirname "$0")/.."
formats=(png)
if [ "${1:-}" = "--all-formats" ]; then
  formats=(png svg pdf)
  shift
fi
out=${1:-docs/figures}
mkdir -p "$out"

cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j "$(nproc)" --target iglic > /dev/null
iglic=build/release/iglic

for format in "${formats[@]}"; do
  samples/fig3.sh "$iglic" "$out/fig3.$format"
  samples/fig4.sh "$iglic" "$out/fig4.$format"
  "$iglic" plot samples/fig7.json -o "$out/fig7.$format"
  "$iglic" plot samples/paper-grasps.json -o "$out/paper-grasps.$format"
  for object in block paper-example-16 paper-example-17 three-fingers-lift-clear \
      u-shape-concavity block-near-vertex; do
    "$iglic" draw samples/objects.json --object "$object" -o "$out/draw-$object.$format"
  done
done
ls -l "$out"
