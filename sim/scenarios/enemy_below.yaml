name: enemy_below
description: Collision course from slightly below (elevation -10 degrees), camera pitched down 5 degrees, no net.
duration_s: 30
seed: 52
ally:
  start_ned_m: [0, 0, -25]
  cruise_speed_mps: 4
  camera_pitch_deg: -5
  mission: [[200, 0, -25]]
enemies:
  - size: medium
    trajectory: {kind: collision, closing_speed_mps: 8, miss_distance_m: 0, time_to_impact_s: 5, elevation_deg: -10}
expect:
  min_separation_m: 3
  collided: false
