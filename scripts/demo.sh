#!/usr/bin/env bash
# Builds iglic and runs its main job on the shipped samples: the chart of the paper's
# worked examples and one grasp for each outcome (iglic.png), the two examples explained
# step by step, and every sample grasp classified.
# Installs missing Debian packages first (as root). Usage: scripts/demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j "$(nproc)" --target iglic
iglic=build/release/iglic

echo "== iglic plot samples/paper-grasps.json -o iglic.png"
"$iglic" plot samples/paper-grasps.json -o iglic.png
echo "wrote iglic.png"
echo
echo "== Example (16), P1 of Fig. 7"
"$iglic" classify --psi1 pi --psi2 -pi/4 --ratio -0.75 --tg-ratio -0.5
echo
echo "== Example (17), P2 of Fig. 7"
"$iglic" classify --psi1 7pi/6 --psi2 pi/4 --ratio 0.7 --tg-ratio -0.5
echo
echo "== samples/paper-grasps.csv"
"$iglic" classify --input samples/paper-grasps.csv
