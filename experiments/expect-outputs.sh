#!/bin/bash
# Runs an experiment and checks what it says it made:
#
#   experiments/expect-outputs.sh [--expect REGEX]... -- PROGRAM ARGS...
#
# Passes when PROGRAM exits 0, prints at least one "wrote FILE.csv (N rows)" (or "N cells", a
# map's) line, every CSV so
# named holds N rows after its header (the last line naming a file counts: a record rewritten
# as a search goes on), every "figure FILE" exists and is a PNG (or a GIF, or a PDF), and the
# output matches every REGEX (extended, grep -E).
set -o pipefail
expects=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do
  case $1 in
    --expect) expects+=("$2"); shift 2 ;;
    *) echo "usage: $0 [--expect REGEX]... -- PROGRAM ARGS..." >&2; exit 2 ;;
  esac
done
[ "${1:-}" = -- ] && shift
[ $# -gt 0 ] || { echo "usage: $0 [--expect REGEX]... -- PROGRAM ARGS..." >&2; exit 2; }
out=$("$@" 2>&1)
status=$?
printf '%s\n' "$out"
fail() { echo "expect-outputs: $*" >&2; exit 1; }
[ $status -eq 0 ] || fail "$1 exited with status $status"
declare -A rows
while IFS=$'\t' read -r file n; do rows[$file]=$n; done < <(
  printf '%s\n' "$out" | sed -n 's/^\[[a-z_]*\] wrote \(.*\.csv\) (\([0-9]*\) \(rows\|cells\))$/\1\t\2/p')
[ ${#rows[@]} -gt 0 ] || fail "no 'wrote FILE.csv (N rows)' (or cells) line"
for file in "${!rows[@]}"; do
  [ -f "$file" ] || fail "$file: said written, not there"
  have=$(($(grep -vc '^#' "$file") - 1))
  [ "$have" -eq "${rows[$file]}" ] || fail "$file: ${rows[$file]} rows said, $have there"
done
while IFS= read -r fig; do
  [ -s "$fig" ] || fail "$fig: said drawn, not there"
  head -c 4 "$fig" | grep -qaE $'^(\x89PNG|GIF8|%PDF)' || fail "$fig: not a PNG, GIF or PDF"
done < <(printf '%s\n' "$out" | sed -n 's/^\[[a-z_]*\] figure \(.*\)$/\1/p')
for re in "${expects[@]}"; do
  printf '%s\n' "$out" | grep -qE -- "$re" || fail "no line matches '$re'"
done
echo "expect-outputs: ${#rows[@]} CSV files hold the rows they were said to"
