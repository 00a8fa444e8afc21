# CommonRoad vehicle type 3 (VW Vanagon), vehiclemodels 3.0.2 parameters.
vehicle:
  type: 3
  name: VW Vanagon
  length_m: 4.569
  width_m: 1.844
  cog_to_front_axle_m: 1.1507916024
  cog_to_rear_axle_m: 1.3211363976
  steering_angle_min_rad: -1.023
  steering_angle_max_rad: 1.023
  steering_velocity_min_radps: -0.4
  steering_velocity_max_radps: 0.4
  velocity_min_mps: -11.2
  velocity_max_mps: 41.7
  velocity_switch_mps: 7.824
  acceleration_max_mps2: 11.5
