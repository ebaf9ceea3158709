#!/usr/bin/env bash
# The Parts commands on a Blender-made character (tests/blender/export_scene.py): with the
# body's Puff active, lock the eyes, hide the hat and isolate the body through their shortcuts
# (each acting on the part under the cursor); then show every part and hide the hat again, so the
# eyes are in view but locked; paint a stroke across the eyes, Bandage, Apply and export; Blender
# then checks that the eyes and the hat are unchanged in the export.
# Usage: parts_panel.sh SCULPTKIT BLENDER WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
BLENDER=$2
WORK=$3
start_session "$WORK"

export_blender_scene

"$APP" "$WORK/scene.glb" --sculpt Puff --window 1280x800 >"$WORK/log.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log.txt" "opened|vertices" 30 || fail "app did not start: $(cat "$WORK/log.txt")"
settle 1.5
frame_view "$WORK/log.txt"

# Hovers the part and presses the keysym; waits for the parts status line to match.
part_key() {
  read -r sx sy < <(part_point "$WORK/blender.txt" "$1")
  xdotool mousemove "$sx" "$sy"
  settle 0.4
  xdotool key "$2"
  wait_for_log "$WORK/log.txt" "$3" 10 || fail "$2 on $1 at $sx,$sy: no '$3' in $(grep 'parts:' "$WORK/log.txt" | tail -1)"
}
shot "$WORK/0_start.png"
part_key EyeL ctrl+l "parts: hidden none; locked EyeL, EyeR"
part_key Hat ctrl+h "parts: hidden Hat; locked EyeL, EyeR"
part_key Body slash "parts: hidden EyeL, EyeR, Hat; locked EyeL, EyeR"
settle
shot "$WORK/1_isolated.png"
read -r hx hy < <(part_point "$WORK/blender.txt" Hat)
hat_region="60x40+$((hx - 30))+$((hy - 20))"
gone=$(region_changed_pixels "$WORK/0_start.png" "$WORK/1_isolated.png" "$hat_region")
echo "pixels changed where the hat was: $gone"
[ "$gone" -gt 300 ] || fail "hiding did not remove the hat from the view ($gone pixels changed)"

# Every part back, then the hat hidden again: the stroke below crosses the visible, locked eyes.
xdotool mousemove 700 400
xdotool key ctrl+shift+h
wait_for_log "$WORK/log.txt" "parts: hidden none; locked EyeL, EyeR" 10 || fail "show all: $(grep 'parts:' "$WORK/log.txt" | tail -1)"
part_key Hat ctrl+h "parts: hidden Hat; locked EyeL, EyeR"
settle
shot "$WORK/1b_eyes_locked.png"

# A stroke from the left eye's position to the right eye's, across the face.
read -r lx ly < <(part_point "$WORK/blender.txt" EyeL)
read -r rx ry < <(part_point "$WORK/blender.txt" EyeR)
xdotool mousemove "$lx" "$ly"
settle 0.3
xdotool mousedown 1
for k in $(seq 1 12); do
  xdotool mousemove "$((lx + (rx - lx) * k / 12))" "$((ly + (ry - ly) * k / 12))"
  sleep 0.05
done
xdotool mouseup 1
settle
shot "$WORK/2_painted.png"
run_bandage
apply_bandage "Bandage applied to"
settle
shot "$WORK/3_bandaged.png"
export_to "$WORK/export.glb" "$WORK/log.txt"
kill "$APP_PID"
wait "$APP_PID" 2>/dev/null || true
APP_PID=

"$BLENDER" -b --factory-startup --python-exit-code 1 --python "$(dirname "$0")/../blender/parts_check.py" \
  -- "$WORK/scene.glb" "$WORK/export.glb" >"$WORK/check.txt" 2>&1 || fail "Blender check: $(grep -E 'FAIL|Error' "$WORK/check.txt")"
grep "Body Puff" "$WORK/check.txt"
echo "parts_panel: ok"
