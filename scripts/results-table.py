#!/usr/bin/env python3
"""Markdown tables of a study's summary.csv (escort-experiment run/summarize): one table per metric,
a row per team size, a column per swept value, "mean ± standard error" in each cell.

    scripts/results-table.py docs/results/intruder_avoidance-bounded/summary.csv convoy_path_length ...
"""
import csv
import sys


def main(argv):
    if len(argv) < 3 or argv[1] in ("-h", "--help"):
        print(__doc__.strip(), file=sys.stderr)
        return 2 if len(argv) < 3 else 0
    path, metrics = argv[1], argv[2:]
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        print(f"results-table: {path}: {e.strerror}", file=sys.stderr)
        return 2
    if not rows:
        print(f"results-table: {path}: no rows", file=sys.stderr)
        return 2
    sweep = next(iter(rows[0]))  # the swept key is the first column; linked keys follow it
    known = {r["metric"] for r in rows}
    for m in metrics:
        if m not in known:
            print(f"results-table: {path}: no metric {m} (have: {', '.join(sorted(known))})", file=sys.stderr)
            return 2
    for m in metrics:
        cells = {(float(r[sweep]), int(r["mission.scouts"])): r for r in rows if r["metric"] == m}
        values = sorted({v for v, _ in cells})
        teams = sorted({t for _, t in cells})
        fmt = lambda v: f"{v:g}"
        print(f"{m} (n = {rows[0]['n']} a cell)\n")
        print(f"| scouts \\ {sweep} | " + " | ".join(fmt(v) for v in values) + " |")
        print("|---:|" + "---:|" * len(values))
        for t in teams:
            out = []
            for v in values:
                r = cells.get((v, t))
                if not r or not r["mean"]:  # e.g. contacts per scout without scouts
                    out.append("–")
                    continue
                mean, se = float(r["mean"]), float(r["se"] or 0)
                d = 2 if abs(mean) < 10 else 1  # small counts keep two decimals
                out.append(f"{mean:.{d}f} ± {se:.{d}f}")
            print(f"| {t} | " + " | ".join(out) + " |")
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
