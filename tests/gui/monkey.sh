#!/usr/bin/env bash
# Robustness ("monkey") test: a seeded random sequence of clicks, drags, wheel turns, key presses
# (every shortcut of the command table except Quit) and menu use on the bundled sample, for a
# bounded time. Then: the app is still running; it closes its popups, makes one edit and writes
# the autosave; exporting that state and quitting exits cleanly (status 0, recovery file gone);
# a second start restores the autosave copy, and its export equals the first bit for bit. Any
# sanitizer report in a sanitizer build's log fails the test.
# Replay: MONKEY_SEED=N (default 1) gives the same action sequence; the actions are listed in
# WORKDIR/actions.txt. MONKEY_ACTIONS (default 150) and MONKEY_SECONDS (default 40) bound the run.
# Usage: monkey.sh SCULPTKIT SCULPTKIT_CLI WORKDIR
HERE=$(dirname "$(readlink -f "$0")")
source "$HERE/lib.sh"
APP=$(readlink -f "$1")
CLI=$(readlink -f "$2")
WORK=$(readlink -f "$3")
SEED=${MONKEY_SEED:-1}
ACTIONS=${MONKEY_ACTIONS:-150}
SECONDS_BOUND=${MONKEY_SECONDS:-40}
start_session "$WORK"
RECOVERY="$XDG_STATE_HOME/sculptkit/recovery.skr"
cd "$WORK"  # the file popup starts here: whatever the monkey saves stays inside WORK
# A sanitizer build reports to the log and exits non-zero at the first finding.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$HERE/lsan_system_libs.supp}

sanitizer_clean() {
  ! grep -Eq "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|SUMMARY: UndefinedBehaviorSanitizer" "$1"
}

# Every shortcut but Quit (the test asks for that itself), as xdotool key names.
mapfile -t KEYS < <("$APP" --list-shortcuts | cut -f1 | grep -vx "ctrl+q")
[ "${#KEYS[@]}" -ge 20 ] || fail "--list-shortcuts listed ${#KEYS[@]} shortcuts"

# Menu bar titles (x of the title) and the y range of their items; File stops above Quit.
MENU_X=(25 70 114 160 208)
MENU_LAST_Y=(110 170 170 170 120)

R=0
rnd() { R=$((RANDOM % $1)); }  # sets R (no subshell: RANDOM must advance here)
log_action() { echo "$*" >>"$WORK/actions.txt"; }
click_at() {  # X Y BUTTON: press and release in separate frames
  xdotool mousemove "$1" "$2"
  sleep 0.08
  xdotool mousedown "$3"
  sleep 0.08
  xdotool mouseup "$3"
}
close_menus() { click_at 640 790 1; }  # the status bar: no widgets, closes an open menu

# Uniform over the window below the menu bar: the tool panel, the viewport, dialogs, status bar.
random_click() {
  rnd 1280; local x=$R
  rnd 780; local y=$((R + 20))
  rnd 10; local button=$((R < 7 ? 1 : R < 9 ? 3 : 2))
  log_action "click $x $y button $button"
  click_at "$x" "$y" "$button"
}

# A drag over the viewport: paints on the mesh, orbits off it, pans (MMB) or dollies (Alt+RMB).
random_drag() {
  rnd 960; local x=$((R + 310))
  rnd 740; local y=$((R + 30))
  rnd 400; local dx=$((R - 200))
  rnd 400; local dy=$((R - 200))
  rnd 8; local kind=$R
  local button=1 modifier=""
  case $kind in
    5) button=2 ;;
    6) button=3; modifier=alt ;;
    7) modifier=ctrl ;;  # subtracting stroke
  esac
  log_action "drag $x $y by $dx $dy button $button ${modifier:-plain}"
  xdotool mousemove "$x" "$y"
  sleep 0.05
  [ -n "$modifier" ] && xdotool keydown "$modifier"
  xdotool mousedown "$button"
  for step in 1 2 3 4 5 6; do
    xdotool mousemove "$((x + dx * step / 6))" "$((y + dy * step / 6))"
    sleep 0.04
  done
  xdotool mouseup "$button"
  [ -n "$modifier" ] && xdotool keyup "$modifier"
  return 0
}

