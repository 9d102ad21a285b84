name: two_enemies
description: Two enemies on collision courses, the second 8 s after the first, no net.
duration_s: 40
seed: 91
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 4
  mission: [[250, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: collision, closing_speed_mps: 7, miss_distance_m: 0, time_to_impact_s: 5}
  - size: large
    start_s: 0
    trajectory: {kind: collision, closing_speed_mps: 7, miss_distance_m: 0, time_to_impact_s: 15, azimuth_deg: 20}
expect:
  min_separation_m: 3
  collided: false
  max_offboard_entries: 2
