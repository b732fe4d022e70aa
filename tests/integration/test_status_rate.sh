#!/usr/bin/env bash
# escort/status comes about ten times a second in a lockstep mission, whatever the tick rate
# (it came every 10 ticks: 200-300 samples a second for a progress line), and every tick with
# --status-every 1 (the launcher's scheduled kills need each tick).
source "$(dirname "$0")/lib.sh"
long=(--set map.height=8000 --set mission.max_ticks=20000 --set mission.scouts=1)
rate() {  # rate WORLD-ARGS...: sets n, the samples of escort/status in one second of a mission
  start world "$BIN/escort-world" --scouts 1 "${long[@]}" "$@"
  start convoy "$BIN/escort-convoy" "${long[@]}"
  start scout1 "$BIN/escort-scout" --id 1 "${long[@]}"
  "$BIN/escort-spy" wait 200 --timeout 60 >/dev/null || fail "the mission did not reach tick 200"
  "$BIN/escort-spy" hz status --seconds 1 --json >"$WORK/hz.json" || fail "no escort/status rate"
  for pid in "${PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do wait_pid "$pid" 20 >/dev/null || true; done
  PIDS=()
  n=$(tail -n 1 "$WORK/hz.json" | grep -o '"samples":[0-9]*' | cut -d: -f2)
}
rate
echo "default: $n status samples in 1 s"
((n >= 4 && n <= 30)) || fail "escort/status: $n samples a second by default: $(cat "$WORK/hz.json")"
rate --status-every 1
echo "--status-every 1: $n status samples in 1 s"
((n >= 100)) || fail "escort/status: only $n samples a second with --status-every 1"
echo "ok"
