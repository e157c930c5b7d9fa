#!/usr/bin/env bash
# Regenerates the pictures of docs/gallery.md: runs every command of its code blocks (the
# lines that start with iglic or scripts/, with the built iglic first on PATH), then makes
# the greyscale copies that the gallery shows beside their colour originals.
# Usage: scripts/render-gallery.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j "$(nproc)" --target iglic > /dev/null
export PATH="$PWD/build/release:$PATH"
mkdir -p docs/figures/gallery
sed -n 's/^    \(\(iglic\|scripts\/\).*\)$/\1/p' docs/gallery.md | while IFS= read -r command; do
  echo "$command"
  bash -c "$command"
done
for picture in dots-5000 paper-grasps; do
  scripts/greyscale-png.py "docs/figures/gallery/$picture.png" \
    "docs/figures/gallery/$picture-grey.png"
done
ls -l docs/figures/gallery
