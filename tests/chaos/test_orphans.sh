#!/usr/bin/env bash
# test_orphans (issue 14): a SIGKILLed escort-launch takes its mission with it. Its children get
# SIGKILL from the kernel when it dies (PR_SET_PDEATHSIG): none flies on as an orphan. Free-running
# at 20 ticks/s, so that the mission is still running when the launcher is killed.
source "$(dirname "$0")/../integration/lib.sh"

# Children the test could not see die: stopped by PID, never by name.
extra_cleanup() {
  for pid in ${children:-}; do
    [[ $(cat /proc/"$pid"/comm 2>/dev/null) == escort-* ]] && kill -KILL "$pid" 2>/dev/null
  done
  return 0
}

start launch "$BIN/escort-launch" --rate 20 --scouts 3 --seed 2 --report "$WORK/r.json" --logs "$WORK/logs"
launcher=${PIDS[-1]}
wait_log "$WORK/launch.log" "started escort-scout-3 " 20 || fail "the launcher did not start its scouts"
children=$(sed -n 's/^started escort-[a-z0-9-]* *pid \([0-9]*\)$/\1/p' "$WORK/launch.log" | tr '\n' ' ')
(($(wc -w <<<"$children") == 5)) || fail "expected 5 children, got: $children"
"$BIN/escort-spy" wait 20 --timeout 60 >/dev/null || fail "the mission did not reach tick 20"
for pid in $children; do kill -0 "$pid" 2>/dev/null || fail "child $pid ended before the launcher was killed"; done

kill -KILL "$launcher"
alive() {  # the children still running (a zombie awaiting its reaper counts as gone)
  local out=""
  for pid in $children; do
    [[ -e /proc/$pid && $(awk '{print $3}' /proc/"$pid"/stat 2>/dev/null) != Z ]] && out+="$pid "
  done
  echo "$out"
}
for _ in $(seq 20); do
  [[ -z $(alive) ]] && break
  sleep 0.1
done
left=$(alive)
[[ -z $left ]] || fail "children still running 2 s after the launcher's SIGKILL: $left"
echo "ok: all of $children gone within 2 s of the launcher's SIGKILL"
