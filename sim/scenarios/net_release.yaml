name: net_release
description: Tracking with a net until the net is released at 8 s; from then on the ally must avoid.
duration_s: 35
seed: 71
has_net: true
net_release_s: 8
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 2
  mission: [[150, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: constant_velocity, start_ned_m: [40, 0, -20], velocity_ned_mps: [-2, 0, 0]}
expect:
  captured: false
  min_separation_m: 3
  collided: false
