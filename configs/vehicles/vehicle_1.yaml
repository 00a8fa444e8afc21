# CommonRoad vehicle type 1 (Ford Escort), vehiclemodels 3.0.2 parameters (the checker's set).
vehicle:
  type: 1
  name: Ford Escort
  length_m: 4.298
  width_m: 1.674
  cog_to_front_axle_m: 0.88392     # a_f
  cog_to_rear_axle_m: 1.50876      # b_r
  steering_angle_min_rad: -0.910
  steering_angle_max_rad: 0.910
  steering_velocity_min_radps: -0.4
  steering_velocity_max_radps: 0.4
  velocity_min_mps: -13.9
  velocity_max_mps: 45.8
  velocity_switch_mps: 4.755
  acceleration_max_mps2: 11.5
