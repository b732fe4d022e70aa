#!/usr/bin/env python3
"""Writes escort's three Takagi-Sugeno rule bases (config/fuzzy/*.fll, fuzzylite 6 FLL).

Paper IV.B.2-4: seven triangular input sets NB..PB on normalised inputs in [-1, 1], constant
output terms, a 7 x 7 rule table, weighted-average defuzzification. The paper's own table did not
survive; these are designed as follows (index i in -3..3 for NB..PB):

- scout_speed    dv = f(d, dd):       out = clamp(i_d + i_dd). A PD law on the signed distance to
  the goal along the heading: far ahead and not closing -> speed up; closing fast -> brake. With
  dv integrated into v it has integral action, so a scout keeps pace with a moving slot.
- scout_turn_cf  omega = f(theta, d_omega): out = clamp(i_dw - i_theta). Steer the goal's lateral
  offset to zero (goal to the left -> turn left) while aligning with the reference heading
  (rotated left of it -> turn right).
- scout_turn_mc  domega = f(theta, dtheta): out = clamp(i_theta + i_dtheta). A PD law on the bearing
  error to the convoy, integrated into omega.

Output constants NB..PB = -1, -0.7, -0.4, 0, 0.4, 0.7, 1: nearly linear, firm enough near zero. The
product conjunction makes the control surface the bilinear interpolation of the table: smooth,
no dead zones. Run it again after changing a table; the .fll files are what the programs load.
"""
import os

SETS = ["NB", "NM", "NS", "ZE", "PS", "PM", "PB"]
OUT = [-1.0, -0.7, -0.4, 0.0, 0.4, 0.7, 1.0]


def inputs(name, doc):
    lines = [f"InputVariable: {name}", f"  description: {doc}", "  enabled: true", "  range: -1.000 1.000",
             "  lock-range: true"]
    for k, s in enumerate(SETS):
        c = -1 + k / 3
        pts = [round(v, 3) + 0.0 for v in (c - 1 / 3, c, c + 1 / 3)]  # + 0.0: no "-0.000"
        lines.append("  term: {} Triangle {:.3f} {:.3f} {:.3f}".format(s, *pts))
    return lines


def engine(name, doc, a, adoc, b, bdoc, out, odoc, table):
    lines = [f"Engine: {name}", f"  description: {doc}"]
    lines += inputs(a, adoc) + inputs(b, bdoc)
    lines += [f"OutputVariable: {out}", f"  description: {odoc}", "  enabled: true", "  range: -1.000 1.000",
              "  lock-range: false", "  aggregation: none", "  defuzzifier: WeightedAverage TakagiSugeno",
              "  default: 0.000", "  lock-previous: false"]
    lines += [f"  term: {s} Constant {v:.3f}" for s, v in zip(SETS, OUT)]
    lines += ["RuleBlock: rules", "  enabled: true", "  conjunction: AlgebraicProduct", "  disjunction: none",
              "  implication: none", "  activation: General"]
    for i, sa in enumerate(SETS):
        for j, sb in enumerate(SETS):
            o = max(-3, min(3, table(i - 3, j - 3))) + 3
            lines.append(f"  rule: if {a} is {sa} and {b} is {sb} then {out} is {SETS[o]}")
    return "\n".join(lines) + "\n"


here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "fuzzy")
os.makedirs(here, exist_ok=True)
files = {
    "scout_speed.fll": engine("scout_speed", "change of speed dv = f(d, dd) (paper IV.B.3-4)",
                              "d", "signed distance to the goal along the heading / (2 v_scout)",
                              "dd", "change of d over one tick / v_scout",
                              "dv", "change of speed / v_scout", lambda i, j: i + j),
    "scout_turn_cf.fll": engine("scout_turn_cf", "angular speed omega = f(theta, d_omega) in circular formation (IV.B.3)",
                                "theta", "heading minus reference heading / (pi / 2)",
                                "d_omega", "lateral offset of the goal (left positive) / (2 v_scout)",
                                "omega", "angular speed / omega_max", lambda i, j: j - i),
    "scout_turn_mc.fll": engine("scout_turn_mc", "change of angular speed domega = f(theta, dtheta) moving to the convoy (IV.B.4)",
                                "theta", "bearing to the convoy minus heading / pi",
                                "dtheta", "change of theta over one tick / (omega_max / pi)",
                                "domega", "change of angular speed / omega_max", lambda i, j: i + j),
}
for f, text in files.items():
    with open(os.path.join(here, f), "w") as fh:
        fh.write(text)
    print("wrote", os.path.join("config", "fuzzy", f))
