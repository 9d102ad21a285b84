name: track_weave
description: Net on board; an enemy weaves sideways (2 m, 6 s period) while drifting across.
duration_s: 45
seed: 63
has_net: true
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 2
  mission: [[100, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: weave, start_ned_m: [18, -4, -20], velocity_ned_mps: [0, 1, 0], amplitude_m: 2, period_s: 6}
expect:
  captured: true
  capture_within_s: 35
