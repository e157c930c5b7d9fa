#!/usr/bin/env bash
# Checks that iglic's results do not depend on the build type: every given iglic binary
# must produce the same bytes (standard output, standard error, exit status and images) on
# the runs of scripts/record-outputs.sh: the samples, the bad-input corpus and a generated
# grid of grasps that includes the chart's boundaries, in every output format.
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

# What each binary says about the samples, the bad-input corpus, a grid of grasps on and
# across the chart's boundaries and the figures: scripts/record-outputs.sh.
reference=""
for index in "${!binaries[@]}"; do
  scripts/record-outputs.sh "${binaries[$index]}" "$scratch/$index"
  if [ -z "$reference" ]; then
    reference=$index
  elif ! diff -r "$scratch/$reference" "$scratch/$index" > "$scratch/diff"; then
    echo "check-build-determinism: ${binaries[$index]} differs from ${binaries[$reference]}:" >&2
    head -n 20 "$scratch/diff" >&2
    exit 1
  fi
done
runs=$(find "$scratch/$reference" -name '*.status' | wc -l)
echo "check-build-determinism: ${#binaries[@]} binaries agree byte for byte on $runs runs"
