# escort's configuration: every parameter of the mission, with its default.
# Units: cells (distances), ticks (time), cells/tick (speeds), radians (angles).
# Programs take --config FILE (any subset of these keys) and repeatable --set key=value.
# Paper defaults (section V): v_convoy 1, r_convoy 15, r_scout 30, r_scout_detect 3 r_scout,
# v_scout 3, r_I 15, v_I 0.5, 15 intruders, weights distance 1, gradient 0, traversability 0,
# distance transform 1. A unit test keeps this file equal to the schema in core/src/config.cpp.


map:
  width: 250                      # generated map width (columns) (cells); [16, 8000]
  height: 1000                    # generated map height (rows); start and goal on the short edges (cells); [16, 8000]
  street_spacing: 140             # mean distance between parallel streets (cells); [20, 2000]
  building_density: 0.12          # target share of the map covered by buildings (share); [0, 0.5]
  tree_density: 0.0015            # tree clusters per cell (1/cell); [0, 0.05]
  main_street: true               # a main street joins start and goal (false: none; the streets are the cross and side ones); true | false

mission:
  seed: 1                         # seed of the map, the intruders and the tie-breaks; [0, 4294967295]
  max_ticks: 4000                 # the mission ends with outcome timeout after this many ticks (ticks); [1, 1000000]
  scouts: 8                       # number of scouts (robots); [0, 64]
  goal_tolerance: 1.5             # the convoy has arrived when this close to the goal (cells); [0.5, 50]
  clock_timeout: 10               # a robot that gets no clock for this long ends with a message (exit 1) (seconds); [0.5, 3600]
  stall_timeout: 10               # a lockstep world that gets no team sample for this long ends the mission with outcome stalled (seconds); [0.5, 3600]

convoy:
  v_convoy: 1                     # maximum convoy speed v_convoy (cells/tick); [0.05, 10]
  r_convoy: 15                    # convoy sensor range r_convoy (cells); [1, 200]
  size: 2                         # convoy radius; obstacles are inflated by it when planning (cells); [0, 20]

scout:
  v_scout: 3                      # maximum scout speed v_scout (cells/tick); [0.05, 20]
  r_scout: 30                     # scout terrain sensor range r_scout (cells); [1, 200]
  r_scout_detect: 90              # scout intruder detection range r_scout_detect (paper: 3 r_scout) (cells); [1, 600]
  omega_max: 0.6                  # scout turn-rate limit (radians/tick); [0.01, 3.14159]
  mc_enter: 1.6                   # switch to move-to-convoy beyond this many d_safety from the convoy (x d_safety); [1.05, 10]
  mc_leave: 1.25                  # back to circular formation once closer than this (hysteresis, < mc_enter) (x d_safety); [1, 10]
  ao_lookahead: 4                 # an obstacle this close ahead starts obstacle avoidance (cells); [1, 50]

intruders:
  count: 15                       # number of intruders (intruders); [0, 1000]
  r_I: 15                         # intruder detection range r_I (cells); [1, 200]
  v_I: 0.5                        # maximum intruder speed v_I (cells/tick); [0, 10]
  wander_turn: 0.3                # largest heading change per tick while wandering (radians/tick); [0, 3.14159]

weights:
  distance: 1                     # weight of distance travelled; [0, 1000]
  gradient: 0                     # weight of terrain gradient; [0, 1000]
  distance_transform: 1           # weight of intruder danger (distance transform); [0, 1000]
  traversability: 0               # weight of off-street terrain (street costs 0, off-street 1); [0, 1000]

planner:
  unknown: optimistic             # unknown cells: optimistic = flat intruder-free street; pessimistic = off-street next to an intruder; optimistic | pessimistic
  danger_model: bounded           # intruder danger: bounded = linear fall-off over danger_radius from intruders remembered intruder_memory ticks; paper = 8-bit distance transform of the intruders in view, on sensed cells; bounded | paper
  danger_radius: 30               # radius of influence of a known intruder on the danger layer (bounded model) (cells); [1, 500]
  danger_hysteresis: 2            # an intruder is redrawn on the danger layer once it moved this far (bounded model) (cells); [1, 100]
  intruder_memory: 60             # a sighted intruder is forgotten this long after it was last seen (bounded model) (ticks); [1, 1000000]
