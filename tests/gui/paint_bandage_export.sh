#!/usr/bin/env bash
# A person's session in the real window under Xvfb: paint a stroke over the elbow of the sample
# arm with the mouse, press B (Bandage), check the elbow changed on screen while the shoulder did
# not and the app reported the solve, press Enter (Apply), export with Ctrl+E, check the export
# with sculptkit-cli info, then quit with Ctrl+Q (no unsaved changes after the export).
# Usage: paint_bandage_export.sh SCULPTKIT SCULPTKIT_CLI WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
CLI=$2
WORK=$3
start_session "$WORK"

"$APP" --window 1280x800 >"$WORK/log.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log.txt" "vertices" 30 || fail "app did not start: $(cat "$WORK/log.txt")"
settle 2
shot "$WORK/0_start.png"

bandage_elbow_and_apply

export_to "$WORK/export.glb" "$WORK/log.txt"
"$CLI" info "$WORK/export.glb" >"$WORK/info.txt" 2>&1 || fail "sculptkit-cli info failed: $(cat "$WORK/info.txt")"
grep -q "elbow_bend_90" "$WORK/info.txt" || fail "export lacks the sculpt names: $(cat "$WORK/info.txt")"

xdotool key ctrl+q
for _ in $(seq 1 100); do running "$APP_PID" || break; sleep 0.1; done
running "$APP_PID" && fail "app did not quit on Ctrl+Q after saving"
wait "$APP_PID" || fail "app exited with an error"
APP_PID=
echo "paint_bandage_export: ok"
