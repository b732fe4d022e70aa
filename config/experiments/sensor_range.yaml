# Paper section V.B, Fig. 16-18: the influence of the scouts' sensor range, scout.r_scout x team size,
# with the intruder detection range kept at 3 r_scout as in the paper (linked, not fixed at 90).
#   escort-experiment run config/experiments/sensor_range.yaml --out results/sensor_range
# The swept ranges are not in the paper's text (only on the figures' axes): 10 to 50 cells around
# the paper's 30. A larger r_scout also widens the formation (d_safety), as the paper notes.
study: sensor_range
repeats: 100
seed_base: 1            # repeat r runs seed 1 + r: every cell sees the same 100 maps and intruders
fixed:
  map.width: 250        # section V: random maps of 250 x 1000
  map.height: 1000
  map.main_street: true # a street joins start and goal (the generator's default; the paper does not say): with
                        # street preference the convoy can then keep to streets, as Fig. 22 reports; without one
                        # every route crosses off-street blocks (seeds 1-6, w_t 4: 2-7 deviations against 0-4,
                        # paths up to 2x longer) and the deviations measure the map more than the planner
  convoy.v_convoy: 1
  convoy.r_convoy: 15
  scout.v_scout: 3
  intruders.r_I: 15
  intruders.v_I: 0.5
  intruders.count: 15
  weights.distance: 1
  weights.gradient: 0
  weights.traversability: 0
  weights.distance_transform: 1
linked:
  scout.r_scout_detect: "3 * scout.r_scout"   # r_scoutIDetect = 3 r_scout
sweep:
  scout.r_scout: [10, 20, 30, 40, 50]
team_sizes: [0, 1, 2, 3, 4, 6, 8, 12, 16]
