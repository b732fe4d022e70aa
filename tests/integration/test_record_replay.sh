#!/usr/bin/env bash
# escort-spy record / play / echo --from: a lockstep mission recorded into SQLite (every clock, each
# terrain tile once, the final status with the report); `echo status --from FILE` ends with the live
# run's report; a recorder SIGKILLed mid-mission leaves a readable file (WAL, commits every 200 ms);
# the recording played on another domain is seen by a live `escort-spy echo` there, report included.
source "$(dirname "$0")/lib.sh"
play_domain=$((ESCORT_DOMAIN + 1))
report_of() { jq -cS '.. | objects | select(has("trajectory_digest"))' | tail -n 1; }  # the last report in JSON lines

start recorder "$BIN/escort-spy" record "$WORK/mission.db"
recorder=${PIDS[-1]}
start killed "$BIN/escort-spy" record "$WORK/killed.db"
killed=${PIDS[-1]}
wait_for 10 has_participant "$recorder" || fail "the recorder did not join the domain"
wait_for 10 has_participant "$killed" || fail "the second recorder did not join the domain"
sleep 1  # discovery: the recorders match the mission's writers before its first clock
start waiter "$BIN/escort-spy" wait 100 --timeout 120
waiter=${PIDS[-1]}
"$BIN/escort-launch" -q --seed 3 --scouts 4 --report "$WORK/live.json" --logs "$WORK/logs" >"$WORK/launch.log" 2>&1 &
launch=$!
PIDS+=($launch)
wait_pid "$waiter" 120 || fail "the mission did not reach tick 100"
kill -KILL "$killed"
wait_pid "$launch" 200 || fail "the mission failed: $(tail -5 "$WORK/launch.log")"
wait_pid "$recorder" 20 || fail "the recorder did not stop at the mission's end"
grep -q "(finished, tick [0-9]*)$" "$WORK/recorder.log" || fail "the recorder did not see the mission end, or lost samples: $(cat "$WORK/recorder.log")"

# The recording ends with the live report, and holds every clock and each terrain tile.
live=$(jq -cS . "$WORK/live.json")
from_file=$("$BIN/escort-spy" echo escort/status --from "$WORK/mission.db" --json | report_of)
[[ -n $from_file ]] || fail "echo --from printed no report"
[[ $from_file == "$live" ]] || fail "the recorded report differs from the live one: $from_file vs $live"
ticks=$(jq .ticks "$WORK/live.json")
clocks=$("$BIN/escort-spy" echo clock --from "$WORK/mission.db" --json | wc -l)
((clocks == ticks + 1)) || fail "$clocks clocks recorded for a mission of $ticks ticks (+ the final one)"
tiles=$("$BIN/escort-spy" echo terrain --from "$WORK/mission.db" --json --count 1 | jq .tile_count)  # not head: SIGPIPE under pipefail
ntiles=$("$BIN/escort-spy" echo terrain --from "$WORK/mission.db" --json | wc -l)
((ntiles == tiles)) || fail "$ntiles terrain tiles recorded of $tiles"
reports=$("$BIN/escort-spy" echo report --from "$WORK/mission.db" --json --count 5 | wc -l)
((reports == 5)) || fail "echo --from --count 5 printed $reports lines"
echo "recorded: $clocks clocks, $ntiles tiles; the report matches ($(jq -r .trajectory_digest "$WORK/live.json"))"

# The SIGKILLed recorder's file has what it committed before the kill.
killed_clocks=$("$BIN/escort-spy" echo clock --from "$WORK/killed.db" --json | wc -l)
((killed_clocks >= 50)) || fail "the killed recorder's file holds $killed_clocks clocks (tick 100 was reached)"
echo "killed at tick >= 100: $killed_clocks clocks readable"

# Bad input: exit 2.
set +e
"$BIN/escort-spy" record "$WORK/mission.db" >/dev/null 2>&1; rc_exists=$?
"$BIN/escort-spy" echo status --from "$WORK/launch.log" >/dev/null 2>&1; rc_notdb=$?
"$BIN/escort-spy" play "$WORK/nothing.db" >/dev/null 2>&1; rc_missing=$?
"$BIN/escort-spy" record "$WORK/x.db" nosuchtopic >/dev/null 2>&1; rc_topic=$?
set -e
((rc_exists == 2 && rc_notdb == 2 && rc_missing == 2 && rc_topic == 2)) ||
  fail "bad input exit codes: existing $rc_exists, not a recording $rc_notdb, missing $rc_missing, topic $rc_topic"

# Replay on another domain, twice as fast, to a live echo started before it.
start echo "$BIN/escort-spy" --domain "$play_domain" echo status --json
echo_pid=${PIDS[-1]}
wait_for 10 has_participant "$echo_pid" || fail "the live echo did not join domain $play_domain"
"$BIN/escort-spy" play "$WORK/mission.db" --domain "$play_domain" --rate 2 --start-delay 1 --linger 1 \
  >"$WORK/play.log" 2>&1 || fail "play failed: $(cat "$WORK/play.log")"
wait_log "$WORK/echo.log" trajectory_digest 10 || fail "the live echo on the play domain saw no report"
replayed=$(report_of <"$WORK/echo.log")
[[ $replayed == "$live" ]] || fail "the replayed report differs: $replayed vs $live"
echo "replayed on domain $play_domain: $(cat "$WORK/play.log")"
echo "ok"
