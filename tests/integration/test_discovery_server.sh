#!/usr/bin/env bash
# Fast DDS's discovery server instead of multicast discovery (README "Across machines and
# containers"): with ROS_DISCOVERY_SERVER set, the processes are clients of the server and find no
# one without it (a fifth client listening for 3 s sees none of them, and the world still waits for
# its team); once the server runs, the mission completes.
source "$(dirname "$0")/lib.sh"
port=$((11811 + ESCORT_DOMAIN))  # this test's own server port
export ROS_DISCOVERY_SERVER="127.0.0.1:$port"
start world "$BIN/escort-world" --scouts 2 --report "$WORK/report.json"
world=${PIDS[-1]}
start convoy "$BIN/escort-convoy"
start scout1 "$BIN/escort-scout" --id 1 --set mission.scouts=2
start scout2 "$BIN/escort-scout" --id 2 --set mission.scouts=2
wait_log "$WORK/world.log" "waiting for the team: convoy missing, 0 of 2 scouts" 20 || fail "the world did not start"
for pid in "${PIDS[@]}"; do wait_for 20 has_participant "$pid" || fail "process $pid has no participant"; done
"$BIN/escort-spy" list --json --seconds 3 >"$WORK/alone.json" || fail "escort-spy list failed"
grep -q '"escort-\(world\|convoy\|scout\)' "$WORK/alone.json" && fail "discovered without the server: $(cat "$WORK/alone.json")"
grep -q "convoy ready\|[12] of 2 scouts" "$WORK/world.log" && fail "discovered without the server: $(tail -n 2 "$WORK/world.log")"
start server fast-discovery-server -i 0 -l 127.0.0.1 -p "$port"
rc=0; wait_pid "$world" 120 || rc=$?
((rc == 0)) || fail "escort-world exited with $rc"
grep -q '"outcome": "goal_reached"' "$WORK/report.json" || fail "$(head -5 "$WORK/report.json")"
echo "ok"
