name: track_slow
description: Net on board; a slow enemy crosses ahead at 1.5 m/s and must be captured.
duration_s: 40
seed: 61
has_net: true
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 2
  mission: [[100, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: constant_velocity, start_ned_m: [18, -6, -20], velocity_ned_mps: [0, 1.5, 0]}
expect:
  captured: true
  capture_within_s: 25
  max_offboard_entries: 1
