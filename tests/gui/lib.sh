# Shared helpers of the GUI tests: a private Xvfb display, the app under Mesa's software GL,
# image measurements with ImageMagick. Every process started here is ended by its own PID.
set -euo pipefail

# Xvfb picks the display number itself (-displayfd) and reports it once it accepts clients:
# choosing a free number here and starting Xvfb on it raced with concurrent tests, which then
# drove each other's windows.
start_display() {
  local number_file
  number_file=$(mktemp)
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$number_file" >/dev/null 2>&1 &
  XVFB_PID=$!
  for _ in $(seq 1 100); do
    if [ -s "$number_file" ]; then
      export DISPLAY=":$(tr -d '[:space:]' <"$number_file")"
      rm -f "$number_file"
      return 0
    fi
    kill -0 "$XVFB_PID" 2>/dev/null || break
    sleep 0.1
  done
  rm -f "$number_file"
  echo "Xvfb did not start" >&2
  return 1
}

# A test's private session: WORK emptied, HOME and the XDG folders inside it (no user settings,
# recovery files or recent files leak in or out), Mesa's software GL, a display of its own, and
# cleanup when the script exits.
start_session() {
  local work=$1
  rm -rf "$work" && mkdir -p "$work/home"
  export HOME="$work/home" XDG_CONFIG_HOME="$work/home/config" XDG_STATE_HOME="$work/home/state"
  export LIBGL_ALWAYS_SOFTWARE=1
  trap cleanup EXIT
  start_display
}

cleanup() {
  if [ -n "${APP_PID:-}" ]; then kill "${APP_PID}" 2>/dev/null || true; wait "${APP_PID}" 2>/dev/null || true; fi
  if [ -n "${XVFB_PID:-}" ]; then kill "${XVFB_PID}" 2>/dev/null || true; wait "${XVFB_PID}" 2>/dev/null || true; fi
}

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# Waits until FILE contains PATTERN (grep -E), at most SECONDS.
wait_for_log() {
  local file=$1 pattern=$2 seconds=$3
  for _ in $(seq 1 $((seconds * 10))); do
    grep -Eq "$pattern" "$file" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}

shot() { import -window root "$1"; }
settle() { sleep "${1:-0.7}"; }
running() { [ -e "/proc/$1" ] && [ "$(awk '{ print $3 }' "/proc/$1/stat")" != "Z" ]; }

# Ctrl+E, the file name cleared with held keys (the app idles between frames, and Dear ImGui 1.86
# loses a chord pressed and released between two of them; the typed path would then land after
# the old name), PATH typed, Enter. True once LOG reports the save, false after SECONDS (default
# 60). PAUSE (default 1.5 s) lets the browser open before typing.
try_export() {
  local path=$1 log=$2 seconds=${3:-60} pause=${4:-1.5}
  type_export "$path" "$pause"
  wait_for_log "$log" "saved $path" "$seconds"
}

# The keys of try_export, without waiting for the save.
type_export() {
  xdotool key ctrl+e
  settle "$2"
  xdotool keydown ctrl+a; settle 0.3; xdotool keyup ctrl+a
  xdotool keydown BackSpace; settle 1.5; xdotool keyup BackSpace
  xdotool type --delay 20 "$1"
  xdotool key Return
}

# try_export, failing the test when the save is not reported.
export_to() {
  try_export "$1" "$2" 60 "${3:-1.5}" || fail "export to $1 not reported: $(tail -5 "$2")"
}

# Mean brightness (0–1) of a region WxH+X+Y of an image.
region_mean() {
  convert "$1" -crop "$2" +repage -colorspace Gray -format '%[fx:mean]' info:
}

# Standard deviation of brightness of a region (0 for a blank picture).
region_stddev() {
  convert "$1" -crop "$2" +repage -colorspace Gray -format '%[fx:standard_deviation]' info:
}

# Number of pixels that differ by more than 8 % between two images in a region.
region_changed_pixels() {
  local a b
  a=$(mktemp --suffix=.png) b=$(mktemp --suffix=.png)
  convert "$1" -crop "$3" +repage "$a"
  convert "$2" -crop "$3" +repage "$b"
  compare -metric AE -fuzz 8% "$a" "$b" null: 2>&1 | awk '{ printf "%d\n", $1 }' || true
  rm -f "$a" "$b"
}

