# Route search, reference path and curvilinear frame. Every key is required; unknown keys are
# errors (frenetix fails at load time naming the key).
route:
  # A lane change costs as much as this many metres of driving.
  lane_change_cost_m: 30.0
  # Lanelet types a car must not route over (CommonRoad laneletType names).
  excluded_types: [sidewalk, bicycleLane, crosswalk]
  # Without a goal position: how far the longest continuation ahead may reach.
  max_continuation_m: 2000.0
  # ... and which one at a fork, tried in turn by `plan` (the valid solution with the lowest TR1
  # is kept; a route equal to an earlier one is not planned again): straightest (the successor
  # turning least that is still long enough), longest (the longest chain), rightmost and leftmost
  # (the successor turning farthest right / left that is still long enough). Corpus: straightest
  # alone TR1 median 4.12 -> 3.94 but 12 of the 49 changed routes worse; the first two: 176 valid,
  # median 3.20; all four: 177 valid (ESP_SantBoideLlobregat-4), median 2.83.
  continuations: [straightest, longest, rightmost, leftmost]
  # ... but no farther than v0 T + a T^2 / 2 by the goal's last step T, with this acceleration
  # (vehicle 1's a_max): a longer continuation may loop back past the start.
  reach_accel_mps2: 11.5
  # The reference follows real lanes this far before the start and after the goal lanelet.
  lead_in_out_m: 60.0
reference_path:
  # Final vertex spacing (see ReferencePathConfig for the trade-off).
  spacing_m: 0.5
  # Control-point spacing of the smoothing cubic B-spline.
  control_spacing_m: 4.0
  # Distance over which a lane change blends from one centre line into the next.
  lane_change_length_m: 40.0
  # Straight extension beyond both ends, so start and goal lie well inside.
  extension_m: 50.0
  # The driver's line through tight corners: where the smoothed centre line curves more than
  # trigger_curvature, the reference moves inside the route's lanes (edge_clearance_m from their
  # edges) to lower its curvature and curvature rate (NLopt L-BFGS, bounded). A 7 m corner's
  # centre line needs 0.4 rad/s of steering (the KS limit) at 4 m/s; see LineOptimiserConfig.
  line_optimiser:
    trigger_curvature: 0.1          # 1/m (0: off)
    window_m: 30.0                  # optimised this far before and after the tight part
    edge_clearance_m: 0.9           # half the widest vehicle (0.85 m) plus a margin
    weight_curvature: 1.0           # per (1/m)^2 m
    weight_curvature_rate: 4.0      # per (1/m^2)^2 m
    weight_offset: 0.002            # per m^2 m
    control_spacing_m: 2.0          # the offsets: a cubic B-spline with controls this far apart
    max_evaluations: 3000
frame:
  # Largest |d| in the projection domain (CommonRoad's CLCS default).
  lateral_limit_m: 20.0
  # Smallest 1 - kappa*d accepted: keeps points a tenth of the radius off the curvature centre.
  min_q: 0.1
