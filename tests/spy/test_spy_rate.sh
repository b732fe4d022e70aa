#!/usr/bin/env bash
# escort-spy hz and bw of escort/pose in a free-running mission at 10 ticks/s (world, convoy,
# 2 scouts). The rate the code gives: each robot's main loop waits for an event at most 100 ms
# (robot_link.cpp waitEvent(held, 0.1)) and rewrites the pose once more than 250 ms passed
# (timing.hpp kKeepAlive): every third wake-up, so one pose per 300 ms per robot; the convoy also
# wakes on each report, every 100 ms at 10 ticks/s, which keeps the same 300 ms. Three robots:
# 10 poses/s. A pose is 64 bytes of CDR (4 encapsulation + 60: robot_id, role, tick, 5 doubles,
# behaviour, aligned), so bw is 640 B/s.
source "$(dirname "$0")/mission.sh"
mission 2 --rate 10
"$BIN/escort-spy" wait 20 --timeout 60 >/dev/null || fail "the mission did not reach tick 20"
sleep 1  # the hellos are over
"$BIN/escort-spy" hz pose --window 10 --seconds 10 --interval 10 --json >"$WORK/hz.jsonl" || fail "hz failed"
"$BIN/escort-spy" bw pose --window 10 --seconds 10 --interval 10 --json >"$WORK/bw.jsonl" || fail "bw failed"
python3 - "$WORK/hz.jsonl" "$WORK/bw.jsonl" <<'PY' || fail "hz/bw off: $(cat "$WORK/hz.jsonl" "$WORK/bw.jsonl")"
import json, sys
hz = json.loads(open(sys.argv[1]).read().splitlines()[-1])
bw = json.loads(open(sys.argv[2]).read().splitlines()[-1])
expected_rate, size = 3 / 0.3, 64
print(f"hz: {hz['rate_hz']:.2f}/s (expected {expected_rate:.2f}), min {hz['interval_min_s']*1e3:.1f} ms, "
      f"max {hz['interval_max_s']*1e3:.1f} ms, std {hz['interval_std_s']*1e3:.1f} ms over {hz['samples']} samples")
print(f"bw: {bw['bytes_per_s']:.0f} B/s (expected {expected_rate*size:.0f}), mean {bw['mean_bytes']:.1f} B")
assert abs(hz["rate_hz"] - expected_rate) <= 0.1 * expected_rate
assert bw["mean_bytes"] == size
assert abs(bw["bytes_per_s"] - expected_rate * size) <= 0.1 * expected_rate * size
assert abs(bw["bytes_per_s"] - bw["samples"] / bw["window_s"] * size) <= 0.1 * bw["bytes_per_s"]
PY
# --all picks up every topic a writer offers: the twelve of escort::wire::topic.
"$BIN/escort-spy" hz --all --seconds 3 --interval 3 --json >"$WORK/all.jsonl" || fail "hz --all failed"
(($(wc -l <"$WORK/all.jsonl") == 12)) && grep -q '"topic":"escort/mission"' "$WORK/all.jsonl" ||
  fail "hz --all: $(cat "$WORK/all.jsonl")"
echo "ok"