# Centroid "x y" (in pixels of the region) of pixels brighter than THRESHOLD (0–1), measured on a
# 1/4-scale copy.
bright_centroid() {
  convert "$1" -crop "$2" +repage -scale 25% -colorspace Gray -depth 8 txt:- |
    awk -v t="$3" -F'[,: ()]+' 'NR > 1 { g = $4 / 255.0; if (g > t) { sx += $1; sy += $2; n++ } }
      END { if (n == 0) print "none"; else printf "%.1f %.1f %d\n", 4 * sx / n, 4 * sy / n, n }'
}

# Paints one stroke across the inside of the sample arm's elbow (1280x800 window, front view:
# the elbow is right of centre), then moves the pointer away so the brush circle hides nothing.
paint_elbow_stroke() {
  xdotool mousemove 960 505
  sleep 0.3
  xdotool mousedown 1
  for x in 965 975 985 995 1005 1015 1025 1035 1045; do
    xdotool mousemove "$x" 518
    sleep 0.08
  done
  xdotool mouseup 1
  xdotool mousemove 700 300
}

# The sample arm's elbow painted, bandaged and applied, as a user would (after 0_start.png in
# $WORK): the stroke must paint the elbow, Bandage must change it on screen and leave the
# unpainted shoulder alone, Enter must apply. Screenshots 1_painted.png and 2_bandaged.png.
bandage_elbow_and_apply() {
  paint_elbow_stroke
  settle
  shot "$WORK/1_painted.png"
  local ELBOW=140x110+930+460
  local SHOULDER=120x100+540+470
  local painted
  painted=$(region_changed_pixels "$WORK/0_start.png" "$WORK/1_painted.png" "$ELBOW")
  echo "pixels changed by painting: $painted"
  [ "$painted" -gt 500 ] || fail "the stroke did not paint the elbow ($painted pixels changed)"

  bandage_and_check "$WORK/1_painted.png" "$WORK/2_bandaged.png" "$ELBOW" "$SHOULDER" elbow shoulder
  apply_bandage "Bandage applied to"
}

# B runs Bandage on the painted selection; waits for its solve in the log.
run_bandage() {
  xdotool key b
  wait_for_log "$WORK/log.txt" "Bandage solved in [0-9.]+ ms" 60 || fail "no Bandage solve reported: $(tail -5 "$WORK/log.txt")"
}

# Enter applies the live tool; waits for the log line matching $1.
apply_bandage() {
  xdotool key Return
  wait_for_log "$WORK/log.txt" "$1" 30 || fail "Apply not reported: $(tail -5 "$WORK/log.txt")"
}

# run_bandage, then screenshot $2 and check against $1 that region $3 changed on screen and
# region $4 did not ($5, $6: what the two regions show, for the messages).
bandage_and_check() {
  local before=$1 after=$2 solved untouched
  run_bandage
  settle
  shot "$after"
  solved=$(region_changed_pixels "$before" "$after" "$3")
  untouched=$(region_changed_pixels "$before" "$after" "$4")
  echo "$5 pixels changed by Bandage: $solved, $6 pixels changed: $untouched"
  [ "$solved" -gt 200 ] || fail "Bandage did not change the $5 on screen ($solved pixels)"
  [ "$untouched" -lt 20 ] || fail "Bandage changed the unpainted $6 ($untouched pixels)"
}

# F over the viewport frames the mesh; the app's log line gives the framed box and the viewport:
# FRAMED_BOX=(x0 y0 z0 x1 y1 z1) and vp_w vp_h vp_x vp_y.
frame_view() {
  local line
  xdotool mousemove 700 400
  xdotool key f
  settle
  line=$(grep "framed mesh box" "$1" | tail -1)
  [ -n "$line" ] || fail "no framing reported: $(cat "$1")"
  read -r -a FRAMED_BOX < <(echo "$line" | sed -E 's/.*min \(([^)]*)\) max \(([^)]*)\).*/\1 \2/; s/,//g')
  read -r vp_w vp_h vp_x vp_y < <(echo "$line" | sed -E 's/.*in viewport ([0-9.]+)x([0-9.]+)\+([0-9.]+)\+([0-9.]+).*/\1 \2 \3 \4/')
}

