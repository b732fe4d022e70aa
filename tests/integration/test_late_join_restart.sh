#!/usr/bin/env bash
# A scout started late joins the running mission from transient-local state; a killed scout is
# dropped from the roster; restarted, it joins again; the mission still reaches the goal.
# Free-running at 100 ticks/s, so that the mission lasts long enough to join it.
source "$(dirname "$0")/lib.sh"
start world "$BIN/escort-world" --scouts 2 --rate 100 --report "$WORK/report.json"
world=${PIDS[-1]}
start convoy "$BIN/escort-convoy"
start scout1 "$BIN/escort-scout" --id 1 --set mission.scouts=2
start scout2 "$BIN/escort-scout" --id 2 --set mission.scouts=2
scout2=${PIDS[-1]}
"$BIN/escort-spy" wait 150 --timeout 60 >/dev/null || fail "the mission did not reach tick 150"
start scout3 "$BIN/escort-scout" --id 3 --set mission.scouts=2       # late joiner
wait_log "$WORK/scout3.log" "in the roster from tick" 30 || fail "scout 3 never joined"
multicast=$((7400 + 250 * ESCORT_DOMAIN))  # every participant's; the others are its own
dead_ports=$(udp_ports "$scout2" | grep -vx "$multicast")
[[ -n $dead_ports ]] || fail "no UDP ports found for scout 2 (pid $scout2)"
kill -KILL "$scout2"
wait_log "$WORK/world.log" "escort-scout-2 lost" 20 || fail "the world did not notice scout 2's death"
start scout2b "$BIN/escort-scout" --id 2 --set mission.scouts=2     # restart
scout2b=${PIDS[-1]}
wait_log "$WORK/scout2b.log" "in the roster from tick" 30 || fail "the restarted scout 2 never rejoined"
# Not the dead one's ports (its participant id): the peers would push into its stale shared-memory
# port (the terrain came 1.4-2.3 s late, see pickParticipantId).
reused=$(comm -12 <(echo "$dead_ports") <(udp_ports "$scout2b"))
[[ -z $reused ]] || fail "the restarted scout took the killed one's ports: $reused"
rc=0; wait_pid "$world" 120 || rc=$?
((rc == 0)) || fail "escort-world exited with $rc"
grep -q '"outcome": "goal_reached"' "$WORK/report.json" || fail "$(head -5 "$WORK/report.json")"
for id in 1 2 3; do grep -q "\"$id\":" "$WORK/report.json" || fail "scout $id was never scored"; done
echo "scout 3 joined at $(grep -o 'from tick [0-9]*' "$WORK/scout3.log"), scout 2 rejoined $(grep -o 'from tick [0-9]*' "$WORK/scout2b.log")"
echo "ok"
