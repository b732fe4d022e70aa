#!/usr/bin/env bash
# For 3 seeds, escort-sim (one process) and escort-launch (world, convoy, 8 scouts over DDS in
# lockstep) give identical reports: every metric and the trajectory digest. Also: --stats has every
# figure the benchmark reads, and a quiet launcher stays off the domain.
source "$(dirname "$0")/lib.sh"
for seed in 1 7 13; do
  "$BIN/escort-sim" -q --seed "$seed" --report "$WORK/sim$seed.json" >/dev/null || fail "escort-sim seed $seed"
  # A monitor on the first mission: a quiet launcher without kills reads no escort/status (it joins
  # no DDS domain), while the nine robots read the clock.
  if ((seed == 1)); then start spy "$BIN/escort-spy" list --json --seconds 5; spy=${PIDS[-1]}; fi
  "$BIN/escort-launch" -q --seed "$seed" --report "$WORK/dds$seed.json" --logs "$WORK/logs$seed" \
    --stats "$WORK/stats$seed.json" >"$WORK/launch$seed.log" 2>&1 ||
    { cat "$WORK/launch$seed.log"; fail "escort-launch seed $seed"; }
  for key in ticks mission_s tick_rtt_p50_us tick_rtt_p99_us tick_rtt_mean_us ticks_over_1ms ticks_over_1ms_s; do
    grep -q "\"$key\": [0-9]" "$WORK/stats$seed.json" || fail "--stats has no $key: $(cat "$WORK/stats$seed.json")"
  done
  if ((seed == 1)); then
    wait_pid "$spy" 30 || fail "escort-spy list failed"
    grep -A6 '"topic": "escort/clock"' "$WORK/spy.log" | grep -q '"readers_seen": 9' || fail "the monitor missed the mission: $(cat "$WORK/spy.log")"
    grep -A6 '"topic": "escort/status"' "$WORK/spy.log" | grep -q '"readers_seen": 0' || fail "a quiet launcher read escort/status: $(cat "$WORK/spy.log")"
  fi
  if ! diff "$WORK/sim$seed.json" "$WORK/dds$seed.json"; then fail "seed $seed: the reports differ"; fi
  echo "seed $seed: identical ($(grep -o '"trajectory_digest": "[0-9a-f]*"' "$WORK/dds$seed.json"))"
done
echo "ok"
