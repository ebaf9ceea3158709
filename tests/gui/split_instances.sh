#!/usr/bin/env bash
# The "Split instances?" modal as a person meets it, on a Blender-made character
# (tests/blender/export_scene.py) whose eyes EyeL and EyeR share one mesh: with the eyes' Blink
# active, paint each eye differently, Bandage and Apply, Save: the modal asks, naming the mesh and
# the nodes; Cancel writes nothing (the file is as Blender made it) and keeps the work on screen.
# Export then asks again; "Split instances" writes EyeR as its own mesh "EyeMesh.EyeR", the file
# passes the Khronos glTF-Validator against the input, and EyeL's mesh changes only in its Blink
# (tests/gui/split_check.py compares the two files as JSON, accessor data as numbers).
# Usage: split_instances.sh SCULPTKIT BLENDER PYTHON3 WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
BLENDER=$2
PYTHON=$3
WORK=$4
HERE=$(cd "$(dirname "$0")" && pwd)
start_session "$WORK"

export_blender_scene
cp "$WORK/scene.glb" "$WORK/input.glb"

"$APP" "$WORK/scene.glb" --sculpt Blink --window 1280x800 >"$WORK/log.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log.txt" "opened|vertices" 30 || fail "app did not start: $(cat "$WORK/log.txt")"
settle 1.5
frame_view "$WORK/log.txt"
shot "$WORK/0_start.png"

# A dab of N wiggles at x y; the app must report painting on PART.
dab() {
  local before
  before=$(grep -c "painted on part" "$WORK/log.txt" || true)
  xdotool mousemove "$1" "$2"
  settle 0.3
  xdotool mousedown 1
  for _ in $(seq 1 "$3"); do
    xdotool mousemove "$(($1 + 3))" "$2"; sleep 0.08
    xdotool mousemove "$1" "$(($2 + 3))"; sleep 0.08
  done
  xdotool mouseup 1
  wait_for_log "$WORK/log.txt" "painted on part '$4'" 10 &&
    [ "$(grep -c "painted on part" "$WORK/log.txt")" -gt "$before" ] || fail "the dab at $1,$2 did not paint $4"
}
# The eyes' centres: with Blink at 1 the eye's upper half is squashed, so the front-most vertex
# part_point takes for an eye no longer lies on it; its centre still does.
read -r lx ly < <(part_point "$WORK/blender.txt" EyeL centre)
read -r rx ry < <(part_point "$WORK/blender.txt" EyeR centre)
# Each eye painted in its own place: the two instances' selections differ in the shared mesh.
dab "$lx" "$((ly + 8))" 4 EyeL
dab "$rx" "$((ry + 16))" 2 EyeR
xdotool mousemove 700 150
settle
shot "$WORK/1_painted.png"
run_bandage
apply_bandage "Bandage applied to Blink"
settle
shot "$WORK/2_bandaged.png"

QUESTION="Mesh 'EyeMesh' is shared by 'EyeL' and 'EyeR', which the edit changes differently in 'Blink'"
# Waits for the Nth question, screenshots the modal as SHOT and sets BUTTONS (Split, Cancel).
see_modal() {
  for _ in $(seq 1 100); do
    [ "$(grep -cF "$QUESTION" "$WORK/log.txt" || true)" -ge "$1" ] && break
    sleep 0.1
  done
  [ "$(grep -cF "$QUESTION" "$WORK/log.txt" || true)" -ge "$1" ] || fail "no split question: $(tail -3 "$WORK/log.txt")"
  settle
  shot "$2"
  mapfile -t BUTTONS < <(modal_buttons "$2")
  [ "${#BUTTONS[@]}" = 2 ] || fail "the modal in $2 shows ${#BUTTONS[@]} buttons, not Split instances and Cancel"
  echo "modal buttons: ${BUTTONS[*]}"
}
click() { xdotool mousemove $1; settle 0.3; xdotool click 1; }

# Save in place asks; Cancel writes nothing and keeps the edit.
xdotool mousemove 700 150
xdotool key ctrl+s
see_modal 1 "$WORK/3_modal.png"
click "${BUTTONS[1]}"
wait_for_log "$WORK/log.txt" "not saved: the instances stay shared, the edit is kept" 10 ||
  fail "Cancel not reported: $(tail -3 "$WORK/log.txt")"
xdotool mousemove 700 150
settle
shot "$WORK/4_cancelled.png"
cmp -s "$WORK/scene.glb" "$WORK/input.glb" || fail "Cancel wrote the input file"
[ -z "$(modal_buttons "$WORK/4_cancelled.png")" ] || fail "the modal is still open after Cancel"
EYES="240x80+$((rx - 50))+$((ry - 30))"
kept=$(region_changed_pixels "$WORK/2_bandaged.png" "$WORK/4_cancelled.png" "$EYES")
echo "eye pixels changed by Cancel: $kept"
[ "$kept" -lt 20 ] || fail "Cancel changed the eyes on screen ($kept pixels)"

# Export asks again; Split instances writes.
type_export "$WORK/export.glb" 1.5
see_modal 2 "$WORK/5_modal_again.png"
[ ! -e "$WORK/export.glb" ] || fail "the export was written before the answer"
click "${BUTTONS[0]}"
wait_for_log "$WORK/log.txt" "saved $WORK/export.glb" 30 || fail "Split instances not saved: $(tail -3 "$WORK/log.txt")"
settle
shot "$WORK/6_split.png"
kill "$APP_PID"
wait "$APP_PID" 2>/dev/null || true
APP_PID=

cmp -s "$WORK/scene.glb" "$WORK/input.glb" || fail "the export changed the input file"
node "$HERE/../tools/gltf-validator/validate.mjs" "$WORK/export.glb" "$WORK/input.glb" ||
  fail "the glTF-Validator finds what the input did not have"
"$PYTHON" "$HERE/split_check.py" "$WORK/input.glb" "$WORK/export.glb" || fail "split check"
echo "split_instances: ok"