# Screen point "x y" of a glTF-axes world point in the front view frame_view framed (the camera
# model of the app: fov 0.7 rad, FRAMED_BOX's circumscribed sphere fitted with 5 % margin,
# looking down −z), computed here independently of the app's own projection.
screen_point() {
  awk -v x="$1" -v y="$2" -v z="$3" -v w="$vp_w" -v h="$vp_h" -v ox="$vp_x" -v oy="$vp_y" \
      -v x0="${FRAMED_BOX[0]}" -v y0="${FRAMED_BOX[1]}" -v z0="${FRAMED_BOX[2]}" \
      -v x1="${FRAMED_BOX[3]}" -v y1="${FRAMED_BOX[4]}" -v z1="${FRAMED_BOX[5]}" 'BEGIN {
    cx = (x0 + x1) / 2; cy = (y0 + y1) / 2; cz = (z0 + z1) / 2
    r = sqrt((x1 - x0) ^ 2 + (y1 - y0) ^ 2 + (z1 - z0) ^ 2) / 2
    half = 0.35; if (w < h) half = 0.35 * w / h
    d = r / sin(half) * 1.05; t = sin(0.35) / cos(0.35)
    depth = cz + d - z
    nx = (x - cx) / (depth * t * w / h); ny = (y - cy) / (depth * t)
    printf "%d %d\n", ox + (nx + 1) * w / 2, oy + (1 - ny) * h / 2 }'
}

# Blender ($BLENDER) exports tests/blender/export_scene.py's character to $WORK/scene.glb (and the
# transfer target scene_target.glb); its report, with each part's world box, is $WORK/blender.txt.
export_blender_scene() {
  "$BLENDER" -b --factory-startup --python-exit-code 1 \
    --python "$(dirname "${BASH_SOURCE[0]}")/../blender/export_scene.py" \
    -- "$WORK/scene.glb" "$WORK/scene_target.glb" >"$WORK/blender.txt" 2>&1 ||
    fail "Blender export failed: $(tail -5 "$WORK/blender.txt")"
}

# Screen point of part NAME of tests/blender/export_scene.py's character, from its report REPORT:
# the part's box centre, or for the eyes (which sit on the body) their front-most vertex unless
# the third argument is "centre".
part_point() {
  local p
  read -r -a p < <(awk -v n="$2" '$1 == "part" && $2 == n { print $4, $5, $6, $8, $9, $10 }' "$1")
  [ "${#p[@]}" = 6 ] || fail "part $2 is not in $1"
  case $2:${3:-} in Eye*:) screen_point "${p[3]}" "${p[4]}" "${p[5]}" ;; *) screen_point "${p[0]}" "${p[1]}" "${p[2]}" ;; esac
}

# Centres "x y", left to right, of the buttons of the open modal in screenshot IMAGE: the modal is
# the window with the active title bar colour (#294A7A in the app's style, opaque), its buttons
# the runs of columns below that title which hold button-coloured pixels (about #2A4C74: the
# translucent modal lets the view behind shift it a little) in the button row.
modal_buttons() {
  local title w h x y
  title=$(convert "$1" -fill black +opaque '#294A7A' -fill white -opaque '#294A7A' -format '%@' info: 2>/dev/null)
  IFS='x+' read -r w h x y <<<"$title"
  [ "$w" -gt 20 ] || return 0
  convert "$1" -crop "${w}x400+${x}+$((y + h))" +repage -depth 8 txt:- |
    awk -F'[,: ()]+' -v ox="$x" -v oy="$((y + h))" '
    function near(v, c) { return v >= c - 8 && v <= c + 8 }
    NR > 1 && near($3, 42) && near($4, 76) && near($5, 116) { n++; bx[n] = $1; by[n] = $2; row[$2]++ }
    END {
      for (r in row) if (row[r] > best) best = row[r]
      for (r in row) if (row[r] >= best / 2) { band[r] = 1; if (y0 == "" || r + 0 < y0) y0 = r + 0; if (r + 0 > y1) y1 = r + 0 }
      for (i = 1; i <= n; i++) if (by[i] in band) { col[bx[i]] = 1; if (bx[i] > xmax) xmax = bx[i] }
      for (c = 0; c <= xmax + 3; c++) {
        if (c in col) { if (start == "") start = c; last = c }
        else if (start != "" && c > last + 2) { printf "%d %d\n", ox + (start + last) / 2, oy + (y0 + y1) / 2; start = "" }
      }
    }'
}
