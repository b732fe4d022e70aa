#!/usr/bin/env bash
# test_security_mission (issue 17): a lockstep mission with DDS Security on (authentication,
# access control, encryption) ends with the report of escort-sim, the one-process run, trajectory
# digest included; every process ran as its identity, and escort-ctl set as the operator still
# reaches the convoy while a scout's identity cannot publish weights.
source "$(dirname "$0")/../integration/lib.sh"
K=$WORK/keys
MISSION=(--scouts 3 --seed 2)
"${ESCORT_SOURCE_DIR:?}/scripts/escort-pki" init "$K" --scouts 3 >"$WORK/pki.log" || fail "escort-pki: $(cat "$WORK/pki.log")"

"$BIN/escort-sim" -q "${MISSION[@]}" --report "$WORK/sim.json" >/dev/null || fail "escort-sim"
secure_launch "$WORK/secure.json" "$WORK/logs" "$WORK/launch.log" "${MISSION[@]}" --security "$K" ||
  fail "the secure mission failed: $(tail -n 20 "$WORK/launch.log")"
diff "$WORK/sim.json" "$WORK/secure.json" || fail "the secure mission's report is not escort-sim's"
echo "secure mission: identical to escort-sim ($(grep -o '"trajectory_digest": "[0-9a-f]*"' "$WORK/secure.json"))"
for p in world convoy scout-1; do
  grep -qi "security: refused" "$WORK/logs/escort-$p.log" && fail "escort-$p refused one of its own: $(cat "$WORK/logs/escort-$p.log")"
done

# A secure free-running mission for the operator: escort-ctl set as the operator reaches the convoy;
# with a scout's identity escort-ctl cannot even create its writer.
start launch "$BIN/escort-launch" --scouts 1 --seed 3 --rate 20 --security "$K" --logs "$WORK/free" \
  --report "$WORK/free.json"
"$BIN/escort-spy" --security "$K" wait 5 --timeout 120 >"$WORK/wait.log" 2>&1 || fail "the monitor never saw tick 5: $(cat "$WORK/wait.log")"
"$BIN/escort-ctl" --security "$K" set weights.distance_transform=2 >"$WORK/ctl.log" 2>&1 ||
  fail "escort-ctl set as the operator failed: $(cat "$WORK/ctl.log")"
grep -q "no convoy matched" "$WORK/ctl.log" && fail "the operator's weights found no convoy: $(cat "$WORK/ctl.log")"
mkdir -p "$WORK/fake/operator"
cp "$K"/*.pem "$K"/governance.p7s "$WORK/fake/" && cp "$K/scout-1/"* "$WORK/fake/operator/"
rc=0
"$BIN/escort-ctl" --security "$WORK/fake" set weights.distance_transform=3 >"$WORK/ctl2.log" 2>&1 || rc=$?
((rc != 0)) || fail "escort-ctl with a scout's identity published weights: $(cat "$WORK/ctl2.log")"
grep -q "cannot create writer on escort/params" "$WORK/ctl2.log" || fail "not refused by access control: $(cat "$WORK/ctl2.log")"
echo "escort-ctl: the operator sets weights, a scout's identity cannot"
echo "ok"
