#!/usr/bin/env bash
# test_rogue (issue 14): for every attack of escort-rogue, the lockstep mission with the attacker on
# its domain must end as the one without it: every process exits with its usual code (0), and the
# report is the same, trajectory digest included (the `rejected` counters apart, which must then
# name the attack: the world's own, and the robots' as "TOPIC@ROBOT", e.g. "escort/clock@scout-2"). Each attack runs on its own domain, ESCORT_DOMAIN + 1 + its index; the missions
# run one at a time. ESCORT_ROGUE_ATTACKS="a b" runs only those; ESCORT_ROGUE_TIMEOUT bounds each mission.
source "$(dirname "$0")/../integration/lib.sh"

# One case each: the attacks of issue 14 (escort-rogue --list has them all, this list must too).
ATTACKS=(bad_bool_clock huge_tick_clock nan_pose_clock nan_team team_at_goal tile_wrap tile_huge_map
  forged_reports future_reports long_plan bad_params max_revision stolen_pose duplicate_scout_hello fake_hellos
  forged_mission forged_rejections)
EARLY=" tile_wrap tile_huge_map forged_mission "  # sent before the mission starts: the robots join after them
read -r -a RUN <<<"${ESCORT_ROGUE_ATTACKS:-${ATTACKS[*]}}"
TIMEOUT=${ESCORT_ROGUE_TIMEOUT:-60}
MISSION=(--scouts 3 --seed 2)

listed=$("$BIN/escort-rogue" --list | awk '{print $1}' | sort | tr '\n' ' ')
[[ $listed == "$(printf '%s\n' "${ATTACKS[@]}" | sort | tr '\n' ' ')" ]] || fail "escort-rogue --list is not ATTACKS: $listed"

# The launcher's children, by the PIDs it printed: a launcher killed by `timeout` may leave some.
extra_cleanup() {
  for pid in $(sed -n 's/^started .* pid \([0-9]*\)$/\1/p' "$WORK"/*.out 2>/dev/null); do
    [[ $(cat /proc/"$pid"/comm 2>/dev/null) == escort-* ]] && kill -KILL "$pid" 2>/dev/null
  done
  [[ -n ${ESCORT_ROGUE_KEEP:-} ]] && mkdir -p "$ESCORT_ROGUE_KEEP" && cp -r "$WORK"/. "$ESCORT_ROGUE_KEEP"/
  return 0
}

mission() {  # mission DOMAIN NAME [ARGS...]: the lockstep mission; its exit code
  local domain=$1 name=$2
  shift 2
  ESCORT_DOMAIN=$domain timeout -k 10 "$TIMEOUT" "$BIN/escort-launch" "${MISSION[@]}" --report "$WORK/$name.json" \
    --logs "$WORK/$name.logs" "$@" >"$WORK/$name.out" 2>&1
}

without_rejected() {  # the report without its top-level "rejected" object
  awk '/^  "rejected": / { skip = $0 !~ /\{\},?$/; next } !skip { print } skip && /^  }/ { skip = 0 }' "$1"
}
rejected() {  # the report's top-level "rejected" object
  awk '/^  "rejected": / { p = $0 !~ /\{\},?$/; print; next } p { print } p && /^  }/ { p = 0 }' "$1"
}

mission "$ESCORT_DOMAIN" base || fail "the mission without an attacker failed: $(tail -n 5 "$WORK/base.out")"
[[ -s $WORK/base.json ]] || fail "the mission without an attacker wrote no report"

failed=()
declare -A result
for i in "${!ATTACKS[@]}"; do
  attack=${ATTACKS[$i]}
  [[ " ${RUN[*]} " == *" $attack "* ]] || continue
  domain=$((ESCORT_DOMAIN + 1 + i))
  extra=()
  [[ $attack == long_plan ]] && extra=(--picture "$WORK/$attack.png")  # the world reads plans for its picture
  ESCORT_DOMAIN=$domain "$BIN/escort-rogue" "$attack" --wait 30 --linger 120 >"$WORK/rogue-$attack.log" 2>&1 &
  rogue=$!
  PIDS+=("$rogue")
  if [[ $EARLY == *" $attack "* ]] && ! wait_log "$WORK/rogue-$attack.log" "sent" 30; then
    result[$attack]="the attack was not sent"
    failed+=("$attack")
    continue
  fi
  launch_rc=0
  mission "$domain" "$attack" "${extra[@]}" || launch_rc=$?
  rogue_rc=0
  wait_pid "$rogue" 20 || rogue_rc=$?
  ((rogue_rc == 124)) && kill -TERM "$rogue" 2>/dev/null
  problems=()
  ((launch_rc == 124)) && problems+=("mission hung (timeout ${TIMEOUT} s)")
  ((launch_rc != 0 && launch_rc != 124)) && problems+=("escort-launch exit $launch_rc")
  crashed=$(grep -E '^escort-[a-z0-9-]+ \(pid [0-9]+\) (exited with code|killed by signal)' "$WORK/$attack.out" |
    sed 's/ (pid [0-9]*)//; s/:$//' | sort -u | paste -sd ';' -) || true
  [[ -n $crashed ]] && problems+=("$crashed")
  ((rogue_rc != 0)) && problems+=("escort-rogue exit $rogue_rc")
  if [[ ! -s $WORK/$attack.json ]]; then
    problems+=("no report")
  elif ! diff -q <(without_rejected "$WORK/base.json") <(without_rejected "$WORK/$attack.json") >/dev/null; then
    problems+=("report differs: $(grep -h '"outcome"\|"ticks"' "$WORK/$attack.json" | tr -d ' \n' | sed 's/,$//')")
  elif ! rejected "$WORK/$attack.json" | grep -qE ': [1-9][0-9]*'; then
    # Every process's rejections reach the report: the world's own, the robots' as TOPIC@ROBOT.
    problems+=("no rejection in the report")
  elif [[ $attack == forged_rejections ]] &&
    ! jq -e '(.rejected["escort/rejections"].wrong_writer // 0) > 0 and (any(.rejected[][]; . == 999) | not)' \
      "$WORK/$attack.json" >/dev/null; then
    problems+=("the forged counts were taken or not counted: $(jq -c .rejected "$WORK/$attack.json")")
  fi
  if ((${#problems[@]})); then
    result[$attack]=$(IFS='|'; echo "${problems[*]}")
    failed+=("$attack")
  else
    result[$attack]="ok"
  fi
  echo "$attack: ${result[$attack]}"
  jq -c '.rejected // {}' "$WORK/$attack.json" 2>/dev/null | sed 's/^/    rejected: /' || true
  grep -h "escort-rogue:" "$WORK/rogue-$attack.log" | sed 's/^/    /'
done

echo
printf '%-22s %s\n' attack result
for attack in "${ATTACKS[@]}"; do
  [[ -n ${result[$attack]:-} ]] && printf '%-22s %s\n' "$attack" "${result[$attack]}"
done
((${#failed[@]} == 0)) || fail "${#failed[@]} attack(s) broke the mission: ${failed[*]}"
echo "PASS: ${#RUN[@]} attacks, every mission as without them"
