#!/usr/bin/env bash
# The golden test: iglic's output bytes on the set that scripts/record-outputs.sh runs
# (samples, bad-input corpus, the boundary grid, the figures in PNG, SVG and PDF) must hash
# to tests/golden/outputs.sha256, so that a change in output bytes is always deliberate.
#
# Usage: scripts/check-golden.sh IGLIC_BINARY            compare, and name the runs that differ
#        scripts/check-golden.sh IGLIC_BINARY --update   rewrite the hashes (a deliberate change:
#                                                        say why in the commit message)
# Image bytes also depend on the Cairo, pixman, FreeType and zlib builds of Debian 12: a
# new Debian release may change them without any change of iglic's.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 IGLIC_BINARY [--update]" >&2; exit 1; }
binary=$(realpath "$1")
cd "$(dirname "$0")/.."
golden=tests/golden/outputs.sha256
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

scripts/record-outputs.sh "$binary" "$scratch/outputs"
(cd "$scratch/outputs" && sha256sum -- * | sort -k 2 -V) > "$scratch/outputs.sha256"
if [ "${2:-}" = "--update" ]; then
  cp "$scratch/outputs.sha256" "$golden"
  echo "check-golden: wrote $(wc -l < "$golden") hashes to $golden"
  exit 0
fi
if diff -q "$golden" "$scratch/outputs.sha256" > /dev/null; then
  echo "check-golden: $(wc -l < "$golden") output files match $golden"
  exit 0
fi
echo "check-golden: output bytes differ from $golden in these runs:" >&2
diff "$golden" "$scratch/outputs.sha256" | awk '/^[<>]/ { print $3 }' | sort -u -V |
  while read -r file; do
    run=${file%%.*}
    printf '  %s: iglic %s\n' "$file" "$(tr '\n' ' ' < "$scratch/outputs/$run.args")" >&2
  done | head -n 40
echo "If the change is deliberate: scripts/check-golden.sh IGLIC_BINARY --update" >&2
exit 1
