#!/bin/sh
# The Makefile against the programs' lists, through make's dry run with the build's lists:
#
#   makefile-check.sh SOURCE_DIR BUILD_DIR
#
# every figure of `paper_figures --list` has a rule for its output file that runs
# `paper_figures --figure ID` and simulates the main walk first exactly when the list marks the
# figure "walk"; `make figure-files` (what `make figures` makes) runs every figure once and no
# other; `make analysis` runs every map of `analysis_maps --list` once, in its order, and no
# other; `make test` and `make figures` both run the install step of `make deps` (as root) before
# they build, so that either is the first command on a fresh machine. Prints the first difference
# and exits 1.
set -eu
src=$1
build=$2
# a make of its own: not the jobserver or flags of a make that runs ctest
unset MAKEFLAGS MFLAGS MAKELEVEL
dry() { make -s -C "$src" -n -B BUILD="$build" "$@"; }
fail() {
  echo "makefile-check: $*" >&2
  exit 1
}

figures=$("$build/experiments/paper_figures" --list)
[ -n "$figures" ] || fail "paper_figures --list printed nothing"
echo "$figures" | while read -r id out walk; do
  cmds=$(dry "$out") || fail "make -n $out failed"
  echo "$cmds" | grep -q -- "/paper_figures .*--figure $id\$" ||
    fail "the Makefile's rule for $out does not run paper_figures --figure $id"
  if echo "$cmds" | grep -q -- "/cpgwalk walk "; then reads=walk; else reads=""; fi
  [ "$reads" = "$walk" ] ||
    fail "$out: the list says '${walk:-no walk}', the Makefile's rule '${reads:-no walk}'"
done

made=$(dry figure-files | sed -n 's/.*\/paper_figures .*--figure \([^ ]*\)$/\1/p')
listed=$(echo "$figures" | cut -d' ' -f1)
[ "$(echo "$made" | sort)" = "$(echo "$listed" | sort)" ] ||
  fail "make figure-files runs --figure $(echo $made), the list has $(echo $listed)"

# make analysis: its second make, which runs the maps (its rules are those of the Simbody build
# the long runs use; LONG_SIMBODY as SIMBODY names them whether or not a source build is there)
run=$(dry LONG_SIMBODY=package SIMBODY=package analysis-maps | sed -n 's/.*\/analysis_maps .*--map \([^ ]*\).*/\1/p')
maps=$("$build/experiments/analysis_maps" --list)
[ -n "$maps" ] || fail "analysis_maps --list printed nothing"
[ "$run" = "$maps" ] || fail "make analysis runs the maps $(echo $run), the list has $(echo $maps)"
# the two commands of README's "Two commands": the install step of make deps, before the build
for goal in test figures; do
  steps=$(dry "$goal") || fail "make -n $goal failed"
  echo "$steps" | grep -q -- "apt-get install -y -q --no-install-recommends" ||
    fail "make $goal does not run make deps' install step (a fresh machine's first command)"
  [ "$(echo "$steps" | grep -n -m1 -- "apt-get install -y -q" | cut -d: -f1)" -lt \
    "$(echo "$steps" | grep -n -m1 -E -- "cmake (-S|--build)" | cut -d: -f1)" ] ||
    fail "make $goal builds before it installs the packages"
done
echo "makefile-check: $(echo "$listed" | wc -l) figures and $(echo "$maps" | wc -l) maps as listed"
