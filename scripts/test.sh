#!/usr/bin/env bash
# Builds iglic and runs the whole test suite twice: a Release build with warnings as errors,
# and a build with AddressSanitizer and UndefinedBehaviorSanitizer; then checks that both
# give the same output bytes, and runs each fuzz target briefly (IGLIC_FUZZ_SECONDS, 10).
# Installs missing Debian packages first (as root). Usage: scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
jobs=$(nproc)

run_suite() {
  local directory=$1; shift
  cmake -S . -B "$directory" -DIGLIC_WARNINGS_AS_ERRORS=ON "$@" > /dev/null
  cmake --build "$directory" -j "$jobs"
  ctest --test-dir "$directory" -j "$jobs" --output-on-failure
}

echo "== Release build"
run_suite build/release -DCMAKE_BUILD_TYPE=Release
echo "== AddressSanitizer + UndefinedBehaviorSanitizer build"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  run_suite build/sanitize -DCMAKE_BUILD_TYPE=Debug -DIGLIC_SANITIZE=ON
echo "== Same output bytes from the Release and the sanitizer build"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  scripts/check-build-determinism.sh build/release/iglic build/sanitize/iglic
echo "== Fuzz targets, ${IGLIC_FUZZ_SECONDS:=10} s each (clang, libFuzzer)"
scripts/fuzz.sh "$IGLIC_FUZZ_SECONDS"
