name: bad_range
duration_s: 10
ally:
  start_ned_m: [0, 0, -20]
  mission: [[10, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: collision, closing_speed_mps: 99}
