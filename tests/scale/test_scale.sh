#!/usr/bin/env bash
# Scale: escort-launch with 64 scouts (the schema's maximum) on a small map, SCALE_RUNS times
# (default 1). Every run must reach the goal with exit 0 and every process must exit on its own:
# no Fast DDS assertion, no teardown watchdog, no scout without terrain, nothing left running.
# Runs in a mount namespace of its own with a private /dev/shm when root (64 participants' shared
# memory must not mix with other tests'), and counts that nothing is left there either.
if [[ -z ${ESCORT_SCALE_NS:-} && $(id -u) -eq 0 ]] && command -v unshare >/dev/null; then
  export ESCORT_SCALE_NS=private
  exec unshare -m --propagation private bash -c 'mount -t tmpfs -o size=1g tmpfs /dev/shm && exec bash "$0"' "$0"
fi
source "$(dirname "$0")/../integration/lib.sh"
runs=${SCALE_RUNS:-1}
scouts=${SCALE_SCOUTS:-64}
passed=0
for r in $(seq "$runs"); do
  logs="$WORK/run$r"
  t0=$SECONDS
  rc=0
  "$BIN/escort-launch" -q --scouts "$scouts" --seed "$r" --set map.width=160 --set map.height=160 \
    --set intruders.count=4 --wall-limit 240 --report "$WORK/r$r.json" --logs "$logs" >"$WORK/launch$r.log" 2>&1 || rc=$?
  why=()
  ((rc == 0)) || why+=("exit $rc")
  outcome=$(grep -o '"outcome": "[a-z_]*"' "$WORK/r$r.json" 2>/dev/null || echo "no report")
  [[ $outcome == *goal_reached* ]] || why+=("$outcome")
  bad=$(grep -lE "Assertion|did not finish|no terrain|terminate called|Segmentation" "$logs"/*.log 2>/dev/null | xargs -r -n1 basename | tr '\n' ' ' || true)
  [[ -z $bad ]] || why+=("aborts/hangs in: $bad")
  if [[ ${ESCORT_SCALE_NS:-} == private ]]; then  # only then is every file in /dev/shm ours
    left=$(ls /dev/shm | grep -cE "fastrtps|fast_datasharing" || true)
    ((left == 0)) || why+=("$left shared-memory files left")
  fi
  if ((${#why[@]} == 0)); then
    passed=$((passed + 1))
    echo "run $r: ok ($((SECONDS - t0)) s)"
  else
    echo "run $r: FAILED ($((SECONDS - t0)) s): ${why[*]}"
    keep="${SCALE_KEEP:-/tmp}/escort-scale-failed.$BASHPID.$r"
    cp -r "$logs" "$keep" 2>/dev/null && cp "$WORK/launch$r.log" "$keep/" 2>/dev/null && echo "logs kept in $keep"
    (grep -hE "Assertion|did not finish|no terrain|terminate" "$logs"/*.log 2>/dev/null || true) | sort | uniq -c | sort -rn | head -5 || true
    "$BIN/escort-launch" --clean-shm -q >/dev/null 2>&1 || true
  fi
done
echo "$scouts scouts: $passed of $runs runs passed"
((passed == runs)) || fail "$((runs - passed)) of $runs runs failed"
echo "ok"
