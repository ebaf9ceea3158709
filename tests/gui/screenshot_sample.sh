#!/usr/bin/env bash
# sculptkit --screenshot on the bundled sample: the picture is not blank, the mesh is centred in
# the viewport, and a bad file gives an error message (exit 1), not a crash.
# Usage: screenshot_sample.sh SCULPTKIT WORKDIR
source "$(dirname "$0")/lib.sh"
APP=$1
WORK=$2
start_session "$WORK"

"$APP" --window 1280x800 --screenshot "$WORK/sample.png" >"$WORK/log.txt" 2>&1 || fail "screenshot run failed: $(cat "$WORK/log.txt")"
[ -s "$WORK/sample.png" ] || fail "no PNG written"
[ "$(identify -format '%wx%h' "$WORK/sample.png")" = "1280x800" ] || fail "PNG is not 1280x800"

# Viewport: right of the 300 px panel, below the menu bar, above the status bar.
VIEWPORT=980x740+300+24
sd=$(region_stddev "$WORK/sample.png" "$VIEWPORT")
awk -v s="$sd" 'BEGIN { exit !(s > 0.05) }' || fail "viewport looks blank (stddev $sd)"
read -r cx cy count < <(bright_centroid "$WORK/sample.png" "$VIEWPORT" 0.45)
[ "$cx" != "none" ] || fail "no mesh pixels in the viewport"
echo "mesh centroid in viewport: $cx $cy ($count samples)"
awk -v x="$cx" -v y="$cy" 'BEGIN { exit !(x > 980 * 0.3 && x < 980 * 0.7 && y > 740 * 0.3 && y < 740 * 0.7) }' ||
  fail "mesh not centred: centroid $cx,$cy in a 980x740 viewport"

# A broken file: the error is reported and the app still starts on the sample (exit 0 with the
# screenshot), never a crash.
printf 'v 0 0 0\nf 1 2 3\n' >"$WORK/broken.obj"
"$APP" "$WORK/broken.obj" --screenshot "$WORK/broken.png" >"$WORK/broken.txt" 2>&1 || fail "app failed on a broken file: $(cat "$WORK/broken.txt")"
grep -q "error: .*broken.obj" "$WORK/broken.txt" || fail "no error naming broken.obj: $(cat "$WORK/broken.txt")"
"$APP" --window nonsense >"$WORK/usage.txt" 2>&1 && fail "bad --window accepted"
echo "screenshot_sample: ok"
