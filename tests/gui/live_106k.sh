#!/usr/bin/env bash
# Bandage live on a production-size face in the real window: the ICT face subdivided to 106,117
# vertices with jawOpen as its sculpt. Paint a stroke on the face, press B, paint 10 more dabs
# (Bandage re-solves after each), then read the app's own log: the open reports its read and
# first-frame times, and the first preview and every dab
# must come in under three times the live targets (first preview 150 ms, any dab 100 ms), a guard
# against regressions; the benchmark Live/BandageStroke holds the targets themselves.
# Usage: live_106k.sh SCULPTKIT SK_SUBDIVIDED_FACE ICT_DIR WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
MAKE_FACE=$2
ICT=$3
WORK=$4
start_session "$WORK"
FIRST_LIMIT_MS=450
DAB_LIMIT_MS=300

"$MAKE_FACE" "$ICT/generic_neutral_mesh.obj" "$ICT/jawOpen.obj" 1 "$WORK/face106k.glb" \
  >"$WORK/make_face.txt" 2>&1 || fail "could not make the 106k face: $(cat "$WORK/make_face.txt")"
grep -q "^106117 vertices" "$WORK/make_face.txt" || fail "unexpected face: $(cat "$WORK/make_face.txt")"

"$APP" --window 1280x800 "$WORK/face106k.glb" >"$WORK/log.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log.txt" "106117 vertices" 60 || fail "app did not open the face: $(cat "$WORK/log.txt")"
# The open's one log line: the read and the first frame, the frame no sooner than the read.
wait_for_log "$WORK/log.txt" "opened $WORK/face106k.glb: read in [0-9.]+ s, first frame at [0-9.]+ s" 30 ||
  fail "no open-time line: $(cat "$WORK/log.txt")"
read -r read_s frame_s < <(sed -nE 's/.*: read in ([0-9.]+) s, first frame at ([0-9.]+) s/\1 \2/p' "$WORK/log.txt")
awk -v r="$read_s" -v f="$frame_s" 'BEGIN { exit !(r > 0 && f >= r) }' ||
  fail "open times out of order: read $read_s s, first frame $frame_s s"
# The rest-only solver setup runs in the background after loading; give it time to finish so the
# first press measures the press, as a user who looks at the mesh first would see it.
settle 8

# Across the middle of the face (the app frames the whole head, front view).
stroke() {
  local y=$1; shift
  xdotool mousemove "$1" "$y"
  sleep 0.3
  xdotool mousedown 1
  for x in "$@"; do
    xdotool mousemove "$x" "$y"
    sleep 0.25
  done
  xdotool mouseup 1
  xdotool mousemove 80 80
}
stroke 515 770 780 790 800 810
settle
shot "$WORK/1_painted.png"
xdotool key b
wait_for_log "$WORK/log.txt" "Bandage solved in [0-9.]+ ms" 60 || fail "no Bandage solve reported: $(cat "$WORK/log.txt")"
settle 1
stroke 530 822 810 798 786 774 762 750 738 726 714 702
settle 2
shot "$WORK/2_live.png"

mapfile -t solves < <(grep -oE "Bandage solved in [0-9.]+ ms \([a-z-]+" "$WORK/log.txt" |
                      sed -E 's/Bandage solved in ([0-9.]+) ms \((.*)/\1 \2/')
echo "solves (ms, kind): ${solves[*]}"
[ "${#solves[@]}" -ge 6 ] || fail "only ${#solves[@]} Bandage solves reported for 10 live dabs"
first=${solves[0]%% *}
awk -v t="$first" -v lim="$FIRST_LIMIT_MS" 'BEGIN { exit !(t <= lim) }' ||
  fail "first Bandage preview took $first ms (limit $FIRST_LIMIT_MS ms)"
for s in "${solves[@]:1}"; do
  ms=${s%% *}
  awk -v t="$ms" -v lim="$DAB_LIMIT_MS" 'BEGIN { exit !(t <= lim) }' ||
    fail "a live dab took $ms ms (limit $DAB_LIMIT_MS ms): ${solves[*]}"
done
painted=$(region_changed_pixels "$WORK/1_painted.png" "$WORK/2_live.png" 240x160+670+440)
echo "pixels changed around the stroke while painting live: $painted"
[ "$painted" -gt 200 ] || fail "the live Bandage did not change the face on screen ($painted pixels)"
echo "live_106k: ok"
