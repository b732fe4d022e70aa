#!/usr/bin/env bash
# Exit codes tell the outcome: a lockstep mission cut short by mission.max_ticks ends in a timeout
# and exits 1, from escort-world and from escort-launch alike; a mission that reaches the goal exits 0.
source "$(dirname "$0")/lib.sh"
outcome() { grep -o '"outcome": "[a-z_]*"' "$1" | cut -d'"' -f4; }  # outcome REPORT

short=(--set mission.max_ticks=30 --set mission.scouts=2)
start world "$BIN/escort-world" --scouts 2 "${short[@]}" --report "$WORK/world.json"
world=${PIDS[-1]}
start convoy "$BIN/escort-convoy" "${short[@]}"
start scout1 "$BIN/escort-scout" --id 1 "${short[@]}"
start scout2 "$BIN/escort-scout" --id 2 "${short[@]}"
rc=0; wait_pid "$world" 120 || rc=$?
[[ $(outcome "$WORK/world.json") == timeout ]] || fail "escort-world: no timeout in the report: $(head -3 "$WORK/world.json")"
((rc == 1)) || fail "escort-world exited $rc after a timeout (expected 1)"
echo "escort-world: timeout, exit 1"
for pid in "${PIDS[@]}"; do wait_pid "$pid" 20 >/dev/null || true; done
PIDS=()

rc=0; "$BIN/escort-launch" -q --scouts 2 "${short[@]}" --report "$WORK/launch-timeout.json" \
  --logs "$WORK/logs-timeout" >"$WORK/launch-timeout.log" 2>&1 || rc=$?
[[ $(outcome "$WORK/launch-timeout.json") == timeout ]] || fail "escort-launch: no timeout in the report"
((rc == 1)) || { cat "$WORK/launch-timeout.log"; fail "escort-launch exited $rc after a timeout (expected 1)"; }
echo "escort-launch: timeout, exit 1"

rc=0; "$BIN/escort-launch" -q --scouts 3 --seed 2 --report "$WORK/launch-goal.json" \
  --logs "$WORK/logs-goal" >"$WORK/launch-goal.log" 2>&1 || rc=$?
[[ $(outcome "$WORK/launch-goal.json") == goal_reached ]] || fail "escort-launch: the goal was not reached"
((rc == 0)) || { cat "$WORK/launch-goal.log"; fail "escort-launch exited $rc after reaching the goal (expected 0)"; }
echo "escort-launch: goal_reached, exit 0"
echo "ok"
