#!/usr/bin/env bash
# escort-spy robots against a lockstep mission (world, convoy, 3 scouts): every robot ALIVE with
# lag 0; then scout 1 SIGKILLed is DEAD (lease expired) within 2 s, scout 2 SIGTERMed is DEAD
# (clean exit), scout 3 SIGSTOPped is STALE (and not DEAD).
source "$(dirname "$0")/mission.sh"
mission 3
"$BIN/escort-spy" wait 50 --timeout 60 >/dev/null || fail "the mission did not reach tick 50"
start robots "$BIN/escort-spy" robots --json --interval 0.1
spy=${PIDS[-1]}
row() {  # row ID FIELD: FIELD of robot ID in the latest complete line (grep: no interpreter start-up per poll)
  tail -n 2 "$WORK/robots.log" | grep '}]}$' | tail -n 1 | grep -o "{\"id\":$1,[^}]*}" |
    sed -n "s/.*\"$2\":\"\{0,1\}\([^\",}]*\).*/\1/p"
}
state_is() { local o; o=$(tail -n 2 "$WORK/robots.log" | grep '}]}$' | tail -n 1 | grep -o "{\"id\":$1,[^}]*}"); [[ $o == *"\"state\":\"${2%% *}\",\"cause\":\"${2#* }\""* ]]; }
all_alive() { for id in 0 1 2 3; do [[ $(row $id state) == ALIVE && $(row $id lag_ticks) == 0 ]] || return 1; done; }
wait_for 10 all_alive || fail "not every robot ALIVE with lag 0: $(tail -n 1 "$WORK/robots.log")"
sleep 2
all_alive || fail "not every robot ALIVE with lag 0 two seconds later: $(tail -n 1 "$WORK/robots.log")"
echo "all ALIVE, lag 0: $(tail -n 1 "$WORK/robots.log" | head -c 300)"

now() { date +%s%N; }
t0=$(now)
kill -KILL "${SCOUT[1]}"
until state_is 1 "DEAD lease expired"; do
  (($(now) - t0 < 4000000000)) || fail "scout 1 not DEAD (lease expired) after SIGKILL: $(row 1 state) $(row 1 cause)"
  sleep 0.05
done
ms=$((($(now) - t0) / 1000000))
echo "SIGKILL: DEAD (lease expired) after $ms ms"
((ms <= 2000)) || fail "scout 1 DEAD (lease expired) only $ms ms after SIGKILL (limit 2000)"

kill -TERM "${SCOUT[2]}"
wait_for 5 state_is 2 "DEAD clean exit" || fail "scout 2 not DEAD (clean exit) after SIGTERM: $(row 2 state) $(row 2 cause)"
echo "SIGTERM: DEAD (clean exit)"

kill -STOP "${SCOUT[3]}"
extra_cleanup() { kill -CONT "${SCOUT[3]}" 2>/dev/null; }
wait_for 5 state_is 3 "STALE process stopped" || fail "scout 3 not STALE after SIGSTOP: $(row 3 state) $(row 3 cause)"
sleep 2
state_is 3 "STALE process stopped" || fail "scout 3 not STALE 2 s on: $(row 3 state) $(row 3 cause)"
echo "SIGSTOP: STALE (process stopped)"
[[ $(row 0 state) == ALIVE ]] || fail "the convoy is $(row 0 state)"
kill -CONT "${SCOUT[3]}"
echo "ok"
