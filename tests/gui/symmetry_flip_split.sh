#!/usr/bin/env bash
# Flip, split and combine in the real window on the ICT face, against the CLI: open the face with
# its mouthSmile_L, open the Symmetry section, split the smile into _L/_R, combine the halves,
# select the smile again and flip it; the viewport shows the flipped smile (the mouth changed, the
# forehead did not). The export holds the CLI's sculpt names, and its sculpts equal `symmetry
# split` (at the width the app reports), `symmetry combine` and `symmetry flip` of the same input
# bit for bit; the combined halves are the smile itself. Widget positions are those of the default
# 1280x800 layout with the three tool sections collapsed.
# Usage: symmetry_flip_split.sh SCULPTKIT SCULPTKIT_CLI ICT_DIR WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
CLI=$2
ICT=$3
WORK=$4
start_session "$WORK"

# Press and release in separate frames, held long enough for a busy frame to see both.
click_at() {
  xdotool mousemove "$1" "$2"
  sleep 0.2
  xdotool mousedown 1
  sleep 0.25
  xdotool mouseup 1
  sleep 0.3
}

"$CLI" pack --rest "$ICT/generic_neutral_mesh.obj" --sculpt "$ICT/mouthSmile_L.obj" -o "$WORK/face.glb" \
  >"$WORK/pack.txt" 2>&1 || fail "pack failed: $(cat "$WORK/pack.txt")"

LOG="$WORK/log.txt"
"$APP" --window 1280x800 "$WORK/face.glb" --sculpt mouthSmile_L >"$LOG" 2>&1 &
APP_PID=$!
wait_for_log "$LOG" "26719 vertices" 60 || fail "app did not open the face: $(cat "$LOG")"
settle 1.5
click_at 60 306                                  # collapse Relax,
click_at 60 191                                  # Bandage
click_at 60 36                                   # and Selection brush
click_at 57 382                                  # open Symmetry
settle 1
shot "$WORK/0_smile_L.png"
FLIP_BUTTON=30x16+32+462
sd=$(region_stddev "$WORK/0_smile_L.png" "$FLIP_BUTTON")
awk -v s="$sd" 'BEGIN { exit !(s > 0.05) }' || fail "the Symmetry section did not open (Flip button area stddev $sd)"

click_at 186 494                                 # Split into _L/_R
wait_for_log "$LOG" "split 'mouthSmile_L' into 'mouthSmile_L_L' and 'mouthSmile_L_R' with a [0-9.e+-]+ wide falloff" 60 ||
  fail "split not reported: $(tail -5 "$LOG")"
WIDTH=$(sed -n "s/.*split 'mouthSmile_L' into .* with a \([0-9.e+-]*\) wide falloff.*/\1/p" "$LOG" | head -1)
click_at 85 517                                  # Combine _L + _R (the active mouthSmile_L_L and its _R)
wait_for_log "$LOG" "combined 'mouthSmile_L_L' into '[^']+' \(with 'mouthSmile_L_R'\)" 60 ||
  fail "combine not reported: $(tail -5 "$LOG")"
COMBINED=$(sed -n "s/.*combined 'mouthSmile_L_L' into '\([^']*\)'.*/\1/p" "$LOG" | head -1)
click_at 57 173                                  # the sculpt list's mouthSmile_L row
click_at 47 470                                  # Flip
wait_for_log "$LOG" "flipped 'mouthSmile_L' into 'mouthSmile_R'" 60 || fail "flip not reported: $(tail -5 "$LOG")"
settle 1
shot "$WORK/1_flipped.png"
MOUTH=200x90+690+360
FOREHEAD=160x60+710+180
mouth=$(region_changed_pixels "$WORK/0_smile_L.png" "$WORK/1_flipped.png" "$MOUTH")
forehead=$(region_changed_pixels "$WORK/0_smile_L.png" "$WORK/1_flipped.png" "$FOREHEAD")
echo "pixels changed by the flip: mouth $mouth, forehead $forehead"
[ "$mouth" -gt 150 ] || fail "the flipped smile does not show ($mouth mouth pixels changed)"
[ "$forehead" -lt 20 ] || fail "the flip changed the forehead on screen ($forehead pixels)"

export_to "$WORK/app.glb" "$LOG"
"$CLI" symmetry split --mesh "$WORK/face.glb" --sculpt mouthSmile_L --width "$WIDTH" -o "$WORK/cli_split.glb" \
  >"$WORK/cli_split.txt" 2>&1 || fail "CLI split failed: $(cat "$WORK/cli_split.txt")"
"$CLI" symmetry flip --mesh "$WORK/face.glb" --sculpt mouthSmile_L -o "$WORK/cli_flip.glb" \
  >"$WORK/cli_flip.txt" 2>&1 || fail "CLI flip failed: $(cat "$WORK/cli_flip.txt")"
"$CLI" symmetry combine --mesh "$WORK/cli_split.glb" --sculpt mouthSmile_L_L --sculpt mouthSmile_L_R --as "$COMBINED" \
  -o "$WORK/cli_combined.glb" >"$WORK/cli_combined.txt" 2>&1 || fail "CLI combine failed: $(cat "$WORK/cli_combined.txt")"
# Without --as the combination replaces mouthSmile_L: it must be the input's smile exactly.
"$CLI" symmetry combine --mesh "$WORK/cli_split.glb" --sculpt mouthSmile_L_L --sculpt mouthSmile_L_R \
  -o "$WORK/cli_smile_again.glb" >"$WORK/cli_smile_again.txt" 2>&1 || fail "CLI combine failed: $(cat "$WORK/cli_smile_again.txt")"

sculpt_names() { "$CLI" info "$1" | sed -n 's/^  \([^ ]*\)  max displacement.*/\1/p' | sort; }
diff <(sculpt_names "$WORK/app.glb") <(for f in cli_split cli_flip cli_combined; do sculpt_names "$WORK/$f.glb"; done | sort -u) ||
  fail "the app's sculpt names differ from the CLI's"
same_sculpt() {  # NAME A B: files A and B hold the same positions in sculpt NAME
  local out="$WORK/cmp_$1_$(basename "$3" .glb).txt"
  "$CLI" compare "$2" "$3" --sculpt "$1" >"$out" 2>&1 || fail "compare $1 failed: $(cat "$out")"
  grep -q "^max: 0 " "$out" || fail "$1 differs between $2 and $3: $(cat "$out")"
}
same_sculpt mouthSmile_L_L "$WORK/app.glb" "$WORK/cli_split.glb"
same_sculpt mouthSmile_L_R "$WORK/app.glb" "$WORK/cli_split.glb"
same_sculpt "$COMBINED" "$WORK/app.glb" "$WORK/cli_combined.glb"
same_sculpt mouthSmile_R "$WORK/app.glb" "$WORK/cli_flip.glb"
# The same combination under the smile's own name is the input's smile bit for bit.
same_sculpt mouthSmile_L "$WORK/cli_smile_again.glb" "$WORK/face.glb"
"$CLI" compare "$WORK/app.glb" "$WORK/face.glb" >"$WORK/cmp_rest.txt" 2>&1 || fail "compare rest failed"
grep -q "^max: 0 " "$WORK/cmp_rest.txt" || fail "the app's rest differs from the input's: $(cat "$WORK/cmp_rest.txt")"
echo "symmetry_flip_split: ok (split width $WIDTH, halves combined into $COMBINED)"
