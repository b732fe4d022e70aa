#!/usr/bin/env bash
# Two real processes exchange a pose sample over Fast DDS on their own domain id.
source "$(dirname "$0")/lib.sh"

start echo "$BIN/escort-spy" echo pose --count 1 --timeout 20
echo_pid=${PIDS[-1]}
sleep 0.3
"$BIN/escort-spy" pub pose --id 7 --x 12.5 --y 40.25 --count 5 --interval 0.05 || fail "publisher failed"
rc=0; wait_pid "$echo_pid" 20 || rc=$?
((rc == 0)) || fail "the subscriber exited with $rc"
line=$(head -n 1 "$WORK/echo.log")
echo "received: $line"
[[ $line == *'"robot_id":7'* && $line == *'"x":12.5'* && $line == *'"y":40.25'* ]] || fail "wrong sample: $line"

# A subscriber on another domain must see nothing.
ESCORT_DOMAIN=$((ESCORT_DOMAIN + 1)) start other "$BIN/escort-spy" echo pose --count 1 --timeout 3
other_pid=${PIDS[-1]}
"$BIN/escort-spy" pub pose --id 8 --count 10 --interval 0.1 >/dev/null
rc=0; wait_pid "$other_pid" 10 || rc=$?
((rc == 1)) || fail "a reader on domain $((ESCORT_DOMAIN + 1)) got a sample from domain $ESCORT_DOMAIN (rc $rc)"
echo "ok"
