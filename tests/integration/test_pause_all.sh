#!/usr/bin/env bash
# A pause of every process at once (a suspended VM or laptop, a host that stops scheduling): each
# one, resumed, finds every peer's lease run out before it reads their samples, and drops them all.
# The lockstep mission goes on: the world writes the clock of its tick again
# (wire::timing::kClockRepeat), the convoy answers with its relay again, the dropped scouts
# announce themselves and rejoin. Then one scout stopped for 6 s, past mission.clock_timeout (3 s here):
# resumed, it does not blame the world for the time it was stopped itself (PauseGauge), it rejoins.
# What is checked is the recovery, not the outcome. A known defect (label known_defect, outside
# make test; make test-pause runs it PAUSE_RUNS times): Fast DDS 2.9 does not always recover from
# the pause of every process, one path can stay matched and silent (docs/performance.md, "Pauses").
source "$(dirname "$0")/lib.sh"
long=(--set map.height=8000 --set mission.max_ticks=60000 --set mission.scouts=2 --set convoy.v_convoy=0.25
  --set mission.clock_timeout=3)
start world "$BIN/escort-world" --scouts 2 "${long[@]}" --report "$WORK/report.json"
world=${PIDS[-1]}
start convoy "$BIN/escort-convoy" "${long[@]}"
start scout1 "$BIN/escort-scout" --id 1 "${long[@]}"
scout1=${PIDS[-1]}
start scout2 "$BIN/escort-scout" --id 2 "${long[@]}"
team=("${PIDS[@]}")
now() { sed -n 's/^escort-world: tick *\([0-9]*\) .*/\1/p' "$WORK/world.log" | tail -n 1; }
# waits until the world has logged a tick past NEXT with the whole team (roster 3) in it
team_back() { awk -v n="$1" '/^escort-world: tick/ && $3 >= n && $NF == 3 { found = 1 } END { exit !found }' "$WORK/world.log"; }
"$BIN/escort-spy" wait 200 --timeout 60 >/dev/null || fail "the mission did not reach tick 200"

kill -STOP "${team[@]}"
sleep 3
kill -CONT "${team[@]}"
next=$(($(now) + 300))
wait_for 60 team_back "$next" || fail "no tick past $next with the whole team after a 3 s pause of every process: $(tail -n 3 "$WORK/world.log")"
echo "every process paused 3 s: the whole team at tick $next"

kill -STOP "$scout1"
sleep 6
kill -CONT "$scout1"
next=$(($(now) + 300))
wait_for 60 team_back "$next" || fail "no tick past $next with the whole team after scout 1 was stopped 6 s: $(tail -n 3 "$WORK/scout1.log")"
last=$(grep "roster" "$WORK/scout1.log" | tail -1)
[[ $last == *"in the roster from tick"* ]] || fail "scout 1 is out of the roster: $last"
echo "scout 1 stopped 6 s: rejoined, the whole team at tick $next"

for pid in "${team[@]}"; do kill -0 "$pid" 2>/dev/null || fail "process $pid exited: $(tail -n 2 "$WORK"/*.log)"; done
grep -q "world stopped ticking\|the world has gone" "$WORK"/scout*.log "$WORK/convoy.log" && fail "a robot blamed the world for its own pause"
echo "ok"