random_wheel() {
  rnd 960; local x=$((R + 310))
  rnd 740; local y=$((R + 30))
  rnd 2; local button=$((4 + R))
  log_action "wheel $x $y button $button"
  xdotool mousemove "$x" "$y" click "$button"
}

random_key() {
  rnd "${#KEYS[@]}"
  log_action "key ${KEYS[$R]}"
  xdotool key "${KEYS[$R]}"
}

random_menu() {
  rnd 5; local menu=$R
  rnd $((MENU_LAST_Y[menu] - 26)); local y=$((R + 28))
  log_action "menu ${MENU_X[$menu]} item at y $y"
  click_at "${MENU_X[$menu]}" 9 1
  sleep 0.2
  click_at "$((MENU_X[menu] + 30))" "$y" 1
  sleep 0.1
  close_menus
}

"$APP" --window 1280x800 --autosave-seconds 2 >"$WORK/log1.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log1.txt" "vertices" 60 || fail "app did not start: $(cat "$WORK/log1.txt")"
settle 2

# --- the monkey ---
RANDOM=$SEED
: >"$WORK/actions.txt"
echo "monkey: seed $SEED, at most $ACTIONS actions in $SECONDS_BOUND s, ${#KEYS[@]} shortcuts"
start=$(date +%s)
done_actions=0
for ((i = 0; i < ACTIONS; i++)); do
  [ $(($(date +%s) - start)) -ge "$SECONDS_BOUND" ] && break
  rnd 100
  if [ $R -lt 30 ]; then random_key
  elif [ $R -lt 55 ]; then random_click
  elif [ $R -lt 75 ]; then random_drag
  elif [ $R -lt 85 ]; then random_wheel
  else random_menu
  fi
  rnd 4; sleep "0.$((R + 1))"
  done_actions=$((i + 1))
  if ! running "$APP_PID"; then
    status=0
    wait "$APP_PID" || status=$?
    APP_PID=
    fail "the app died (status $status) after action $done_actions of seed $SEED ($(tail -1 "$WORK/actions.txt")): $(tail -20 "$WORK/log1.txt")"
  fi
done
echo "monkey: $done_actions actions in $(($(date +%s) - start)) s"
sanitizer_clean "$WORK/log1.txt" || fail "sanitizer report during the monkey run: $(cat "$WORK/log1.txt")"

# --- calm down: close menus and popups (Esc cancels, Enter closes Rename), then one known edit ---
settle 2
for key in Escape Escape Return Escape Escape; do
  close_menus
  xdotool key "$key"
  settle 0.4
done
close_menus
settle 1
running "$APP_PID" || fail "the app died while its popups were closed: $(tail -20 "$WORK/log1.txt")"
# The monkey may have hidden or locked the sample's one part, which leaves nothing selectable:
# show every part, and unlock it when the app's last parts line says it is locked.
xdotool key ctrl+shift+h
settle 0.5
last_parts=$(grep "^sculptkit: parts: " "$WORK/log1.txt" | tail -1)
case "$last_parts" in *"locked none"*|"") ;; *) xdotool key ctrl+l; settle 0.5 ;; esac
touch "$WORK/before_edit"
xdotool key ctrl+i  # invert the selection: always an edit, so there is unsaved work to autosave
# The autosave (every 2 s while the state changes) must catch up with the edit, then stay put.
for _ in $(seq 1 150); do [ "$RECOVERY" -nt "$WORK/before_edit" ] && break; sleep 0.2; done
[ "$RECOVERY" -nt "$WORK/before_edit" ] || fail "no autosave after the edit: $(tail -20 "$WORK/log1.txt")"
settle 3
cp "$RECOVERY" "$WORK/monkey.skr"
settle 3
cmp -s "$RECOVERY" "$WORK/monkey.skr" || fail "the autosave kept changing without input"
shot "$WORK/1_after_monkey.png"

