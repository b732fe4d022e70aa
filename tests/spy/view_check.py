#!/usr/bin/env python3
"""Checks of escort-view's pictures (PPM files from pngtopnm), for test_spy_view.sh.

  view_check.py ranges PPM CX CY R_CONVOY R_SCOUT DEFAULT_R_CONVOY DEFAULT_R_SCOUT
      the convoy's circle around (CX, CY) and each scout's circle have the mission's radius, not the default
  view_check.py keys MAP_WIDTH PLAIN KNOWN DANGER FINAL
      k dims cells (only darker pixels), d tints toward magenta (only less green), the PNG is the last frame
"""
import math
import sys

BAR = 48  # tools/src/view_draw.hpp kBarHeight
CONVOY = (30, 90, 230)  # core/render.hpp kConvoyColour
SCOUT = (46, 175, 74)  # core/render.hpp kScoutColour


def ppm(path):
    data = open(path, "rb").read()
    tokens, pos = [], 0
    while len(tokens) < 4:  # P6 W H MAXVAL, then one whitespace byte
        while data[pos : pos + 1].isspace():
            pos += 1
        start = pos
        while not data[pos : pos + 1].isspace():
            pos += 1
        tokens.append(data[start:pos])
    assert tokens[0] == b"P6" and tokens[3] == b"255", tokens
    w, h = int(tokens[1]), int(tokens[2])
    return w, h, data[pos + 1 : pos + 1 + 3 * w * h]


def pixel(img, x, y):
    w, h, px = img
    if not (0 <= x < w and 0 <= y < h):
        return None
    i = 3 * (y * w + x)
    return tuple(px[i : i + 3])


def ring_hits(img, cx, cy, r, colour):
    """Fraction of the 180 points (those on the map) of the circle of radius r (cells) around (cx, cy) with the colour within one pixel."""
    hits = points = 0
    for a in range(0, 360, 2):
        x = math.floor(cx + r * math.cos(math.radians(a)))
        y = math.floor(cy + r * math.sin(math.radians(a)))
        if pixel(img, x, BAR + y) is None or y < 0:  # off the map: not drawn
            continue
        points += 1
        hits += any(pixel(img, x + dx, BAR + y + dy) == colour for dx in (-1, 0, 1) for dy in (-1, 0, 1))
    return hits / max(points, 1)


def scout_centres(img):
    """Cells whose whole disc of radius 2 (core/render.cpp: the scout's marker) is scout green."""
    w, h, _ = img
    disc = [(dx, dy) for dy in range(-2, 3) for dx in range(-2, 3) if dx * dx + dy * dy <= 4]
    out = []
    for y in range(2, h - BAR - 2):
        for x in range(2, w - 2):
            if pixel(img, x, BAR + y) == SCOUT and all(pixel(img, x + dx, BAR + y + dy) == SCOUT for dx, dy in disc):
                out.append((x + 0.5, y + 0.5))
    return out


def ranges(path, cx, cy, r_convoy, r_scout, d_convoy, d_scout):
    img = ppm(path)
    ok = True
    got, dflt = ring_hits(img, cx, cy, r_convoy, CONVOY), ring_hits(img, cx, cy, d_convoy, CONVOY)
    print(f"convoy circle: {got:.2f} of radius {r_convoy} drawn, {dflt:.2f} of the default {d_convoy}")
    ok &= got >= 0.7 and dflt <= 0.3
    scouts = scout_centres(img)
    ok &= len(scouts) >= 1
    for sx, sy in scouts:
        got, dflt = ring_hits(img, sx, sy, r_scout, SCOUT), ring_hits(img, sx, sy, d_scout, SCOUT)
        print(f"scout at ({sx:.1f}, {sy:.1f}): {got:.2f} of radius {r_scout} drawn, {dflt:.2f} of the default {d_scout}")
        ok &= got >= 0.6 and dflt <= 0.3
    return ok


def keys(map_width, plain, known, danger, final):
    a, b, c, f = (ppm(p) for p in (plain, known, danger, final))
    ok = a[:2] == b[:2] == c[:2] == f[:2]
    w, h = a[0], a[1]
    dimmed = tinted = brighter = greener = 0
    # The map only: below the status bar and its key line's descenders (the line changes with the
    # keys), left of the bar's margin on a map narrower than the frame.
    for i in (3 * (y * w + x) for y in range(BAR + 4, h) for x in range(min(w, map_width))):
        pa, pb, pc = a[2][i : i + 3], b[2][i : i + 3], c[2][i : i + 3]
        if pa != pb:
            dimmed += 1
            brighter += sum(pb) >= sum(pa)  # k dims unsensed cells: none brighter
        if pb != pc:
            tinted += 1
            greener += pc[1] > pb[1]  # d mixes toward (200, 0, 140): none greener
    same = f[2] == c[2]
    print(f"k changed {dimmed} map pixels ({brighter} not darker), d {tinted} ({greener} greener); "
          f"the PNG is the last frame: {same}")
    return ok and dimmed > 0 and brighter == 0 and tinted > 0 and greener == 0 and same


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "ranges":
        sys.exit(0 if ranges(args[0], *map(float, args[1:])) else 1)
    sys.exit(0 if keys(int(args[0]), *args[1:]) else 1)
