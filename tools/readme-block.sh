#!/bin/sh
# README's generated blocks, one syntax for all: the lines between "<!-- NAME:begin (generated
# by ...) -->" and "<!-- NAME:end -->" replaced by the file BODY (the programs' blocks, claims
# and push-table, are written by calcTextWithBlock in the same syntax). Exit 2, README unchanged,
# when it has no such block.
#
#   tools/readme-block.sh README NAME BODY
set -eu
readme=${1:?usage: tools/readme-block.sh README NAME BODY}
name=${2:?usage: tools/readme-block.sh README NAME BODY}
body=${3:?usage: tools/readme-block.sh README NAME BODY}
grep -q "^<!-- $name:begin" "$readme" && grep -q "^<!-- $name:end -->\$" "$readme" ||
  { echo "$readme: no <!-- $name:begin ... --> ... <!-- $name:end --> block" >&2; exit 2; }
awk -v name="$name" -v body="$body" '
  index($0, "<!-- " name ":begin") == 1 { print; while ((getline line < body) > 0) print line; skip = 1; next }
  $0 == "<!-- " name ":end -->" { skip = 0 }
  !skip { print }' "$readme" >"$readme.tmp"
mv "$readme.tmp" "$readme"
