#!/usr/bin/env bash
# Every topic a live mission has (escort-spy list: what the world, convoy and scouts create) is one
# the spy's table knows: echo takes a sample of each, and `record` stores samples of each but
# escort/intruders (the clock carries its states); escort/mission holds the world's configuration
# (a non-default --set included), and `play` republishes it to a live `echo mission`.
source "$(dirname "$0")/mission.sh"
mission 2 --set scout.r_scout=12
"$BIN/escort-spy" wait 20 --timeout 60 >/dev/null || fail "the mission did not reach tick 20"

"$BIN/escort-spy" list --json --seconds 3 >"$WORK/list.json" || fail "escort-spy list failed"
mapfile -t topics < <(jq -r '.topics[] | select(.writers > 0) | .topic' "$WORK/list.json")
((${#topics[@]} >= 12)) || fail "list shows ${#topics[@]} written topics: ${topics[*]}"
for t in "${topics[@]}"; do
  rc=0; "$BIN/escort-spy" echo "$t" --json --count 1 --timeout 15 >"$WORK/one.json" 2>&1 || rc=$?
  ((rc == 0)) && jq -e . "$WORK/one.json" >/dev/null || fail "echo $t: exit $rc: $(cat "$WORK/one.json")"
done
echo "echo: a sample of each of the ${#topics[@]} topics list shows: ${topics[*]}"

"$BIN/escort-spy" record "$WORK/mission.db" --duration 6 >"$WORK/record.log" 2>&1 || fail "record failed: $(cat "$WORK/record.log")"
for t in "${topics[@]}"; do
  [[ $t == escort/intruders ]] && continue
  n=$("$BIN/escort-spy" echo "$t" --from "$WORK/mission.db" --json | wc -l) || fail "echo $t --from failed"
  ((n >= 1)) || fail "the recording has no sample of $t: $(cat "$WORK/record.log")"
done
r=$("$BIN/escort-spy" echo mission --from "$WORK/mission.db" --field config.scout.r_scout --count 1)
[[ $r == 12 ]] || fail "the recorded escort/mission has scout.r_scout $r, not the world's 12"
echo "record: samples of every topic but escort/intruders; escort/mission with scout.r_scout $r"

# The mission gone, the recording played on its domain to an echo started before.
kill -TERM "$WORLD" "$CONVOY" "${SCOUT[@]}"
for pid in "$WORLD" "$CONVOY" "${SCOUT[@]}"; do wait_pid "$pid" 20 || true; done
start echo "$BIN/escort-spy" echo mission --json --count 1 --timeout 60
echo_pid=${PIDS[-1]}
wait_for 10 has_participant "$echo_pid" || fail "the live echo did not join"
"$BIN/escort-spy" play "$WORK/mission.db" --rate 0 --start-delay 1 --linger 2 >"$WORK/play.log" 2>&1 ||
  fail "play failed: $(cat "$WORK/play.log")"
wait_pid "$echo_pid" 20 || fail "the live echo saw no replayed escort/mission: $(cat "$WORK/echo.log" "$WORK/play.log")"
[[ $(jq '.config["scout.r_scout"]' "$WORK/echo.log") == 12 ]] || fail "replayed escort/mission: $(cat "$WORK/echo.log")"
grep -q "skipping" "$WORK/play.log" && fail "play skipped topics: $(cat "$WORK/play.log")"
echo "play: $(cat "$WORK/play.log"); the live echo got escort/mission with scout.r_scout 12"
echo "ok"
