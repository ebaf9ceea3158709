#!/usr/bin/env bash
# A corrective made in pose, in the real window under Xvfb: Blender makes the skinned arm with its
# elbow-bending action (tests/blender/export_skinned_arm.py); in the Pose window the action is
# picked and the time slider dragged to its end (the 135° frame, 1 s), "(rest)" made active; the collapsed elbow is
# painted in the top view and the selection grown, Bandage solves live on the posed mesh, Enter stores the result as the
# corrective "corrective_Bend_1" (then active: the viewport keeps showing the fix), Ctrl+E exports. The export must hold it after "Bulge"; skinned
# at Bend@1 with it at 1 (sculptkit's Python module) the elbow moves and the upper arm does not;
# Blender, with the frame at 1 s and the key at 1, evaluates that same mesh (tests/blender/pose_check.py).
# Usage: pose_corrective.sh SCULPTKIT SCULPTKIT_CLI BLENDER PYTHON PYTHON_MODULE_DIR WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
CLI=$2
BLENDER=$3
PYTHON=$4
MODULE_DIR=$5
WORK=$6
BLENDER_DIR="$(cd "$(dirname "$0")/../blender" && pwd)"
start_session "$WORK"

"$BLENDER" -b --factory-startup --python "$BLENDER_DIR/export_skinned_arm.py" -- "$WORK/arm.glb" \
  >"$WORK/blender_export.txt" 2>&1 || fail "Blender did not make the arm: $(tail -5 "$WORK/blender_export.txt")"

"$APP" --window 1280x800 "$WORK/arm.glb" >"$WORK/log.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log.txt" "vertices" 30 || fail "app did not start: $(cat "$WORK/log.txt")"
xdotool key 7  # top view: the action bends the elbow in the ground plane
settle 2
shot "$WORK/0_bind.png"

# The Pose window sits at the viewport's top right: Animation combo, then the Time slider.
xdotool mousemove 1055 65 click 1
settle 1
xdotool mousemove 1000 106 click 1  # "Bend", the row under "(bind pose)"
settle 1
xdotool mousemove 1000 88
sleep 0.3
xdotool mousedown 1
for x in 1050 1100 1150 1200 1260; do xdotool mousemove "$x" 88; sleep 0.1; done
xdotool mouseup 1
xdotool mousemove 700 700
settle 0.5
xdotool key f
settle 1.5
shot "$WORK/1_bent.png"
VIEW=980x600+300+170
bent=$(region_changed_pixels "$WORK/0_bind.png" "$WORK/1_bent.png" "$VIEW")
echo "viewport pixels changed by the pose: $bent"
[ "$bent" -gt 20000 ] || fail "picking Bend at its end did not pose the arm ($bent pixels changed)"

# "(rest)" in the Sculpts list: no sculpt overrides the file's morph weights at the pose.
xdotool mousemove 37 541 click 1
settle 0.5
# The collapsed elbow of the bent arm, framed in the top view (see 1_bent.png), above the Parts
# window in the viewport's bottom-right corner (its text changes when a sculpt is added).
ELBOW=260x155+830+420
UPPER=150x100+560+490
xdotool mousemove 860 470
sleep 0.3
xdotool mousedown 1
for step in $(seq 0 12); do xdotool mousemove $((860 + 12 * step)) $((470 + 7 * step)); sleep 0.08; done
xdotool mouseup 1
xdotool mousemove 700 300
# Grown three rings, so the selection takes in the whole collapse, underside included.
for _ in 1 2 3; do xdotool key g; settle 0.4; done
settle
shot "$WORK/2_painted.png"
painted=$(region_changed_pixels "$WORK/1_bent.png" "$WORK/2_painted.png" "$ELBOW")
echo "elbow pixels changed by painting: $painted"
[ "$painted" -gt 500 ] || fail "the stroke did not paint the posed elbow ($painted pixels changed)"

bandage_and_check "$WORK/2_painted.png" "$WORK/3_bandaged.png" "$ELBOW" "$UPPER" "posed elbow" "upper arm"
apply_bandage "corrective 'corrective_Bend_1' at Bend@1: [1-9][0-9]* vertices moved"
settle
shot "$WORK/4_applied.png"
# The corrective is now the active sculpt at weight 1: the posed arm shows the fix, not the collapse.
kept=$(region_changed_pixels "$WORK/3_bandaged.png" "$WORK/4_applied.png" "$ELBOW")
echo "elbow pixels changed by Apply: $kept"
[ "$kept" -lt 100 ] || fail "after Apply the posed elbow no longer shows the fix ($kept pixels changed)"

export_to "$WORK/export.glb" "$WORK/log.txt"
"$CLI" info "$WORK/export.glb" >"$WORK/info.txt" 2>&1 || fail "sculptkit-cli info failed: $(cat "$WORK/info.txt")"
grep -A2 "^sculpts:" "$WORK/info.txt" | tr -d '\n' | grep -Eq "Bulge.*corrective_Bend_1" ||
  fail "export lacks the corrective after Bulge: $(cat "$WORK/info.txt")"

# The corrective at 1 at Bend@1, as sculptkit skins it: what Blender must evaluate.
PYTHONPATH="$MODULE_DIR" "$PYTHON" - "$WORK" <<'PY' || fail "posed corrective check failed"
import sys
import numpy as np
import sculptkit
work = sys.argv[1]
doc = sculptkit.load(work + "/export.glb")
plain = np.asarray(doc.posed("Bend@1"))
fixed = np.asarray(doc.posed("Bend@1", weights={"corrective_Bend_1": 1.0}))
rest = np.asarray(doc.rest)
moved = np.linalg.norm(fixed - plain, axis=1)
upper = rest[:, 0] < 1.0  # the upper arm, far from the elbow at x = 2
print(f"corrective moves the posed elbow up to {moved.max():.4g}, the upper arm up to {moved[upper].max():.3g}")
assert moved.max() > 1e-3, "the corrective does not change the posed mesh"
assert moved[upper].max() == 0, "the corrective moved the unpainted upper arm"
with open(work + "/fixed_posed.obj", "w") as f:
    f.writelines(f"v {x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in fixed)
PY
"$BLENDER" -b --factory-startup --python "$BLENDER_DIR/pose_check.py" -- "$WORK/arm.glb" "$WORK/export.glb" \
  "$WORK/fixed_posed.obj" corrective_Bend_1 >"$WORK/blender_check.txt" 2>&1 || true
grep -q "pose check ok" "$WORK/blender_check.txt" || fail "Blender: $(grep -E 'FAIL|Error|ok' "$WORK/blender_check.txt" | head -5)"
grep "pose check" "$WORK/blender_check.txt"

xdotool key ctrl+q
for _ in $(seq 1 100); do running "$APP_PID" || break; sleep 0.1; done
running "$APP_PID" && fail "app did not quit on Ctrl+Q after saving"
wait "$APP_PID" || fail "app exited with an error"
APP_PID=
echo "pose_corrective: ok"
