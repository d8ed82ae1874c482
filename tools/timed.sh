#!/bin/sh
# Run a command and, when it succeeds and takes at least MIN seconds, append its wall time to the
# timings log (build/timings.csv, not committed; `make timings` puts the last of each target
# into data/timings.csv and README's table of how long things take).
#
#   tools/timed.sh LOG TARGET MIN COMMAND [ARG ...]
#
# A line of LOG: target,wall_s,date (UTC),machine (cores, CPU model, load average at the start,
# then TIMED_NOTE from the environment when set, e.g. which Simbody ran).
# The command's exit status is passed on.
set -u
log=${1:?usage: tools/timed.sh LOG TARGET MIN COMMAND...}
target=${2:?usage: tools/timed.sh LOG TARGET MIN COMMAND...}
min=${3:?usage: tools/timed.sh LOG TARGET MIN COMMAND...}
shift 3
[ $# -gt 0 ] || { echo "timed.sh: no command" >&2; exit 2; }
cpu=$(sed -n 's/^model name[[:space:]]*:[[:space:]]*//p' /proc/cpuinfo 2>/dev/null | head -n 1 | tr -d ',')
load=$(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo "?")
machine="$(nproc) cores ${cpu:-unknown CPU} load $load$(echo "${TIMED_NOTE:-}" | tr -d ',')"
start=$(date +%s.%N)
"$@"
status=$?
end=$(date +%s.%N)
if [ "$status" -eq 0 ]; then
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.0f", b - a }')
  if [ "$wall" -ge "$min" ]; then
    mkdir -p "$(dirname "$log")"
    printf '%s,%s,%s,%s\n' "$target" "$wall" "$(date -u +%Y-%m-%d)" "$machine" >>"$log"
  fi
fi
exit "$status"
