#!/usr/bin/env bash
# An operator changes the planner weights mid-mission with escort-ctl: the convoy applies the new
# revision at its next tick and echoes the weights in force; bad keys are refused (exit 2).
source "$(dirname "$0")/lib.sh"
start world "$BIN/escort-world" --scouts 1 --rate 50
start convoy "$BIN/escort-convoy"
start scout1 "$BIN/escort-scout" --id 1 --set mission.scouts=1
"$BIN/escort-spy" wait 20 --timeout 60 >/dev/null || fail "no tick 20"
# The plan reaches a monitor (the convoy writes it ~10 times a second while anyone listens).
"$BIN/escort-spy" echo plan --json -n 3 --timeout 10 >"$WORK/plans.jsonl" || fail "no plan samples"
plan_ticks=$(grep -o '"tick":[0-9]*' "$WORK/plans.jsonl" | cut -d: -f2 | tr '\n' ' ')
read -r p1 p2 p3 <<<"$plan_ticks"
((p1 < p2 && p2 < p3)) || fail "plan samples not fresh: ticks $plan_ticks"
"$BIN/escort-ctl" get >"$WORK/before.json" || fail "escort-ctl get found no weights"
grep -q '"weights.traversability": 0.0' "$WORK/before.json" || fail "$(cat "$WORK/before.json")"
"$BIN/escort-ctl" set weights.traversability=5 weights.distance_transform=2 || fail "escort-ctl set failed"
# The convoy echoes the weights in force (escort/params) once it has applied them.
in_force() { "$BIN/escort-ctl" get >"$WORK/after.json" && grep -q "\"revision\": $1," "$WORK/after.json"; }
wait_for 20 in_force 1 || fail "the convoy did not apply the new weights: $(cat "$WORK/after.json")"
grep -q '"weights.traversability": 5.0' "$WORK/after.json" || fail "$(cat "$WORK/after.json")"
grep -q '"weights.distance_transform": 2.0' "$WORK/after.json" || fail "$(cat "$WORK/after.json")"
rc=0; "$BIN/escort-ctl" set weights.distance=-3 >/dev/null 2>&1 || rc=$?
((rc == 2)) || fail "an out-of-range weight must be refused with 2, got $rc"
echo "ok"
