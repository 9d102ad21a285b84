name: bad_kind
duration_s: 10
ally:
  start_ned_m: [0, 0, -20]
  mission: [[10, 0, -20]]
enemies:
  - size: huge
    trajectory: {kind: hover}
