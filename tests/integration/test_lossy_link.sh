#!/usr/bin/env bash
# On a link that loses 10 % of the user-data messages (Fast DDS's test UDP transport), reliable
# delivery and the lockstep barrier still give exactly the one-process mission (a short one: each
# loss costs up to a heartbeat period, 50 ms), and the convoy received every scout report.
source "$(dirname "$0")/lib.sh"
"$BIN/escort-sim" -q --seed 2 --scouts 3 --set mission.max_ticks=120 --report "$WORK/sim.json" >/dev/null || true
rc=0
ESCORT_TRANSPORT=lossy:10 "$BIN/escort-launch" -q --seed 2 --scouts 3 --set mission.max_ticks=120 \
  --report "$WORK/lossy.json" --logs "$WORK/logs" >"$WORK/out.log" 2>&1 || rc=$?
((rc == 0 || rc == 1)) || { cat "$WORK/out.log"; fail "escort-launch exited $rc"; }
[[ -s $WORK/lossy.json ]] || { cat "$WORK/out.log"; fail "no report"; }
diff "$WORK/sim.json" "$WORK/lossy.json" || fail "10 % loss changed the mission"
# No scout report lost (the convoy counts them against each writer's seq): the same counts as the
# one-process mission's (3 scouts x the ticks), and none missing.
sent=$(sed -n 's/^  "patches_sent": \([0-9]*\),$/\1/p' "$WORK/lossy.json")
((${sent:-0} > 0)) || fail "the report counts no scout report: $(grep '"patches_' "$WORK/lossy.json")"
grep -q '^  "patches_lost": 0,$' "$WORK/lossy.json" || fail "reports lost: $(grep '"patches_' "$WORK/lossy.json")"
echo "10 % loss: $sent reports sent, all received"

rc=0; ESCORT_TRANSPORT=lossy:x "$BIN/escort-spy" list --seconds 0.1 >/dev/null 2>&1 || rc=$?
((rc == 2)) || fail "a bad ESCORT_TRANSPORT must be a usage error (2), got $rc"
echo "ok"
