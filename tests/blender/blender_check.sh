#!/usr/bin/env bash
# Imports the app's export (written by paint_bandage_export.sh) in Blender headless and checks the
# shape-key names and displacements against what sculptkit-cli info reads from the same file.
# Usage: blender_check.sh BLENDER SCULPTKIT_CLI EXPORT.glb
set -euo pipefail
BLENDER=$1
CLI=$2
FILE=$3
[ -s "$FILE" ] || { echo "FAIL: no export at $FILE (run gui_paint_bandage_export first)" >&2; exit 1; }
# info lines "  NAME  max displacement VALUE" → NAME=VALUE
mapfile -t sculpts < <("$CLI" info "$FILE" | awk '$1 != "" && $2 == "max" && $3 == "displacement" { print $1 "=" $4 }')
[ "${#sculpts[@]}" -gt 0 ] || { echo "FAIL: sculptkit-cli info lists no sculpts in $FILE" >&2; exit 1; }
printf 'expected: %s\n' "${sculpts[@]}"
"$BLENDER" -b --factory-startup --python-exit-code 1 --python "$(dirname "$0")/blender_check.py" -- "$FILE" "${sculpts[@]}"
