#!/usr/bin/env bash
# The app on a Blender-made character scene (tests/blender/export_scene.py: a rotated,
# non-uniformly scaled body, two eyes sharing one mesh — one mirrored —, a hat): the framed
# world box is the one Blender reports, the screenshot shows the parts where Blender puts them,
# and a stroke at the screen point of a part's Blender position paints that part.
# Usage: blender_scene.sh SCULPTKIT BLENDER WORKDIR
source "$(dirname "$0")/../gui/lib.sh"
APP=$1
BLENDER=$2
WORK=$3
start_session "$WORK"

export_blender_scene
read -r -a blender_box < <(awk '/^world box/ { print $4, $5, $6, $8, $9, $10 }' "$WORK/blender.txt")
[ "${#blender_box[@]}" = 6 ] || fail "Blender reported no world box: $(cat "$WORK/blender.txt")"

"$APP" "$WORK/scene.glb" --window 1280x800 >"$WORK/log.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log.txt" "opened|vertices" 30 || fail "app did not start: $(cat "$WORK/log.txt")"
settle 1.5
# F frames the mesh once the window has its real size; the log gives the box and the viewport.
# (The app shows the first sculpt, Smile, which raises the body's top but stays inside the box
# the hat's tip and the body's sides set.)
frame_view "$WORK/log.txt"
app_box=("${FRAMED_BOX[@]}")
echo "Blender world box: ${blender_box[*]}"
echo "app framed box:    ${app_box[*]} (viewport ${vp_w}x${vp_h}+${vp_x}+${vp_y})"
for k in 0 1 2 3 4 5; do
  awk -v a="${app_box[$k]}" -v b="${blender_box[$k]}" 'BEGIN { d = a - b; exit !(d < 1e-4 && d > -1e-4) }' ||
    fail "framed box ${app_box[*]} is not Blender's world box ${blender_box[*]}"
done

shot "$WORK/scene.png"
VIEWPORT="${vp_w%.*}x${vp_h%.*}+${vp_x%.*}+${vp_y%.*}"
sd=$(region_stddev "$WORK/scene.png" "$VIEWPORT")
awk -v s="$sd" 'BEGIN { exit !(s > 0.05) }' || fail "viewport looks blank (stddev $sd)"

# A short stroke at each part's Blender position (box centre; the eyes' front-most vertex, as
# they sit on the body); the app must name that part.
for part in Body Hat EyeL EyeR; do
  read -r -a p < <(awk -v n="$part" '$1 == "part" && $2 == n { print $4, $5, $6, $8, $9, $10 }' "$WORK/blender.txt")
  case $part in Eye*) point=("${p[3]}" "${p[4]}" "${p[5]}") ;; *) point=("${p[0]}" "${p[1]}" "${p[2]}") ;; esac
  read -r sx sy < <(screen_point "${point[@]}")
  echo "$part at (${point[*]}) → screen $sx,$sy"
  before=$(grep -c "painted on part" "$WORK/log.txt" || true)
  xdotool mousemove "$sx" "$sy"
  settle 0.4
  xdotool mousedown 1
  xdotool mousemove "$((sx + 2))" "$sy"
  sleep 0.2
  xdotool mouseup 1
  for _ in $(seq 1 100); do
    [ "$(grep -c "painted on part" "$WORK/log.txt" || true)" -gt "$before" ] && break
    sleep 0.1
  done
  got=$(grep -o "painted on part '[^']*'" "$WORK/log.txt" | sed -n "$((before + 1))p")
  [ "$got" = "painted on part '$part'" ] || fail "stroke at $part's position ($sx,$sy): '${got:-nothing reported}'"
done
shot "$WORK/painted.png"

kill "$APP_PID"
wait "$APP_PID" 2>/dev/null || true
APP_PID=
echo "blender_scene: ok"
