#!/usr/bin/env bash
# escort-view draws the mission's sensor ranges (escort/mission), not this host's configuration: a
# mission started with non-default convoy.r_convoy and scout.r_scout, a viewer with none, and the
# circles in its picture have the mission's radii (not the defaults). Keys, headless (--keys): k
# dims the unsensed cells, d tints the danger near sighted intruders, s writes each frame as a PNG.
source "$(dirname "$0")/mission.sh"
for tool in pngtopnm python3; do command -v "$tool" >/dev/null || fail "$tool missing (scripts/debian-packages.txt: netpbm)"; done
# Intruders dense and never forgotten: the danger layer has sightings to draw by tick 50.
mission 2 --set scout.r_scout=12 --set convoy.r_convoy=9 --set intruders.count=400 --set planner.intruder_memory=1000000
"$BIN/escort-spy" wait 40 --timeout 60 >/dev/null || fail "the mission did not reach tick 40"
check="$ESCORT_SOURCE_DIR/tests/spy/view_check.py"
mkdir -p "$WORK/snaps"
"$BIN/escort-view" --png "$WORK/final.png" --at-tick 50 --timeout 60 --keys "s k s d s" --snapshot-dir "$WORK/snaps" \
  >"$WORK/view.log" 2>&1 || fail "escort-view failed: $(cat "$WORK/view.log")"
grep -q "sensor ranges convoy.r_convoy 9, scout.r_scout 12 (escort/mission)" "$WORK/view.log" ||
  fail "the view did not take the mission's ranges: $(cat "$WORK/view.log")"
mapfile -t snaps < <(grep -oE 'snapshot [^ ]+\.png' "$WORK/view.log" | cut -d' ' -f2)
((${#snaps[@]} == 3)) || fail "${#snaps[@]} snapshots for 3 s keys: $(cat "$WORK/view.log")"
for f in "${snaps[@]}" "$WORK/final.png"; do pngtopnm "$f" >"${f%.png}.ppm" || fail "not a PNG: $f"; done
read -r cx cy < <(grep -oE 'convoy \([0-9.]+, [0-9.]+\)' "$WORK/view.log" | tr -d '(),' | cut -d' ' -f2,3)
python3 "$check" ranges "${snaps[0]%.png}.ppm" "$cx" "$cy" 9 12 15 30 || fail "the circles do not have the mission's radii"
python3 "$check" keys 250 "${snaps[0]%.png}.ppm" "${snaps[1]%.png}.ppm" "${snaps[2]%.png}.ppm" "$WORK/final.ppm" ||
  fail "the keys did not change the picture as they should"

rc=0; "$BIN/escort-view" --keys "k x" --png "$WORK/x.png" --at-tick 1 >"$WORK/bad.log" 2>&1 || rc=$?
((rc == 2)) || fail "--keys with an unknown key: exit $rc"
rc=0; "$BIN/escort-view" --keys "k" >"$WORK/bad.log" 2>&1 || rc=$?
((rc == 2)) || fail "--keys without --png: exit $rc"
echo "ok"
