name: hover_on_path
description: An enemy hovers on the mission path; the ally must go around it without a net.
duration_s: 40
seed: 41
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 4
  mission: [[120, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: hover, start_ned_m: [40, 0, -20], amplitude_m: 0.3, period_s: 4}
expect:
  min_separation_m: 3
  collided: false
