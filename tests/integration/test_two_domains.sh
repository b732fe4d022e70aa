#!/usr/bin/env bash
# Two missions on two domains at once: no cross-talk (each report equals its one-process twin).
source "$(dirname "$0")/lib.sh"
d1=$ESCORT_DOMAIN d2=$((ESCORT_DOMAIN + 1))
start m1 "$BIN/escort-launch" -q --domain "$d1" --seed 21 --scouts 4 --report "$WORK/a.json" --logs "$WORK/la"
p1=${PIDS[-1]}
start m2 "$BIN/escort-launch" -q --domain "$d2" --seed 22 --scouts 4 --report "$WORK/b.json" --logs "$WORK/lb"
p2=${PIDS[-1]}
rc=0; wait_pid "$p1" 240 || rc=$?; ((rc == 0)) || fail "mission 1 exited $rc"
rc=0; wait_pid "$p2" 240 || rc=$?; ((rc == 0)) || fail "mission 2 exited $rc"
"$BIN/escort-sim" -q --seed 21 --scouts 4 --report "$WORK/a_sim.json" >/dev/null
"$BIN/escort-sim" -q --seed 22 --scouts 4 --report "$WORK/b_sim.json" >/dev/null
diff "$WORK/a.json" "$WORK/a_sim.json" || fail "mission 1 differs from its one-process twin"
diff "$WORK/b.json" "$WORK/b_sim.json" || fail "mission 2 differs from its one-process twin"
echo "ok"
