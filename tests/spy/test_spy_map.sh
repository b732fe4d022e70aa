#!/usr/bin/env bash
# escort-spy map under tmux against a live mission (world, convoy, 2 scouts): the screen shows the
# convoy's glyph 'C' and a scout's id on the map (not only in the status line), and q quits and
# restores the terminal.
source "$(dirname "$0")/mission.sh"
command -v tmux >/dev/null || fail "tmux is missing (scripts/debian-packages.txt)"
mission 2
"$BIN/escort-spy" wait 20 --timeout 60 >/dev/null || fail "the mission did not reach tick 20"
session="escort-spy-test-$$"
extra_cleanup() { tmux kill-session -t "$session" 2>/dev/null; }
tmux new-session -d -s "$session" -x 120 -y 40 "ESCORT_DOMAIN=$ESCORT_DOMAIN '$BIN/escort-spy' map --follow 0 --scale 2; sleep 30"
has_robots() {
  tmux capture-pane -p -t "$session" >"$WORK/screen.txt"
  head -n -1 "$WORK/screen.txt" >"$WORK/map.txt"  # the map, without the status line
  grep -q 'C' "$WORK/map.txt" && grep -q '[12]' "$WORK/map.txt"
}
wait_for 15 has_robots || fail "no convoy and scout on the map: $(cat "$WORK/screen.txt")"
grep -q '▀' "$WORK/map.txt" || fail "no half-block terrain: $(cat "$WORK/screen.txt")"
tail -n 1 "$WORK/screen.txt" | grep -q "tick [0-9]" || fail "no status line: $(tail -n 1 "$WORK/screen.txt")"
echo "map: $(grep -c . "$WORK/map.txt") lines, convoy and scouts shown; status: $(tail -n 1 "$WORK/screen.txt")"
tmux send-keys -t "$session" q
sleep 1
tmux capture-pane -p -t "$session" >"$WORK/after.txt"
grep -q '▀' "$WORK/after.txt" && fail "q did not leave the map: $(cat "$WORK/after.txt")"
echo "ok"
