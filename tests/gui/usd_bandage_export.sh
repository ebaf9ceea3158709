#!/usr/bin/env bash
# The app on a USD character under Xvfb: the sample arm converted to .usdc (sculptkit-cli convert),
# opened from the command line, a stroke painted over the elbow, Bandage (B) solved live and
# applied (Enter), exported as .usdc with Ctrl+E; pxr then finds the export equal to the input
# except the offsets of the one bandaged blend shape.
# Usage: usd_bandage_export.sh SCULPTKIT SCULPTKIT_CLI SAMPLE_GLB PYTHON WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
CLI=$2
SAMPLE=$3
PYTHON=$4
WORK=$5
start_session "$WORK"

"$CLI" convert "$SAMPLE" "$WORK/arm.usdc" >"$WORK/convert.txt" 2>&1 || fail "convert failed: $(cat "$WORK/convert.txt")"
"$APP" --window 1280x800 "$WORK/arm.usdc" >"$WORK/log.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log.txt" "vertices" 60 || fail "app did not open the USD file: $(cat "$WORK/log.txt")"
settle 2
shot "$WORK/0_start.png"

bandage_elbow_and_apply
export_to "$WORK/export.usdc" "$WORK/log.txt"

"$PYTHON" - "$WORK/arm.usdc" "$WORK/export.usdc" <<'PY' || fail "the export is not the input with one blend shape edited"
import sys
from pxr import Usd
def values(path):
    stage = Usd.Stage.Open(path)
    return {str(a.GetPath()): (str(a.Get()), tuple(a.GetTimeSamples()))
            for p in stage.Traverse() for a in p.GetAttributes()}
before, after = values(sys.argv[1]), values(sys.argv[2])
changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
print("changed:", changed)
sys.exit(0 if len(changed) == 1 and changed[0].endswith(".offsets") else 1)
PY

xdotool key ctrl+q
for _ in $(seq 1 100); do running "$APP_PID" || break; sleep 0.1; done
running "$APP_PID" && fail "app did not quit on Ctrl+Q after saving"
wait "$APP_PID" || fail "app exited with an error"
APP_PID=
echo "usd_bandage_export: ok"
