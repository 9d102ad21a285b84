name: overtaking
description: The ally overtakes a slower enemy flying the same track ahead of it, no net.
duration_s: 40
seed: 31
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 5
  mission: [[250, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: constant_velocity, start_ned_m: [30, 0, -20], velocity_ned_mps: [2, 0, 0]}
expect:
  min_separation_m: 3
  collided: false
  max_offboard_entries: 1
