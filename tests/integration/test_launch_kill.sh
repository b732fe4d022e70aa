#!/usr/bin/env bash
# escort-launch kills scheduled scouts with SIGKILL, reports it, the team goes on without them, and
# nothing is left behind: no process, no stale shared-memory file of this run.
source "$(dirname "$0")/lib.sh"
before=$(ls /dev/shm | sort)
start launch "$BIN/escort-launch" --seed 5 --scouts 6 --kill 2@150 --kill 5@300 --report "$WORK/r.json" \
  --picture "$WORK/m.png" --logs "$WORK/logs"
launcher=${PIDS[-1]}
# Lockstep children run under SCHED_BATCH (policy 3, field 41 of /proc/PID/stat), threads included.
wait_log "$WORK/launch.log" "started escort-scout-1 " 20 || fail "the launcher did not start scout 1"
scout1=$(sed -n 's/^started escort-scout-1 *pid \([0-9]*\)$/\1/p' "$WORK/launch.log")
# Once the mission runs, scout 1 has all its DDS entities, and with them all its threads.
"$BIN/escort-spy" wait 1 --timeout 60 >/dev/null || fail "the mission did not start"
for task in /proc/"$scout1"/task/*; do
  policy=$(sed 's/^.*) //' "$task/stat" | awk '{print $39}')
  [[ $policy == 3 ]] || fail "scout 1 thread ${task##*/} runs under policy $policy, not SCHED_BATCH (3)"
done
rc=0
wait_pid "$launcher" 120 || rc=$?
cp "$WORK/launch.log" "$WORK/out.log"
cat "$WORK/out.log"
((rc == 0)) || fail "escort-launch exited $rc"
# The launcher kills when it sees the mission at or past the tick (it polls escort/status).
killed_at() { sed -n "s/^killed escort-scout-$1 (pid [0-9]*) at tick \([0-9]*\)$/\1/p" "$WORK/out.log"; }
t2=$(killed_at 2) t5=$(killed_at 5)
[[ -n $t2 ]] && ((t2 >= 150 && t2 < 250)) || fail "scout 2 not killed at tick 150 (got '${t2}')"
[[ -n $t5 ]] && ((t5 >= 300 && t5 < 400)) || fail "scout 5 not killed at tick 300 (got '${t5}')"
# The world drops a dead scout on its lost liveliness, or when the convoy's relay of a tick no longer
# names it (the convoy saw the liveliness go first); the convoy must not have waited it out.
grep -qE "escort-scout-2 (lost|did not act)" "$WORK/logs/escort-world.log" || fail "the world did not drop scout 2"
grep -q "missing from some scouts" "$WORK/logs/escort-convoy.log" &&
  fail "the convoy waited out a dead scout (--report-wait) instead of seeing its liveliness go"
grep -q '"outcome": "goal_reached"' "$WORK/r.json" || fail "mission failed"
# Only the launcher knows it killed them: robots_lost says so, the world's own sight kept.
lost=$(sed -n '/^  "robots_lost": \[/,/^  \],\?$/p' "$WORK/r.json" | tr -d ' \n')
for id in 2 5; do
  [[ $lost == *"\"id\":$id,\"tick\":"*'"cause":"killed_by_launcher"'* ]] || fail "robots_lost lacks scout $id: $lost"
done
for id in 2 5; do  # (a loaded machine can make the world lose others for a moment: they rejoin)
  grep -q "^lost: .*escort-scout-$id at tick [0-9]* (killed_by_launcher)" "$WORK/out.log" ||
    fail "the launcher did not tell scout $id's loss"
done
[[ -s $WORK/m.png ]] || fail "no picture"
for pid in $(grep -o 'pid [0-9]*' "$WORK/out.log" | awk '{print $2}'); do
  kill -0 "$pid" 2>/dev/null && fail "process $pid is still running"
done
after=$(ls /dev/shm | sort)
new=$(comm -13 <(echo "$before") <(echo "$after") | grep -cE "fastrtps|fast_datasharing" || true)
((new == 0)) || fail "stale shared-memory files left: $(comm -13 <(echo "$before") <(echo "$after"))"
# --strict: the same kind of mission, goal reached, is a failure once a robot died.
rc=0
"$BIN/escort-launch" -q --seed 5 --scouts 3 --kill 2@30 --strict --set map.height=200 --report "$WORK/s.json" \
  --logs "$WORK/strict-logs" >"$WORK/strict.log" 2>&1 || rc=$?
grep -q '"outcome": "goal_reached"' "$WORK/s.json" || fail "the --strict mission did not reach the goal"
((rc == 1)) || fail "escort-launch --strict exited $rc after a death: $(cat "$WORK/strict.log")"
echo "ok"
