# Sampling, feasibility and cost settings of one planning cycle. Every key is required; unknown
# keys are errors.
sampling:                           # time step: the scenario's own (dt of the file)
  horizon_s: 3.0                    # every candidate is extended to the full horizon
  t_min_s: 1.1
  d_min_m: -3.0
  d_max_m: 3.0
  level_min: 2                      # 800 candidates
  level_max: 4                      # 12,716 candidates: the last rung of densification (5: 87,120)
  base_count: 3                     # end speeds/offsets at level 0; n_{i+1} = 2 n_i - 1
  low_velocity_threshold_mps: 2.0   # below: lateral motion planned over arc length
  velocity_floor_mps: 0.001
  velocity_cap_mps: 36.0
  accel_up_fraction: 0.1666667      # end speeds up to v0 + a_max * horizon / 6
  lateral_delays_s: []              # lateral moves that begin late (see retry); none regularly
vehicle:
  type: 1                           # the solution's vehicle: configs/vehicles/vehicle_<type>.yaml (1: Ford Escort)
evaluator:
  threads: 2
  block_size: 64                    # candidates per parallel task
costs:
  # FRENETIX defaults (velocity_offset 1, distance_to_reference_path 5, jerks 0.2), with the
  # reference weight doubled: corpus TR1 median 5.15 -> 4.75, mean 28.9 -> 27.4 (tuning runs in
  # the issue 6 note).
  lateral_jerk: 0.2
  longitudinal_jerk: 0.2
  velocity_offset: 1.0
  distance_to_reference_path: 10.0
  orientation_offset: 0.0
  acceleration: 0.0
  distance_to_obstacles: 60.0       # TR1's D term (nearest obstacle ahead in the lane band); tuned
  goal_miss: 5.0                    # per m^2 short of the goal region at its deadline (or past it before it opens)
  # Per m^2 short of it at a deadline beyond the horizon, at the candidate's end speed: following a
  # slow leader that would arrive too late costs, overtaking less (generated overtake scenarios:
  # 2 of 4 solved with 0.1, none with 0; corpus: same 175 valid and median, TR1 mean 9.05 -> 8.93).
  goal_miss_beyond_horizon: 0.1
loop:
  replan_every_steps: 1             # replan from the executed state after every step
  safety_margin_m: 0.2              # added to the ego box's length and width for collision checks
  last_resort_margins_m: [0.1, 0.05, 0.0]  # tried in order when nothing clears with safety_margin_m
  steering_rate_factor: 4.0         # sampling levels check against the steering-rate bounds x this
  relaxed_steering_rate_factor: 16.0 # rung after the densest level: steering-rate bounds x this
  # Goal due within the horizon and the choice misses it: levels searched for a way into the goal
  # up to this one (at the first level only with the smaller margins when it is level_min). The
  # dense search is the retry's last variant: in runs that fail, every cycle near the deadline
  # climbed to level 4 in vain (corpus with 4 here: 189 CPU s; with 2 and the retry: see README).
  goal_search_level_max: 2
  emergency_decelerations: [0.5, 0.8, 1.0]   # stopping profiles, fractions of a_max, in order
  # Last rung before keeping the previous plan: open-loop KS manoeuvres (constant acceleration,
  # steering driven to a target and held), for starts the Frenet bundle cannot leave.
  manoeuvre_accelerations: [-1.0, -0.6, -0.3, 0.0, 0.3]   # fractions of a_max
  manoeuvre_steering_angles: 9      # steering targets across [-delta_max, delta_max] (0: no rung)
  default_speed_mps: 13.9           # where no speed limit applies (at least the initial speed)
  goal_time_margin_s: 1.0           # be in the goal region this long inside its time interval
  # Desired speed = factor x current speed, raised to what the goal's deadline needs. `plan` runs
  # once per factor and keeps the valid solution with the lowest TR1: a slower approach keeps larger
  # gaps (TR1's D), a quicker one a shorter run (less lane-centre offset integrated). Corpus: TR1
  # mean 9.62 -> 8.51, median 4.49 -> 4.07, same 168 valid (session 5 note); [1, 0.5] -> these
  # four: median 3.90 -> 3.68, 17 -> 18 of 21 below FRENETIX (session 21).
  approach_speed_factors: [1.0, 0.5, 0.75, 0.25]
  # And once per entry here with costs.longitudinal_jerk times it (each with every approach
  # factor; the first is the regular run): a lighter jerk weight brakes earlier behind a slower
  # leader and keeps TR1's distance term lower. With the four factors: median 3.68 -> 3.36,
  # 18 -> 20 of 21 below FRENETIX (DEU_Gar-1, USA_US101-3), same 175 valid; plan's own time over
  # the corpus 163 -> 362 s (README, "TR1 against FRENETIX").
  longitudinal_jerk_factors: [1.0, 0.25, 0.1]
  # The factors whose run starts steered as the reference curves where the problem gives no
  # steering angle (the checker compares none); the others start with straight wheels.
  initial_steering_factors: [1.0]
  goal_position_margin_m: 5.0       # aim this far inside the goal region (capped at a quarter of it; 2.0 -> 5.0: USA_Peach-3_4 solved, no loss)
  max_extra_steps: 0                # stop at the goal's last time step
  wall_time_limit_s: 300.0          # per planning problem
  cycle_budget_work: 1900000        # per planning cycle, in work units (README, "The cycle budget"): once spent, no denser rung is tried (0: none)
  selection_batch: 1                # candidates per thread in selection's first parallel batch (speed only)
  obstacle_band_m: 3.0              # lane band beyond the widest offset for the distance term
  steps_without_goal_time: 200      # how long a problem without a goal time runs
  reach_margin_m: 2.0               # added to a cycle's reach when filtering obstacles
