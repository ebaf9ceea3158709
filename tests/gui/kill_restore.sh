#!/usr/bin/env bash
# No lost work (issue 7): paint over the elbow, Bandage, Apply (the app autosaves the recovery
# file on every Apply), export that state as the reference, SIGKILL the app, start it again,
# accept the restore offer with Enter, export, and check with sculptkit-cli that the restored
# sculpt equals the applied one exactly and differs from the sculpt as loaded.
# The reference export is a Save As, which (correctly) deletes the recovery file; the test puts
# back the byte-identical copy the app wrote at Apply, so the kill leaves exactly the state of a
# crash right after Apply.
# Usage: kill_restore.sh SCULPTKIT SCULPTKIT_CLI SAMPLE.glb WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
CLI=$2
SAMPLE=$3
WORK=$4
start_session "$WORK"
RECOVERY="$XDG_STATE_HOME/sculptkit/recovery.skr"

# --- session 1: edit, apply, then die ---
"$APP" --window 1280x800 >"$WORK/log1.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log1.txt" "vertices" 30 || fail "app did not start: $(cat "$WORK/log1.txt")"
settle 2
paint_elbow_stroke
settle
xdotool key b
wait_for_log "$WORK/log1.txt" "Bandage solved in [0-9.]+ ms" 60 || fail "no Bandage solve: $(cat "$WORK/log1.txt")"
xdotool key Return
wait_for_log "$WORK/log1.txt" "Bandage applied to" 30 || fail "Apply not reported: $(cat "$WORK/log1.txt")"
for _ in $(seq 1 100); do [ -s "$RECOVERY" ] && break; sleep 0.1; done  # written right after the log line
[ -s "$RECOVERY" ] || fail "no recovery file at $RECOVERY after Apply"
cp "$RECOVERY" "$WORK/applied.skr"
export_to "$WORK/applied.glb" "$WORK/log1.txt"
[ -e "$RECOVERY" ] && fail "Save As left the recovery file behind"
cp "$WORK/applied.skr" "$RECOVERY"
kill -KILL "$APP_PID"
wait "$APP_PID" 2>/dev/null && fail "the app survived SIGKILL"
APP_PID=
cmp -s "$WORK/applied.skr" "$RECOVERY" || fail "the recovery file changed during the kill"

# --- session 2: the offer, Enter restores ---
"$APP" --window 1280x800 >"$WORK/log2.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log2.txt" "vertices" 30 || fail "app did not restart: $(cat "$WORK/log2.txt")"
settle 2
shot "$WORK/1_offer.png"
xdotool key Return
wait_for_log "$WORK/log2.txt" "restored unsaved work" 30 || fail "restore not reported: $(cat "$WORK/log2.txt")"
settle
shot "$WORK/2_restored.png"
closed=$(region_changed_pixels "$WORK/1_offer.png" "$WORK/2_restored.png" 500x160+390+320)
echo "pixels changed where the restore offer was: $closed"
[ "$closed" -gt 1000 ] || fail "no restore offer was on screen or it did not close ($closed pixels)"
export_to "$WORK/restored.glb" "$WORK/log2.txt"
settle 1  # the file browser closes a frame after it logs the save; shortcuts wait for that
xdotool key ctrl+q
wait "$APP_PID" || fail "app exited with an error"
APP_PID=
[ -e "$RECOVERY" ] && fail "clean quit left the recovery file behind"

# --- the restored sculpt is the applied one, bit for bit after export ---
"$CLI" info "$WORK/restored.glb" >"$WORK/info.txt" 2>&1 || fail "info failed: $(cat "$WORK/info.txt")"
cat "$WORK/info.txt"
for name in elbow_bend_90 elbow_bend_135 shoulder_raise_60 elbow_bend_90_shoulder_45; do
  grep -q "^  $name " "$WORK/info.txt" || fail "restored export lacks sculpt $name"
  "$CLI" compare "$WORK/applied.glb" "$WORK/restored.glb" --sculpt "$name" >"$WORK/cmp_$name.txt" 2>&1 ||
    fail "compare failed: $(cat "$WORK/cmp_$name.txt")"
  grep -q "^max: 0 " "$WORK/cmp_$name.txt" || fail "restored $name differs from the applied one: $(cat "$WORK/cmp_$name.txt")"
done
"$CLI" compare "$WORK/applied.glb" "$WORK/restored.glb" >"$WORK/cmp_rest.txt" 2>&1
grep -q "^max: 0 " "$WORK/cmp_rest.txt" || fail "restored rest differs: $(cat "$WORK/cmp_rest.txt")"
"$CLI" compare "$SAMPLE" "$WORK/restored.glb" --sculpt elbow_bend_90 >"$WORK/cmp_sample.txt" 2>&1
cat "$WORK/cmp_sample.txt"
grep -q "^max: 0 " "$WORK/cmp_sample.txt" && fail "restored elbow_bend_90 equals the loaded sculpt: the edit was lost"
echo "kill_restore: ok"
