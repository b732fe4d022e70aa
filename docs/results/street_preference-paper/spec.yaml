study: street_preference
repeats: 100
seed_base: 1
fixed:
  map.width: 250
  map.height: 1000
  map.main_street: true
  convoy.v_convoy: 1
  convoy.r_convoy: 15
  scout.r_scout: 30
  scout.v_scout: 3
  intruders.r_I: 15
  intruders.v_I: 0.5
  intruders.count: 15
  weights.distance: 1
  weights.gradient: 0
  weights.distance_transform: 1
  planner.danger_model: paper
sweep:
  weights.traversability: [0, 1, 2, 4, 8]
team_sizes: [0, 1, 2, 3, 4, 6, 8, 12, 16]
linked:
  scout.r_scout_detect: 3 * scout.r_scout
