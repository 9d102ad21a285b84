name: birds_only
description: Only birds about; kestrel must not react.
duration_s: 30
seed: 101
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 4
  mission: [[150, 0, -20]]
birds:
  count: 6
  centre_ned_m: [60, 0, -20]
  radius_m: 50
expect:
  no_offboard: true
