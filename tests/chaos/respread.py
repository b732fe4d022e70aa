#!/usr/bin/env python3
# tests/chaos/respread.py TEAM.jsonl: for each scout lost in a recorded mission (escort-spy echo team >
# TEAM.jsonl beside an escort-launch --kill run), the ticks until the survivors are evenly spaced
# around the convoy again. Used for the README figure; not part of a test.
import json, math, sys
ticks = {}
for line in open(sys.argv[1]):
    try: m = json.loads(line)
    except ValueError: continue
    ticks[m["tick"]] = m["poses"]
def err(poses):
    c = next(p for p in poses if p["robot_id"] == 0)
    a = sorted(math.atan2(p["y"] - c["y"], p["x"] - c["x"]) for p in poses if p["robot_id"] != 0)
    n = len(a)
    if n < 2: return 0.0, n
    gaps = [a[i + 1] - a[i] for i in range(n - 1)] + [a[0] + 2 * math.pi - a[-1]]
    even = 2 * math.pi / n
    return max(abs(g - even) for g in gaps) / even, n
series = sorted((t, *err(p)) for t, p in ticks.items())
out = []
for i in range(1, len(series)):
    t, e, n = series[i]
    if n < series[i - 1][2]:  # a scout left
        before = sorted(x[1] for x in series[max(0, i - 150):i - 10] if x[2] == series[i - 1][2])
        base = before[int(len(before) * 0.9)] if before else 0.1
        goal = max(base, 0.1)
        for j in range(i, len(series) - 10):
            if series[j][2] != n: break
            if all(series[k][1] <= goal for k in range(j, j + 10)):
                out.append((t, n + 1, n, series[j][0] - t, e, goal)); break
        else:
            out.append((t, n + 1, n, None, e, goal))
for t, a, b, d, e, g in out:
    print(f"loss at tick {t}: {a} -> {b} scouts, spacing error {e:.2f}, even (<= {g:.2f}) again after {d} ticks")