prediction:
  inflation_per_s_m: 0.3            # obstacles known only by their state: box growth per second
  lateral_margin_m: 0.0             # and their width grown by this from the first step
  use_turn_rate: true
  along_lanes: true                 # co-simulated vehicles along their lanes and every fork
road:
  excluded_types: [sidewalk, bicycleLane]   # the competition's rule; stricter than the checker
retry:
  # Only when no run of loop.approach_speed_factors is valid: `plan` plans again with each variant
  # (acceleration, span, both, the delays with the span, the initial steering, then the acceleration
  # with the dense goal search, then with the hurry factor), keeping the first valid solution. Session 6 on the corpus failures:
  # 0.5 solves DEU_Lohmar-58 (a deadline needing a quicker start), a 5 m span USA_US101-15.
  accel_up_fraction: 0.5            # end speeds up to v0 + this x a_max x horizon (0: off)
  lateral_span_m: 5.0               # end offsets over [-span, span] (0: off)
  lateral_delays_s: [0.5, 1.0, 1.5] # lateral moves may also begin this late ([]: off)
  initial_steering: true            # then start steered (unless the first factor's run did)
  goal_search_level_max: 4          # last: the acceleration with the deadline's goal search this dense (0: off)
  hurry_speed_factor: 1.5           # then the acceleration with desired speed = this x current (0: off; ZAM_Zip-1_6)
  # Very last: goal dashes from the initial state, open-loop KS runs holding an offset in
  # [-lateral_span_m, lateral_span_m] at these fractions of the allowed acceleration, then turning
  # at a constant curvature into the goal (DEU_B471-1: a heading 0.25 rad across the lane).
  goal_dash_accel_fractions: [0.6, 0.8, 1.0]   # ([]: off)
  goal_dash_offset_step_m: 0.5      # spacing of the held offsets
  goal_dash_turns: 12               # turn curvatures a side, k / turns of the friction circle's
  goal_dash_max_steps: 3000000      # KS steps one dash search may simulate (0: no limit; corpus: 2.28 million at most, CHN_Sha-12)
  # Then, only when the best run so far collides: every rung prefers plans that end where the ego
  # can brake to a stop (at this fraction of a_max) and stand this long clear of the predicted
  # traffic; a recorded follower that never brakes hits an ego that stops in its lane (CHN_Sha-12).
  yield_hold_s: 5.0                 # (0: off)
  yield_brake_fraction: 0.5