# Export through the file popup (try_export); a second attempt after closing the error is allowed
# and reported.
export_final() {
  local path=$1 log=$2 attempt
  for attempt in 1 2; do
    try_export "$path" "$log" 30 2 && return 0
    echo "monkey: export attempt $attempt not reported: $(grep 'error' "$log" | tail -1)"
    xdotool key Escape
    settle 1
  done
  fail "export to $path not reported: $(tail -20 "$log")"
}

# --- the state the autosave holds, exported; then a clean quit ---
export_final "$WORK/final.glb" "$WORK/log1.txt"
settle 1
xdotool key ctrl+q
status=0
wait "$APP_PID" || status=$?
APP_PID=
[ "$status" -eq 0 ] || fail "app exited with status $status: $(tail -20 "$WORK/log1.txt")"
[ -e "$RECOVERY" ] && fail "clean quit left the recovery file behind"
sanitizer_clean "$WORK/log1.txt" || fail "sanitizer report at exit: $(cat "$WORK/log1.txt")"

# --- the autosave restores: a second start, Enter, export ---
cp "$WORK/monkey.skr" "$RECOVERY"
"$APP" --window 1280x800 >"$WORK/log2.txt" 2>&1 &
APP_PID=$!
wait_for_log "$WORK/log2.txt" "vertices" 60 || fail "app did not restart: $(cat "$WORK/log2.txt")"
settle 2
xdotool key Return
wait_for_log "$WORK/log2.txt" "restored unsaved work" 60 || fail "restore not reported: $(cat "$WORK/log2.txt")"
settle 2
shot "$WORK/2_restored.png"
export_final "$WORK/restored.glb" "$WORK/log2.txt"
settle 1
xdotool key ctrl+q
wait "$APP_PID" || fail "restored app exited with an error: $(tail -20 "$WORK/log2.txt")"
APP_PID=
sanitizer_clean "$WORK/log2.txt" || fail "sanitizer report in the restored session: $(cat "$WORK/log2.txt")"

# --- the restored document is the autosaved one: same sculpts, same positions ---
"$CLI" info "$WORK/final.glb" >"$WORK/info_final.txt" 2>&1 || fail "info failed: $(cat "$WORK/info_final.txt")"
"$CLI" info "$WORK/restored.glb" >"$WORK/info_restored.txt" 2>&1 || fail "info failed: $(cat "$WORK/info_restored.txt")"
mapfile -t SCULPTS < <(sed -n 's/^  \([^ ]*\)  max displacement.*/\1/p' "$WORK/info_final.txt")
# The sculpt rows (name and max displacement); the part rows name the file's mesh, which a
# restored document (no source scene) names anew.
sculpt_rows() { grep "  max displacement " "$1" | sed 's/  on: .*//'; }
diff <(sculpt_rows "$WORK/info_final.txt") <(sculpt_rows "$WORK/info_restored.txt") ||
  fail "restored sculpt list differs from the autosaved one"
"$CLI" compare "$WORK/final.glb" "$WORK/restored.glb" >"$WORK/cmp_rest.txt" 2>&1 || fail "compare failed: $(cat "$WORK/cmp_rest.txt")"
grep -q "^max: 0 " "$WORK/cmp_rest.txt" || fail "restored rest differs: $(cat "$WORK/cmp_rest.txt")"
for name in "${SCULPTS[@]}"; do
  "$CLI" compare "$WORK/final.glb" "$WORK/restored.glb" --sculpt "$name" >"$WORK/cmp.txt" 2>&1 ||
    fail "compare $name failed: $(cat "$WORK/cmp.txt")"
  grep -q "^max: 0 " "$WORK/cmp.txt" || fail "restored $name differs: $(cat "$WORK/cmp.txt")"
done
echo "monkey: ok (seed $SEED, $done_actions actions, ${#SCULPTS[@]} sculpts restored)"
