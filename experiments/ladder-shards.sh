#!/bin/sh
# The ladder's search split over shards, rung by rung, as a cluster would run it:
#
#   experiments/ladder-shards.sh LADDER SHARDS DATA_DIR FIG_DIR [ladder flags...]
#
# LADDER is the ladder program (build/experiments/ladder), SHARDS the number of shards per rung.
# For each rung R: `ladder --rung R --shard i/SHARDS` for every i (here one after the other; on
# a cluster one job each, e.g. a Slurm array per rung, or `parallel` over i), then
# `ladder --rung R --merge` of the parts, which rewrites every output as one run would and says
# whether a rung R + 1 follows. The data files are then the same bytes as one `ladder` run with
# the same flags (ctest experiment.ladder.shards checks it with --quick).
set -eu
[ $# -ge 4 ] || { echo "usage: $0 LADDER SHARDS DATA_DIR FIG_DIR [ladder flags...]" >&2; exit 2; }
ladder=$1 shards=$2 data=$3 figs=$4
shift 4
rung=0
while :; do
  parts=
  i=0
  while [ "$i" -lt "$shards" ]; do
    "$ladder" "$@" --data-dir "$data" --fig-dir "$figs" --rung "$rung" --shard "$i/$shards"
    parts="$parts $data/ladder/ladder-search.rung-$rung.part-$i-of-$shards.csv"
    i=$((i + 1))
  done
  # shellcheck disable=SC2086
  out=$("$ladder" "$@" --data-dir "$data" --fig-dir "$figs" --rung "$rung" --merge $parts)
  echo "$out"
  case "$out" in
    *"the ladder is complete"*) break ;;
  esac
  rung=$((rung + 1))
done
