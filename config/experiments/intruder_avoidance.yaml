# Paper section V.A, Fig. 13-15: the influence of intruder avoidance, weights.distance_transform x team size.
#   escort-experiment run config/experiments/intruder_avoidance.yaml --out results/intruder_avoidance
# The paper's text gives the fixed parameters but not the swept weights (those are on the figures'
# axes only): these five go from no avoidance (0) to danger costing 8x the distance term at an intruder.
study: intruder_avoidance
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
  scout.r_scout: 30
  scout.v_scout: 3
  intruders.r_I: 15
  intruders.v_I: 0.5
  intruders.count: 15
  weights.distance: 1
  weights.gradient: 0
  weights.traversability: 0
linked:
  scout.r_scout_detect: "3 * scout.r_scout"   # r_scoutIDetect = 3 r_scout
sweep:
  weights.distance_transform: [0, 1, 2, 4, 8]
team_sizes: [0, 1, 2, 3, 4, 6, 8, 12, 16]
