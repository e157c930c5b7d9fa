#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, AddressSanitizer + UndefinedBehaviorSanitizer) and
# runs each for SECONDS seconds from its seed corpus in tests/fuzz/corpus/<target>/, then
# prints how many inputs each executed. Stops at the first crash, leak, hang or sanitizer
# report, leaving the reproducing input as build/fuzz/crashes/<target>-crash-* (replay:
# build/fuzz/tests/fuzz/<target> FILE).
# Usage: scripts/fuzz.sh [SECONDS]   (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=build/fuzz
targets=(fuzz_number_text fuzz_csv_reader fuzz_jsonl_reader fuzz_json_reader fuzz_object_reader)

CC=clang CXX=clang++ cmake -S . -B "$build" -DIGLIC_FUZZ=ON -DIGLIC_BUILD_TESTS=OFF \
  -DIGLIC_WARNINGS_AS_ERRORS=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" > /dev/null  # -O1 -g without NDEBUG: asserts on
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"

mkdir -p "$build/crashes"
status=0
summary=()
for target in "${targets[@]}"; do
  # New inputs go to a scratch corpus, so the committed seeds stay small and reviewed.
  work="$build/corpus/$target"
  mkdir -p "$work"
  log="$build/$target.log"
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
      "$build/tests/fuzz/$target" "$work" "tests/fuzz/corpus/$target" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -artifact_prefix="$build/crashes/$target-" -print_final_stats=1 > "$log" 2>&1; then
    result=ok
  else
    result=FAILED
    status=1
    tail -n 40 "$log" >&2
  fi
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  summary+=("$(printf '%-20s %10s executions in %ss  %s' "$target" "${executions:-?}" \
    "$seconds" "$result")")
done
printf '%s\n' "${summary[@]}"
exit "$status"
