#!/usr/bin/env bash
# A convoy brain that survives its process (issue 14): SIGKILL the convoy mid-mission and start it
# again; the new process rebuilds its belief from the team (the world's transient-local record of
# the convoy's belief tiles) and its pose from the world's clock, the world keeps the mission going
# while it re-joins within the grace, and the mission ends goal_reached. Lockstep (the world
# finishes the dead convoy's tick with the last poses and goes on) and free-running (--rate).
source "$(dirname "$0")/lib.sh"

restart_mission() {  # restart_mission NAME KILL_TICK [WORLD-ARGS...]
  local name=$1 at=$2
  shift 2
  start "$name-world" "$BIN/escort-world" --scouts 3 --seed 3 --status-every 1 --report "$WORK/$name.json" "$@"
  local world=${PIDS[-1]}
  start "$name-convoy" "$BIN/escort-convoy"
  local convoy=${PIDS[-1]}
  for id in 1 2 3; do start "$name-scout$id" "$BIN/escort-scout" --id "$id"; done
  "$BIN/escort-spy" wait "$at" --timeout 60 >/dev/null || fail "$name: the mission did not reach tick $at"
  kill -KILL "$convoy"
  echo "$name: convoy (pid $convoy) killed at tick $at or just after"
  start "$name-convoy2" "$BIN/escort-convoy"
  wait_log "$WORK/$name-convoy2.log" "rebuilt [1-9][0-9]* known cells from the team" 20 ||
    fail "$name: the restarted convoy did not rebuild its belief from the team"
  local rc=0
  wait_pid "$world" 180 || rc=$?
  ((rc == 0)) || fail "$name: escort-world exited $rc"
  grep -q '"outcome": "goal_reached"' "$WORK/$name.json" || fail "$name: $(grep '"outcome"' "$WORK/$name.json")"
  grep -q "took over at tick" "$WORK/$name-world.log" || fail "$name: the world did not log the take-over"
  echo "$name: $(grep -o 'rebuilt [0-9]* known cells' "$WORK/$name-convoy2.log"), $(grep -o 'resuming the mission at tick [0-9]*' "$WORK/$name-convoy2.log"), $(grep -o '"outcome": "[a-z_]*"' "$WORK/$name.json")"
}

restart_mission lockstep 150
restart_mission free 200 --rate 100
echo "ok"
