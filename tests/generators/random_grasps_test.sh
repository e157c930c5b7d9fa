#!/usr/bin/env bash
# scripts/random-grasps.sh writes valid grasps: the timing scripts and the examples pipe its
# rows into classify, which must accept every one of them (exit status 0), so that a run
# measures or shows the chart, not the handling of bad records.
#
# 1. A few thousand rows of its fixed seed classify with exit status 0, one result a row.
# 2. Every tg_ratio lies strictly between -1 and 0 (docs/model.md, inequality (7)).
# 3. At both ends of awk's rand(), [0, 1), every row is still valid: run with an awk whose
#    rand() is 0, then just below 1. Negating rand() wrote tg_ratio -0 at its low end.
# 4. With a RATIO, every row has that ratio and the same angles and tg_ratio as without.
# 5. A count that is not a whole number, or a ratio that is not a number, is refused with
#    exit status 1, the reason and the usage on standard error and nothing on standard
#    output, and promptly: awk compared a count of "x" as a string and never ended.
#
# Usage: tests/generators/random_grasps_test.sh IGLIC_BINARY
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 IGLIC_BINARY" >&2; exit 1; }
iglic=$(realpath "$1")
generator=$(realpath "$(dirname "$0")/../../scripts/random-grasps.sh")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0
fail() { echo "random-grasps: $*" >&2; failures=$((failures + 1)); }

# classify_rows CSV: classify's exit status on CSV in $status, its output in
# $scratch/results.csv and its messages in $scratch/stderr.
classify_rows() {
  status=0
  "$iglic" classify --input "$1" --format csv > "$scratch/results.csv" 2> "$scratch/stderr" ||
    status=$?
}

rows=5000
"$generator" "$rows" > "$scratch/grasps.csv"
classify_rows "$scratch/grasps.csv"
if [ "$status" -eq 0 ]; then
  results=$(($(wc -l < "$scratch/results.csv") - 1))
  [ "$results" -eq "$rows" ] || fail "$rows rows gave $results results"
else
  fail "classify of $rows rows exited with status $status: $(head -n 3 "$scratch/stderr")"
fi
outside=$(awk -F, 'NR > 1 && !($4 > -1 && $4 < 0) { print NR ": " $4 }' "$scratch/grasps.csv")
[ -z "$outside" ] || fail "tg_ratio outside (-1, 0) on lines: $(head -n 3 <<< "$outside")"

# 4.
"$generator" 200 -0.6 > "$scratch/one-ratio.csv"
"$generator" 200 > "$scratch/any-ratio.csv"
other=$(awk -F, 'NR > 1 && $3 + 0 != -0.6 { print NR }' "$scratch/one-ratio.csv")
[ -z "$other" ] || fail "with RATIO -0.6, lines $(head -n 3 <<< "$other") have another ratio"
[ "$(cut -d, -f1,2,4 "$scratch/one-ratio.csv")" = "$(cut -d, -f1,2,4 "$scratch/any-ratio.csv")" ] ||
  fail "RATIO changed the angles or tg_ratio"

# 5.
usage="usage: scripts/random-grasps.sh N [RATIO] (N a whole number, RATIO a number)"
refusals=(
  'x|random-grasps.sh: N: "x" is not a whole number'
  '1.5|random-grasps.sh: N: "1.5" is not a whole number'
  '-3|random-grasps.sh: N: "-3" is not a whole number'
  '2 abc|random-grasps.sh: RATIO: "abc" is not a number'
  '2 0.5x|random-grasps.sh: RATIO: "0.5x" is not a number'
  '|random-grasps.sh: give a count N and at most a RATIO'
  '2 0.5 7|random-grasps.sh: give a count N and at most a RATIO'
)
for refusal in "${refusals[@]}"; do
  read -r -a arguments <<< "${refusal%%|*}"
  status=0
  timeout 10 "$generator" "${arguments[@]}" > "$scratch/out" 2> "$scratch/err" || status=$?
  expected="${refusal#*|}"$'\n'"$usage"
  [ "$status" -eq 1 ] || fail "arguments \"${refusal%%|*}\" exited with status $status, not 1"
  [ "$(cat "$scratch/err")" = "$expected" ] ||
    fail "arguments \"${refusal%%|*}\" said: $(cat "$scratch/err")"
  [ ! -s "$scratch/out" ] || fail "arguments \"${refusal%%|*}\" wrote to standard output"
done
for accepted in "3 -0.6" "3 +2" "3 .5" "3 1e-3" "0"; do
  read -r -a arguments <<< "$accepted"
  "$generator" "${arguments[@]}" > /dev/null 2> "$scratch/err" ||
    fail "arguments \"$accepted\" were refused: $(cat "$scratch/err")"
done

# An awk whose rand() always returns one value, in a directory put first on PATH.
real_awk=$(command -v awk)
for value in 0 0.99999999999999989; do
  mkdir -p "$scratch/awk-$value"
  cat > "$scratch/awk-$value/awk" <<WRAPPER
#!/usr/bin/env bash
arguments=()
for argument in "\$@"; do arguments+=("\${argument//rand()/$value}"); done
exec "$real_awk" "\${arguments[@]}"
WRAPPER
  chmod +x "$scratch/awk-$value/awk"
  PATH="$scratch/awk-$value:$PATH" "$generator" 3 > "$scratch/end.csv"
  classify_rows "$scratch/end.csv"
  [ "$status" -eq 0 ] ||
    fail "with rand() = $value, classify exited with status $status: $(head -n 1 "$scratch/stderr")"
done

if [ "$failures" -gt 0 ]; then exit 1; fi
echo "random-grasps: $rows rows and both ends of rand() classify with exit status 0; bad" \
  "arguments are refused"
