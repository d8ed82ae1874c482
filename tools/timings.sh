#!/bin/sh
# `make timings`: the measured wall times of the long make targets, kept in one table.
#
#   tools/timings.sh TABLE LOG README
#
# TABLE (data/timings.csv, committed) keeps one row per target: target,wall_s,date,machine. The
# last line of each target in LOG (build/timings.csv, appended by tools/timed.sh as the
# targets run) replaces that target's row; then README's block "timings"
# (tools/readme-block.sh) is rewritten from TABLE. Every other text of the package points to
# that section instead of stating a time.
set -eu
table=${1:?usage: tools/timings.sh TABLE LOG README}
log=${2:?usage: tools/timings.sh TABLE LOG README}
readme=${3:?usage: tools/timings.sh TABLE LOG README}
[ -f "$table" ] || { echo "timings: $table: no such table" >&2; exit 2; }

# what each target's time measures, in the table's order (the only place that says so)
order='build|make build with no program built yet: compile everything (the configure step aside)
test|make test: every ctest (the build already there)
test-sanitize|make test-sanitize: the fast tests under ASan + UBSan (its build aside)
figures|make figures, its last run that regenerated outputs for a minute or more (the build aside)
solutions|make solutions: the nine exercises computed afresh
analysis|make analysis: the stability analysis and every map (the build aside)
search|make search: the seeded search behind the chosen values
ladder-search|make ladder, its first part: the CMA-ES search of every rung
ladder-claims|make ladder, its second part: every claim at every rung and over the populations
simbody-release|make simbody-release: Simbody built from Debian source twice, around the walk'"'"'s profile (beside other builds on that day)'

tmp=$(mktemp)
trap 'rm -f "$tmp" "$tmp.md" "$tmp.block"' EXIT
[ -f "$log" ] || log=/dev/null
# the table's rows, each replaced by the last line of its target in the log
awk -F, -v order="$order" '
  BEGIN { n = split(order, lines, "\n"); for (i = 1; i <= n; ++i) { split(lines[i], f, "|"); known[f[1]] = 1 } }
  FILENAME == ARGV[1] && FNR == 1 { next }
  { if (!($1 in known) || NF != 4) {
      printf "timings: %s:%d: not a line of a known target: %s\n", FILENAME, FNR, $0 > "/dev/stderr"; exit 2 }
    row[$1] = $0 }
  END {
    print "target,wall_s,date,machine"
    for (i = 1; i <= n; ++i) { split(lines[i], f, "|"); if (f[1] in row) print row[f[1]] }
  }' "$table" "$log" >"$tmp"
# the README section
awk -F, -v order="$order" '
  BEGIN { n = split(order, lines, "\n")
          for (i = 1; i <= n; ++i) { split(lines[i], f, "|"); what[f[1]] = f[2] } }
  NR > 1 {
    s = $2 + 0
    if (s < 90) t = sprintf("%d s", s); else if (s < 5400) t = sprintf("%d min", int(s / 60 + 0.5));
    else t = sprintf("%.1f h", s / 3600)
    printf "| `%s` | %s | %s | %s, %s |\n", $1, what[$1], t, $3, $4
  }' "$tmp" >"$tmp.md"
{
  echo "| target | what is timed | wall time | measured (date, machine) |"
  echo "| --- | --- | --- | --- |"
  cat "$tmp.md"
} >"$tmp.block"
"$(dirname "$0")/readme-block.sh" "$readme" timings "$tmp.block"
cmp -s "$tmp" "$table" || cp "$tmp" "$table"
echo "timings: $(($(wc -l <"$table") - 1)) targets in $table and $readme"
