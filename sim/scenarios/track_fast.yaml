name: track_fast
description: Net on board; an enemy crosses ahead at 3 m/s.
duration_s: 40
seed: 62
has_net: true
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 2
  mission: [[100, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: constant_velocity, start_ned_m: [20, -12, -20], velocity_ned_mps: [0, 3, 0]}
expect:
  captured: true
  capture_within_s: 30
