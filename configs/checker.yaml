# frenetix check: TR1 weights and the road rule. Every key required.
tr1:
  # Competition report (arXiv 2411.06425, 2512.19564): [0.01, 22, 8, 5]. The public checker's
  # code uses lane_center 0.5 instead of 5.
  jerk_lon: 0.01
  steering_rate: 22.0
  distance_obstacles: 8.0
  lane_center: 5.0
  w_dist: 0.2
road:
  # Lanelet types that are not road. [] matches the public checker (every lanelet counts);
  # the competition rule is [sidewalk, bicycleLane].
  excluded_types: []
