name: enemy_above
description: Collision course from slightly above (elevation 10 degrees), no net.
duration_s: 30
seed: 51
ally:
  start_ned_m: [0, 0, -20]
  cruise_speed_mps: 4
  mission: [[200, 0, -20]]
enemies:
  - size: medium
    trajectory: {kind: collision, closing_speed_mps: 8, miss_distance_m: 0, time_to_impact_s: 5, elevation_deg: 10}
expect:
  min_separation_m: 3
  collided: false
