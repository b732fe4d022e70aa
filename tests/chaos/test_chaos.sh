#!/usr/bin/env bash
# test_chaos (issue 14): a loop of free-running missions (escort-launch --rate) with random seeds and
# random outside failures: 1 <= k < N scouts SIGKILLed or SIGSTOPped (then SIGCONTed) at random
# times, alone or together. Each mission must: not hang (a wall limit), not crash (no core or abort
# exit, no "terminate called"), leave no process behind (checked by the PIDs the launcher printed),
# reach the goal, list every victim in the report's robots_lost within 1.5 s of wall time of its
# kill or stop (the world's detection time), lose no live scout's report (a report lost is a gap
# in its writer's seq, which the convoy names: only a stopped scout may have one), and leave no
# stale /dev/shm port file of its domain. Prints one line per mission and a summary line.
#   ESCORT_CHAOS_MISSIONS  missions to run (default 20; `make test` runs 3, `make chaos` 20)
#   ESCORT_CHAOS_SEED      seed of the test's own randomness (default: the time; printed)
#   ESCORT_CHAOS_HEIGHT    map height, cells: the mission's length (default 600)
#   ESCORT_CHAOS_RATE      ticks per second (default 50)
#   ESCORT_CHAOS_KEEP      a directory to copy the missions' logs to
source "$(dirname "$0")/../integration/lib.sh"
command -v jq >/dev/null || fail "jq is needed (scripts/debian-packages.txt)"
MISSIONS=${ESCORT_CHAOS_MISSIONS:-20}
CHAOS_SEED=${ESCORT_CHAOS_SEED:-$(date +%s)}
HEIGHT=${ESCORT_CHAOS_HEIGHT:-600}
RATE=${ESCORT_CHAOS_RATE:-50}
DETECT_MAX=1.5  # seconds: the issue's bound on the world's detection of a dead scout
RANDOM=$CHAOS_SEED
echo "chaos: $MISSIONS missions, test seed $CHAOS_SEED, map height $HEIGHT, --rate $RATE"

extra_cleanup() {  # a launcher that hung or failed may leave children: stop them by their PIDs
  for pid in $(sed -n 's/^started .* pid \([0-9]*\)$/\1/p' "$WORK"/m*/launch.out 2>/dev/null); do
    [[ $(cat /proc/"$pid"/comm 2>/dev/null) == escort-* ]] && kill -CONT "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
  done
  [[ -n ${ESCORT_CHAOS_KEEP:-} ]] && mkdir -p "$ESCORT_CHAOS_KEEP" && cp -r "$WORK"/. "$ESCORT_CHAOS_KEEP"/
  return 0
}

# The SHM port files of domain @1 (Fast DDS names them after their port, 7400 + 250 domain + ...):
# other tests on this machine create and leave their own files meanwhile.
shm_files() {
  ls /dev/shm 2>/dev/null | awk -v lo=$((7400 + 250 * $1)) -v hi=$((7650 + 250 * $1)) '
    match($0, /^(sem\.)?fastrtps_port[0-9]+/) { p = $0; sub(/^(sem\.)?fastrtps_port/, "", p); p += 0
      if (p >= lo && p < hi) print }' | sort || true
}
# The /dev/shm files of @1 (a list) that no live process maps or holds open: stale.
stale_shm() {
  local held
  held=$( (cat /proc/[0-9]*/maps 2>/dev/null | grep -o '/dev/shm/[^ ]*'
    ls -l /proc/[0-9]*/fd 2>/dev/null | grep -o '/dev/shm/[^ ]*') | sed 's|/dev/shm/||' | sort -u)
  comm -23 <(echo "$1" | sed '/^$/d') <(echo "$held" | sed '/^$/d')
}

now() { date +%s.%N; }
calc() { awk "BEGIN { printf \"%.6f\", $* }"; }  # floating-point arithmetic
is() { awk "BEGIN { exit !($*) }"; }               # a floating-point comparison
pid_of() { sed -n "s/^started escort-scout-$2 *pid \([0-9]*\)\$/\1/p" "$1"; }

