#!/usr/bin/env bash
# Two real processes exchange a pose sample over Fast DDS on their own domain id; a reader on the
# next domain, listening all the while, gets nothing.
source "$(dirname "$0")/lib.sh"

# No pause before publishing: the publisher waits (bounded) for a matched reader, then for its acks.
start echo "$BIN/escort-spy" echo pose --json --count 1 --timeout 20
echo_pid=${PIDS[-1]}
"$BIN/escort-ctl" pub pose --id 7 --x 12.5 --y 40.25 --count 5 --interval 0.05 || fail "publisher failed"
rc=0; wait_pid "$echo_pid" 20 || rc=$?
((rc == 0)) || fail "the subscriber exited with $rc"
line=$(head -n 1 "$WORK/echo.log")
echo "received: $line"
[[ $line == *'"robot_id":7,'* && $line == *'"x":12.5,'* && $line == *'"y":40.25,'* ]] || fail "wrong sample: $line"

# A subscriber on another domain sees nothing: it listens (its participant up) from before the
# publisher starts until a subscriber on this domain has the sample and the publisher has gone.
ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1)) start other "$BIN/escort-spy" echo pose --json --count 1 --timeout 60
other_pid=${PIDS[-1]}
start same "$BIN/escort-spy" echo pose --json --count 1 --timeout 20
same_pid=${PIDS[-1]}
wait_for 20 has_participant "$other_pid" || fail "the subscriber on domain $((ESCORT_DOMAIN + 1)) did not start"
"$BIN/escort-ctl" pub pose --id 8 --count 10 --interval 0.1 >/dev/null || fail "publisher failed"
rc=0; wait_pid "$same_pid" 20 || rc=$?
((rc == 0)) || fail "the subscriber on domain $ESCORT_DOMAIN got nothing (rc $rc)"
grep -q '"robot_id":8,' "$WORK/same.log" || fail "wrong sample: $(cat "$WORK/same.log")"
kill -0 "$other_pid" 2>/dev/null || fail "the subscriber on domain $((ESCORT_DOMAIN + 1)) stopped: $(cat "$WORK/other.log")"
kill -TERM "$other_pid"
rc=0; wait_pid "$other_pid" 10 || rc=$?
((rc == 1)) || fail "the subscriber on domain $((ESCORT_DOMAIN + 1)) exited $rc (1: nothing came)"
grep -q '"robot_id"' "$WORK/other.log" && fail "a reader on domain $((ESCORT_DOMAIN + 1)) got a sample from domain $ESCORT_DOMAIN: $(cat "$WORK/other.log")"
echo "ok"
