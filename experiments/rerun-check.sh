#!/bin/bash
# Makes an output again from its sidecar alone, in another folder, and compares the bytes:
#
#   experiments/rerun-check.sh PROGRAM DATA_FILE NEW_DIR
#
# PROGRAM is the program the sidecar's "rerun:" line names (its path in the build), DATA_FILE an
# output of an earlier run, NEW_DIR an empty folder. The rerun line's --params (the sidecar) is
# replaced by a copy in NEW_DIR and its --data-dir and --fig-dir by NEW_DIR; every other word is
# run as written. Exit status 0 when NEW_DIR/<name of DATA_FILE> has the same bytes.
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: $0 PROGRAM DATA_FILE NEW_DIR" >&2; exit 2; }
program=$1 file=$2 new=$3
side="$file.params.toml"
line=$(sed -n 's/^# rerun: //p' "$side")
[ -n "$line" ] || { echo "$side: no rerun line" >&2; exit 1; }
rm -rf "$new" && mkdir -p "$new" && cp "$side" "$new/params.toml"
eval "words=($line)"  # the words as a shell splits them (the line is quoted for one)
args=()
for ((i = 1; i < ${#words[@]}; i++)); do
  case ${words[i]} in
    --params) args+=(--params "$new/params.toml"); i=$((i + 1)) ;;
    --data-dir | --fig-dir) args+=("${words[i]}" "$new"); i=$((i + 1)) ;;
    *) args+=("${words[i]}") ;;
  esac
done
"$program" "${args[@]}" >/dev/null
cmp "$file" "$new/$(basename "$file")"
echo "rerun from $side: the same bytes"