completed=0 run=0 lost_total=0 detections=()
failures=()
for ((m = 1; m <= MISSIONS; m++)); do
  dir=$WORK/m$m
  mkdir -p "$dir"
  seed=$((RANDOM % 100000)) n=$((3 + RANDOM % 3)) k=$((1 + RANDOM % (n - 1)))
  # k distinct victims, each killed (KILL) or stopped for 2-3.5 s (STOP), alone or all at once.
  victims=()
  while ((${#victims[@]} < k)); do
    v=$((1 + RANDOM % n))
    [[ " ${victims[*]} " == *" $v "* ]] || victims+=("$v")
  done
  together=$((RANDOM % 3 == 0))
  span=$(calc "$HEIGHT / $RATE * 0.5")  # failures in the first half of the mission
  at0=$(calc "1 + $RANDOM / 32767 * $span")
  plan=()
  for v in "${victims[@]}"; do
    if ((together)); then at=$at0; else at=$(calc "1 + $RANDOM / 32767 * $span"); fi
    if ((RANDOM % 2)); then what=KILL; else what=STOP; fi
    plan+=("$(printf '%.2f %s %d %.2f' "$at" "$what" "$v" "$(calc "2 + $RANDOM / 32767 * 1.5")")")
  done
  mapfile -t plan < <(printf '%s\n' "${plan[@]}" | sort -n)
  domain=$((ESCORT_DOMAIN + m % 2))  # consecutive missions on different domains
  shm_before=$(shm_files "$domain")
  ((run += 1))
  t_start=$(now)
  ESCORT_DOMAIN=$domain "$BIN/escort-launch" --rate "$RATE" --scouts "$n" --seed "$seed" \
    --set map.height="$HEIGHT" --wall-limit 120 --report "$dir/report.json" --logs "$dir/logs" >"$dir/launch.out" 2>&1 &
  launcher=$!
  PIDS+=("$launcher")
  problems=()
  if ! wait_log "$dir/launch.out" "^tick " 60; then
    problems+=("the mission did not start")
  else
    t0=$(now)
    declare -A killed_at=() resume=()
    next=0
    # One loop for the failures (by their offset from t0) and the resumes of the stopped scouts.
    while ((next < ${#plan[@]} || ${#resume[@]})); do
      t=$(calc "$(now) - $t0")
      if ((next < ${#plan[@]})); then
        read -r at what v hold <<<"${plan[$next]}"
        if is "$t >= $at"; then
          pid=$(pid_of "$dir/launch.out" "$v")
          killed_at[$v]=$(now)
          kill -"$what" "$pid" 2>/dev/null || problems+=("scout $v (pid $pid) was gone before its SIG$what")
          [[ $what == STOP ]] && resume[$v]="$pid $(calc "$t + $hold")"
          echo "  $(printf '%6.2f' "$t") s: SIG$what scout $v (pid $pid)" >>"$dir/plan.txt"
          ((next += 1))
          continue
        fi
      fi
      for v in "${!resume[@]}"; do
        read -r pid until <<<"${resume[$v]}"
        if is "$t >= $until"; then
          kill -CONT "$pid" 2>/dev/null || true
          echo "  $(printf '%6.2f' "$t") s: SIGCONT scout $v (pid $pid)" >>"$dir/plan.txt"
          unset "resume[$v]"
        fi
      done
      sleep 0.05
    done
  fi
  rc=0
  wait_pid "$launcher" 180 || rc=$?
  wall=$(calc "$(now) - $t_start")
  ((rc == 124)) && problems+=("hang: escort-launch still running after 180 s")
  grep -q "exceeded its wall limit" "$dir/launch.out" && problems+=("hang: the wall limit stopped the mission")
  ((rc != 0 && rc != 124)) && problems+=("escort-launch exited $rc")
  grep -qE '^escort-[a-z0-9-]+ \(pid [0-9]+\) (exited with code|killed by signal)' "$dir/launch.out" &&
    problems+=("a process failed: $(grep -E '\(pid [0-9]+\) (exited|killed)' "$dir/launch.out" | head -2 | tr '\n' ' ')")
  grep -lE 'terminate called|Assertion .* failed|Aborted|Segmentation' "$dir"/logs/*.log >/dev/null 2>&1 &&
    problems+=("a crash in $(grep -lE 'terminate called|Assertion .* failed|Aborted|Segmentation' "$dir"/logs/*.log | xargs -n1 basename | tr '\n' ' ')")
  for pid in $(sed -n 's/^started .* pid \([0-9]*\)$/\1/p' "$dir/launch.out"); do
    [[ $(cat /proc/"$pid"/comm 2>/dev/null) == escort-* ]] && problems+=("orphan: pid $pid still runs")
  done
  report=$dir/report.json
  detect_line=""
  if [[ ! -s $report ]]; then
    problems+=("no report")
  else
    outcome=$(jq -r .outcome "$report")
    [[ $outcome == goal_reached ]] || problems+=("outcome $outcome")
    lost=$(jq '.patches_lost' "$report")
    lost_total=$((lost_total + ${lost:-0}))
    # Reports are lost only by a stopped scout, written while the convoy had dropped it: the convoy
    # names each gap; a live scout's gap is a failure.
    gaps=$(sed -n 's/^escort-convoy: scout \([0-9]*\): reports .* never came$/\1/p' "$dir/logs/escort-convoy.log" | sort -u)
    for v in $gaps; do
      [[ $(printf '%s\n' "${plan[@]}") == *"STOP $v "* ]] || problems+=("scout $v lost reports without being stopped")
    done
    ((${lost:-0} == 0)) || [[ -n $gaps ]] || problems+=("patches lost: $lost of $(jq .patches_sent "$report"), no gap named")
    for v in "${!killed_at[@]}"; do
      detected=$(jq -r --argjson id "$v" --argjson t "${killed_at[$v]}" \
        '[.robots_lost[] | select(.id == $id and .detected_at >= $t) | .detected_at] | first // empty' "$report")
      if [[ -z $detected ]]; then
        problems+=("scout $v not in robots_lost")
        continue
      fi
      d=$(calc "$detected - ${killed_at[$v]}")
      detections+=("$d")
      detect_line+=" $v:$(printf '%.2f' "$d")s"
      is "$d > $DETECT_MAX" && problems+=("scout $v detected after $(printf '%.2f' "$d") s")
    done
  fi
  stale=$(stale_shm "$(comm -13 <(echo "$shm_before") <(shm_files "$domain"))")
  [[ -n $stale ]] && problems+=("stale /dev/shm files: $(echo "$stale" | head -3 | tr '\n' ' ')")
  plan_text=$(printf '%s;' "${plan[@]}")
  if ((${#problems[@]} == 0)); then
    ((completed += 1))
    printf 'mission %2d: ok    seed %5d, %d scouts, %s detected%s, patches lost %s, %.1f s\n' "$m" "$seed" "$n" \
      "$plan_text" "$detect_line" "${lost:-?}" "$wall"
  else
    failures+=("mission $m")
    printf 'mission %2d: FAIL  seed %5d, %d scouts, %s: %s\n' "$m" "$seed" "$n" "$plan_text" "$(IFS='|'; echo "${problems[*]}")"
    cat "$dir/plan.txt" 2>/dev/null || true
    tail -n 5 "$dir/launch.out"
  fi
  unset killed_at resume
done

if ((${#detections[@]})); then
  stats=$(printf '%s\n' "${detections[@]}" | awk '{ s += $1; if ($1 > m) m = $1 } END { printf "mean %.2f s, max %.2f s (%d)", s / NR, m, NR }')
else
  stats="none"
fi
echo "chaos: missions completed $completed / $run, detection time $stats, patches lost $lost_total" \
  "(by stopped scouts; 0 by live ones) (test seed $CHAOS_SEED)"
((${#failures[@]} == 0)) || fail "${#failures[@]} mission(s) failed: ${failures[*]}"
echo "ok"
