#!/usr/bin/env bash
# SIGINT/SIGTERM: every process deletes its participant and exits 0 (a world that is stopped tells
# the robots with a last clock). A dead world (SIGKILL): the robots stop with a clear message
# within a few seconds instead of hanging. Free-running (--rate) so that the mission lasts.
source "$(dirname "$0")/lib.sh"
start world "$BIN/escort-world" --scouts 2 --rate 40
world=${PIDS[-1]}
start convoy "$BIN/escort-convoy"
convoy=${PIDS[-1]}
start scout1 "$BIN/escort-scout" --id 1 --set mission.scouts=2
s1=${PIDS[-1]}
start scout2 "$BIN/escort-scout" --id 2 --set mission.scouts=2
s2=${PIDS[-1]}
"$BIN/escort-spy" wait 40 --timeout 60 >/dev/null || fail "no tick 40"
kill -TERM "$s1"
rc=0; wait_pid "$s1" 5 || rc=$?; ((rc == 0)) || fail "scout 1 exited $rc on SIGTERM"
kill -INT "$s2"
rc=0; wait_pid "$s2" 5 || rc=$?; ((rc == 0)) || fail "scout 2 exited $rc on SIGINT"
wait_log "$WORK/world.log" "escort-scout-2 lost" 10 || fail "the world did not see the scouts leave"
"$BIN/escort-spy" wait 80 --timeout 30 >/dev/null || fail "the mission stalled after the scouts left"
kill -TERM "$world"
rc=0; wait_pid "$world" 5 || rc=$?; ((rc == 0)) || fail "the world exited $rc on SIGTERM"
rc=0; wait_pid "$convoy" 10 || rc=$?; ((rc == 0)) || fail "the convoy exited $rc after the world stopped"
grep -q "mission finished" "$WORK/convoy.log" || fail "the convoy was not told"

# The world dies hard mid-mission: the robots notice within a few seconds and say so.
export ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1))
start world2 "$BIN/escort-world" --scouts 1 --rate 40
w2=${PIDS[-1]}
start convoy2 "$BIN/escort-convoy"
c2=${PIDS[-1]}
start scout21 "$BIN/escort-scout" --id 1 --set mission.scouts=1
s21=${PIDS[-1]}
"$BIN/escort-spy" wait 40 --timeout 60 >/dev/null || fail "no tick 40 (second mission)"
kill -KILL "$w2"
t0=$(date +%s)
rc=0; wait_pid "$c2" 15 || rc=$?; ((rc == 1)) || fail "the convoy exited $rc after the world was killed (expected 1)"
rc=0; wait_pid "$s21" 15 || rc=$?; ((rc == 1)) || fail "the scout exited $rc after the world was killed (expected 1)"
echo "robots stopped $(( $(date +%s) - t0 )) s after the world was killed"
grep -q "the world has gone" "$WORK/convoy2.log" || fail "no clear message from the convoy"
grep -q "the world has gone" "$WORK/scout21.log" || fail "no clear message from the scout"
echo "ok"
