# CommonRoad vehicle type 2 (BMW 320i), vehiclemodels 3.0.2 parameters (the checker's set).
vehicle:
  type: 2
  name: BMW 320i
  length_m: 4.508
  width_m: 1.610
  cog_to_front_axle_m: 1.1561957064
  cog_to_rear_axle_m: 1.4227170936
  steering_angle_min_rad: -1.066
  steering_angle_max_rad: 1.066
  steering_velocity_min_radps: -0.4
  steering_velocity_max_radps: 0.4
  velocity_min_mps: -13.9
  velocity_max_mps: 50.8
  velocity_switch_mps: 7.319
  acceleration_max_mps2: 11.5
