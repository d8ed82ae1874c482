#!/bin/bash
# Every rerun line runs as printed and makes its file again, byte for byte:
#
#   tests/rerun-as-printed.sh BUILD_DIR WORK_DIR
#
# First every program writes its outputs, short (--quick, a 0.5 s walk), into WORK_DIR/made with
# relative paths, as a user would from a project folder. Then for each file that has a rerun
# line (a data file's sidecar FILE.params.toml, or a file carrying its own header, such as a
# ladder's rung file) the line is run as printed, in an empty folder that holds only what it
# reads: the --params file it names and the files and folders after the input flags below (for
# --replay, the record beside its --params sidecar). The file made there must have the first run's bytes;
# a file with its own header and every sidecar may differ only in its "# command:" line (how it
# was run this time). A sidecar without a rerun line fails, and so does a program of the list
# none of whose outputs was checked. The programs are found on PATH: BUILD_DIR and
# BUILD_DIR/experiments.
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BUILD_DIR WORK_DIR" >&2; exit 2; }
build=$(cd "$1" && pwd) work=$2
export PATH="$build:$build/experiments:$PATH"
rm -rf "$work" && mkdir -p "$work/made" && work=$(cd "$work" && pwd)
made=$work/made
cd "$made" || exit 2

# 1. the outputs, each program's as a user makes them
run() {
  echo "+ $*" >>"$work/made.log"
  "$@" >>"$work/made.log" 2>&1 || { echo "FAILED to make: $*" >&2; tail -5 "$work/made.log" >&2; exit 1; }
}
run cpgwalk walk --duration 0.5 --out runs/walk.csv --summary runs/walk-summary.json \
  --samples runs/walk-samples.csv
run cpgwalk walk --duration 0.2 --log-every 0.01 --set cpg.u0=4.5 --out runs/walk-u0.csv
run cpgwalk cpg --duration 1 --out runs/cpg.csv
run cpgwalk cpg --duration 3 --set cpg.beta=2.4 --stepper dopri5 --out runs/cpg-dopri5.csv
run cpgwalk exercise 1 --set cpg.u0=4.5 --reference exercises/reference-1.toml
run cpgwalk exercise 4 --student alice --reference exercises/alice-4.toml
for program in cpg_oscillation_region cpg_period_amplitude cpg_time_constants limit_sweep \
  search_walk stability walk_variants; do
  run "$program" --quick --data-dir data --fig-dir figures
done
run analysis_maps --quick --map kh-kk --data-dir data --fig-dir figures
run ladder --quick --starts 2 --rung-dir rungs --data-dir data --fig-dir figures
run ladder_claims --quick --rung-dir rungs --data-dir data --fig-dir figures
run cpgwalk walk --duration 4 --quiet --out data/walk.csv --summary data/walk-summary.json \
  --samples data/walk-samples.csv
run paper_figures --quick --figure 10 --data-dir data --fig-dir figures
run claims --quick --walk data/walk.csv --walk-summary data/walk-summary.json \
  --walk-samples data/walk-samples.csv --variants data/walk-variants.json \
  --cpg-summary data/cpg-time-constants-summary.csv --report-dir paper --data-dir data \
  --fig-dir figures

# the flags whose value is a file (or, --rung-dir, a folder) the program reads
input_flags=" --params --walk --walk-summary --walk-samples --variants --cpg-summary --record
  --population --merge --check --rung-dir "

# 2. every file with a rerun line, rerun in a folder of its own
checked=0 failed=0
declare -A checked_programs
compare() {  # FIRST AGAIN: the same bytes but the "# command:" line
  cmp -s <(grep -v '^# command: ' "$1") <(grep -v '^# command: ' "$2")
}
while IFS= read -r file; do
  case $file in
    *.params.toml) continue ;;
  esac
  if [ -f "$file.params.toml" ]; then
    side=$file.params.toml own=0
  elif head -5 "$file" 2>/dev/null | grep -q '^# rerun: '; then
    side=$file own=1
  else
    continue
  fi
  line=$(sed -n 's/^# rerun: //p' "$side" | head -1)
  if [ -z "$line" ]; then
    echo "FAIL $file: $side has no rerun line"
    failed=$((failed + 1))
    continue
  fi
  eval "words=($line)"
  if [[ " ${words[*]} " == *" --set "* ]] || { [ $own = 0 ] && ! grep -qxF "# output: ${file##*/}" "$side"; }; then
    echo "FAIL $file: its rerun line holds --set, or its sidecar does not name it: $line"
    failed=$((failed + 1))
    continue
  fi
  new=$work/rerun/$checked
  mkdir -p "$new"
  for ((i = 1; i < ${#words[@]}; i++)); do
    if [[ $input_flags == *" ${words[i]} "* ]] && [ -e "${words[i + 1]:-}" ]; then
      mkdir -p "$new/$(dirname "${words[i + 1]}")"
      cp -r "${words[i + 1]}" "$new/${words[i + 1]}"
      if [ "${words[i]}" = --params ] && [[ " ${words[*]} " == *" --replay "* ]]; then
        record=${words[i + 1]%.params.toml}
        [ -f "$record" ] && cp "$record" "$new/$record"
      fi
    fi
  done
  rm -f "$new/$file"  # never the file to be made
  if ! (cd "$new" && eval "$line") >"$new.log" 2>&1; then
    echo "FAIL $file: its rerun line failed: $line"
    tail -3 "$new.log"
    failed=$((failed + 1))
  elif [ ! -f "$new/$file" ]; then
    echo "FAIL $file: its rerun line did not make it: $line"
    failed=$((failed + 1))
  elif ! if [ $own = 1 ]; then compare "$file" "$new/$file"; else cmp -s "$file" "$new/$file"; fi; then
    echo "FAIL $file: the rerun made other bytes ($new/$file): $line"
    failed=$((failed + 1))
  elif [ $own = 0 ] && ! compare "$side" "$new/$side"; then
    echo "FAIL $file: the rerun's sidecar differs beyond its command line ($new/$side)"
    diff "$side" "$new/$side" | head -6
    failed=$((failed + 1))
  else
    echo "ok   $file (${words[0]})"
    checked_programs[${words[0]}]=1
  fi
  checked=$((checked + 1))
done < <(find . -type f ! -name '*.log' | sed 's|^\./||' | LC_ALL=C sort)

for program in cpgwalk cpg_oscillation_region cpg_period_amplitude cpg_time_constants \
  limit_sweep search_walk stability walk_variants analysis_maps ladder ladder_claims \
  paper_figures claims; do
  if [ -z "${checked_programs[$program]:-}" ]; then
    echo "FAIL $program: no output of it was rerun"
    failed=$((failed + 1))
  fi
done
echo "$checked files rerun from their rerun lines, $failed failed"
[ $failed -eq 0 ]
