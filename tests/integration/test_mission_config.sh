#!/usr/bin/env bash
# One mission, one configuration (issue 14): the world publishes its configuration on escort/mission
# and the robots adopt it. A world started with --seed 7 --set weights.distance_transform=4 and
# robots started without either fly exactly escort-sim --seed 7 --set weights.distance_transform=4
# (the same report, trajectory digest included); a robot whose own explicit setting (--set or
# --config) conflicts with the world's refuses to join with exit 2, naming the key and both values;
# an explicit setting that agrees is fine.
source "$(dirname "$0")/lib.sh"
MISSION=(--seed 7 --set weights.distance_transform=4 --scouts 3)
"$BIN/escort-sim" -q "${MISSION[@]}" --report "$WORK/sim.json" >/dev/null || fail "escort-sim"

start world "$BIN/escort-world" "${MISSION[@]}" --report "$WORK/dds.json" --wait 60
world=${PIDS[-1]}

rc=0; "$BIN/escort-convoy" --set weights.distance_transform=1 --wait 20 >"$WORK/conflict.log" 2>&1 || rc=$?
((rc == 2)) || fail "a convoy with a conflicting --set exited $rc, not 2: $(cat "$WORK/conflict.log")"
grep -q "weights.distance_transform=1 (--set) conflicts with the world's 4" "$WORK/conflict.log" ||
  fail "the conflict message does not name the key and both values: $(cat "$WORK/conflict.log")"

printf 'mission:\n  seed: 8\n' >"$WORK/own.yaml"
rc=0; "$BIN/escort-scout" --id 1 --config "$WORK/own.yaml" --wait 20 >"$WORK/conflict-file.log" 2>&1 || rc=$?
((rc == 2)) || fail "a scout with a conflicting --config exited $rc, not 2: $(cat "$WORK/conflict-file.log")"
grep -q "mission.seed=8 ($WORK/own.yaml) conflicts with the world's 7" "$WORK/conflict-file.log" ||
  fail "the conflict message does not name the key, the file and both values: $(cat "$WORK/conflict-file.log")"

start convoy "$BIN/escort-convoy" --wait 60
start scout1 "$BIN/escort-scout" --id 1 --wait 60
start scout2 "$BIN/escort-scout" --id 2 --wait 60
start scout3 "$BIN/escort-scout" --id 3 --set mission.scouts=3 --wait 60  # explicit, and the world's
rc=0; wait_pid "$world" 180 || rc=$?
((rc == 0)) || fail "escort-world exited $rc"
grep -q "mission configuration adopted" "$WORK/convoy.log" || fail "the convoy did not say it adopted the world's configuration"
diff "$WORK/sim.json" "$WORK/dds.json" || fail "robots started without the world's --seed/--set flew another mission"
echo "identical to escort-sim ($(grep -o '"trajectory_digest": "[0-9a-f]*"' "$WORK/dds.json"))"
echo "ok"
