#!/usr/bin/env bash
# Lockstep, the team's poses relayed by the convoy: a scout that stalls (SIGSTOP) past its
# liveliness lease is dropped without the tick waiting out --report-wait; resumed, it announces
# itself again and rejoins; a killed scout is dropped the same way; the mission reaches the goal. A
# long map (8000 rows), so that the mission lasts long enough for all this. (Late joins and restarts
# are test_late_join_restart's.) The convoy at half speed, so that the mission outlasts the test's
# steps even on a loaded machine (at full speed an extra monitor once made it end first in CI).
source "$(dirname "$0")/lib.sh"
long=(--set map.height=8000 --set mission.max_ticks=20000 --set mission.scouts=2 --set convoy.v_convoy=0.5)
start world "$BIN/escort-world" --scouts 2 "${long[@]}" --report "$WORK/report.json"
world=${PIDS[-1]}
start convoy "$BIN/escort-convoy" "${long[@]}"
start scout1 "$BIN/escort-scout" --id 1 "${long[@]}"
scout1=${PIDS[-1]}
start scout2 "$BIN/escort-scout" --id 2 "${long[@]}"
scout2=${PIDS[-1]}
"$BIN/escort-spy" wait 300 --timeout 60 >/dev/null || fail "the mission did not reach tick 300"
# The convoy's relay of a tick names the convoy first, then every scout of the roster.
"$BIN/escort-spy" echo team --json -n 1 --timeout 10 >"$WORK/team.json" || fail "no sample on escort/team"
ids=$(grep -o '"robot_id":[0-9]*' "$WORK/team.json" | cut -d: -f2 | tr '\n' ' ')
ticks=$(grep -o '"tick":[0-9]*' "$WORK/team.json" | sort -u | wc -l)
[[ $ids == "0 1 2 " ]] && ((ticks == 1)) || fail "bad team sample: $(cat "$WORK/team.json")"

kill -STOP "$scout2"
wait_log_re "$WORK/world.log" "escort-scout-2 (lost|did not act)" 20 || fail "the world did not drop the stalled scout 2"
kill -CONT "$scout2"
wait_log "$WORK/scout2.log" "dropped from the roster" 20 || fail "scout 2 did not learn it was dropped"
wait_log_re "$WORK/scout2.log" "in the roster from tick [1-9]" 30 || fail "scout 2 did not rejoin"

kill -KILL "$scout1"
wait_log_re "$WORK/world.log" "escort-scout-1 (lost|did not act)" 20 || fail "the world did not drop the killed scout 1"

rc=0; wait_pid "$world" 240 || rc=$?
((rc == 0)) || fail "escort-world exited with $rc"
grep -q '"outcome": "goal_reached"' "$WORK/report.json" || fail "$(head -5 "$WORK/report.json")"
# Deaths and stalls are seen through liveliness: the convoy never had to wait a scout out.
grep -q "missing from some scouts" "$WORK/convoy.log" && fail "the convoy waited out a scout (--report-wait)"
# Scout 2 ends the mission in the roster (its stall may cost it a second drop, when its participant
# is removed after its writer: it announces itself again each time).
last=$(grep "roster" "$WORK/scout2.log" | tail -1)
[[ $last == *"in the roster from tick"* ]] || fail "scout 2 ended out of the roster: $last"
# The report lists both losses: scout 2's stall (its lease expired, or the convoy saw it go first:
# missed_tick), then a new join, and scout 1's death.
lost=$(sed -n '/^  "robots_lost": \[/,/^  \],\?$/p' "$WORK/report.json" | tr -d ' \n')
[[ $lost =~ \"id\":2,\"tick\":[0-9]+,\"cause\":\"(lease_expired|missed_tick)\",\"detected_at\":[0-9.e+]+,\"rejoined_tick\" ]] ||
  fail "robots_lost lacks scout 2's stall and rejoin: $lost"
[[ $lost == *'"id":1,"tick":'*'"cause":"'* ]] || fail "robots_lost lacks scout 1's death: $lost"
# Every report counted lost is a gap the convoy named (a report written while the convoy had
# dropped its writer: the stall can cost one).
named=$(sed -n 's/^escort-convoy: scout [0-9]*: reports \([0-9]*\)\.\.\([0-9]*\) of its writer never came$/\1 \2/p' \
  "$WORK/convoy.log" | awk '{ n += $2 - $1 + 1 } END { print n + 0 }')
grep -q "^  \"patches_lost\": $named,\$" "$WORK/report.json" ||
  fail "patches_lost is not the gaps the convoy named ($named): $(grep '"patches_' "$WORK/report.json")"
echo "scout 2 rejoined $(grep -o 'from tick [0-9]*' "$WORK/scout2.log" | tail -1)"
echo "ok"
