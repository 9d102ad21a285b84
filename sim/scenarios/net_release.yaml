name: net_release
description: >
  Tracking with a net until the net is released at 4 s; from then on the ally must avoid. (The
  release was at 8 s, but the enemy starts 40 m ahead closing at 2 m/s against the ally's own
  2 m/s mission: without any approach it is 8 m away at 8 s and 2 s from impact, and a tracking
  law that approaches at all has it in the net before 8 s. Released at 4 s it is about 20 m
  away: tracking first, then a real avoidance.)
duration_s: 35
seed: 71
has_net: true
net_release_s: 4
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
