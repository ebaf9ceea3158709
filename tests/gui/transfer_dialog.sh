#!/usr/bin/env bash
# The transfer dialog in the real window: open the target character, Ctrl+T, type the source
# path, use the open document as target, check connectivity, Run, see the side-by-side preview
# (both halves show a mesh), Accept: the open document gains the transferred sculpts, and the
# sculpts appear in the export. Widget positions are those of the default 1280x800 layout.
# Usage: transfer_dialog.sh SCULPTKIT SCULPTKIT_CLI SOURCE.glb TARGET.glb WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
CLI=$2
SOURCE=$3
TARGET=$4
WORK=$5
start_session "$WORK"

click() { xdotool mousemove "$1" "$2"; sleep 0.3; xdotool click 1; sleep 0.4; }

"$APP" --window 1280x800 "$TARGET" >"$WORK/log.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log.txt" "vertices" 30 || fail "app did not start: $(cat "$WORK/log.txt")"
sleep 2
xdotool key ctrl+t
sleep 0.8
click 540 341                                   # Source field
xdotool type --delay 10 "$SOURCE"
click 450 405                                   # Use the open document as target
click 436 428                                   # Load and check connectivity
sleep 1
import -window root "$WORK/1_ready.png"
click 352 563                                   # Run
wait_for_log "$WORK/log.txt" "transfer preview: 4 sculpts" 60 || fail "no transfer preview: $(cat "$WORK/log.txt")"
sleep 1
import -window root "$WORK/2_preview.png"
# Both halves of the viewport show a mesh.
for half in 480x700+305+60 480x700+795+160; do
  sd=$(region_stddev "$WORK/2_preview.png" "$half")
  awk -v s="$sd" 'BEGIN { exit !(s > 0.04) }' || fail "preview half $half looks empty (stddev $sd)"
done
click 982 144                                   # Accept
wait_for_log "$WORK/log.txt" "accepted 4 transferred sculpts" 30 || fail "accept not reported: $(cat "$WORK/log.txt")"
export_to "$WORK/transferred.glb" "$WORK/log.txt" 0.8
"$CLI" info "$WORK/transferred.glb" >"$WORK/info.txt" 2>&1 || fail "sculptkit-cli info failed: $(cat "$WORK/info.txt")"
grep -q "sculpts: *4" "$WORK/info.txt" || fail "export should hold 4 sculpts: $(cat "$WORK/info.txt")"
grep -q "elbow_bend_135" "$WORK/info.txt" || fail "export lacks the transferred names: $(cat "$WORK/info.txt")"
echo "transfer_dialog: ok"
