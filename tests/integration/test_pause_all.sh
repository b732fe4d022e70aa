#!/usr/bin/env bash
# A pause of every process at once (a suspended VM or laptop, a host that stops scheduling): each
# one, resumed, finds every peer's lease run out before it reads their samples, and drops them all.
# The lockstep mission must go on: the world writes the clock of its tick again
# (wire::timing::kClockRepeat), the convoy answers with its relay again, dropped scouts announce
# themselves and rejoin. Two pauses: 3 s (past every lease), and 12 s (past mission.clock_timeout
# and stall_timeout: a process does not blame a peer for the time it was stopped itself).
source "$(dirname "$0")/lib.sh"
long=(--set map.height=4000 --set mission.max_ticks=20000 --set mission.scouts=2 --set convoy.v_convoy=0.5)
start world "$BIN/escort-world" --scouts 2 "${long[@]}" --report "$WORK/report.json"
world=${PIDS[-1]}
start convoy "$BIN/escort-convoy" "${long[@]}"
start scout1 "$BIN/escort-scout" --id 1 "${long[@]}"
start scout2 "$BIN/escort-scout" --id 2 "${long[@]}"
team=("${PIDS[@]}")
now() { sed -n 's/^escort-world: tick *\([0-9]*\) .*/\1/p' "$WORK/world.log" | tail -n 1; }
pause() {  # pause SECONDS: stops the four processes at once, resumes them, waits for 300 more ticks
  kill -STOP "${team[@]}"
  sleep "$1"
  kill -CONT "${team[@]}"
  local next=$(($(now) + 300))
  "$BIN/escort-spy" wait "$next" --timeout 60 >/dev/null || fail "the mission did not reach tick $next after a $1 s pause"
  echo "tick $next reached after a $1 s pause"
}
"$BIN/escort-spy" wait 200 --timeout 60 >/dev/null || fail "the mission did not reach tick 200"
pause 3
pause 12
rc=0; wait_pid "$world" 240 || rc=$?
((rc == 0)) || fail "escort-world exited with $rc"
grep -q '"outcome": "goal_reached"' "$WORK/report.json" || fail "$(grep '"outcome"' "$WORK/report.json")"
for i in 1 2 3; do
  rc=0; wait_pid "${team[$i]}" 20 || rc=$?
  ((rc == 0)) || fail "${team[$i]} exited with $rc: $(tail -n 2 "$WORK/$([[ $i == 1 ]] && echo convoy || echo scout$((i - 1))).log")"
done
for s in 1 2; do
  last=$(grep "roster" "$WORK/scout$s.log" | tail -1)
  [[ $last == *"in the roster from tick"* ]] || fail "scout $s ended out of the roster: $last"
done
grep -q "world stopped ticking\|the world has gone" "$WORK"/scout*.log "$WORK/convoy.log" && fail "a robot blamed the world for its own pause"
echo "ok"
