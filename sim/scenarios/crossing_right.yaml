name: crossing_right
description: Enemy crossing from the right on a collision course, no net.
duration_s: 30
seed: 22
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 4
  mission: [[200, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: collision, closing_speed_mps: 7, miss_distance_m: 0, time_to_impact_s: 6, azimuth_deg: 30}
expect:
  min_separation_m: 3
  collided: false
  max_offboard_entries: 1
