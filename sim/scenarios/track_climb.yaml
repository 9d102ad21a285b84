name: track_climb
description: >
  Net on board; an enemy crosses ahead at 1.5 m/s while climbing at 0.5 m/s, so the net must
  follow it up (the other track_* targets fly level).
duration_s: 40
seed: 64
has_net: true
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 2
  mission: [[100, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: constant_velocity, start_ned_m: [18, -6, -19], velocity_ned_mps: [0, 1.5, -0.5]}
expect:
  captured: true
  capture_within_s: 25
  max_offboard_entries: 1
