#!/usr/bin/env bash
# escort-view: in a window under Xvfb beside a live lockstep mission, the screen shows the convoy's
# colour where escort/status puts the convoy at the end; headless, --png FILE --at-tick N draws it
# where the status of that tick puts it; --at-tick past the mission's end exits 1; bad input exits 2.
source "$(dirname "$0")/lib.sh"
for tool in Xvfb xwd xwdtopnm pnmdepth pngtopnm pnmcut pnmtoplainpnm; do
  command -v "$tool" >/dev/null || fail "$tool missing (scripts/debian-packages.txt: xvfb x11-apps netpbm)"
done
head_domain=$((ESCORT_DOMAIN + 1))
blue="30 90 230"  # core/render.hpp's convoy colour (0x1E5AE6)
bar="30 34 40"    # escort-view's status bar background
bar_height=48     # tools/src/view_draw.hpp kBarHeight

# pixels PNM: one "R G B" line per pixel, row by row (after a "W H" line).
pixels() {
  pnmtoplainpnm "$1" | tr -s ' \n' '\n\n' | awk 'NR == 2 { w = $1 } NR == 3 { print w, $1 }
    NR > 4 { c[(NR - 5) % 3] = $1; if ((NR - 5) % 3 == 2) print c[0], c[1], c[2] }'
}
# colour_at PNM X Y HALF R G B: pixels of colour R G B in the square of side 2 HALF + 1 around (X, Y).
colour_at() {
  pnmcut -left $(($2 - $4)) -top $(($3 - $4)) -width $((2 * $4 + 1)) -height $((2 * $4 + 1)) "$1" >"$WORK/cut.ppm"
  pixels "$WORK/cut.ppm" | awk -v want="$5 $6 $7" 'NR > 1 && $0 == want { ++n } END { print n + 0 }'
}
# origin PPM: "X Y" of the first pixel (row by row) of the status bar's colour: the frame's top-left corner.
origin() {
  pixels "$1" | awk -v want="$bar" 'NR == 1 { w = $1 } NR > 1 && $0 == want { p = NR - 2; print p % w, int(p / w); exit }'
}
# last_status LOG [TICK]: the JSON of the last status line (of tick TICK) of an `escort-spy echo status` log.
last_status() {
  jq -c --argjson t "${2:-null}" '.. | objects | select(has("phase") and has("convoy")) | select($t == null or .tick == $t)' "$1" | tail -n 1
}

# 1. The window, under Xvfb (it picks a free display and prints its number).
start xvfb Xvfb -displayfd 1 -screen 0 600x1200x24 -nolisten tcp
wait_log_re "$WORK/xvfb.log" '^[0-9]+$' 10 || fail "Xvfb did not start"
export DISPLAY=":$(grep -E '^[0-9]+$' "$WORK/xvfb.log" | head -n 1)"
start view "$BIN/escort-view"
start status "$BIN/escort-spy" echo status --json
wait_for 10 has_participant "${PIDS[-1]}" || fail "escort-spy echo did not join"
"$BIN/escort-launch" -q --seed 2 --scouts 3 --report "$WORK/live.json" --logs "$WORK/logs" >"$WORK/launch.log" 2>&1 ||
  fail "the mission failed: $(tail -5 "$WORK/launch.log")"
wait_log "$WORK/view.log" "finished" 20 || fail "escort-view did not show the mission's end: $(cat "$WORK/view.log")"
grep -q "map 250x1000 cells at (0, $bar_height), 1 px per cell" "$WORK/view.log" || fail "layout: $(cat "$WORK/view.log")"
sleep 0.5
xwd -root -silent | xwdtopnm 2>/dev/null | pnmdepth 255 >"$WORK/screen.ppm" || fail "no screenshot"
read -r ox oy < <(origin "$WORK/screen.ppm") || true
[[ -n ${oy:-} ]] || fail "the window is not on the screen"
final=$(last_status "$WORK/status.log")
[[ $(jq -r .phase <<<"$final") == finished ]] || fail "no final status: $final"
cx=$(jq '.convoy[0] | floor' <<<"$final") cy=$(jq '.convoy[1] | floor' <<<"$final")
n=$(colour_at "$WORK/screen.ppm" $((ox + cx)) $((oy + bar_height + cy)) 3 $blue)
((n >= 12)) || fail "the screen has $n convoy-blue pixels around ($cx, $cy), where the status puts the convoy"
echo "window at ($ox, $oy): $n convoy-blue pixels around the convoy's final cell ($cx, $cy)"

# 2. Headless: the picture at tick 150, and a tick the mission never reaches.
export ESCORT_DOMAIN=$head_domain
start status2 "$BIN/escort-spy" echo status --json
wait_for 10 has_participant "${PIDS[-1]}" || fail "escort-spy echo did not join domain $head_domain"
start at150 "$BIN/escort-view" --png "$WORK/at150.png" --at-tick 150 --timeout 120
at150=${PIDS[-1]}
start never "$BIN/escort-view" --png "$WORK/never.png" --at-tick 1000000 --timeout 120
never=${PIDS[-1]}
"$BIN/escort-launch" -q --seed 2 --scouts 3 --report "$WORK/live2.json" --logs "$WORK/logs2" >"$WORK/launch2.log" 2>&1 ||
  fail "the second mission failed: $(tail -5 "$WORK/launch2.log")"
wait_pid "$at150" 30 || fail "escort-view --at-tick 150 failed: $(cat "$WORK/at150.log")"
set +e
wait_pid "$never" 30
rc_never=$?
set -e
((rc_never == 1)) || fail "escort-view --at-tick past the end exited $rc_never, not 1: $(cat "$WORK/never.log")"
[[ ! -e $WORK/never.png ]] || fail "escort-view wrote a picture of a tick the mission never reached"
tick=$(grep -oE 'at tick [0-9]+' "$WORK/at150.log" | grep -oE '[0-9]+')
((tick >= 150)) || fail "the picture is of tick $tick"
st=$(last_status "$WORK/status2.log" "$tick")
[[ -n $st ]] || fail "no status of tick $tick in the live echo"
cx=$(jq '.convoy[0] | floor' <<<"$st") cy=$(jq '.convoy[1] | floor' <<<"$st")
pngtopnm "$WORK/at150.png" >"$WORK/at150.ppm"
n=$(colour_at "$WORK/at150.ppm" "$cx" $((bar_height + cy)) 3 $blue)
((n >= 12)) || fail "the PNG of tick $tick has $n convoy-blue pixels around ($cx, $cy), where the status puts the convoy"
echo "--png at tick $tick: $n convoy-blue pixels around ($cx, $cy); --at-tick 1000000 exited 1"

# 3. Bad input.
set +e
"$BIN/escort-view" --png "$WORK/x.png" >/dev/null 2>&1; rc_alone=$?
"$BIN/escort-view" --scale 0 >/dev/null 2>&1; rc_scale=$?
"$BIN/escort-view" --set scout.r_scout=-1 --png "$WORK/x.png" --at-tick 1 >/dev/null 2>&1; rc_set=$?
set -e
((rc_alone == 2 && rc_scale == 2 && rc_set == 2)) || fail "bad input: --png alone $rc_alone, --scale 0 $rc_scale, bad --set $rc_set"
"$BIN/escort-view" --help | grep -q -- "--at-tick" || fail "--help does not list --at-tick"
echo "ok"
