#!/bin/sh
# `make bench`, its end: README's speed table from the bench runs.
#
#   tools/bench-table.sh TABLE LOG README
#
# LOG (build/bench.csv, not committed) gets one row per bench_walk run; the last row of each
# build (Debian's package, the source build) replaces that build's row of TABLE
# (data/bench.csv, committed), and README's block "bench" (tools/readme-block.sh) is rewritten
# from TABLE, with the date and machine of each row.
set -eu
table=${1:?usage: tools/bench-table.sh TABLE LOG README}
log=${2:?usage: tools/bench-table.sh TABLE LOG README}
readme=${3:?usage: tools/bench-table.sh TABLE LOG README}
header='build,rtf_best,rtf_median,sample_us,position_us,velocity_us,dynamics_us,acceleration_us,project_us,force_us,floor_us,floor_rtf,walk_over_floor,date,machine,simbody'
for f in "$table" "$log"; do
  [ -f "$f" ] || continue
  [ "$(head -n 1 "$f")" = "$header" ] ||
    { echo "bench-table: $f: its first line is not the header $header" >&2; exit 2; }
done

tmp=$(mktemp)
trap 'rm -f "$tmp" "$tmp.md" "$tmp.block"' EXIT
[ -f "$table" ] || echo "$header" >"$table"
[ -f "$log" ] || log=/dev/null
awk -F, -v header="$header" '
  FNR == 1 { next }
  { if (NF != 16 || ($1 != "package" && $1 != "source")) {
      printf "bench-table: %s:%d: not a bench row: %s\n", FILENAME, FNR, $0 > "/dev/stderr"; exit 2 }
    row[$1] = $0 }
  END { print header; if ("package" in row) print row["package"]; if ("source" in row) print row["source"] }
' "$table" "$log" >"$tmp"
awk -F, 'NR > 1 {
    name = $1 == "package" ? "Debian'"'"'s package (no `NDEBUG`)" : "source build (`make simbody-release`)"
    printf "| %s | %.1fx (median of five %.1fx) | %.2f us | %.2f / %.2f / %.2f / %.2f us | %.2f us (custom force %.2f) | %.2f us: %.1fx | %.2f | %s, %s |\n",
      name, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15
  }' "$tmp" >"$tmp.md"
{
  echo "| Simbody 3.7 | 60 s walk, whole process (best of five) | one sample in the walk | Simbody: Position / Velocity / Dynamics / Acceleration | the project's own code | floor: one realize | walk / floor | measured |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
  cat "$tmp.md"
} >"$tmp.block"
"$(dirname "$0")/readme-block.sh" "$readme" bench "$tmp.block"
cp "$tmp" "$table"
